// The Frequency response dock (Qt Test, offscreen): a single Duffing oscillator's branches over
// Ω drawn stable solid and unstable dashed with the two folds of its hysteresis loop, the
// Bifurcation dock's sweeps over them, a click on a branch point opening that state and showing
// its orbit's Floquet multipliers, bad input refused at the form, the main window's entry, and
// the dock saved with the session and restored in another window without computing.
#include <QAction>
#include <QMenu>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "BifurcationDock.hpp"
#include "ContinuationDock.hpp"
#include "MainWindow.hpp"
#include "ParameterPanel.hpp"
#include "ui_test_support.hpp"

Q_DECLARE_METATYPE(chainlab::Scenario)

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// The n = 1 Duffing oscillator of tests/analysis/bifurcation_test.cpp (α = β = 1, γ = 0.05,
// a0 = 0.03), bistable between its harmonic-balance folds at Ω ≈ 1.084 and 1.170.
Scenario singleDuffing() {
    Scenario s = basicScenario(1);
    s.chain.kind = ChainKind::Links;
    s.chain.links.alphaLeft = {1.0};
    s.chain.links.betaLeft = {1.0};
    s.chain.links.gammaLeft = {0.05};
    s.chain.links.alphaRight = s.chain.links.betaRight = s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = 0.03;
    s.initialX = {0.0};
    return s;
}

bool runToEnd(ContinuationDock& dock) {
    QSignalSpy finished(&dock, &ContinuationDock::finished);
    if (!dock.start()) return false;
    return finished.wait(60000);
}

}  // namespace

class ContinuationDockTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        testing::isolate();
        qRegisterMetaType<chainlab::Scenario>();
    }

    void theDuffingLoopHasTwoFoldsAndAnUnstableMiddleBranch() {
        ContinuationDock dock;
        dock.resize(1200, 600);
        dock.setBaseScenario(singleDuffing());
        dock.setRequest("Omega", 0.9, 1.4);
        QVERIFY(runToEnd(dock));
        QVERIFY2(dock.problemsText().isEmpty(), qPrintable(dock.problemsText()));
        const SteadyStateContinuationResult& r = dock.result();
        QVERIFY(!r.branches.empty());
        // What is drawn is what was computed: the folds' parameters, one stable stretch on each
        // side of the loop and the unstable one between.
        std::vector<double> folds;
        for (const SteadyStateBranch& b : r.branches) {
            for (const ContinuationEvent& e : b.events) {
                if (e.type == ContinuationEventType::Fold) folds.push_back(e.parameter);
            }
        }
        std::vector<double> drawn = dock.plot()->eventParameters("fold");
        std::sort(folds.begin(), folds.end());
        std::sort(drawn.begin(), drawn.end());
        QCOMPARE(drawn, folds);
        QCOMPARE(folds.size(), std::size_t{2});
        QVERIFY2(std::fabs(folds[0] - 1.084) < 0.01 && std::fabs(folds[1] - 1.170) < 0.01,
                 qPrintable(QStringLiteral("folds %1 %2").arg(folds[0]).arg(folds[1])));
        QVERIFY(dock.plot()->stableGraphs() >= 2);
        QVERIFY(dock.plot()->unstableGraphs() >= 1);
        QCOMPARE(dock.plot()->xAxis->label(), QStringLiteral("Ω"));
        QCOMPARE(dock.plot()->yAxis->label(), QStringLiteral("amplitude of X₁"));
        QVERIFY2(dock.statusText().contains(QStringLiteral("2 fold")),
                 qPrintable(dock.statusText()));
        // Inside the loop the middle branch's points are unstable, the others stable.
        int stable = 0, unstable = 0;
        for (const ResponseBranch& b : dock.diagram().branches) {
            for (const ResponsePoint& p : b.points) {
                if (p.parameter > folds[0] + 0.01 && p.parameter < folds[1] - 0.01)
                    (p.stable ? stable : unstable) += 1;
            }
        }
        QVERIFY(stable > 0 && unstable > 0);
    }

    void aClickedPointRunsItsStateAndShowsItsMultipliers() {
        ContinuationDock dock;
        dock.resize(1200, 600);
        dock.show();
        dock.setBaseScenario(singleDuffing());
        dock.setRequest("Omega", 0.9, 1.4);
        QVERIFY(runToEnd(dock));
        QVERIFY(QTest::qWaitForWindowExposed(&dock));
        dock.plot()->replot();
        // The stable point of largest amplitude: the upper branch, near its fold.
        std::size_t branch = 0, index = 0;
        double largest = -1;
        int flat = 0, chosen = -1;
        for (std::size_t b = 0; b < dock.diagram().branches.size(); ++b) {
            const auto& points = dock.diagram().branches[b].points;
            for (std::size_t k = 0; k < points.size(); ++k, ++flat) {
                if (points[k].stable && points[k].event.empty() &&
                    points[k].amplitude[0] > largest) {
                    largest = points[k].amplitude[0];
                    branch = b;
                    index = k;
                    chosen = flat;
                }
            }
        }
        QVERIFY(chosen >= 0);
        const ResponsePoint& p = dock.diagram().branches[branch].points[index];
        QSignalSpy opened(&dock, &ContinuationDock::openScenarioRequested);
        dock.openPoint(chosen);
        QCOMPARE(opened.count(), 1);
        const Scenario s = opened.takeFirst().at(0).value<Scenario>();
        QCOMPARE(s.excitation.Omega, p.parameter);
        QVERIFY(std::fabs(s.initialX[0] - p.a[0] * std::cos(p.phi[0])) < 1e-12);
        QVERIFY(std::fabs(s.initialV[0] + p.parameter * p.a[0] * std::sin(p.phi[0])) < 1e-12);
        // Its orbit, shot from the slow-flow state: stable, two multipliers inside the circle
        // with the product exp(−γT) of a damped oscillator (Liouville).
        QVERIFY(dock.waitForSpectrum(30000));
        QCOMPARE(dock.spectrumPlot()->kind(), MultiplierPlot::Kind::Multipliers);
        const auto& mu = dock.spectrumPlot()->values();
        QCOMPARE(mu.size(), std::size_t{2});
        for (const auto& m : mu) QVERIFY(std::abs(m) < 1.0);
        const double T = 2 * M_PI / p.parameter;
        QVERIFY(std::fabs(std::abs(mu[0] * mu[1]) - std::exp(-0.05 * T)) < 1e-6);
        // The click in the plot finds the same point.
        const QPointF at = dock.plot()->pointPixel(branch, index);
        QCOMPARE(dock.plot()->pointAt(at), chosen);
    }

    void periodicOrbitsOfTheFullEquationsFoldWhereTheSlowFlowDoes() {
        ContinuationDock dock;
        dock.setBaseScenario(singleDuffing());
        dock.setRequest("Omega", 1.0, 1.3, "orbit");
        QVERIFY(runToEnd(dock));
        QVERIFY2(dock.problemsText().isEmpty(), qPrintable(dock.problemsText()));
        QVERIFY(dock.orbitResult().ok);
        std::vector<double> folds = dock.plot()->eventParameters("fold");
        std::sort(folds.begin(), folds.end());
        QCOMPARE(folds.size(), std::size_t{2});
        // Harmonic balance 1.0823 and 1.1718, within 2 %.
        QVERIFY2(std::fabs(folds[0] / 1.0823 - 1) < 0.02 && std::fabs(folds[1] / 1.1718 - 1) < 0.02,
                 qPrintable(QStringLiteral("folds %1 %2").arg(folds[0]).arg(folds[1])));
        QVERIFY(dock.plot()->titleText().contains(QStringLiteral("periodic orbits")));
        // A point's multipliers are shown as computed, on the unit circle.
        const ResponsePoint& p = dock.diagram().branches[0].points[1];
        dock.openPoint(1);
        QCOMPARE(dock.spectrumPlot()->kind(), MultiplierPlot::Kind::Multipliers);
        QCOMPARE(dock.spectrumPlot()->values(), p.multipliers);
    }

    void theSweepsAndTheLivePointAreDrawnOverTheBranches() {
        ContinuationDock dock;
        dock.setBaseScenario(singleDuffing());
        dock.setRequest("Omega", 0.9, 1.4);
        QVERIFY(runToEnd(dock));
        const int before = dock.plot()->plottableCount();
        BifurcationResult sweeps;
        sweeps.definition.base = singleDuffing();
        sweeps.definition.oscillators = {1};
        BifurcationCell cell;
        cell.value = 1.0;
        cell.status = CellStatus::Ok;
        cell.X = {{0.1}};
        cell.V = {{0.0}};
        sweeps.upCells = {cell};
        sweeps.downCells = {cell};
        dock.setSweeps(&sweeps);
        QCOMPARE(dock.plot()->plottableCount(), before + 2);  // up and down
        SteadyStateSummary summary;
        summary.oscillators.resize(1);
        summary.oscillators[0].harmonicAmplitude = 0.2;
        Scenario running = singleDuffing();
        running.excitation.Omega = 1.1;
        dock.setLiveSummary(running, &summary);
        dock.plot()->rebuild();
        QCOMPARE(dock.plot()->plottableCount(), before + 3);
        dock.setSweeps(nullptr);
    }

    void badInputIsRefusedNamingTheField() {
        ContinuationDock dock;
        dock.setBaseScenario(singleDuffing());
        dock.setRequest("kappa", 0.9, 1.4);
        QVERIFY(!dock.start());
        QVERIFY2(dock.problemsText().contains(QStringLiteral("Parameter")),
                 qPrintable(dock.problemsText()));
        dock.setRequest("Omega", 1.0, 1.0);
        QVERIFY(!dock.start());
        QVERIFY(dock.problemsText().contains(QStringLiteral("To")));
        Scenario friction = singleDuffing();
        friction.friction.enabled = true;
        dock.setBaseScenario(friction);
        dock.setRequest("Omega", 0.9, 1.4);
        QVERIFY(!dock.start());
        QVERIFY2(dock.problemsText().contains(QStringLiteral("friction")),
                 qPrintable(dock.problemsText()));
        QVERIFY(!dock.isRunning());
    }

    void theMainWindowOpensItWithThePanelsScenario() {
        MainWindow window;
        QAction* entry = nullptr;
        for (QAction* a : window.findChildren<QAction*>()) {
            if (a->text() == QStringLiteral("&Frequency response…")) entry = a;
        }
        QVERIFY(entry != nullptr);
        QCOMPARE(entry->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+F")));
        entry->trigger();
        auto* dock = window.findChild<ContinuationDock*>();
        QVERIFY(dock != nullptr);
        QVERIFY(!dock->isHidden());  // shown in the (unshown) window
        QCOMPARE(dock->baseScenario().size(),
                 window.findChild<ParameterPanel*>()->scenario().size());
    }

    // Saved with the session and opened in another window whose dock holds another form: the
    // form, the base scenario and the branches come back as they were, drawn, without a run.
    void theSessionKeepsTheFormAndTheBranches() {
        MainWindow::Options o;
        o.autosave = false;
        o.restoreLayout = false;
        o.confirmations = false;
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("response.chainlab"));
        nlohmann::json saved;
        std::vector<double> folds;
        std::vector<std::size_t> points;
        {
            MainWindow w(o);
            w.openScenario(singleDuffing());
            auto* dock = w.findChild<ContinuationDock*>();
            dock->setBaseScenario(singleDuffing());
            dock->setRequest("Omega", 0.9, 1.4);
            QVERIFY(runToEnd(*dock));
            saved = steadyStateContinuationToJson(dock->result());
            for (const SteadyStateBranch& b : dock->result().branches) {
                points.push_back(b.points.size());
                for (const ContinuationEvent& e : b.events) {
                    if (e.type == ContinuationEventType::Fold) folds.push_back(e.parameter);
                }
            }
            QCOMPARE(folds.size(), std::size_t{2});
            QString error;
            QVERIFY2(w.saveSessionFile(path, &error), qPrintable(error));
        }
        MainWindow w(o);
        auto* dock = w.findChild<ContinuationDock*>();
        dock->setRequest("a0", 0.1, 0.2, "orbit");
        QString error;
        QVERIFY2(w.openSessionFile(path, &error), qPrintable(error));
        QVERIFY(!dock->isRunning());
        const Parsed<ContinuationDock::Request> form = dock->requestFromForm();
        QVERIFY(form.ok());
        QCOMPARE(form.value->parameter, std::string("Omega"));
        QCOMPARE(form.value->from, 0.9);
        QCOMPARE(form.value->to, 1.4);
        QCOMPARE(form.value->method, std::string("slowflow"));
        QCOMPARE(dock->findChild<QSpinBox*>(QStringLiteral("oscillator"))->value(), 1);
        QCOMPARE(dock->baseScenario().size(), std::size_t{1});
        QCOMPARE(dock->baseScenario().excitation.a0, 0.03);
        QCOMPARE(dock->baseScenario().chain.links.gammaLeft, std::vector<double>{0.05});
        QCOMPARE(dock->diagram().branches.size(), points.size());
        for (std::size_t b = 0; b < points.size(); ++b)
            QCOMPARE(dock->diagram().branches[b].points.size(), points[b]);
        QCOMPARE(steadyStateContinuationToJson(dock->result()), saved);
        std::vector<double> drawn = dock->plot()->eventParameters("fold");
        std::sort(drawn.begin(), drawn.end());
        std::sort(folds.begin(), folds.end());
        QCOMPARE(drawn, folds);  // exactly: the saved numbers, not recomputed ones
        QVERIFY(dock->plot()->stableGraphs() >= 2);
        QVERIFY(dock->plot()->unstableGraphs() >= 1);
        QVERIFY2(dock->statusText().contains(QStringLiteral("%1 branches").arg(points.size())),
                 qPrintable(dock->statusText()));

        // A session whose continuation part is broken is refused, naming it; the dock is kept.
        auto j = nlohmann::json::parse(*readTextFile(path.toStdString()));
        j["continuation"]["result"]["branches"][0]["points"][0]["a"] = "x";
        QVERIFY(writeFileAtomically(path.toStdString(), j.dump()));
        QVERIFY(!w.openSessionFile(path, &error));
        QVERIFY2(error.startsWith(QStringLiteral("continuation:")), qPrintable(error));
        QCOMPARE(dock->diagram().branches.size(), points.size());
        j = nlohmann::json::parse(*readTextFile(path.toStdString()));
        j["continuation"] = 3;
        QVERIFY(writeFileAtomically(path.toStdString(), j.dump()));
        QVERIFY(!w.openSessionFile(path, &error));
        QVERIFY2(error.contains(QStringLiteral("continuation")), qPrintable(error));
    }

    // Periodic-orbit branches are kept with the session too: restored in another window from
    // the saved numbers, their folds exactly the computed ones, drawn without a run.
    void theSessionKeepsOrbitBranches() {
        MainWindow::Options o;
        o.autosave = false;
        o.restoreLayout = false;
        o.confirmations = false;
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("orbits.chainlab"));
        std::vector<double> folds;
        nlohmann::json saved;
        {
            MainWindow w(o);
            w.openScenario(singleDuffing());
            auto* dock = w.findChild<ContinuationDock*>();
            dock->setBaseScenario(singleDuffing());
            dock->setRequest("Omega", 1.0, 1.3, "orbit");
            QVERIFY(runToEnd(*dock));
            QVERIFY(dock->orbitResult().ok);
            for (const ContinuationEvent& e : dock->orbitResult().branch.events) {
                if (e.type == ContinuationEventType::Fold) folds.push_back(e.parameter);
            }
            QCOMPARE(folds.size(), std::size_t{2});
            saved = orbitContinuationToJson(singleDuffing(), dock->orbitResult());
            QString error;
            QVERIFY2(w.saveSessionFile(path, &error), qPrintable(error));
        }
        MainWindow w(o);
        auto* dock = w.findChild<ContinuationDock*>();
        QString error;
        QVERIFY2(w.openSessionFile(path, &error), qPrintable(error));
        QVERIFY(!dock->isRunning());
        QCOMPARE(dock->requestFromForm().value->method, std::string("orbit"));
        QCOMPARE(dock->diagram().method, std::string("orbit"));
        std::vector<double> restored;
        for (const ContinuationEvent& e : dock->orbitResult().branch.events) {
            if (e.type == ContinuationEventType::Fold) restored.push_back(e.parameter);
        }
        QCOMPARE(restored, folds);  // exactly: the saved numbers, not recomputed ones
        std::vector<double> drawn = dock->plot()->eventParameters("fold");
        std::vector<double> sorted = folds;
        std::sort(drawn.begin(), drawn.end());
        std::sort(sorted.begin(), sorted.end());
        QCOMPARE(drawn, sorted);
        QCOMPARE(orbitContinuationToJson(singleDuffing(), dock->orbitResult()), saved);
        // Its points' multipliers are shown as saved.
        const ResponsePoint& p = dock->diagram().branches[0].points[1];
        dock->openPoint(1);
        QCOMPARE(dock->spectrumPlot()->values(), p.multipliers);
    }
};

QTEST_MAIN(ContinuationDockTest)
#include "chainlab/files/atomic_file.hpp"
#include "continuation_dock_test.moc"
