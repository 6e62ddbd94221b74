// The Basins dock (Qt Test, offscreen): a real run of the single Duffing oscillator inside its
// bistable band mapped in two categorical classes with the not-settled and diverged ones in the
// legend, a clicked cell's initial state handed on, bad input refused at the form, cancel, the
// exports, and the main window's menu entry running a clicked cell live.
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
#include "ParameterPanel.hpp"
#include "analysis/one_oscillator.hpp"
#include "chainlab/io.hpp"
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
};

QTEST_MAIN(BasinDockTest)
#include "basin_dock_test.moc"
