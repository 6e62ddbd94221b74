// The Bifurcation dock (Qt Test, offscreen): a real short run plotted point by point, the two
// branches of a single Duffing oscillator inside its hysteresis loop, a click on a dot opening
// that cell's state, bad input refused at the form, cancel, the session round trip, and the
// main window's menu entry.
#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLineEdit>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolTip>
#include <QtTest>
#include <cmath>

#include "BifurcationDock.hpp"
#include "MainWindow.hpp"
#include "ParameterPanel.hpp"
#include "ui_test_support.hpp"

Q_DECLARE_METATYPE(chainlab::Scenario)

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// The n = 1 Duffing oscillator of tests/analysis/bifurcation_test.cpp (α = β = 1, γ = 0.05,
// a0 = 0.03), whose harmonic-balance folds are at Ω ≈ 1.084 and 1.170.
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

// Ω = 2.0, 2.05, 2.1 both ways on the basic n = 3 chain, X_1 and X_n, 4 points after 5 periods.
BifurcationDefinition smallChainDiagram() {
    BifurcationDefinition d;
    d.base = basicScenario(3);
    d.parameter = "Omega";
    d.values = {2.0, 2.05, 2.1};
    d.oscillators = {1, kLastOscillator};
    d.section.transientPeriods = 5;
    d.section.periods = 4;
    return d;
}

bool runToEnd(BifurcationDock& dock) {
    QSignalSpy finished(&dock, &BifurcationDock::finished);
    if (!dock.start()) return false;
    return finished.wait(120000);
}

double amplitude(const BifurcationCell& cell) {
    double a = 0.0;
    for (std::size_t k = 0; k < cell.X[0].size(); ++k)
        a = std::max(a, std::hypot(cell.X[0][k], cell.V[0][k] / cell.value));
    return a;
}

int plottedPoints(const BifurcationPlot& plot) {
    int points = 0;
    for (int g = 0; g < plot.graphCount(); ++g) points += plot.graph(g)->data()->size();
    return points;
}

}  // namespace

class BifurcationDockTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        testing::isolate();
        qRegisterMetaType<chainlab::Scenario>();
    }

    void aShortRunPlotsEveryPointOfEveryCell() {
        BifurcationDock dock;
        dock.setDefinition(smallChainDiagram());
        const Parsed<BifurcationDefinition> form = dock.definitionFromForm();
        QVERIFY(form.ok());
        QCOMPARE(form.value->values, (std::vector<double>{2.0, 2.05, 2.1}));
        QVERIFY(runToEnd(dock));
        const BifurcationResult& r = dock.result();
        QCOMPARE(r.count(CellStatus::Ok), std::size_t{6});
        QCOMPARE(r.up, (std::vector<double>{2.0, 2.05, 2.1}));
        // One graph per oscillator and direction, 3 values × 4 points each.
        QCOMPARE(dock.plot()->graphCount(), 4);
        for (int g = 0; g < 4; ++g) QCOMPARE(dock.plot()->graph(g)->data()->size(), 12);
        QCOMPARE(dock.plot()->graph(0)->name(), QStringLiteral("X₁ up"));
        QCOMPARE(dock.plot()->graph(3)->name(), QStringLiteral("X₃ down"));
        QCOMPARE(dock.plot()->graph(0)->pen().color(), directionColour(SweepDirection::Up));
        QVERIFY(directionColour(SweepDirection::Up) != directionColour(SweepDirection::Down));
        QCOMPARE(dock.plot()->xAxis->label(), QStringLiteral("Ω"));
        QVERIFY(dock.plot()->yAxis->label().startsWith(QStringLiteral("Xᵢ")));
        QVERIFY2(dock.statusText().startsWith(QStringLiteral("6 ok, 0 failed, 0 cancelled")),
                 qPrintable(dock.statusText()));
        QVERIFY(dock.problemsText().isEmpty());
        // The plotted values are the cells' section points (X_n of the up cells: graph 1).
        std::vector<double> expected, shown;
        for (const BifurcationCell& c : r.upCells)
            expected.insert(expected.end(), c.X[1].begin(), c.X[1].end());
        for (auto it = dock.plot()->graph(1)->data()->constBegin();
             it != dock.plot()->graph(1)->data()->constEnd(); ++it)
            shown.push_back(it->value);
        std::sort(expected.begin(), expected.end());
        std::sort(shown.begin(), shown.end());
        QCOMPARE(shown, expected);
        QCOMPARE(dock.plot()->cellDescription(4).left(13), QStringLiteral("Ω = 2.05, dow"));
    }

    void upAndDownDifferInsideTheDuffingLoop() {
        BifurcationDock dock;
        BifurcationDefinition d;
        d.base = singleDuffing();
        d.parameter = "Omega";
        d.values = rangeValues(1.0, 1.26, 0.004);
        d.oscillators = {1};
        d.section.transientPeriods = 120;
        d.section.periods = 8;
        dock.setDefinition(d);
        QVERIFY(runToEnd(dock));
        const BifurcationResult& r = dock.result();
        QCOMPARE(r.count(CellStatus::Ok), 2 * d.values.size());
        const std::size_t mid = r.up.size() / 2;
        const BifurcationCell& up = r.upCells[mid];
        const BifurcationCell& down = r.downCells[r.down.size() - 1 - mid];
        const double inside = up.value;  // Ω = 1.132, between the folds 1.084 and 1.170
        QVERIFY(inside > 1.084 + 0.02 && inside < 1.170 - 0.02);
        QCOMPARE(down.value, inside);
        QCOMPARE(dock.plot()->cellDescription(static_cast<int>(mid)),
                 QStringLiteral("Ω = 1.132, up: period-1"));
        QVERIFY2(amplitude(up) > 3 * amplitude(down),
                 qPrintable(QStringLiteral("%1 vs %2").arg(amplitude(up)).arg(amplitude(down))));
        // Outside the loop both directions end on the one response.
        QVERIFY(std::fabs(amplitude(r.upCells[0]) - amplitude(r.downCells.back())) < 1e-6);
        // The plot shows the two branches apart: the dots of one value, up against down.
        auto plotted = [&](int graph, double value) {
            std::vector<double> y;
            for (auto it = dock.plot()->graph(graph)->data()->constBegin();
                 it != dock.plot()->graph(graph)->data()->constEnd(); ++it) {
                if (std::fabs(it->key - value) < 1e-9) y.push_back(it->value);
            }
            return y;
        };
        const std::vector<double> yUp = plotted(0, inside), yDown = plotted(1, inside);
        QCOMPARE(yUp.size(), std::size_t{8});
        QCOMPARE(yDown.size(), std::size_t{8});
        double apart = 0.0;
        for (std::size_t k = 0; k < 8; ++k) apart = std::max(apart, std::fabs(yUp[k] - yDown[k]));
        QVERIFY2(apart > 0.5 * amplitude(down), qPrintable(QString::number(apart)));
        const std::vector<double> yUp0 = plotted(0, 1.0), yDown0 = plotted(1, 1.0);
        for (std::size_t k = 0; k < 8; ++k) QVERIFY(std::fabs(yUp0[k] - yDown0[k]) < 1e-6);
    }

    void failedCellsAreNamedUnderTheForm() {
        BifurcationDock dock;
        BifurcationDefinition d = smallChainDiagram();
        d.parameter = "a0";
        d.values = {-0.1, 0.3};  // a0 < 0 cannot run; the other value goes on
        dock.setDefinition(d);
        QVERIFY(runToEnd(dock));
        QCOMPARE(dock.result().count(CellStatus::Failed), std::size_t{2});
        QCOMPARE(dock.result().count(CellStatus::Ok), std::size_t{2});
        QVERIFY2(dock.problemsText().startsWith(QStringLiteral("2 failed:\na0 = -0.1, up: failed: "
                                                               "excitation.a0")),
                 qPrintable(dock.problemsText()));
        // A failed cell has no dots and opens nothing.
        QSignalSpy opened(&dock, &BifurcationDock::openScenarioRequested);
        dock.openCell(0);
        QCOMPARE(opened.count(), 0);
        QCOMPARE(dock.plot()->graph(0)->data()->size(), 4);
    }

    void aClickOnADotOpensThatCellsState() {
        BifurcationDock dock;
        dock.setDefinition(smallChainDiagram());
        QVERIFY(runToEnd(dock));
        dock.resize(1100, 600);
        dock.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dock));
        BifurcationPlot* plot = dock.plot();
        plot->replot();
        const int index = static_cast<int>(dock.result().upCells.size()) + 1;  // down, Ω = 2.05
        const QPointF pixel = plot->pointPixel(index, 1, 2);
        QVERIFY(plot->rect().contains(pixel.toPoint()));
        const int hit = plot->cellAt(pixel);
        QVERIFY(hit >= 0);
        const BifurcationCell* cell = plot->cell(hit);
        QCOMPARE(cell->value, 2.05);
        // Hovering names the cell and its response.
        QTest::mouseMove(plot, pixel.toPoint());
        QTRY_COMPARE(QToolTip::text(), plot->cellDescription(hit));
        QVERIFY2(
            QToolTip::text().startsWith(QStringLiteral("Ω = 2.05, ")) &&
                QToolTip::text().contains(QString::fromStdString(responseLabel(cell->response))),
            qPrintable(QToolTip::text()));
        QSignalSpy opened(&dock, &BifurcationDock::openScenarioRequested);
        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, pixel.toPoint());
        QVERIFY(opened.wait(5000));
        QCOMPARE(opened.count(), 1);
        const auto s = opened.at(0).at(0).value<chainlab::Scenario>();
        QCOMPARE(s.excitation.Omega, 2.05);
        QCOMPARE(s.excitation.a0, basicScenario(3).excitation.a0);
        QCOMPARE(s.initialX,
                 std::vector<double>(cell->endState.begin(), cell->endState.begin() + 3));
        QCOMPARE(s.initialV, std::vector<double>(cell->endState.begin() + 3, cell->endState.end()));
        QVERIFY(validate(s).empty());
        QCOMPARE(QString::fromStdString(s.title),
                 QStringLiteral("Bifurcation diagram — Ω = 2.05, down branch"));
        // A drag pans instead.
        QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, pixel.toPoint());
        QTest::mouseMove(plot, pixel.toPoint() + QPoint(60, 0));
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, pixel.toPoint() + QPoint(60, 0));
        QTest::qWait(2 * QApplication::doubleClickInterval());
        QCOMPARE(opened.count(), 1);
    }

    void badInputNamesTheFieldAndDoesNotRun() {
        BifurcationDock dock;
        dock.setBaseScenario(basicScenario(3));
        auto* step = dock.findChild<QDoubleSpinBox*>(QStringLiteral("step"));
        auto* oscillators = dock.findChild<QLineEdit*>(QStringLiteral("oscillators"));
        QVERIFY(step != nullptr && oscillators != nullptr);
        step->setValue(0.0);
        QVERIFY(!dock.start());
        QVERIFY(!dock.isRunning());
        QVERIFY2(dock.problemsText().startsWith(QStringLiteral("Step: must be positive")),
                 qPrintable(dock.problemsText()));
        step->setValue(0.1);
        oscillators->setText(QStringLiteral("1,9"));
        QVERIFY(!dock.start());
        QVERIFY(!dock.isRunning());
        QVERIFY2(dock.problemsText().contains(
                     QStringLiteral("Oscillators: oscillator 9 does not exist (n = 3)")),
                 qPrintable(dock.problemsText()));
        oscillators->setText(QStringLiteral("first"));
        QVERIFY(!dock.start());
        QVERIFY(dock.problemsText().startsWith(QStringLiteral("Oscillators:")));
        QVERIFY(dock.result().upCells.empty());
    }

    void cancelStopsARun() {
        BifurcationDock dock;
        BifurcationDefinition d = smallChainDiagram();
        d.values = rangeValues(1.5, 2.5, 0.02);  // 51 values, 102 cells
        d.section.transientPeriods = 4000;
        dock.setDefinition(d);
        QSignalSpy finished(&dock, &BifurcationDock::finished);
        QVERIFY(dock.start());
        QVERIFY(dock.isRunning());
        QTest::qWait(300);
        dock.cancel();
        QVERIFY(finished.wait(30000));
        QVERIFY(!dock.isRunning());
        const BifurcationResult& r = dock.result();
        const std::size_t total = 2 * d.values.size();
        QVERIFY(r.count(CellStatus::Cancelled) > total / 2);
        QCOMPARE(r.count(CellStatus::Ok) + r.count(CellStatus::Cancelled), total);
        QVERIFY2(dock.statusText().contains(QStringLiteral("cancelled")),
                 qPrintable(dock.statusText()));
    }

    void theSessionRestoresTheResultWithoutRecomputing() {
        BifurcationDock dock;
        dock.setDefinition(smallChainDiagram());
        auto* points = dock.findChild<QSpinBox*>(QStringLiteral("points"));
        QVERIFY(runToEnd(dock));
        points->setValue(7);  // an edit after the run: the form is kept as it is
        BifurcationDock restored;
        QSignalSpy finished(&restored, &BifurcationDock::finished);
        QString error;
        QVERIFY2(restored.fromJson(dock.toJson(), &error), qPrintable(error));
        QVERIFY(!restored.isRunning());
        QCOMPARE(finished.count(), 0);
        QCOMPARE(bifurcationCsv(restored.result()), bifurcationCsv(dock.result()));
        QCOMPARE(restored.result().wallSeconds, dock.result().wallSeconds);
        for (std::size_t c = 0; c < dock.result().downCells.size(); ++c)
            QCOMPARE(restored.result().downCells[c].endState, dock.result().downCells[c].endState);
        QCOMPARE(plottedPoints(*restored.plot()), 48);
        QCOMPARE(restored.findChild<QSpinBox*>(QStringLiteral("points"))->value(), 7);
        QCOMPARE(restored.definitionFromForm().value->values,
                 dock.definitionFromForm().value->values);
        // A damaged document is refused and leaves the dock as it was.
        nlohmann::json bad = dock.toJson();
        bad["result"]["cells"][0]["end_state"] = {1.0};
        QVERIFY(!restored.fromJson(bad, &error));
        QVERIFY2(error.contains(QStringLiteral("cells[0].end_state")), qPrintable(error));
        QCOMPARE(bifurcationCsv(restored.result()), bifurcationCsv(dock.result()));
    }

    void exportsAndReloads() {
        BifurcationDock dock;
        dock.setDefinition(smallChainDiagram());
        QVERIFY(runToEnd(dock));
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("b.csv"));
        const QString json = dir.filePath(QStringLiteral("b.json"));
        const QString png = dir.filePath(QStringLiteral("b.png"));
        const QString pdf = dir.filePath(QStringLiteral("b.pdf"));
        QString error;
        QVERIFY2(dock.exportCsv(csv, &error), qPrintable(error));
        QVERIFY2(dock.exportJson(json, &error), qPrintable(error));
        QVERIFY(dock.exportPng(png));
        QVERIFY(dock.exportPdf(pdf));
        QFile csvFile(csv);
        QVERIFY(csvFile.open(QIODevice::ReadOnly));
        QCOMPARE(csvFile.readAll().toStdString(), bifurcationCsv(dock.result()));
        QCOMPARE(QImage(png).width(), 1200);
        QFile pdfFile(pdf);
        QVERIFY(pdfFile.open(QIODevice::ReadOnly));
        QVERIFY(pdfFile.read(4) == "%PDF");
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 4);  // no partial files left
        BifurcationDock loaded;
        QVERIFY2(loaded.loadJson(json, &error), qPrintable(error));
        QCOMPARE(bifurcationCsv(loaded.result()), bifurcationCsv(dock.result()));
        QVERIFY(!loaded.loadJson(csv, &error));
        QVERIFY2(error.startsWith(QStringLiteral("kind:")), qPrintable(error));
    }

    void theMainWindowOpensTheDockAndKeepsItInTheSession() {
        QTemporaryDir dir;
        MainWindow::Options o;
        o.autosave = false;
        o.restoreLayout = false;
        o.confirmations = false;
        MainWindow w(o);
        w.openScenario(testing::testScenario());
        QAction* action = nullptr;
        for (QAction* a : w.analysisMenu()->actions()) {
            if (a->text() == QStringLiteral("Bifurcation diagram…")) action = a;
        }
        QVERIFY(action != nullptr);
        QCOMPARE(action->shortcut(), QKeySequence(QStringLiteral("Ctrl+B")));
        action->trigger();
        auto* dock = w.findChild<BifurcationDock*>();
        QVERIFY(dock != nullptr && !dock->isHidden());
        QCOMPARE(dock->baseScenario().title, testing::testScenario().title);
        // Its cells open in the window.
        dock->setDefinition(smallChainDiagram());
        QVERIFY(runToEnd(*dock));
        const int index = 2;  // up, Ω = 2.1
        emit dock->plot()->cellClicked(index);
        const Scenario shown = w.findChild<ParameterPanel*>()->scenario();
        QCOMPARE(shown.excitation.Omega, 2.1);
        QCOMPARE(shown.initialX[2], dock->result().upCells[2].endState[2]);
        // Saved and opened with the session.
        const QString path = dir.filePath(QStringLiteral("s.chainlab"));
        QString error;
        QVERIFY2(w.saveSessionFile(path, &error), qPrintable(error));
        MainWindow again(o);
        QVERIFY2(again.openSessionFile(path, &error), qPrintable(error));
        const auto* reopened = again.findChild<BifurcationDock*>();
        QCOMPARE(bifurcationCsv(reopened->result()), bifurcationCsv(dock->result()));
    }
};

QTEST_MAIN(BifurcationDockTest)
#include "bifurcation_dock_test.moc"
