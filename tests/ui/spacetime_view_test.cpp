// The Space–time tab of a live run: a linear chain started on its steady state above the pass
// band shows the evanescent wave of the closed form (transmission.hpp), bin by bin; a long chain
// is decimated to the tab's columns and bins; a hidden tab keeps folding chunks in but does not
// redraw.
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
};

QTEST_MAIN(SpaceTimeViewTest)
#include "spacetime_view_test.moc"
