// Result files open in their docks through the path of File → Open, drag and drop and the
// command line (MainWindow::openFile): a bifurcation diagram, a basin map, a multistability map
// and slow-flow and periodic-orbit branches, each written by the core's writer as chainlab-cli
// writes it, come back in their dock exactly as the file has them, drawn without a run, with
// the form set from the file's definition and the dock's base scenario in the main window. A
// broken or unknown file is refused naming its key and leaves the window as it was.
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <nlohmann/json.hpp>

#include "BasinDock.hpp"
#include "BifurcationDock.hpp"
#include "ContinuationDock.hpp"
#include "MainWindow.hpp"
#include "MultistabilityDock.hpp"
#include "ParameterPanel.hpp"
#include "chainlab/batch/basins.hpp"
#include "chainlab/batch/bifurcation.hpp"
#include "chainlab/batch/multistability.hpp"
#include "chainlab/nonlinear/orbit_continuation.hpp"
#include "chainlab/nonlinear/steady_state_continuation.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// One Duffing oscillator (α = β = 1, γ = 0.05, a0 = 0.03), bistable between Ω ≈ 1.08 and 1.17.
Scenario singleDuffing(double Omega = 1.12) {
    Scenario s = basicScenario(1);
    s.title = "Duffing";
    s.chain.kind = ChainKind::Links;
    s.chain.links.alphaLeft = {1.0};
    s.chain.links.betaLeft = {1.0};
    s.chain.links.gammaLeft = {0.05};
    s.chain.links.alphaRight = s.chain.links.betaRight = s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = 0.03;
    s.excitation.Omega = Omega;
    s.initialX = {0.0};
    return s;
}

MainWindow::Options quiet() {
    MainWindow::Options o;
    o.autosave = false;
    o.restoreLayout = false;
    o.confirmations = false;
    return o;
}

// The document as chainlab-cli writes it: the result with its provenance.
QString writeResult(const QTemporaryDir& dir, const char* name, nlohmann::json document,
                    const Scenario& scenario) {
    document["provenance"] = {{"chainlab_version", "test"}, {"scenario", scenarioToJson(scenario)}};
    const QString path = dir.filePath(QLatin1String(name));
    writeFileAtomically(path.toStdString(), document.dump(1) + "\n");
    return path;
}

std::vector<double> eventParameters(const std::vector<ContinuationEvent>& events,
                                    const char* type) {
    std::vector<double> out;
    for (const ContinuationEvent& e : events)
        if (e.name == type) out.push_back(e.parameter);
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

class DockFilesTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void aBifurcationDiagramOpensInItsDock() {
        BifurcationDefinition d;
        d.base = singleDuffing();
        d.parameter = "Omega";
        d.values = {1.0, 1.1, 1.2};
        d.directions = BifurcationDirections::Up;
        d.oscillators = {1};
        d.section.transientPeriods = 20;
        d.section.periods = 4;
        const BifurcationResult r = runBifurcation(d);
        QCOMPARE(r.count(CellStatus::Ok), std::size_t{3});
        QTemporaryDir dir;
        const QString path = writeResult(dir, "b.json", bifurcationResultToJson(r), d.base);
        MainWindow w(quiet());
        QString error;
        QVERIFY2(w.openFile(path, &error), qPrintable(error));
        auto* dock = w.findChild<BifurcationDock*>();
        QVERIFY(!dock->isHidden() && !dock->isRunning());
        QCOMPARE(bifurcationResultToJson(dock->result()), bifurcationResultToJson(r));
        const Parsed<BifurcationDefinition> form = dock->definitionFromForm();
        QVERIFY(form.ok());
        QCOMPARE(form.value->parameter, std::string("Omega"));
        QCOMPARE(form.value->values.size(), std::size_t{3});
        QCOMPARE(form.value->values.front(), 1.0);
        QCOMPARE(form.value->values.back(), 1.2);
        QCOMPARE(form.value->section.periods, 4);
        QCOMPARE(scenarioToJson(w.panel()->scenario()), scenarioToJson(d.base));
    }

    void aBasinMapOpensInItsDockAndABrokenOneIsRefusedNamingTheKey() {
        BasinMapDefinition d;
        d.base = singleDuffing();
        d.x = {"X0.1", {-1.0, 0.0, 1.0}};
        d.y = {"V0.1", {0.0, 0.5}};
        d.settings.maxPeriods = 200;
        const BasinMap map = runBasinMap(d);
        QTemporaryDir dir;
        const nlohmann::json document = basinMapToJson(map);
        const QString path = writeResult(dir, "basins.json", document, d.base);
        MainWindow w(quiet());
        QString error;
        QVERIFY2(w.openFile(path, &error), qPrintable(error));
        auto* dock = w.findChild<BasinDock*>();
        QVERIFY(!dock->isHidden());
        QCOMPARE(basinMapToJson(dock->result()), document);
        QCOMPARE(dock->plot()->grid().category.size(), std::size_t{6});
        const Parsed<BasinMapDefinition> form = dock->definitionFromForm();
        QVERIFY(form.ok());
        QCOMPARE(form.value->x.parameter, std::string("X0.1"));
        QCOMPARE(form.value->x.values, d.x.values);
        QCOMPARE(form.value->y.values, d.y.values);
        QCOMPARE(form.value->settings.maxPeriods, 200);

        // A broken file: refused with its key, the dock and the window as they were.
        nlohmann::json broken = document;
        broken["cells"]["id"] = "x";
        const QString bad = writeResult(dir, "bad.json", broken, singleDuffing(1.5));
        QVERIFY(!w.openFile(bad, &error));
        QVERIFY2(error.contains(QStringLiteral("cells.id")), qPrintable(error));
        QCOMPARE(basinMapToJson(dock->result()), document);
        QCOMPARE(w.panel()->scenario().excitation.Omega, 1.12);
        // An unknown result without a scenario, and a JSON file that is neither.
        const QString unknown = dir.filePath(QStringLiteral("unknown.json"));
        writeFileAtomically(unknown.toStdString(), R"({"kind": "chainlab-widgets"})");
        QVERIFY(!w.openFile(unknown, &error));
        QVERIFY2(error.startsWith(QStringLiteral("kind:")), qPrintable(error));
        // The window is still usable: the good file opens again.
        QVERIFY2(w.openFile(path, &error), qPrintable(error));
    }

    void aMultistabilityMapOpensInItsDock() {
        MultistabilityDefinition d;
        d.base = singleDuffing();
        d.x = {"Omega", {0.9, 1.12}};
        d.y = {"a0", {0.03}};
        d.starts = 4;
        d.seed = 3;
        d.boxX = d.boxV = 1.0;
        d.settings.maxPeriods = 200;
        const MultistabilityMap map = runMultistability(d);
        QTemporaryDir dir;
        const nlohmann::json document = multistabilityToJson(map);
        const QString path = writeResult(dir, "m.json", document, d.base);
        MainWindow w(quiet());
        QString error;
        QVERIFY2(w.openFile(path, &error), qPrintable(error));
        auto* dock = w.findChild<MultistabilityDock*>();
        QVERIFY(!dock->isHidden());
        QCOMPARE(multistabilityToJson(dock->result()), document);
        const CategoricalGrid& grid = dock->plot()->grid();
        QCOMPARE(grid.category.size(), std::size_t{2});
        QCOMPARE(grid.category[0], static_cast<int>(map.cells[0].attractors));
        QCOMPARE(grid.category[1], static_cast<int>(map.cells[1].attractors));
        const Parsed<MultistabilityDefinition> form = dock->definitionFromForm();
        QVERIFY(form.ok());
        QCOMPARE(form.value->x.values, d.x.values);
        QCOMPARE(form.value->starts, 4);
        QCOMPARE(form.value->seed, std::uint64_t{3});
        QCOMPARE(form.value->boxX, 1.0);
    }

    void slowFlowBranchesOpenInTheFrequencyResponseDock() {
        const Scenario s = singleDuffing();
        const SteadyStateContinuationResult r = continueSteadyStates(s, "Omega", 0.9, 1.4);
        QVERIFY(!r.branches.empty());
        nlohmann::json document = steadyStateContinuationToJson(r);
        document["scenario"] = scenarioToJson(s);
        QTemporaryDir dir;
        const QString path = writeResult(dir, "c.json", document, s);
        MainWindow w(quiet());
        QString error;
        QVERIFY2(w.openFile(path, &error), qPrintable(error));
        auto* dock = w.findChild<ContinuationDock*>();
        QVERIFY(!dock->isHidden() && !dock->isRunning());
        QCOMPARE(steadyStateContinuationToJson(dock->result()), steadyStateContinuationToJson(r));
        std::vector<double> folds;
        for (const SteadyStateBranch& b : r.branches) {
            const std::vector<double> f = eventParameters(b.events, "fold");
            folds.insert(folds.end(), f.begin(), f.end());
        }
        std::sort(folds.begin(), folds.end());
        std::vector<double> drawn = dock->plot()->eventParameters("fold");
        std::sort(drawn.begin(), drawn.end());
        QCOMPARE(drawn, folds);
        QCOMPARE(folds.size(), std::size_t{2});
        const Parsed<ContinuationDock::Request> form = dock->requestFromForm();
        QVERIFY(form.ok());
        QCOMPARE(form.value->method, std::string("slowflow"));
        QCOMPARE(form.value->from, 0.9);
        QCOMPARE(form.value->to, 1.4);
    }

    void orbitBranchesOpenInTheFrequencyResponseDock() {
        const Scenario s = singleDuffing();
        OrbitContinuationSettings settings;
        settings.parameter = "Omega";
        settings.from = 1.0;
        settings.to = 1.3;
        const OrbitContinuationResult r = continueOrbits(s, {}, settings);
        QVERIFY2(r.ok, r.message.c_str());
        const nlohmann::json document = orbitContinuationToJson(s, r);
        QTemporaryDir dir;
        const QString path = writeResult(dir, "o.json", document, s);
        MainWindow w(quiet());
        QString error;
        QVERIFY2(w.openFile(path, &error), qPrintable(error));
        auto* dock = w.findChild<ContinuationDock*>();
        QVERIFY(!dock->isHidden() && !dock->isRunning());
        QCOMPARE(orbitContinuationToJson(dock->baseScenario(), dock->orbitResult()), document);
        QCOMPARE(dock->diagram().method, std::string("orbit"));
        QCOMPARE(dock->diagram().branches.at(0).points.size(), r.points.size());
        std::vector<double> drawn = dock->plot()->eventParameters("fold");
        std::sort(drawn.begin(), drawn.end());
        QCOMPARE(drawn, eventParameters(r.branch.events, "fold"));
        QCOMPARE(drawn.size(), std::size_t{2});
        const Parsed<ContinuationDock::Request> form = dock->requestFromForm();
        QVERIFY(form.ok());
        QCOMPARE(form.value->method, std::string("orbit"));
        QCOMPARE(form.value->from, 1.0);
        QCOMPARE(form.value->to, 1.3);
        // A point of the branch broken: refused naming it, the branch kept.
        nlohmann::json broken = document;
        broken["branches"][0]["points"][1]["multipliers"] = "x";
        QVERIFY(!w.openFile(writeResult(dir, "bad.json", broken, s), &error));
        QVERIFY2(error.contains(QStringLiteral("branches[0].points[1].multipliers")),
                 qPrintable(error));
        QCOMPARE(dock->orbitResult().points.size(), r.points.size());
    }
};

QTEST_MAIN(DockFilesTest)
#include "dock_files_test.moc"
