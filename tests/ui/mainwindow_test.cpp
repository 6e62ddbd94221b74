// The main window on the offscreen platform: it opens, loads presets, a run fills every plot,
// a live Ω edit reaches the worker and continues from the current state, an invalid entry is
// flagged at its field and disables Run, fonts render real glyphs, figures export.
#include <QDockWidget>
#include <QFile>
#include <QFontMetrics>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QPainter>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "MainWindow.hpp"
#include "NumberField.hpp"
#include "ParameterPanel.hpp"
#include "ResponseStatus.hpp"
#include "SteadyText.hpp"
#include "chainlab/model/presets.hpp"
#include "chainview/ChainView.hpp"
#include "main_window_test_support.hpp"
#include "plots/CorrelationPlot.hpp"
#include "plots/PlotBase.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

class MainWindowTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir presets_;

  private slots:
    void initTestCase() {
        testing::isolate();
        QVERIFY(presets_.isValid());
        testing::writePreset(presets_.path(), QStringLiteral("test-basic"),
                             testing::testScenario());
        qputenv("CHAINLAB_PRESET_DIR", presets_.path().toUtf8());
    }

    // A status field that changes at every frame relays nothing out, and its text always fits.
    void steadyStatusTextRelaysNothingOut() {
        QMainWindow w;
        w.setCentralWidget(new QWidget);
        auto* label = new QLabel;
        w.statusBar()->addPermanentWidget(label);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        setSteadyText(label, QStringLiteral("τ = 888.8"));  // the field's first size: a relayout
        QTest::qWait(50);
        struct LayoutRequests : QObject {
            int count = 0;
            bool eventFilter(QObject*, QEvent* e) override {
                if (e->type() == QEvent::LayoutRequest) ++count;
                return false;
            }
        } requests;
        w.installEventFilter(&requests);
        w.statusBar()->installEventFilter(&requests);
        for (int k = 0; k < 50; ++k) {
            setSteadyText(label, QStringLiteral("τ = %1").arg(100.0 + 1.1 * k, 0, 'f', 1));
            QCoreApplication::processEvents();
            QVERIFY(label->width() >= label->sizeHint().width());
        }
        QCOMPARE(requests.count, 0);
        // A longer text grows the field, at the cost of one relayout.
        setSteadyText(label, QStringLiteral("τ = 123456789.0"));
        QCoreApplication::processEvents();
        QVERIFY(label->width() >= label->sizeHint().width());
        QVERIFY(requests.count > 0);
        QCOMPARE(label->text(), QStringLiteral("τ = 123456789.0"));
    }

    void windowOpensWithDocksAndPlots() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.plots().size(), std::size_t(8));
        QStringList docks;
        for (QDockWidget* d : w.findChildren<QDockWidget*>()) docks << d->windowTitle();
        for (const char* title :
             {"Parameters", "Chain view", "Time series", "Phase portrait", "Correlation",
              "Slow flow", "Modes", "Preset notes", "Section", "Spectrum"})
            QVERIFY2(docks.contains(QLatin1String(title)), title);
        QVERIFY(docks.contains(QStringLiteral("Space–time")));
        QVERIFY(w.analysisMenu() != nullptr);
        QVERIFY(w.runAction()->isEnabled());
        // The plot tabs prepared at the first show leave the time series in front, alone.
        for (std::size_t k = 0; k < w.plots().size(); ++k)
            QVERIFY2(w.plots()[k]->visibleRegion().isEmpty() == (k != 0),
                     qPrintable(w.plots()[k]->title()));
    }

    void presetLoadsWithItsNote() {
        MainWindow w(testing::quietWindowOptions());
        QString error;
        QVERIFY2(w.loadPreset(QStringLiteral("test-basic"), &error), qPrintable(error));
        QCOMPARE(QString::fromStdString(w.panel()->scenario().title),
                 QStringLiteral("Test basic set"));
        auto* notes = w.findChild<QTextBrowser*>();
        QVERIFY(notes);
        QVERIFY(notes->toPlainText().contains(QStringLiteral("basic data set")));
        QVERIFY(notes->toPlainText().contains(QStringLiteral("6b")));
        QVERIFY(!w.loadPreset(QStringLiteral("no-such-preset"), &error));
        QVERIFY(error.contains(QStringLiteral("no preset")));
    }

    void everyShippedPresetLoads() {
        QByteArray saved = qgetenv("CHAINLAB_PRESET_DIR");
        qputenv("CHAINLAB_PRESET_DIR", CHAINLAB_SOURCE_PRESETS);
        const std::vector<PresetInfo> presets = listPresets();
        if (presets.empty()) qputenv("CHAINLAB_PRESET_DIR", saved);
        QVERIFY2(!presets.empty(), "no presets found in resources/presets");
        MainWindow w(testing::quietWindowOptions());
        for (const PresetInfo& p : presets) {
            QString error;
            QVERIFY2(w.loadPreset(QString::fromStdString(p.name), &error),
                     qPrintable(QString::fromStdString(p.name) + ": " + error));
            QVERIFY2(w.panel()->isValid(), p.name.c_str());
            QVERIFY2(w.runAction()->isEnabled(), p.name.c_str());
        }
        qputenv("CHAINLAB_PRESET_DIR", saved);
    }

    void runProducesDataInEveryPlot() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.loadPreset(QStringLiteral("test-basic")));
        double lastTauWhenFinished = -1.0;
        connect(&w.controller(), &SimulationController::stateChanged, this, [&] {
            if (w.controller().state() == SimulationController::State::Finished)
                lastTauWhenFinished = w.controller().store().lastTau();
        });
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().state() == SimulationController::State::Finished,
                                 30000);
        // The last sample of the grid h = T/64 lies within one step of τ_end.
        QVERIFY(w.controller().tau() <= 300.0);
        QVERIFY(w.controller().tau() > 300.0 - w.controller().store().gridStep());
        // Every chunk the run delivered is in the store when it reports Finished (the chunks
        // are appended by a drain timer; a stop drains them first).
        QVERIFY(lastTauWhenFinished > 300.0 - w.controller().store().gridStep());
        // Each plot tab, raised in turn, draws on the refresh timer.
        for (int k = 0; k < 8; ++k) {
            w.raisePlot(k);
            QTRY_VERIFY2_WITH_TIMEOUT(w.plots()[static_cast<std::size_t>(k)]->hasData(),
                                      qPrintable(w.plots()[static_cast<std::size_t>(k)]->title()),
                                      15000);
        }
        // The correlation reports Δτ_max for the chosen oscillators and the regime is shown.
        QTRY_VERIFY_WITH_TIMEOUT(w.analysis().latest() && w.analysis().latest()->summary.valid,
                                 10000);
        auto* correlation = qobject_cast<CorrelationPlot*>(w.plots()[2]);
        QVERIFY(correlation->summaryText().contains(QStringLiteral("Δτ_max/T")));
        QTRY_VERIFY(w.regimeText() != QStringLiteral("—"));
        QVERIFY(!w.runAction()->isEnabled());  // finished
    }

    void liveOmegaChangeReachesWorker() {
        MainWindow w(testing::quietWindowOptions());
        QVERIFY(w.loadPreset(QStringLiteral("test-basic")));
        w.panel()->setRunForever(true);
        w.controller().setRunForever(true);
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().tau() > 50.0, 20000);
        const quint64 generation = w.controller().generation();
        w.panel()->omegaField()->setValue(1.5);  // as if typed
        QTRY_COMPARE_WITH_TIMEOUT(w.controller().liveExcitation().Omega, 1.5, 5000);
        // Continued, not restarted: same run, a marker at the switch time.
        QCOMPARE(w.controller().generation(), generation);
        QCOMPARE(w.controller().markers().size(), std::size_t(1));
        QVERIFY(w.controller().markers().front().tau > 50.0);
        const double switchTau = w.controller().markers().front().tau;
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().tau() > switchTau + 20.0, 20000);
        QVERIFY(w.controller().isRunning());
        // Changing n restarts instead.
        w.panel()->nField()->setValue(4);
        QTRY_VERIFY(w.controller().generation() > generation);
        QCOMPARE(w.controller().store().n(), std::size_t(4));
        w.controller().pause();
        QTRY_VERIFY(!w.controller().isRunning());
    }

    void invalidEntryIsFlaggedAndRunDisabled() {
        MainWindow w(testing::quietWindowOptions());
        QVERIFY(w.loadPreset(QStringLiteral("test-basic")));
        QVERIFY(w.runAction()->isEnabled());
        w.panel()->omegaField()->setValue(0.0);
        QVERIFY(!w.panel()->isValid());
        QVERIFY2(w.panel()->problemAt("excitation.Omega").contains(QStringLiteral("positive")),
                 qPrintable(w.panel()->problemAt("excitation.Omega")));
        QVERIFY(w.panel()->omegaField()->styleSheet().contains(QStringLiteral("border")));
        QVERIFY(!w.runAction()->isEnabled());
        w.runAction()->trigger();  // disabled: nothing starts
        QVERIFY(!w.controller().isRunning());
        QVERIFY(w.controller().scenario().excitation.Omega > 0.0);  // the last valid one
        w.panel()->omegaField()->setValue(2.0);
        QVERIFY(w.panel()->isValid());
        QVERIFY(w.panel()->problemAt("excitation.Omega").isEmpty());
        QVERIFY(w.runAction()->isEnabled());
    }

    void initialVelocityFieldSetsV0() {
        MainWindow w(testing::quietWindowOptions());
        QLineEdit* v0 = w.panel()->initialVelocityField();
        QCOMPARE(v0->text(), QStringLiteral("0"));
        v0->selectAll();
        QTest::keyClicks(v0, QStringLiteral("0.5, 0, -0.25"));
        QCOMPARE(w.panel()->scenario().initialVelocities(), (std::vector<double>{0.5, 0, -0.25}));
        QVERIFY(w.panel()->isValid());
        v0->selectAll();
        QTest::keyClicks(v0, QStringLiteral("0.5, 0"));  // two numbers for three oscillators
        QVERIFY(!w.panel()->isValid());
        QVERIFY2(w.panel()->problemAt("initial.V0").contains(QStringLiteral("3 numbers")),
                 qPrintable(w.panel()->problemAt("initial.V0")));
    }

    void predictionButtonsSetOmega() {
        MainWindow w(testing::quietWindowOptions());
        QVERIFY(w.loadPreset(QStringLiteral("test-basic")));
        w.panel()->inPhaseButton()->click();
        // 0.75 Ω_1 with Ω_1 = 0.5176 for n = 3, α = 1 (SPEC §4).
        QVERIFY(std::abs(w.panel()->scenario().excitation.Omega - 0.75 * 0.5176) < 1e-3);
        w.panel()->antiPhaseButton()->click();
        QVERIFY(std::abs(w.panel()->scenario().excitation.Omega - 2.0736) < 1e-3);  // Eq. 35
    }

    void resetStopsAndReturnsToZero() {
        MainWindow w(testing::quietWindowOptions());
        QVERIFY(w.loadPreset(QStringLiteral("test-basic")));
        w.controller().setRunForever(true);
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().tau() > 20.0, 20000);
        w.controller().reset();
        QCOMPARE(w.controller().tau(), 0.0);
        QVERIFY(w.controller().store().empty());
        QTest::qWait(200);  // stale chunks of the old run must not leak in
        QVERIFY(w.controller().store().empty());
        QCOMPARE(w.controller().state(), SimulationController::State::Idle);
    }

    void fontsRenderRealGlyphs() {
        const QFont font = QApplication::font();
        QVERIFY2(!QFontDatabase::families().isEmpty(), "no fonts found");
        const QFontMetrics metrics(font);
        for (char32_t c :
             {U'τ', U'Ω', U'α', U'β', U'γ', U'μ', U'η', U'Δ', U'₀', U'π', U'▶', U'❚', U'⁽', U'²'})
            QVERIFY2(metrics.inFontUcs4(c), qPrintable(QString::number(c, 16)));
        // Drawn Greek differs from drawn unassigned code points (which become boxes).
        auto render = [&](const QString& text) {
            QImage image(200, 40, QImage::Format_RGB32);
            image.fill(Qt::white);
            QPainter p(&image);
            p.setFont(font);
            p.setPen(Qt::black);
            p.drawText(image.rect(), Qt::AlignCenter, text);
            return image;
        };
        const QImage greek = render(QStringLiteral("τΩαβγ"));
        const QImage boxes = render(QString(QChar(0xE000)) + QChar(0xE001) + QChar(0xE002) +
                                    QChar(0xE003) + QChar(0xE004));
        QVERIFY(greek != boxes);
        QVERIFY(render(QStringLiteral("τ")) != render(QStringLiteral("Ω")));
    }

    void exportsFiguresAndTrace() {
        MainWindow w(testing::quietWindowOptions());
        w.show();
        QVERIFY(w.loadPreset(QStringLiteral("test-basic")));
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().state() == SimulationController::State::Finished,
                                 30000);
        QTemporaryDir dir;
        QStringList written;
        QString error;
        QVERIFY2(w.exportAllFigures(dir.path(), &written, &error), qPrintable(error));
        QCOMPARE(written.size(), 8 * 3 + 1);
        QVERIFY(QFileInfo::exists(dir.filePath(QStringLiteral("space-time.png"))));
        for (const QString& path : written)
            QVERIFY2(QFileInfo(path).size() > 500, qPrintable(path));
        const QImage png(dir.filePath(QStringLiteral("time-series.png")));
        QVERIFY(!png.isNull());
        QFile svg(dir.filePath(QStringLiteral("time-series.svg")));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        QVERIFY(svg.readAll().contains("<svg"));
        const QString csv = dir.filePath(QStringLiteral("trace.csv"));
        QVERIFY2(w.exportTraceCsv(csv, &error), qPrintable(error));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QVERIFY(lines.front().startsWith("tau"));
        QVERIFY(lines.size() > 1000);  // 300 τ at 64 samples per period ≈ 3000 rows
    }
};

QTEST_MAIN(MainWindowTest)
#include "mainwindow_test.moc"
