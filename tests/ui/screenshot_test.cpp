// The command line of the GUI: `chainlab --preset NAME --run-for TAU --screenshot F.png` on the
// offscreen platform writes a PNG of the whole window whose pixels show the plotted curves in
// the oscillators' colours and rendered text, at the --size asked for (also with --presentation);
// a session file given as the argument is what runs; --version and bad options behave.
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "Palette.hpp"
#include "files/SessionIO.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

int distinctColours(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

int countNear(const QImage& image, const QColor& colour, int tolerance) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = line[x];
            if (std::abs(qRed(p) - colour.red()) <= tolerance &&
                std::abs(qGreen(p) - colour.green()) <= tolerance &&
                std::abs(qBlue(p) - colour.blue()) <= tolerance)
                ++count;
        }
    }
    return count;
}

}  // namespace

class ScreenshotTest : public QObject {
    Q_OBJECT
  private:
    QTemporaryDir dir_;

    QProcessEnvironment environment() const {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("CHAINLAB_PRESET_DIR"), dir_.path());
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir_.filePath(QStringLiteral("config")));
        env.insert(QStringLiteral("XDG_DATA_HOME"), dir_.filePath(QStringLiteral("data")));
        return env;
    }

    // As from a terminal with no display: no X11, no Wayland, no platform chosen.
    QProcessEnvironment headlessEnvironment() const {
        QProcessEnvironment env = environment();
        for (const char* variable : {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"})
            env.remove(QString::fromLatin1(variable));
        return env;
    }

    int run(const QStringList& arguments, QByteArray* out = nullptr, QByteArray* err = nullptr,
            const QProcessEnvironment* env = nullptr) {
        QProcess p;
        p.setProcessEnvironment(env ? *env : environment());
        p.start(QStringLiteral(CHAINLAB_GUI_EXECUTABLE), arguments);
        if (!p.waitForFinished(150000)) {
            p.kill();
            p.waitForFinished();
            return -1;
        }
        if (out) *out = p.readAllStandardOutput();
        if (err) *err = p.readAllStandardError();
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        testing::writePreset(dir_.path(), QStringLiteral("test-basic"), testing::testScenario());
    }

    void screenshotShowsCurvesAndText() {
        const QString png = dir_.filePath(QStringLiteral("shot.png"));
        QByteArray err;
        const int code = run(
            {QStringLiteral("--preset"), QStringLiteral("test-basic"), QStringLiteral("--run-for"),
             QStringLiteral("200"), QStringLiteral("--screenshot"), png},
            nullptr, &err);
        QVERIFY2(code == 0, err.constData());
        const QImage image = QImage(png).convertToFormat(QImage::Format_RGB32);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), QSize(1600, 1000));
        // Curves of X_1..X_3 in their Okabe–Ito colours (Palette) are on screen.
        for (std::size_t i = 1; i <= 3; ++i) {
            const int pixels = countNear(image, oscillatorColour(i, 3), 24);
            QVERIFY2(pixels > 150,
                     qPrintable(QStringLiteral("X_%1: %2 pixels").arg(i).arg(pixels)));
        }
        // Not blank: many distinct colours, and dark text pixels on the panels.
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 3)
            for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
        QVERIFY2(colours.size() > 200, qPrintable(QString::number(colours.size())));
        QVERIFY(countNear(image, QColor(0, 0, 0), 60) > 2000);
        QVERIFY(!QFile::exists(png + QStringLiteral(".tmp")));
    }

    // Screenshots at the sizes of a small laptop and a desktop: the PNG has that size and shows
    // the curves and text, nothing cut off into a blank.
    // In presentation mode too, at the size asked for (not the screen's).
    void screenshotSizes_data() {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<bool>("presentation");
        QTest::newRow("1280x720") << QSize(1280, 720) << false;
        QTest::newRow("1920x1080") << QSize(1920, 1080) << false;
        QTest::newRow("1280x720 presentation") << QSize(1280, 720) << true;
        QTest::newRow("1920x1080 presentation") << QSize(1920, 1080) << true;
    }
    void screenshotSizes() {
        QFETCH(QSize, size);
        QFETCH(bool, presentation);
        const QString png = dir_.filePath(QStringLiteral("shot-%1x%2%3.png")
                                              .arg(size.width())
                                              .arg(size.height())
                                              .arg(presentation ? "-presentation" : ""));
        QStringList arguments = {QStringLiteral("--preset"),
                                 QStringLiteral("test-basic"),
                                 QStringLiteral("--run-for"),
                                 QStringLiteral("100"),
                                 QStringLiteral("--screenshot"),
                                 png,
                                 QStringLiteral("--size"),
                                 QStringLiteral("%1x%2").arg(size.width()).arg(size.height())};
        if (presentation) arguments << QStringLiteral("--presentation");
        QByteArray err;
        const int code = run(arguments, nullptr, &err);
        QVERIFY2(code == 0, err.constData());
        const QImage image = QImage(png).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(image.size(), size);
        QVERIFY2(distinctColours(image) > 200, qPrintable(QString::number(distinctColours(image))));
        for (std::size_t i = 1; i <= 3; ++i) {
            const int pixels = countNear(image, oscillatorColour(i, 3), 24);
            QVERIFY2(pixels > 100,
                     qPrintable(QStringLiteral("X_%1: %2 pixels").arg(i).arg(pixels)));
        }
        QVERIFY(countNear(image, QColor(0, 0, 0), 60) > 1000);
    }

    // `chainlab FILE.chainlab`: the session's chain (n = 5) is what runs and is drawn.
    void sessionFileArgumentIsOpened() {
        Scenario s = testing::testScenario(150.0);
        s.chain.n = 5;
        Session session;
        session.scenario = s;
        const QString path = dir_.filePath(QStringLiteral("five.chainlab"));
        QString error;
        QVERIFY2(saveSession(path, session, &error), qPrintable(error));
        const QString png = dir_.filePath(QStringLiteral("five.png"));
        QByteArray err;
        const int code = run({path, QStringLiteral("--screenshot"), png}, nullptr, &err);
        QVERIFY2(code == 0, err.constData());
        const QImage image = QImage(png).convertToFormat(QImage::Format_RGB32);
        QCOMPARE(image.size(), QSize(1600, 1000));
        // X_4 and X_5 exist only in the session's chain (the window starts with n = 3).
        for (std::size_t i = 4; i <= 5; ++i) {
            const int pixels = countNear(image, oscillatorColour(i, 5), 20);
            QVERIFY2(pixels > 100,
                     qPrintable(QStringLiteral("X_%1: %2 pixels").arg(i).arg(pixels)));
        }
        // A bad file is refused before any picture, naming the field.
        nlohmann::json bad = scenarioToJson(s);
        bad["chain"]["n"] = 0;
        const QString badPath = dir_.filePath(QStringLiteral("bad.json"));
        writeFileAtomically(badPath.toStdString(), bad.dump(2));
        QCOMPARE(
            run({badPath, QStringLiteral("--screenshot"), dir_.filePath("bad.png")}, nullptr, &err),
            2);
        QVERIFY2(err.contains("chain.n"), err.constData());
        QVERIFY(!QFile::exists(dir_.filePath("bad.png")));
        QCOMPARE(run({QStringLiteral("--screenshot"), dir_.filePath("s.png"),
                      QStringLiteral("--size"), QStringLiteral("big")}),
                 2);
    }

    // The slow flow is integrated on its own thread and may end after the full run: the
    // exported figure of fig7a (n = 10, Ω = 0.1) still shows its curves, as chainlab-cli
    // slowflow computes them.
    void exportedSlowFlowOfFig7aHasCurves() {
        const Parsed<Scenario> fig7a = loadScenarioFile(CHAINLAB_SOURCE_PRESETS "/fig7a.json");
        QVERIFY(fig7a.ok());
        testing::writePreset(dir_.path(), QStringLiteral("fig7a"), *fig7a.value);
        const QString figures = dir_.filePath(QStringLiteral("fig7a-figures"));
        QByteArray err;
        const int code = run(
            {QStringLiteral("--preset"), QStringLiteral("fig7a"), QStringLiteral("--screenshot"),
             dir_.filePath("fig7a.png"), QStringLiteral("--export-figures"), figures},
            nullptr, &err);
        QVERIFY2(code == 0, err.constData());
        const QImage slow = QImage(QDir(figures).filePath(QStringLiteral("slow-flow.png")))
                                .convertToFormat(QImage::Format_RGB32);
        QVERIFY(!slow.isNull());
        for (std::size_t i : {1, 5, 10}) {
            const int pixels = countNear(slow, oscillatorColour(i, 10), 20);
            QVERIFY2(pixels > 500,
                     qPrintable(QStringLiteral("a_%1: %2 pixels").arg(i).arg(pixels)));
        }
    }

    void versionAndErrors() {
        QByteArray out;
        QCOMPARE(run({QStringLiteral("--version")}, &out), 0);
        QVERIFY(out.contains("chainlab"));
        QCOMPARE(run({QStringLiteral("--help")}, &out), 0);
        QVERIFY(out.contains("--screenshot"));
        QByteArray err;
        QCOMPARE(run({QStringLiteral("--preset"), QStringLiteral("nope"),
                      QStringLiteral("--screenshot"), dir_.filePath("x.png")},
                     nullptr, &err),
                 2);
        QVERIFY(err.contains("no preset"));
        QCOMPARE(run({QStringLiteral("--run-for"), QStringLiteral("-3"),
                      QStringLiteral("--screenshot"), dir_.filePath("y.png")}),
                 2);
        QVERIFY(!QFile::exists(dir_.filePath("x.png")));
    }

    void withoutADisplayHelpAnswersAndScreenshotsDrawOffscreen() {
        const QProcessEnvironment headless = headlessEnvironment();
        QByteArray out, err;
        QCOMPARE(run({QStringLiteral("--version")}, &out, &err, &headless), 0);
        QVERIFY2(out.startsWith("chainlab "), out.constData());
        QCOMPARE(run({QStringLiteral("--help")}, &out, &err, &headless), 0);
        QVERIFY2(out.contains("--screenshot"), out.constData());
        // A window needs a display: the reason, not Qt's platform-plugin abort.
        QCOMPARE(
            run({QStringLiteral("--preset"), QStringLiteral("test-basic")}, &out, &err, &headless),
            2);
        QVERIFY2(err.contains("no display") && err.contains("DISPLAY"), err.constData());
        const QString png = dir_.filePath(QStringLiteral("headless.png"));
        QCOMPARE(run({QStringLiteral("--preset"), QStringLiteral("test-basic"),
                      QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
                      QStringLiteral("1280x720")},
                     &out, &err, &headless),
                 0);
        const QImage image(png);
        QVERIFY2(!image.isNull(), err.constData());
        QCOMPARE(image.size(), QSize(1280, 720));
    }

    void aSizeBelowTheWindowsSmallestIsRefused() {
        const QString png = dir_.filePath(QStringLiteral("tiny.png"));
        QByteArray err;
        QCOMPARE(run({QStringLiteral("--preset"), QStringLiteral("test-basic"),
                      QStringLiteral("--screenshot"), png, QStringLiteral("--size"),
                      QStringLiteral("400x300")},
                     nullptr, &err),
                 2);
        QVERIFY2(err.contains("--size 400x300: the window is at least"), err.constData());
        QVERIFY(!QFile::exists(png));
    }
};

QTEST_MAIN(ScreenshotTest)
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "screenshot_test.moc"
