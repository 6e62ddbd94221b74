// The Sweep / Map GUI (Qt Test, offscreen): plots built from results, the Eq. 35 overlay, the
// dock running a real (short) sweep, opening a cell, session round trip, offscreen PNGs.
#include <QImage>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>
#include <cmath>

#include "DockRun.hpp"
#include "MapPlot.hpp"
#include "SweepDock.hpp"
#include "SweepPlot.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/model/predictions.hpp"

Q_DECLARE_METATYPE(chainlab::Scenario)

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// A result with known numbers, no physics: cell k has Δτ_max = k / 10 for every oscillator.
SweepResult syntheticResult(std::vector<SweepAxis> axes, std::vector<std::size_t> oscillators) {
    SweepResult r;
    r.definition.base = basicScenario(3);
    r.definition.axes = std::move(axes);
    r.definition.oscillators = std::move(oscillators);
    for (std::size_t k = 0; k < r.definition.cellCount(); ++k) {
        SweepCell c;
        c.values = cellValues(r.definition, k);
        c.status = CellStatus::Ok;
        for (std::size_t i : r.definition.oscillators) {
            CellOscillator o;
            o.i = i == kLastOscillator ? 3 : i;
            o.dtauMax = static_cast<double>(k) / 10.0;
            o.rMax = 0.01 * static_cast<double>(k);
            c.oscillators.push_back(o);
        }
        r.cells.push_back(c);
    }
    return r;
}

}  // namespace

class SweepUiTest : public QObject {
    Q_OBJECT
  private slots:
    void sweepPlotHasOneGraphPerOscillatorWithGapsForFailedCells() {
        SweepResult r = syntheticResult({{"a0", {0.1, 0.2, 0.3}}}, {1, kLastOscillator});
        r.cells[1].status = CellStatus::Failed;
        SweepPlot plot;
        plot.setResult(&r);
        plot.rebuild();
        QCOMPARE(plot.graphCount(), 2);
        QCOMPARE(plot.graph(0)->data()->size(), 3);
        QCOMPARE(plot.graph(0)->data()->at(2)->value, 0.2);
        QVERIFY(std::isnan(plot.graph(1)->data()->at(1)->value));
        QCOMPARE(plot.graph(1)->name(), QStringLiteral("Xₙ"));
        QCOMPARE(plot.cellNearest(0.29), 2);
    }

    void mapPlotColoursCellsAndOverlaysEq35() {
        const SweepResult r =
            syntheticResult({{"alpha", {0.5, 1.0, 1.5}}, {"Omega", {1.0, 2.0}}}, {3});
        MapPlot plot;
        plot.setResult(&r);
        plot.rebuild();
        QCOMPARE(plot.colorMap()->data()->keySize(), 3);
        QCOMPARE(plot.colorMap()->data()->valueSize(), 2);
        QCOMPARE(plot.colorMap()->data()->cell(1, 1), 0.4);  // cell 1 + 3·1
        QCOMPARE(plot.cellAt(1.02, 1.95), 4);
        QCOMPARE(plot.cellAt(5.0, 1.0), -1);
        QVERIFY(plot.colorMap()->colorScale() != nullptr);
        QVERIFY(plot.colorMap()->gradient().periodic());  // Δτ_max: 0 ≡ 1
        const QVector<QPointF> curve = plot.predictionCurve();
        QVERIFY(curve.size() > 100);
        bool checked = false;
        for (const QPointF& p : curve) {
            if (std::fabs(p.x() - 1.0) < 1e-9) {
                QVERIFY(std::fabs(p.y() - antiPhasePredictionUniform(1.0, 0.1, 0.5)) < 1e-12);
                checked = true;
            }
        }
        QVERIFY(checked);
    }

    void dockRunsASweepAndOpensACell() {
        qRegisterMetaType<chainlab::Scenario>();
        SweepDock dock;
        Scenario base = basicScenario(3);
        base.run.tauEnd = 300.0;
        SweepDefinition d;
        d.base = base;
        d.axes = {{"a0", {0.3, 0.5}}};
        d.oscillators = {1, kLastOscillator};
        d.omegaRule = OmegaRule::AntiPhasePrediction;
        dock.setDefinition(d);
        const Parsed<SweepDefinition> fromForm = dock.definitionFromForm();
        QVERIFY(fromForm.ok());
        QCOMPARE(fromForm.value->axes[0].values, (std::vector<double>{0.3, 0.5}));
        QSignalSpy finished(&dock, &SweepDock::finished);
        QVERIFY(dock.start());
        QVERIFY(dock.isRunning() || finished.count() == 1);
        QVERIFY(finished.wait(60000));
        QCOMPARE(dock.result().count(CellStatus::Ok), std::size_t{2});
        QCOMPARE(dock.sweepPlot()->graphCount(), 2);
        QSignalSpy opened(&dock, &SweepDock::openScenarioRequested);
        emit dock.sweepPlot()->cellClicked(1);
        QCOMPARE(opened.count(), 1);
        const auto s = opened.at(0).at(0).value<chainlab::Scenario>();
        QCOMPARE(s.excitation.a0, 0.5);
        QVERIFY(std::fabs(s.excitation.Omega - 2.0736) < 1e-4);

        // The session keeps the results: a new dock shows them without recomputing.
        SweepDock restored;
        QString error;
        QVERIFY2(restored.fromJson(dock.toJson(), &error), qPrintable(error));
        QCOMPARE(sweepCsv(restored.result()), sweepCsv(dock.result()));
        QVERIFY(!restored.isRunning());
    }

    void invalidFormIsRefusedAtTheForm() {
        SweepDock dock;
        Scenario base = basicScenario(3);
        base.chain.kind = ChainKind::Links;
        base.chain.links = basicScenario(3).buildChain();
        dock.setBaseScenario(base);
        SweepDefinition d;
        d.base = base;
        d.axes = {{"alpha", {0.5, 1.0}}};
        dock.setDefinition(d);
        QVERIFY(!dock.start());
        QVERIFY(!dock.isRunning());
    }

    // The figures the CLI writes through these classes typeset X₁ and Ω⁽²⁾ as the GUI does.
    void labelsAreTypesetAsInTheGui() {
        QCOMPARE(QString::fromStdString(typesetSymbols("X_1")), QStringLiteral("X₁"));
        QCOMPARE(QString::fromStdString(typesetSymbols("X_i vs X_0")), QStringLiteral("Xᵢ vs X₀"));
        QCOMPARE(QString::fromStdString(typesetSymbols("X_10 vs X_i−1")),
                 QStringLiteral("X₁₀ vs Xᵢ₋₁"));
        QCOMPARE(QString::fromStdString(typesetSymbols("Ω^(2), Eq. 35")),
                 QStringLiteral("Ω⁽²⁾, Eq. 35"));
        QCOMPARE(QString::fromStdString(typesetSymbols("ΔX_i = X_i^max − X_i^min")),
                 QStringLiteral("ΔXᵢ = Xᵢᵐᵃˣ − Xᵢᵐⁱⁿ"));
        // Δτ_max and r_max keep their underscore (as in the GUI); unknown marks stay.
        QCOMPARE(QString::fromStdString(typesetSymbols("Δτ_max, r_max, X_q, a^b")),
                 QStringLiteral("Δτ_max, r_max, X_q, a^b"));
        for (SweepQuantity q : kSweepQuantities) {
            const QString label = QString::fromStdString(sweepQuantityLabel(q));
            QVERIFY2(!label.contains(QLatin1String("X_")) && !label.contains('^'),
                     qPrintable(label));
        }
        QCOMPARE(QString::fromStdString(sweepQuantityLabel(SweepQuantity::DtauMax)),
                 QStringLiteral("Δτ_max/T (Xᵢ vs X₀)"));
        QCOMPARE(QString::fromStdString(sweepAxisLabel("X0")), QStringLiteral("Xᵢ₀"));
        QCOMPARE(QString::fromStdString(sweepAxisLabel("Omega")), QStringLiteral("Ω"));

        SweepResult sweep = syntheticResult({{"a0", {0.1, 0.2}}}, {1, kLastOscillator});
        SweepPlot plot;
        plot.setResult(&sweep);
        FigureOptions options;
        options.title = "Fig. 14 — X_n vs X_0";
        plot.setOptions(options);
        plot.rebuild();
        QCOMPARE(plot.titleText(), QStringLiteral("Fig. 14 — Xₙ vs X₀"));
        QCOMPARE(plot.graph(0)->name(), QStringLiteral("X₁"));
        QCOMPARE(plot.yAxis->label(), QStringLiteral("Δτ_max/T (Xᵢ vs X₀)"));
        QCOMPARE(plot.xAxis->label(), QStringLiteral("a0"));

        SweepResult map = syntheticResult({{"alpha", {0.5, 1.0}}, {"Omega", {1.0, 2.0}}}, {3});
        MapPlot mapPlot;
        mapPlot.setResult(&map);
        mapPlot.rebuild();
        QCOMPARE(mapPlot.predictionName(), QStringLiteral("Ω⁽²⁾, Eq. 35"));
        QCOMPARE(mapPlot.colorScale()->axis()->label(), QStringLiteral("Δτ_max/T (Xᵢ vs X₀), X₃"));
        QCOMPARE(mapPlot.xAxis->label(), QStringLiteral("α"));
    }

    // A map by response period: one flat colour per period, not periodic apart, failed cells
    // grey; the colour scale names the chain's period, not an oscillator's.
    void mapPlotColoursCellsByPeriod() {
        SweepResult r = syntheticResult({{"a0", {1.0, 2.0, 3.0, 4.0, 5.0}}, {"Omega", {1.0}}}, {3});
        const int periods[] = {1, 2, 3, 0};
        for (std::size_t k = 0; k < 4; ++k) {
            ResponseClassification c;
            c.period = periods[k];
            c.kind = c.period > 0 ? ResponseKind::Periodic : ResponseKind::QuasiPeriodic;
            r.cells[k].response = c;
        }
        r.cells[4].status = CellStatus::Failed;
        MapPlot plot;
        plot.setResult(&r);
        FigureOptions options;
        options.quantity = SweepQuantity::Period;
        plot.setOptions(options);
        plot.rebuild();
        QCPColorMapData* data = plot.colorMap()->data();
        QList<QRgb> colours;
        for (int ix = 0; ix < 4; ++ix) {
            QCOMPARE(data->cell(ix, 0), double(periods[ix]));
            colours.push_back(
                plot.colorMap()->gradient().color(data->cell(ix, 0), plot.colorMap()->dataRange()));
        }
        QVERIFY(std::isnan(data->cell(4, 0)));
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b) QVERIFY2(colours[a] != colours[b], "periods alike");
        // Each period is one level: p ± 0.4 has p's colour.
        const QCPRange range = plot.colorMap()->dataRange();
        QCOMPARE(plot.colorMap()->gradient().color(2.4, range),
                 plot.colorMap()->gradient().color(2.0, range));
        QCOMPARE(plot.colorScale()->axis()->label(),
                 QStringLiteral("response period p (0: not periodic)"));
        QCOMPARE(QString::fromStdString(sweepQuantityName(SweepQuantity::Period)),
                 QStringLiteral("period"));
    }

    // The chaos test's periods: form → definition → form, and saved with the dock.
    void chaosTestPeriodsGoIntoTheDefinition() {
        SweepDock dock;
        dock.setBaseScenario(basicScenario(3));
        auto* periods = dock.findChild<QSpinBox*>(QStringLiteral("lyapunovPeriods"));
        QVERIFY(periods);
        QCOMPARE(periods->specialValueText(), QStringLiteral("off"));
        QVERIFY(!periods->toolTip().isEmpty());
        periods->setValue(500);
        const Parsed<SweepDefinition> d = dock.definitionFromForm();
        QVERIFY(d.ok());
        QCOMPARE(d.value->lyapunovPeriods, 500);
        SweepDock other;
        nlohmann::json state = dock.toJson();
        state["result"] = nullptr;  // no run yet: the form alone
        QVERIFY(other.fromJson(state));
        QCOMPARE(other.findChild<QSpinBox*>(QStringLiteral("lyapunovPeriods"))->value(), 500);
    }

    // A sweep's figure is titled by what was swept, not by its base preset's title.
    void figuresAreTitledByTheSweep() {
        SweepDefinition fig9a;
        fig9a.base = basicScenario(3);
        fig9a.base.title = "Fig. 6b — anti-phase vibrations";
        fig9a.axes = {{"a0", {0.05, 0.1}}};
        fig9a.omegaRule = OmegaRule::AntiPhasePrediction;
        QCOMPARE(QString::fromStdString(sweepFigureTitle(fig9a)),
                 QStringLiteral("Sweep of a0, Ω at the anti-phase prediction, n = 3"));
        SweepDefinition map;
        map.base = basicScenario(3);
        map.axes = {{"alpha", {0.5, 1.0}}, {"Omega", {1.0, 2.0}}};
        QCOMPARE(QString::fromStdString(sweepFigureTitle(map)),
                 QStringLiteral("Map of α × Ω, n = 3"));
        SweepDefinition overN;
        overN.base = basicScenario(3);
        overN.base.excitation.Omega = 2.074;
        overN.base.friction.enabled = true;
        overN.base.friction.mu = 0.05;
        overN.axes = {{"n", {2, 4}}};
        QCOMPARE(QString::fromStdString(sweepFigureTitle(overN)),
                 QStringLiteral("Sweep of n, Ω = 2.074, dry friction μ = 0.05"));
        // The dock titles its plot the same way.
        SweepDock dock;
        SweepResult r = syntheticResult({{"a0", {0.1, 0.2}}}, {1});
        r.definition.omegaRule = OmegaRule::AntiPhasePrediction;
        r.definition.base.title = "Fig. 6b — anti-phase vibrations";
        dock.setResult(r);
        QCOMPARE(dock.sweepPlot()->titleText(),
                 QStringLiteral("Sweep of a0, Ω at the anti-phase prediction, n = 3"));
    }

    void offscreenPngsAreDrawn() {
        QTemporaryDir dir;
        const SweepResult map =
            syntheticResult({{"beta", {0.0, 0.25, 0.5}}, {"Omega", {0.5, 1.0, 2.0}}}, {3});
        const std::string path = dir.filePath(QStringLiteral("map.png")).toStdString();
        std::string error;
        QVERIFY2(writeMapPng(map, FigureOptions{}, path, &error), error.c_str());
        const QImage image(QString::fromStdString(path));
        QCOMPARE(image.width(), 900);
        QVERIFY(image.pixel(450, 300) != image.pixel(5, 5));  // something was drawn
        const SweepResult sweep = syntheticResult({{"a0", {0.1, 0.2, 0.3}}}, {1, 2});
        const std::string line = dir.filePath(QStringLiteral("sweep.png")).toStdString();
        QVERIFY2(writeSweepPng(sweep, FigureOptions{}, line, &error), error.c_str());
        QVERIFY(QFile::exists(QString::fromStdString(line)));
        QVERIFY(!writeMapPng(sweep, FigureOptions{}, line, &error));  // a sweep is no map
    }

    // The docks' shared run: Run off and Cancel on while it runs, the posted updates and the
    // result handed over on the GUI thread, Cancel reaching the worker, the label as
    // progressText writes it; destroying it mid-run cancels and joins the worker.
    void theDocksRunHandsOverUpdatesAndTheResult() {
        QPushButton run, cancel;
        QProgressBar bar;
        QLabel label;
        std::vector<int> posted;
        int result = 0;
        bool cancelled = true;
        DockRun<int, int>::Handlers handlers;
        handlers.progress = [&](std::vector<int>& updates, const RunProgress&) {
            posted.insert(posted.end(), updates.begin(), updates.end());
        };
        handlers.finished = [&](int&& r, bool c) {
            result = r;
            cancelled = c;
        };
        {
            DockRun<int, int> job(RunControls{&run, &cancel, &bar, &label, QStringLiteral("runs")},
                                  handlers);
            QVERIFY(!cancel.isEnabled());
            QVERIFY(job.start(
                [](DockRun<int, int>::Job& j) {
                    int sum = 0;
                    for (int k = 1; k <= 4; ++k) {
                        RunProgress p;
                        p.done = static_cast<std::size_t>(k);
                        p.total = 4;
                        j.post(k, p);
                        sum += k;
                    }
                    return sum;
                },
                4, QStringLiteral("Starting")));
            QVERIFY(!run.isEnabled() && cancel.isEnabled());
            QCOMPARE(label.text(), QStringLiteral("Starting"));
            QVERIFY(job.wait(10000));
            QCOMPARE(result, 10);
            QVERIFY(!cancelled);
            QCOMPARE(posted, (std::vector<int>{1, 2, 3, 4}));
            QVERIFY(run.isEnabled() && !cancel.isEnabled());
            QCOMPARE(bar.value(), 4);
            QVERIFY2(label.text().startsWith(QStringLiteral("4 / 4 runs — elapsed")),
                     qPrintable(label.text()));

            // Cancel reaches the worker, which returns what it has.
            QVERIFY(job.start(
                [](DockRun<int, int>::Job& j) {
                    while (!j.cancelled()) QThread::msleep(1);
                    return -1;
                },
                1, QString()));
            QVERIFY(job.isRunning());
            job.cancel();
            QVERIFY(job.wait(10000));
            QCOMPARE(result, -1);
            QVERIFY(cancelled);

            QVERIFY(job.start(
                [](DockRun<int, int>::Job& j) {
                    while (!j.cancelled()) QThread::msleep(1);
                    return 0;
                },
                1, QString()));
        }  // destroyed running: cancelled and joined, nothing handed over
        QCOMPARE(result, -1);
        RunProgress p;
        p.done = 3;
        p.total = 8;
        p.failed = 1;
        p.elapsedSeconds = 65;
        p.remainingSeconds = 7;
        QCOMPARE(progressText(p, QStringLiteral("cells")),
                 QStringLiteral("3 / 8 cells, 1 failed — elapsed 1:05, remaining ~0:07"));
    }
};

QTEST_MAIN(SweepUiTest)
#include "sweep_ui_test.moc"
