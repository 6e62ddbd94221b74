// GUI smoke test of the chain view on the offscreen platform: `chainlab --preset demo-antiphase
// --run-for 60 --screenshot F.png` must exit 0 and its screenshot must contain the rendered
// chain in the chain view's rectangle (white picture, ground line, exciter block, phase-coloured
// masses). The rectangle comes from a MainWindow built in this process with the same options
// and size as the screenshot run (objectName "chainView", canvas "chainCanvas").
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFontDatabase>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>

#include "ChainView.hpp"
#include "MainWindow.hpp"

using namespace chainlab::ui;

namespace {

QRect chainCanvasRect() {
    // Same font as app/gui/main.cpp, same options and size as a --screenshot run.
    if (QFontDatabase::families().contains(QStringLiteral("DejaVu Sans"))) {
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPointSizeF(9.5);
        QApplication::setFont(font);
    }
    MainWindow::Options options;
    options.autosave = false;
    options.restoreLayout = false;
    options.confirmations = false;
    MainWindow window(options);
    QString error;
    if (!window.loadPreset(QStringLiteral("demo-antiphase"), &error)) return {};
    window.resize(1600, 1000);
    window.show();
    QTest::qWait(50);
    auto* view = window.findChild<ChainView*>(QStringLiteral("chainView"));
    if (view == nullptr || !view->isVisible() || view->canvas() == nullptr) return {};
    QWidget* canvas = view->canvas();
    return QRect(canvas->mapTo(&window, QPoint(0, 0)), canvas->size());
}

}  // namespace

TEST(ChainViewGuiSmoke, ScreenshotShowsTheRenderedChainInTheChainView) {
    const QRect rect = chainCanvasRect();
    ASSERT_TRUE(rect.isValid()) << "no visible ChainView \"chainView\" in the main window";
    ASSERT_GT(rect.width(), 400);
    ASSERT_GT(rect.height(), 100);

    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString shot = dir.filePath(QStringLiteral("smoke.png"));
    QProcess chainlab;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("HOME"), dir.path());  // no settings or autosave of the user
    chainlab.setProcessEnvironment(env);
    chainlab.setProcessChannelMode(QProcess::ForwardedChannels);
    chainlab.start(
        QStringLiteral(CHAINLAB_GUI_EXE),
        {QStringLiteral("--preset"), QStringLiteral("demo-antiphase"), QStringLiteral("--run-for"),
         QStringLiteral("60"), QStringLiteral("--screenshot"), shot});
    ASSERT_TRUE(chainlab.waitForStarted(10000));
    ASSERT_TRUE(chainlab.waitForFinished(150000)) << "chainlab did not finish";
    ASSERT_EQ(chainlab.exitStatus(), QProcess::NormalExit);
    ASSERT_EQ(chainlab.exitCode(), 0);

    const QImage image = QImage(shot).convertToFormat(QImage::Format_RGB32);
    ASSERT_FALSE(image.isNull()) << "no screenshot at " << shot.toStdString();
    // Inset a little: the window of the run may differ from ours by a few pixels of layout.
    const QRect area = rect.adjusted(8, 8, -8, -8).intersected(image.rect());
    ASSERT_GT(area.width(), 300);

    long white = 0, exciter = 0, chromatic = 0;
    int longestDarkRow = 0;
    for (int y = area.top(); y <= area.bottom(); ++y) {
        int darkInRow = 0;
        for (int x = area.left(); x <= area.right(); ++x) {
            const QRgb p = image.pixel(x, y);
            const int r = qRed(p), g = qGreen(p), b = qBlue(p);
            white += r == 255 && g == 255 && b == 255;
            exciter += std::abs(r - 64) <= 4 && std::abs(g - 64) <= 4 && std::abs(b - 64) <= 4;
            chromatic += std::max({r, g, b}) - std::min({r, g, b}) > 30;
            darkInRow += qGray(p) < 90;
        }
        longestDarkRow = std::max(longestDarkRow, darkInRow);
    }
    const double pixels = static_cast<double>(area.width()) * area.height();
    EXPECT_GT(white / pixels, 0.3) << "the chain view's white picture is missing";
    EXPECT_GT(longestDarkRow, 0.6 * area.width()) << "no ground line across the view";
    EXPECT_GT(exciter, 150) << "no exciter block (dark grey X_0)";
    EXPECT_GT(chromatic, 1500) << "no phase-coloured masses";
    if (HasFailure()) {
        const QString kept = QDir::current().absoluteFilePath(QStringLiteral("gui_smoke.png"));
        image.save(kept);
        ADD_FAILURE() << "screenshot kept at " << kept.toStdString() << ", view rectangle "
                      << rect.x() << "," << rect.y() << " " << rect.width() << "×" << rect.height();
    }
}
