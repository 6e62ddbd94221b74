// The desktop app as teachers and researchers meet it (offscreen): every control that shows a
// model value agrees after each preset; the slow flow of fig7a is drawn and, with friction on,
// replaced by a notice; session and scenario files open from a drop and from the command line's
// path; Open recent remembers them; the About text names every licence; the window icon exists;
// the default window fits the screen.
#include <QDropEvent>
#include <QMenu>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "About.hpp"
#include "MainWindow.hpp"
#include "ParameterPanel.hpp"
#include "SessionIO.hpp"
#include "SlowFlowPlot.hpp"
#include "WindowSize.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/model/presets.hpp"
#include "chainview/ChainScene.hpp"
#include "chainview/ChainView.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

MainWindow::Options quiet() {
    MainWindow::Options o;
    o.autosave = false;
    o.restoreLayout = false;
    o.confirmations = false;
    return o;
}

// The chain view's caption as drawn (the second header line of its scene).
QString chainCaption(const ChainView& view) {
    SceneStyle style;
    const ChainGeometry g = buildChainGeometry(view.currentFrame(), {}, style, QSizeF(800, 300));
    for (const TextLabel& label : g.labels)
        if (label.text.contains(QLatin1String("dry friction"))) return label.text;
    return QString();
}

SlowFlowPlot* slowFlowOf(const MainWindow& w) {
    for (PlotBase* p : w.plots())
        if (auto* s = qobject_cast<SlowFlowPlot*>(p)) return s;
    return nullptr;
}

// A drop of `path` on the window, as a file manager sends it.
bool dropFile(MainWindow& w, const QString& path) {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    const QPoint at = w.rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&w, &enter);
    if (!enter.isAccepted()) return false;
    QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&w, &drop);
    return drop.isAccepted();
}

}  // namespace

class DesktopTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir_;

  private slots:
    void initTestCase() {
        testing::isolate();
        QVERIFY(dir_.isValid());
        qputenv("CHAINLAB_PRESET_DIR", CHAINLAB_SOURCE_PRESETS);
        QSettings().remove(QStringLiteral("recentFiles"));
    }

    // The panel's friction, the chain view's toggle, μ, η and caption, and the slow flow's
    // notice all come from the loaded scenario, whichever preset was loaded before.
    void frictionAgreesEverywhereAfterEachPreset() {
        const std::vector<PresetInfo> presets = listPresets();
        QVERIFY(presets.size() >= 10);
        MainWindow w(quiet());
        int withFriction = 0;
        // Twice round, so that each preset follows one with the other friction state.
        for (int round = 0; round < 2; ++round) {
            for (const PresetInfo& p : presets) {
                const QString name = QString::fromStdString(p.name);
                QVERIFY2(w.loadPreset(name), qPrintable(name));
                const Parsed<Scenario> preset = loadPreset(p.name);
                QVERIFY(preset.ok());
                const Friction& f = preset.value->friction;
                withFriction += f.enabled && round == 0 ? 1 : 0;
                QCOMPARE(w.panel()->scenario().friction.enabled, f.enabled);
                QCOMPARE(w.chainView()->friction().enabled, f.enabled);
                QCOMPARE(w.chainView()->friction().mu, f.mu);
                QCOMPARE(w.chainView()->friction().eta, f.eta);
                auto* toggle =
                    w.chainView()->findChild<QCheckBox*>(QStringLiteral("frictionToggle"));
                QVERIFY(toggle);
                QCOMPARE(toggle->isChecked(), f.enabled);
                const QString caption = chainCaption(*w.chainView());
                QVERIFY2(caption.contains(f.enabled ? QLatin1String("dry friction on")
                                                    : QLatin1String("dry friction off")),
                         qPrintable(name + ": " + caption));
                QCOMPARE(slowFlowOf(w)->frictionEnabled(), f.enabled);
            }
        }
        QVERIFY(withFriction >= 2);  // fig16, fig17a/b: both states are exercised
        // A session restores it too, and the chain view's toggle reaches the panel.
        QVERIFY(w.loadPreset(QStringLiteral("fig16")));
        w.chainView()->findChild<QCheckBox*>(QStringLiteral("frictionToggle"))->click();
        QCOMPARE(w.panel()->scenario().friction.enabled, false);
        QVERIFY(chainCaption(*w.chainView()).contains(QLatin1String("dry friction off")));
        QVERIFY(!slowFlowOf(w)->frictionEnabled());
    }

    // fig7a (n = 10, Ω = 0.1): the slow flow arrives and is drawn, as chainlab-cli slowflow
    // computes it; with friction on the plot says why there is none.
    void slowFlowOfFig7aIsDrawnAndFrictionGetsANotice() {
        MainWindow w(quiet());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        Scenario s = *loadPreset("fig7a").value;
        s.run.tauEnd = 2000.0;  // 32 periods: the slow flow's 8 samples per period are 255
        w.openScenario(s);
        w.raisePlot(3);
        SlowFlowPlot* slow = slowFlowOf(w);
        QVERIFY(slow->notice().contains(QLatin1String("as it is integrated")));
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().state() == SimulationController::State::Finished,
                                 60000);
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().store().slowSamples() > 200, 30000);
        w.refreshAll();
        QVERIFY(slow->hasData());
        QVERIFY(slow->notice().isEmpty());
        QCOMPARE(slow->graphCount(), 9);  // a, θ, e for X1, X5, X10
        QVERIFY(slow->graph(0)->data()->size() > 200);
        // a_1 leaves its start 0.25 (the CLI's slow flow: a_1 = 0.43 at τ = 0.31).
        double aMax = 0.0;
        for (auto it = slow->graph(0)->data()->constBegin();
             it != slow->graph(0)->data()->constEnd(); ++it)
            aMax = std::max(aMax, it->value);
        QVERIFY2(aMax > 0.4 && aMax < 2.0, qPrintable(QString::number(aMax)));
        // The amplitude axis spans the curve, not a 1e-9 sliver.
        QVERIFY(slow->axisRects().front()->axis(QCPAxis::atBottom)->range().size() > 1000.0);

        s.friction.enabled = true;
        w.openScenario(s);
        QVERIFY(slow->frictionEnabled());
        QVERIFY2(slow->notice().contains(QLatin1String("no friction term")),
                 qPrintable(slow->notice()));
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().state() == SimulationController::State::Finished,
                                 60000);
        w.refreshAll();
        QCOMPARE(w.controller().store().slowSamples(), std::size_t(0));  // not computed
        QCOMPARE(slow->graphCount(), 0);
        QVERIFY(!slow->notice().isEmpty());
        // The exported figure is the notice, not an empty frame.
        const QString png = dir_.filePath(QStringLiteral("slow-friction.png"));
        QString error;
        QVERIFY2(slow->exportTo(png, &error, 900, 600), qPrintable(error));
        const QImage image = QImage(png).convertToFormat(QImage::Format_RGB32);
        int dark = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) dark += qGray(image.pixel(x, y)) < 100;
        QVERIFY2(dark > 500, qPrintable(QString::number(dark)));
    }

    // fig16 without friction starts at Xᵢ(0) = 0, where Eq. 19 divides by zero: the plot says
    // so (chainlab-cli slowflow fails there too) instead of a frame around one sample at τ = 0.
    void singularSlowFlowIsExplained() {
        MainWindow w(quiet());
        Scenario s = *loadPreset("fig16").value;
        s.friction.enabled = false;
        s.run.tauEnd = 200.0;
        w.openScenario(s);
        SlowFlowPlot* slow = slowFlowOf(w);
        QVERIFY(!slow->frictionEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(!w.controller().slowFlowProblem().isEmpty(), 20000);
        QVERIFY2(slow->notice().contains(QStringLiteral("singular at aᵢ = 0")),
                 qPrintable(slow->notice()));
        // One nonzero start and it integrates.
        s.initialX.assign(s.size(), 0.1);
        w.openScenario(s);
        QVERIFY(slow->notice().contains(QLatin1String("as it is integrated")));
        w.controller().run();
        QTRY_VERIFY_WITH_TIMEOUT(w.controller().store().slowSamples() > 20, 30000);
        QVERIFY(w.controller().slowFlowProblem().isEmpty());
    }

    void droppedSessionOpensAndIsRemembered() {
        Session session;
        session.scenario = testing::testScenario();
        session.scenario.chain.n = 5;
        session.scenario.title = "Dropped session";
        const QString path = dir_.filePath(QStringLiteral("dropped.chainlab"));
        QString error;
        QVERIFY2(saveSession(path, session, &error), qPrintable(error));
        MainWindow w(quiet());
        QVERIFY(w.acceptDrops());
        QVERIFY(dropFile(w, path));
        QCOMPARE(w.panel()->scenario().size(), std::size_t(5));
        QCOMPARE(QString::fromStdString(w.panel()->scenario().title),
                 QStringLiteral("Dropped session"));
        QVERIFY(w.windowTitle().contains(QLatin1String("dropped.chainlab")));
        // Other files are refused at the drag already.
        const QString text = dir_.filePath(QStringLiteral("notes.txt"));
        QFile(text).open(QIODevice::WriteOnly);
        QVERIFY(!dropFile(w, text));
        QCOMPARE(w.panel()->scenario().size(), std::size_t(5));
        // Open recent lists it first, with its path as tooltip.
        auto* recent = w.findChild<QMenu*>(QStringLiteral("recentMenu"));
        QVERIFY(recent && recent->isEnabled());
        QCOMPARE(recent->actions().front()->data().toString(), QFileInfo(path).absoluteFilePath());
    }

    // What main() does with `chainlab FILE`: a scenario (.json) or a session opens; a bad one
    // is refused with the field named.
    void commandLineFileOpens() {
        MainWindow w(quiet());
        Scenario s = testing::testScenario();
        s.chain.n = 4;
        s.title = "From the command line";
        const QString json = dir_.filePath(QStringLiteral("scenario.json"));
        writeFileAtomically(json.toStdString(), scenarioToJson(s).dump(2));
        QString error;
        QVERIFY2(w.openFile(json, &error), qPrintable(error));
        QCOMPARE(w.panel()->scenario().size(), std::size_t(4));
        QCOMPARE(w.chainView()->friction().enabled, false);
        auto* recent = w.findChild<QMenu*>(QStringLiteral("recentMenu"));
        QCOMPARE(recent->actions().front()->data().toString(), QFileInfo(json).absoluteFilePath());

        nlohmann::json bad = scenarioToJson(s);
        bad["excitation"]["Omega"] = -1.0;
        const QString badPath = dir_.filePath(QStringLiteral("bad.json"));
        writeFileAtomically(badPath.toStdString(), bad.dump(2));
        QVERIFY(!w.openFile(badPath, &error));
        QVERIFY2(error.contains(QLatin1String("excitation.Omega")), qPrintable(error));
        QVERIFY(!w.openFile(dir_.filePath(QStringLiteral("missing.chainlab")), &error));
        QCOMPARE(w.panel()->scenario().size(), std::size_t(4));  // unchanged by the failures
    }

    void aboutNamesTheLicencesAndHelpHasAboutQt() {
        const QString about = aboutChainLabHtml();
        QVERIFY(about.contains(QStringLiteral(CHAINLAB_VERSION_STRING)));
        for (const char* text :
             {"GPL-3.0-or-later", "Qt 6", "LGPL-3.0", "QCustomPlot", "GPL-3.0", "FFTW",
              "GPL-2.0-or-later", "Eigen", "MPL-2.0", "Boost", "BSL-1.0", "nlohmann-json", "MIT"})
            QVERIFY2(about.contains(QLatin1String(text)), text);
        MainWindow w(quiet());
        QVERIFY(w.findChild<QAction*>(QStringLiteral("aboutAction")));
        QVERIFY(w.findChild<QAction*>(QStringLiteral("aboutQtAction")));
        // The built-in icon (an SVG through Qt's icon engine) draws.
        QVERIFY(!w.windowIcon().isNull());
        const QImage icon = w.windowIcon().pixmap(64, 64).toImage();
        QCOMPARE(icon.size(), QSize(64, 64));
        int opaque = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) opaque += qAlpha(icon.pixel(x, y)) > 128;
        QVERIFY2(opaque > 400, qPrintable(QString::number(opaque)));
    }

    // 1440 × 900 where it fits; on a 1366 × 768 laptop (and the offscreen 800 × 600 screen) the
    // window fits the available area.
    void defaultWindowFitsTheScreen() {
        QCOMPARE(fittedWindowSize(QRect(0, 0, 1920, 1050)), QSize(1440, 900));
        const QSize laptop = fittedWindowSize(QRect(0, 0, 1366, 740));
        QVERIFY(laptop.width() <= 1366 && laptop.height() <= 740 - 24);
        QVERIFY(laptop.width() >= 1300 && laptop.height() >= 650);
        MainWindow w(quiet());
        const QRect available = w.screen()->availableGeometry();
        if (QGuiApplication::platformName() == QLatin1String("offscreen")) {
            QCOMPARE(available.size(), QSize(1366, 768));  // the laptop of main()
            QVERIFY2(w.width() >= 1300 && w.height() >= 700,
                     qPrintable(QStringLiteral("%1x%2").arg(w.width()).arg(w.height())));
        }
        QVERIFY2(w.width() <= available.width() && w.height() <= available.height(),
                 qPrintable(QStringLiteral("%1x%2 on %3x%4")
                                .arg(w.width())
                                .arg(w.height())
                                .arg(available.width())
                                .arg(available.height())));
        QVERIFY(available.contains(w.geometry()));
    }
};

// On the offscreen platform the screen is a 1366 × 768 laptop's (the platform's configuration
// file), so that the window has to adapt.
int main(int argc, char** argv) {
    QTemporaryDir config;
    if (qgetenv("QT_QPA_PLATFORM") == "offscreen" && config.isValid()) {
        const QString path = config.filePath(QStringLiteral("screen.json"));
        QFile file(path);
        if (file.open(QIODevice::WriteOnly))
            file.write(R"({"screens": [{"name": "laptop", "x": 0, "y": 0, "width": 1366,
                "height": 768, "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]})");
        file.close();
        qputenv("QT_QPA_PLATFORM", "offscreen:configfile=" + QFile::encodeName(path));
    }
    QApplication app(argc, argv);
    DesktopTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "desktop_test.moc"
