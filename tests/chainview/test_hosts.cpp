// The two hosts agree: under Xvfb (xcb platform, Mesa llvmpipe via LIBGL_ALWAYS_SOFTWARE=1) the
// QOpenGLWidget host renders the golden states — through its paintGL into the widget's own
// framebuffer, and through renderImage in its context — and both match the OSMesa references
// in tests/golden within the same tolerance as the golden test.
#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QOpenGLWidget>
#include <QTest>

#include "ChainView.hpp"
#include "GoldenStates.hpp"
#include "ImageCompare.hpp"

using namespace chainlab::ui;
using namespace chainlab::ui::golden;

namespace {

void expectMatchesReference(const QImage& image, const GoldenState& state, const char* path) {
    const QString reference = QDir(QStringLiteral(CHAINLAB_GOLDEN_DIR))
                                  .filePath(QString::fromStdString(state.name) + ".png");
    const QImage expected(reference);
    ASSERT_FALSE(expected.isNull()) << "no reference " << reference.toStdString();
    const ImageDifference d = compareImages(image, expected);
    std::printf("%s via %s: %s\n", state.name.c_str(), path, qPrintable(d.describe()));
    if (d.matches()) return;
    const QString stem = QString::fromStdString(state.name) + "." + path;
    const QString actualPath = QFileInfo(stem + ".actual.png").absoluteFilePath();
    const QString diffPath = QFileInfo(stem + ".diff.png").absoluteFilePath();
    image.save(actualPath, "PNG");
    if (!d.diff.isNull()) d.diff.save(diffPath, "PNG");
    ADD_FAILURE() << state.name << " via " << path << ": " << d.describe().toStdString()
                  << "\n  rendered: " << actualPath.toStdString()
                  << "\n  diff:     " << diffPath.toStdString()
                  << "\n  reference (OSMesa): " << reference.toStdString();
}

class ChainViewHosts : public ::testing::TestWithParam<GoldenState> {
  protected:
    void SetUp() override {
        if (QGuiApplication::platformName() != QLatin1String("xcb"))
            GTEST_SKIP() << "needs a display (run under xvfb-run); platform is "
                         << QGuiApplication::platformName().toStdString();
        if (ChainView::availableHost() != ChainView::Host::Widget)
            GTEST_SKIP() << "no OpenGL 3.3 core context on this display";
    }
};

}  // namespace

TEST_P(ChainViewHosts, QOpenGLWidgetHostMatchesTheOSMesaReference) {
    const GoldenState& state = GetParam();
    ChainView view(ChainView::Host::Widget);
    ASSERT_EQ(view.host(), ChainView::Host::Widget);
    applyState(view, state);
    view.canvas()->setFixedSize(goldenSize());
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    auto* widget = qobject_cast<QOpenGLWidget*>(view.canvas());
    ASSERT_NE(widget, nullptr);
    ASSERT_EQ(widget->devicePixelRatioF(), 1.0);

    const QImage painted = widget->grabFramebuffer();  // paintGL into the widget's FBO
    ASSERT_EQ(painted.size(), goldenSize());
    expectMatchesReference(painted, state, "widget");

    const QImage exported = view.renderImage(goldenSize());  // the widget's context, own FBO
    expectMatchesReference(exported, state, "widget-export");
    std::printf("%s: %s\n", state.name.c_str(), qPrintable(view.rendererInfo()));
}

INSTANTIATE_TEST_SUITE_P(States, ChainViewHosts, ::testing::ValuesIn(goldenStates()),
                         [](const ::testing::TestParamInfo<GoldenState>& info) {
                             return info.param.name;
                         });
