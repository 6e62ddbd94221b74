// Sessions and crash recovery: save → open restores the scenario exactly (bit for bit, through
// the panel) and the view settings; an unclean exit (the marker left behind) leads to the
// recovery offer at the next start, and restoring it brings back the autosaved scenario; a
// clean exit offers nothing.
#include <QClipboard>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "Autosave.hpp"
#include "MainWindow.hpp"
#include "OscillatorChooser.hpp"
#include "ParameterPanel.hpp"
#include "SessionIO.hpp"
#include "TimeSeriesPlot.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/command_lines.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

// Values that no spin box shows in full, so only an exact path round-trips them.
Scenario awkwardScenario() {
    Scenario s = testing::testScenario(1234.5678);
    s.title = "Awkward";
    s.chain.n = 5;
    s.chain.alpha = 1.0 / 3.0;
    s.chain.beta = 0.1234567890123;
    s.chain.gamma = 2e-3 / 7.0;
    s.excitation.a0 = 0.61803398874989;
    s.excitation.Omega = 2.0736123456789;
    s.friction.enabled = true;
    s.friction.mu = 0.0312345;
    s.friction.eta = 12345.678;
    s.initialX = {0.1, 0.2, 0.3, 0.4, 0.55555555555};
    s.initialV = {0.0, -0.25, 0.125, 0.0, 1.0 / 7.0};
    s.run.rtol = 3.3e-9;
    s.run.atol = 1.7e-11;
    s.run.method = Method::Rosenbrock4;
    s.analysis.windowPeriods = 17;
    s.shownOscillators = {2, 5};
    return s;
}

MainWindow::Options quiet(bool autosave, const QString& dir = QString()) {
    MainWindow::Options o;
    o.autosave = autosave;
    o.autosaveDirectory = dir;
    o.autosaveIntervalMs = 3600 * 1000;  // the test saves explicitly
    o.restoreLayout = false;
    o.confirmations = false;
    return o;
}

}  // namespace

class SessionTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { testing::isolate(); }

    void saveOpenRoundTripIsExact() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("s.chainlab"));
        const Scenario original = awkwardScenario();
        {
            MainWindow w(quiet(false));
            w.openScenario(original);
            QCOMPARE(scenarioToJson(w.panel()->scenario()), scenarioToJson(original));
            w.timeSeriesPlot()->setWindowPeriods(33);
            w.timeSeriesPlot()->setLogScale(true);
            w.chooser()->setChosen({1, 4});
            QString error;
            QVERIFY2(w.saveSessionFile(path, &error), qPrintable(error));
            QVERIFY(!w.isDirty());
        }
        MainWindow w(quiet(false));
        QVERIFY(scenarioToJson(w.panel()->scenario()) != scenarioToJson(original));
        QString error;
        QVERIFY2(w.openSessionFile(path, &error), qPrintable(error));
        QCOMPARE(scenarioToJson(w.panel()->scenario()), scenarioToJson(original));
        QCOMPARE(scenarioToJson(w.controller().scenario()), scenarioToJson(original));
        QCOMPARE(w.timeSeriesPlot()->windowPeriods(), 33);
        QVERIFY(w.timeSeriesPlot()->logScale());
        QCOMPARE(w.chooser()->chosen(), (std::vector<std::size_t>{1, 4}));
        // The document is versioned.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const auto json = nlohmann::json::parse(f.readAll().toStdString());
        QCOMPARE(json.at("schema").get<int>(), kSessionSchema);
        QVERIFY(json.contains("view"));
        // No sweep was run: nothing to keep (a dock with results adds a "sweep" section).
        QVERIFY(!json.contains("sweep"));
    }

    // The scenario leaves the GUI as a scenario file, a command line and a Python script, and
    // comes back in from a result file of the CLI (its provenance).
    void scenarioLeavesAsFileCommandLineAndPythonAndComesBackFromAResult() {
        QTemporaryDir dir;
        const Scenario original = awkwardScenario();
        MainWindow w(quiet(false));
        w.openScenario(original);
        const std::string exported = dir.filePath(QStringLiteral("s.json")).toStdString();
        QString error;
        QVERIFY2(w.exportScenarioFile(QString::fromStdString(exported), &error), qPrintable(error));
        const Parsed<Scenario> back = loadScenarioFile(exported);
        QVERIFY(back.ok());
        QCOMPARE(scenarioToJson(*back.value), scenarioToJson(original));

        QAction* copyLine = nullptr;
        QAction* copyPython = nullptr;
        for (QAction* a : w.findChildren<QAction*>()) {
            if (a->text() == QStringLiteral("Copy as &command line")) copyLine = a;
            if (a->text() == QStringLiteral("Copy as &Python")) copyPython = a;
        }
        QVERIFY(copyLine != nullptr && copyPython != nullptr);
        QCOMPARE(copyLine->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+C")));
        copyLine->trigger();
        const QString line = QGuiApplication::clipboard()->text();
        QCOMPARE(line, QString::fromStdString(simulateCommandLine(original)));
        QVERIFY2(line.contains(QStringLiteral("excitation.Omega=2.0736123456789")),
                 qPrintable(line));  // every digit, not the spin box's
        copyPython->trigger();
        const QString script = QGuiApplication::clipboard()->text();
        QCOMPARE(script, QString::fromStdString(simulatePython(original)));
        QVERIFY2(script.contains(QStringLiteral("chainlab.simulate(")) &&
                     script.contains(QStringLiteral("\"excitation.Omega\": 2.0736123456789")),
                 qPrintable(script));

        const QString result = dir.filePath(QStringLiteral("modes.json"));
        const nlohmann::json document{
            {"frequencies", {1.0}},
            {"provenance", {{"chainlab_version", "0"}, {"scenario", scenarioToJson(original)}}}};
        QVERIFY(writeFileAtomically(result.toStdString(), document.dump()));
        MainWindow other(quiet(false));
        QVERIFY2(other.openFile(result, &error), qPrintable(error));
        QCOMPARE(scenarioToJson(other.panel()->scenario()), scenarioToJson(original));
    }

    void sweepSectionIsKeptAndChecked() {
        Session session;
        session.scenario = basicScenario(3);
        session.sweep = {{"result", {{"cells", nlohmann::json::array()}}}};
        const Parsed<Session> back = sessionFromJson(sessionToJson(session));
        QVERIFY(back.ok());
        QCOMPARE(back.value->sweep, session.sweep);
        nlohmann::json bad = sessionToJson(session);
        bad["sweep"] = 3;
        const Parsed<Session> rejected = sessionFromJson(bad);
        QVERIFY(!rejected.ok());
        QCOMPARE(QString::fromStdString(rejected.problems.front().field), QStringLiteral("sweep"));
    }

    void badSessionsAreRejectedWithReasons() {
        QTemporaryDir dir;
        auto write = [&](const char* name, const std::string& text) {
            const QString p = dir.filePath(QLatin1String(name));
            writeFileAtomically(p.toStdString(), text);
            return p;
        };
        Session good;
        good.scenario = awkwardScenario();
        nlohmann::json future = sessionToJson(good);
        future["schema"] = 99;
        nlohmann::json unknown = sessionToJson(good);
        unknown["view"]["colour"] = "red";
        MainWindow w(quiet(false));
        const std::string before = scenarioToJson(w.panel()->scenario()).dump();
        QString error;
        QVERIFY(!w.openSessionFile(write("a.chainlab", "{not json"), &error));
        QVERIFY(error.contains(QStringLiteral("JSON")));
        QVERIFY(!w.openSessionFile(write("b.chainlab", future.dump()), &error));
        QVERIFY(error.contains(QStringLiteral("schema")));
        QVERIFY(!w.openSessionFile(write("c.chainlab", unknown.dump()), &error));
        QVERIFY(error.contains(QStringLiteral("view.colour")));
        QCOMPARE(scenarioToJson(w.panel()->scenario()).dump(), before);  // untouched
    }

    void uncleanExitOffersRecovery() {
        QTemporaryDir dir;
        const Scenario edited = awkwardScenario();
        QString marker, autosaved;
        QByteArray markerBytes, autosaveBytes;
        {
            MainWindow w(quiet(true, dir.path()));
            QVERIFY(!w.recoveryOffered());
            w.openScenario(edited);
            QVERIFY(w.autosave()->saveNow());
            marker = w.autosave()->markerPath();
            autosaved = w.autosave()->autosavePath();
            QVERIFY(QFile::exists(marker));
            QVERIFY(QFile::exists(autosaved));
            // Simulate a crash: what a killed process leaves behind is the marker and the last
            // autosave; keep copies, since this window's destructor exits cleanly.
            QFile m(marker), a(autosaved);
            QVERIFY(m.open(QIODevice::ReadOnly) && a.open(QIODevice::ReadOnly));
            markerBytes = m.readAll();
            autosaveBytes = a.readAll();
        }
        QVERIFY(!QFile::exists(marker));  // the clean exit removed them
        writeFileAtomically(marker.toStdString(), markerBytes.toStdString());
        writeFileAtomically(autosaved.toStdString(), autosaveBytes.toStdString());

        MainWindow w(quiet(true, dir.path()));
        QVERIFY(w.recoveryOffered());
        QVERIFY(w.autosave()->recoveryAvailable());
        QVERIFY(scenarioToJson(w.panel()->scenario()) != scenarioToJson(edited));
        QString error;
        QVERIFY2(w.restoreRecovery(&error), qPrintable(error));
        QCOMPARE(scenarioToJson(w.panel()->scenario()), scenarioToJson(edited));
        QVERIFY(!w.recoveryOffered());
        QVERIFY(w.isDirty());  // recovered work is not saved work
    }

    void cleanExitOffersNothing() {
        QTemporaryDir dir;
        { MainWindow w(quiet(true, dir.path())); }
        MainWindow w(quiet(true, dir.path()));
        QVERIFY(!w.recoveryOffered());
    }

    void discardedRecoveryIsGone() {
        QTemporaryDir dir;
        Autosave first(dir.path());
        first.begin(
            [] {
                Session s;
                s.scenario = awkwardScenario();
                return sessionToText(s);
            },
            3600000);
        QVERIFY(first.saveNow());
        // No endCleanly(): the process "died".
        Autosave second(dir.path());
        QVERIFY(second.recoveryAvailable());
        second.discardRecovery();
        Autosave third(dir.path());
        QVERIFY(!third.recoveryAvailable());
    }
};

QTEST_MAIN(SessionTest)
#include "session_test.moc"
