// The Space–time tab of a live run: a linear chain started on its steady state above the pass
// band shows the evanescent wave of the closed form (transmission.hpp), bin by bin; a long chain
// is decimated to the tab's columns and bins; a hidden tab neither folds chunks in nor redraws,
// and shows when raised the grid of a tab shown all along, as far as the store holds it.
#include <QDockWidget>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <complex>

#include "MainWindow.hpp"
#include "SpaceTimeLayer.hpp"
#include "chainlab/analyse/transmission.hpp"
#include "main_window_test_support.hpp"
#include "plots/SpaceTimePlot.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

constexpr int kSpaceTimeTab = 7;  // in MainWindow::plots()

// β = 0, Ω = 2.1 above the band edge 2√α = 2, from X_i = Re Z_i, X_i' = Re iΩZ_i: no transient.
Scenario evanescentChain(std::size_t n, const std::vector<std::complex<double>>& Z) {
    Scenario s = basicScenario(n);
    s.chain.beta = 0.0;
    s.excitation.Omega = 2.1;
    s.run.samplesPerPeriod = 64;
    s.run.tauEnd = 30 * s.excitation.period();
    s.initialX.clear();
    s.initialV.clear();
    for (const auto& z : Z) {
        s.initialX.push_back(z.real());
        s.initialV.push_back((std::complex<double>(0, 2.1) * z).real());
    }
    return s;
}

// The space–time grid of a run to its end, the tab shown all along or raised only at the end.
struct RunGrid {
    std::vector<SpaceTimeColumn> columns;
    std::size_t samplesPerColumn = 0, completedColumns = 0, foldedWhileHidden = 0;
    std::size_t recentSamples = 0;
    double recentFirstTau = 0.0;
    std::vector<double> cells;  // the drawn map, column by column
};

RunGrid runGrid(const Scenario& s, int periods, bool shownAllAlong) {
    RunGrid out;
    MainWindow w(testing::quietWindowOptions());
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return out;
    auto* plot = qobject_cast<SpaceTimePlot*>(w.plots()[kSpaceTimeTab]);
    plot->setPeriodsShown(periods);
    w.raisePlot(shownAllAlong ? kSpaceTimeTab : 0);
    if (!testing::runToEnd(w, s)) return out;
    if (!shownAllAlong) {
        QTest::qWait(100);  // refresh ticks pass
        if (const SpaceTimeAccumulator* folded = plot->foldedGrid())
            out.foldedWhileHidden = folded->completedColumns();
        w.raisePlot(kSpaceTimeTab);
    }
    w.refreshAll();
    if (!QTest::qWaitFor([&] { return plot->hasData(); }, 10000)) return out;
    const SpaceTimeAccumulator* grid = plot->grid();
    out.columns.assign(grid->columns().begin(), grid->columns().end());
    out.samplesPerColumn = grid->samplesPerColumn();
    out.completedColumns = grid->completedColumns();
    out.recentSamples = w.controller().store().recentSamples();
    out.recentFirstTau = w.controller().store().recentFirstTau();
    QCPColorMapData* map = plot->layer().map()->data();
    for (int k = 0; k < map->keySize(); ++k)
        for (int i = 0; i < map->valueSize(); ++i) out.cells.push_back(map->cell(k, i));
    return out;
}

bool sameColumn(const SpaceTimeColumn& a, const SpaceTimeColumn& b) {
    return a.tauFrom == b.tauFrom && a.tauTo == b.tauTo && a.X == b.X;
}

}  // namespace

class SpaceTimeViewTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void evanescentWaveAsTheClosedForm() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* plot = qobject_cast<SpaceTimePlot*>(w.plots()[kSpaceTimeTab]);
        QVERIFY(plot);
        QCOMPARE(plot->title(), QStringLiteral("Space–time"));
        QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("SpaceTimeDock")));
        const std::size_t n = 12;
        const Scenario base = basicScenario(n);
        const auto Z = uniformChainTransmission(n, base.chain.alpha, base.chain.gamma,
                                                base.excitation.a0, 2.1);
        w.raisePlot(kSpaceTimeTab);
        QVERIFY(testing::runToEnd(w, evanescentChain(n, Z)));
        w.refreshAll();
        QTRY_VERIFY_WITH_TIMEOUT(plot->hasData(), 10000);
        const SpaceTimeAccumulator* grid = plot->grid();
        QVERIFY(grid);
        QCOMPARE(grid->oscillatorBins(), n);  // a bin per oscillator
        // The last 20 periods of 64 samples in at most kColumns columns.
        QCOMPARE(grid->samplesPerColumn(), std::size_t(3));
        QVERIFY(grid->columns().size() <= SpaceTimePlot::kColumns);
        QVERIFY(grid->columns().size() >= 20 * 64 / 3 - 1);
        // Per oscillator the largest |X_i| over the window is its amplitude |Z_i|, sampled
        // 64 times a period: within 1 − cos(π/64) = 1.2e-3 below it.
        for (std::size_t i = 0; i < n; ++i) {
            double peak = 0.0;
            for (const SpaceTimeColumn& c : grid->columns())
                peak = std::max(peak, std::fabs(c.X[i]));
            const double exact = std::abs(Z[i]);
            QVERIFY2(peak <= exact * (1 + 1e-6) && peak >= exact * (1 - 1.3e-3),
                     qPrintable(QStringLiteral("i %1: %2 vs %3").arg(i + 1).arg(peak).arg(exact)));
        }
        // The colour scale is symmetric about rest, at the largest |X| shown (oscillator 1).
        const QCPRange range = plot->layer().map()->dataRange();
        QCOMPARE(range.lower, -range.upper);
        QVERIFY(std::fabs(range.upper - std::abs(Z[0])) < 1.3e-3 * std::abs(Z[0]));
        QCOMPARE(plot->layer().map()->data()->keySize(), int(grid->columns().size()));
        QCOMPARE(plot->layer().map()->data()->valueSize(), int(n));
    }

    void longChainIsDecimatedAndHiddenTabNotRedrawn() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* plot = qobject_cast<SpaceTimePlot*>(w.plots()[kSpaceTimeTab]);
        plot->setPeriodsShown(4);
        w.raisePlot(0);  // the space–time tab hidden behind the time series
        Scenario s = basicScenario(2000);
        s.run.samplesPerPeriod = 400;  // 1600 samples in 4 periods: 3 per column
        s.run.tauEnd = 3 * s.excitation.period();
        const quint64 drawsBefore = plot->draws();
        QVERIFY(testing::runToEnd(w, s));
        QTest::qWait(300);  // refresh ticks pass
        QCOMPARE(plot->draws(), drawsBefore);
        QVERIFY(plot->grid() && plot->grid()->completedColumns() > 0);
        w.raisePlot(kSpaceTimeTab);
        QTRY_VERIFY_WITH_TIMEOUT(plot->hasData(), 10000);
        const SpaceTimeAccumulator* grid = plot->grid();
        QCOMPARE(grid->oscillatorBins(), SpaceTimePlot::kBins);
        QCOMPARE(grid->samplesPerColumn(), std::size_t(3));
        QVERIFY(grid->columns().size() <= SpaceTimePlot::kColumns);
        QCOMPARE(plot->layer().map()->data()->valueSize(), int(SpaceTimePlot::kBins));
        // The y axis spans the chain, not the bins.
        QCOMPARE(plot->yAxis->range().upper, 2000.5);
        const quint64 drawn = plot->draws();
        w.refreshAll();  // nothing new: no redraw
        QCOMPARE(plot->draws(), drawn);
    }

    // A run many times longer than the store's full-resolution tier (at least 50 periods), the tab
    // hidden until the end: it folded nothing meanwhile, and then shows the grid a tab shown
    // all along shows, cell for cell.
    void hiddenTabShowsTheGridOfAShownOne() {
        Scenario s = basicScenario(6);
        s.run.samplesPerPeriod = 64;
        s.run.tauEnd = 400 * s.excitation.period();
        const RunGrid shown = runGrid(s, 20, true), raised = runGrid(s, 20, false);
        QVERIFY(!shown.columns.empty());
        QVERIFY(shown.recentSamples < 400 * 64 / 2);  // the store let go of most of the run
        // 20 periods of 64 samples, 3 to a column.
        QCOMPARE(shown.samplesPerColumn, std::size_t(3));
        QCOMPARE(shown.columns.size(), std::size_t(20 * 64 / 3 + 1));
        // Of the run's columns it folded only those of the first chunk.
        QVERIFY(raised.foldedWhileHidden < shown.completedColumns / 4);
        QCOMPARE(raised.samplesPerColumn, shown.samplesPerColumn);
        QCOMPARE(raised.columns.size(), shown.columns.size());
        for (std::size_t k = 0; k < shown.columns.size(); ++k)
            QVERIFY2(sameColumn(raised.columns[k], shown.columns[k]),
                     qPrintable(QString::number(k)));
        QCOMPARE(raised.cells, shown.cells);
    }

    // A window longer than the store holds at full resolution: the tab shown all along folded
    // the samples as they came; one raised at the end has only the store's, so it shows the
    // newest of the same columns, those whose samples the store holds whole, and no older one.
    void hiddenTabShowsWhatTheStoreHoldsOfALongerWindow() {
        Scenario s = basicScenario(6);
        s.run.samplesPerPeriod = 64;
        s.run.tauEnd = 400 * s.excitation.period();
        const RunGrid shown = runGrid(s, 200, true), raised = runGrid(s, 200, false);
        QVERIFY(!shown.columns.empty() && !raised.columns.empty());
        QCOMPARE(raised.samplesPerColumn, shown.samplesPerColumn);
        const std::size_t perColumn = shown.samplesPerColumn;
        // 200 periods of 64 samples fill the shown tab's columns; the store holds fewer.
        QCOMPARE(shown.columns.size(), (200 * 64 + perColumn - 1) / perColumn);
        QVERIFY(raised.recentSamples < 200 * 64);
        QVERIFY(raised.columns.size() < shown.columns.size());
        // Every column the store holds whole, and none it does not.
        QVERIFY(raised.columns.size() + 1 >= raised.recentSamples / perColumn);
        QVERIFY(raised.columns.size() <= raised.recentSamples / perColumn);
        QVERIFY(raised.columns.front().tauFrom >= raised.recentFirstTau);
        const std::size_t older = shown.columns.size() - raised.columns.size();
        for (std::size_t k = 0; k < raised.columns.size(); ++k)
            QVERIFY2(sameColumn(raised.columns[k], shown.columns[older + k]),
                     qPrintable(QString::number(k)));
    }
};

QTEST_MAIN(SpaceTimeViewTest)
#include "spacetime_view_test.moc"
