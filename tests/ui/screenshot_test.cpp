// The command line of the GUI: `chainlab --preset NAME --run-for TAU --screenshot F.png` on the
// offscreen platform writes a PNG of the whole window whose pixels show the plotted curves in
// the oscillators' colours and rendered text; --version and bad options behave.
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "Palette.hpp"
#include "ui_test_support.hpp"

using namespace chainlab;
using namespace chainlab::ui;

namespace {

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

    int run(const QStringList& arguments, QByteArray* out = nullptr, QByteArray* err = nullptr) {
        QProcess p;
        p.setProcessEnvironment(environment());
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
};

QTEST_MAIN(ScreenshotTest)
#include "screenshot_test.moc"
