// The Basins and Multistability docks (Qt Test, offscreen): a real run of the single Duffing
// oscillator inside its bistable band mapped in two categorical classes with the not-settled and
// diverged ones in the legend, a clicked cell's initial state handed on, bad input refused at the
// form, cancel, the exports, the main window's menu entry running a clicked cell live, the dock
// saved and restored with the session; the multistability map counting two attractors inside
// the band and one on either side.
#include <QAction>
#include <QImage>
#include <QLineEdit>
#include <QMenu>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "BasinDock.hpp"
#include "MainWindow.hpp"
#include "MultistabilityDock.hpp"
#include "ParameterPanel.hpp"
#include "analysis/one_oscillator.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "ui/ui_test_support.hpp"

Q_DECLARE_METATYPE(chainlab::Scenario)

using namespace chainlab;
using namespace chainlab::ui;

namespace {

Scenario duffing() {
    return oneOscillatorScenario(1.0, 1.0, 0.05, 0.03, 1.12);
}

void setAxes(BasinDock& dock, int count) {
    dock.findChild<QSpinBox*>(QStringLiteral("xCount"))->setValue(count);
    dock.findChild<QSpinBox*>(QStringLiteral("yCount"))->setValue(count);
    for (const char* name : {"xFrom", "yFrom"})
        dock.findChild<QDoubleSpinBox*>(QString::fromLatin1(name))->setValue(-1.0);
    for (const char* name : {"xTo", "yTo"})
        dock.findChild<QDoubleSpinBox*>(QString::fromLatin1(name))->setValue(1.0);
}

bool runToEnd(BasinDock& dock) {
    QSignalSpy finished(&dock, &BasinDock::finished);
    if (!dock.start()) return false;
    return finished.wait(120000);
}

}  // namespace

class BasinDockTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        testing::isolate();
        qRegisterMetaType<chainlab::Scenario>();
    }

    void aRunMapsTheTwoBasinsAndAClickHandsOnTheCellsState() {
        BasinDock dock;
        dock.setBaseScenario(duffing());
        setAxes(dock, 9);
        QVERIFY(runToEnd(dock));
        const BasinMap& map = dock.result();
        QCOMPARE(map.cells.size(), std::size_t{81});
        std::size_t periodic = 0;
        for (const Attractor& a : map.attractors) periodic += a.kind == AttractorKind::Periodic;
        QCOMPARE(periodic, std::size_t{2});
        // Both basins, and the classes that stay empty, in the legend; the boundary marked.
        const CategoricalGrid& grid = dock.plot()->grid();
        QCOMPARE(grid.categories.size(), std::size_t{4});
        QVERIFY(grid.categories[2].name.startsWith(QStringLiteral("not settled")));
        QVERIFY(dock.plot()->boundaryGraph()->dataCount() > 0);
        QVERIFY2(dock.statusText().contains(QStringLiteral("2 attractors")),
                 qPrintable(dock.statusText()));
        QSignalSpy requested(&dock, &BasinDock::runScenarioRequested);
        const int index = 3 + 9 * 6;  // X0.1 = -0.25, V0.1 = 0.5
        emit dock.plot()->cellClicked(index);
        QCOMPARE(requested.count(), 1);
        const auto s = requested.at(0).at(0).value<chainlab::Scenario>();
        QCOMPARE(s.initialDisplacements().at(0), -0.25);
        QCOMPARE(s.initialVelocities().at(0), 0.5);
        QCOMPARE(s.run.tauEnd, duffing().run.tauEnd);  // its own run, not the cell's
        QCOMPARE(dock.plot()->cellAt(-0.25, 0.5), index);
    }

    void badInputIsRefusedAtTheForm() {
        BasinDock dock;
        dock.setBaseScenario(duffing());
        dock.findChild<QLineEdit*>(QStringLiteral("xName"))->setText(QStringLiteral("Omega"));
        QVERIFY(!dock.start());
        QVERIFY2(dock.problemsText().contains(QStringLiteral("x coordinate")),
                 qPrintable(dock.problemsText()));
        dock.findChild<QLineEdit*>(QStringLiteral("xName"))->setText(QStringLiteral("X0.2"));
        QVERIFY(!dock.start());  // n = 1
        QVERIFY(!dock.isRunning());
    }

    void cancelKeepsTheCellsDone() {
        BasinDock dock;
        dock.setBaseScenario(duffing());
        setAxes(dock, 200);
        QSignalSpy finished(&dock, &BasinDock::finished);
        QVERIFY(dock.start());
        dock.cancel();
        QVERIFY(finished.wait(60000));
        QVERIFY(dock.result().cancelledCells() > 0);
        QVERIFY(!dock.isRunning());
    }

    void theExportsAreWritten() {
        BasinDock dock;
        dock.setBaseScenario(duffing());
        setAxes(dock, 5);
        QVERIFY(runToEnd(dock));
        QTemporaryDir dir;
        QString error;
        QVERIFY2(dock.exportCsv(dir.filePath(QStringLiteral("b.csv")), &error), qPrintable(error));
        QVERIFY2(dock.exportJson(dir.filePath(QStringLiteral("b.json")), &error),
                 qPrintable(error));
        QVERIFY(dock.exportPng(dir.filePath(QStringLiteral("b.png"))));
        const auto json = nlohmann::json::parse(
            *readTextFile(dir.filePath(QStringLiteral("b.json")).toStdString()));
        double total = 0.0;
        for (const auto& a : json["attractors"]) total += a["fraction"].get<double>();
        QVERIFY(std::fabs(total - 1.0) < 1e-12);
        QVERIFY(readTextFile(dir.filePath(QStringLiteral("b.csv")).toStdString())
                    ->rfind("X0.1,V0.1,attractor", 0) == 0);
        const QImage png(dir.filePath(QStringLiteral("b.png")));
        QCOMPARE(png.width(), 900);
    }

    void theMainWindowRunsAClickedCellLive() {
        MainWindow::Options o;
        o.autosave = false;
        o.restoreLayout = false;
        o.confirmations = false;
        MainWindow w(o);
        w.openScenario(duffing());
        QAction* action = nullptr;
        for (QAction* a : w.analysisMenu()->actions()) {
            if (a->text() == QStringLiteral("Basins of attraction…")) action = a;
        }
        QVERIFY(action != nullptr);
        action->trigger();
        auto* dock = w.findChild<BasinDock*>();
        QVERIFY(dock != nullptr && !dock->isHidden());
        QCOMPARE(dock->baseScenario().excitation.Omega, 1.12);
        setAxes(*dock, 3);
        QVERIFY(runToEnd(*dock));
        emit dock->plot()->cellClicked(8);  // X0.1 = 1, V0.1 = 1
        const Scenario shown = w.findChild<ParameterPanel*>()->scenario();
        QCOMPARE(shown.initialDisplacements().at(0), 1.0);
        QCOMPARE(shown.initialVelocities().at(0), 1.0);
        QVERIFY(w.controller().isRunning());
    }

    // Saved with the session and opened in another window: the form, the base scenario and the
    // map (its cells, attractors and shot orbits) as they were.
    void theSessionKeepsTheFormAndTheMap() {
        MainWindow::Options o;
        o.autosave = false;
        o.restoreLayout = false;
        o.confirmations = false;
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("basins.chainlab"));
        std::string csv;
        {
            MainWindow w(o);
            w.openScenario(duffing());
            auto* dock = w.findChild<BasinDock*>();
            dock->setBaseScenario(duffing());
            setAxes(*dock, 5);
            dock->findChild<QSpinBox*>(QStringLiteral("periods"))->setValue(250);
            QVERIFY(runToEnd(*dock));
            csv = basinCsv(dock->result());
            QString error;
            QVERIFY2(w.saveSessionFile(path, &error), qPrintable(error));
        }
        MainWindow w(o);
        QString error;
        QVERIFY2(w.openSessionFile(path, &error), qPrintable(error));
        auto* dock = w.findChild<BasinDock*>();
        QCOMPARE(dock->findChild<QSpinBox*>(QStringLiteral("xCount"))->value(), 5);
        QCOMPARE(dock->findChild<QSpinBox*>(QStringLiteral("periods"))->value(), 250);
        QCOMPARE(dock->findChild<QDoubleSpinBox*>(QStringLiteral("yFrom"))->value(), -1.0);
        QCOMPARE(dock->baseScenario().excitation.Omega, 1.12);
        QCOMPARE(basinCsv(dock->result()), csv);
        QCOMPARE(dock->plot()->grid().categories.size(), std::size_t{4});
        QVERIFY(dock->result().attractors[0].orbit.stable);
        QVERIFY2(dock->statusText().contains(QStringLiteral("2 attractors")),
                 qPrintable(dock->statusText()));
        // A session whose basins part is broken is refused, naming it.
        auto text = *readTextFile(path.toStdString());
        auto j = nlohmann::json::parse(text);
        j["basins"]["result"]["cells"]["id"] = nlohmann::json::array();
        QVERIFY(writeFileAtomically(path.toStdString(), j.dump()));
        QVERIFY(!w.openSessionFile(path, &error));
        QVERIFY2(error.startsWith(QStringLiteral("basins:")), qPrintable(error));
    }

    void theMultistabilityMapCountsTwoAttractorsInsideTheBandOneOutside() {
        MultistabilityDock dock;
        dock.setBaseScenario(duffing());
        const auto line = [&](const char* name, const char* text) {
            dock.findChild<QLineEdit*>(QString::fromLatin1(name))
                ->setText(QString::fromLatin1(text));
        };
        const auto number = [&](const char* name, double value) {
            dock.findChild<QDoubleSpinBox*>(QString::fromLatin1(name))->setValue(value);
        };
        const auto whole = [&](const char* name, int value) {
            dock.findChild<QSpinBox*>(QString::fromLatin1(name))->setValue(value);
        };
        // Ω = 0.9, 1.12, 1.34 (the band is 1.0823..1.1718); a0 as the scenario has it.
        line("xName", "Omega");
        number("xFrom", 0.9);
        number("xTo", 1.34);
        whole("xCount", 3);
        line("yName", "a0");
        number("yFrom", 0.03);
        number("yTo", 0.03);
        whole("yCount", 1);
        whole("starts", 8);
        whole("seed", 3);
        number("boxX", 1.0);
        number("boxV", 1.0);
        QSignalSpy finished(&dock, &MultistabilityDock::finished);
        QVERIFY(dock.start());
        QVERIFY(finished.wait(120000));
        const MultistabilityMap& map = dock.result();
        QCOMPARE(map.cells.size(), std::size_t{3});
        QCOMPARE(map.definition.seed, std::uint64_t{3});
        QCOMPARE(map.cells[0].attractors, std::size_t{1});
        QCOMPARE(map.cells[1].attractors, std::size_t{2});
        QCOMPARE(map.cells[2].attractors, std::size_t{1});
        const CategoricalGrid& grid = dock.plot()->grid();
        QCOMPARE(grid.categories.size(), std::size_t{3});  // 0, 1, 2 attractors
        QCOMPARE(grid.categories[2].name, QStringLiteral("2 attractors"));
        QCOMPARE(grid.category, (std::vector<int>{1, 2, 1}));
        QVERIFY2(dock.statusText().contains(QStringLiteral("up to 2 attractors")),
                 qPrintable(dock.statusText()));
        QTemporaryDir dir;
        QString error;
        QVERIFY2(dock.exportCsv(dir.filePath(QStringLiteral("m.csv")), &error), qPrintable(error));
        QVERIFY2(dock.exportJson(dir.filePath(QStringLiteral("m.json")), &error),
                 qPrintable(error));
        QVERIFY(dock.exportPng(dir.filePath(QStringLiteral("m.png"))));
        const auto json = nlohmann::json::parse(
            *readTextFile(dir.filePath(QStringLiteral("m.json")).toStdString()));
        QCOMPARE(json["max_attractors"].get<int>(), 2);
        QVERIFY(!QImage(dir.filePath(QStringLiteral("m.png"))).isNull());
        // A parameter that is not one is refused, naming the field.
        line("yName", "X0.1");
        QVERIFY(!dock.start());
        QVERIFY2(dock.problemsText().contains(QStringLiteral("y parameter")),
                 qPrintable(dock.problemsText()));
    }

    void theMainWindowOpensTheMultistabilityDockOnItsScenario() {
        MainWindow::Options o;
        o.autosave = false;
        o.restoreLayout = false;
        o.confirmations = false;
        MainWindow w(o);
        w.openScenario(duffing());
        QAction* action = nullptr;
        for (QAction* a : w.analysisMenu()->actions()) {
            if (a->text() == QStringLiteral("Multistability map…")) action = a;
        }
        QVERIFY(action != nullptr);
        action->trigger();
        auto* dock = w.findChild<MultistabilityDock*>();
        QVERIFY(dock != nullptr && !dock->isHidden());
        QCOMPARE(dock->baseScenario().excitation.Omega, 1.12);
    }
};

QTEST_MAIN(BasinDockTest)
#include "basin_dock_test.moc"
