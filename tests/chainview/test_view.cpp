// ChainView play-back and export: replay follows its own τ (scrubber, speed) and ignores live
// frames; live frames are shown as they come (no frame, no motion: a paused run pauses the
// view); PNG export and the replay's frames drawn for a sequence. The views draw through the
// windowless host CHAINLAB_GL_HOST names (ctest runs each).
#include <gtest/gtest.h>

#include <QDir>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "ChainView.hpp"
#include "GoldenStates.hpp"

using namespace chainlab::ui;

namespace {

// A stored "trace": the n = 3 anti-phase motion at any τ in [0, 100].
ChainView::FrameSource harmonicTrace() {
    return [](double tau, ChainFrame& frame) {
        if (tau < 0.0 || tau > 100.0) return false;
        frame = golden::harmonicFrame(tau, 0.5, 2.074, {0.3586, 0.2738, 0.2472}, {0.4, 5.8, 3.3});
        return true;
    };
}

}  // namespace

TEST(ChainViewPlayback, ReplayShowsTheStoredFrameAtItsOwnTauAndIgnoresLiveFrames) {
    ChainView view;
    view.setReplaySource(harmonicTrace(), 0.0, 100.0);
    view.setPlayback(ChainView::Playback::Replay);
    ASSERT_EQ(view.playback(), ChainView::Playback::Replay);
    view.setReplayTau(42.0);
    EXPECT_DOUBLE_EQ(view.currentFrame().tau, 42.0);
    auto* scrubber = view.findChild<QSlider*>(QStringLiteral("replayScrubber"));
    ASSERT_NE(scrubber, nullptr);
    EXPECT_EQ(scrubber->value(), 4200);  // of 10000
    scrubber->setValue(2500);
    EXPECT_DOUBLE_EQ(view.replayTau(), 25.0);

    ChainFrame live = golden::goldenStates()[0].frame;
    live.tau = 7.0;
    view.showFrame(live);
    EXPECT_DOUBLE_EQ(view.currentFrame().tau, 25.0);
    view.setPlayback(ChainView::Playback::Live);
    EXPECT_DOUBLE_EQ(view.currentFrame().tau, 7.0);
}

TEST(ChainViewPlayback, PlayingAdvancesTauAtTheReplaySpeed) {
    ChainView view;
    view.setReplaySource(harmonicTrace(), 0.0, 100.0);
    view.setPlayback(ChainView::Playback::Replay);
    view.setReplayTau(0.0);
    view.setReplaySpeed(50.0);  // τ per second
    view.setReplayPlaying(true);
    QTest::qWait(400);
    view.setReplayPlaying(false);
    const double reached = view.replayTau();
    EXPECT_GT(reached, 5.0);
    EXPECT_LE(reached, 100.0);
    QTest::qWait(100);
    EXPECT_DOUBLE_EQ(view.replayTau(), reached);  // paused
}

TEST(ChainViewPlayback, WithoutNewFramesTheLivePictureStaysStill) {
    ChainView view;
    golden::applyState(view, golden::goldenStates()[1]);
    const QImage a = view.renderImage(golden::goldenSize());
    QTest::qWait(100);
    EXPECT_EQ(a, view.renderImage(golden::goldenSize()));
    ChainFrame next = golden::goldenStates()[1].frame;
    next.X[0] += 0.1;
    view.showFrame(next);
    EXPECT_NE(a, view.renderImage(golden::goldenSize()));
}

TEST(ChainViewExport, PngAndTheReplaysFrames) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    ChainView view;
    golden::applyState(view, golden::goldenStates()[1]);
    const QString png = dir.filePath(QStringLiteral("view.png"));
    QString error;
    ASSERT_TRUE(view.exportPng(png, QSize(640, 200), &error)) << error.toStdString();
    EXPECT_EQ(QImage(png).size(), QSize(640, 200));

    const auto keep = [](std::vector<QImage>& into) {
        return [&into](std::size_t, const QImage& image) {
            into.push_back(image);
            return true;
        };
    };
    std::vector<QImage> pictures;
    EXPECT_FALSE(view.renderReplay({0.0, 1.0}, QSize(320, 120), 96.0, keep(pictures), &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("Trace:"))) << error.toStdString();
    EXPECT_TRUE(pictures.empty());
    view.setReplaySource(harmonicTrace(), 0.0, 100.0);
    ASSERT_TRUE(
        view.renderReplay({10.0, 10.5, 10.5, 11.0}, QSize(320, 120), 96.0, keep(pictures), &error))
        << error.toStdString();
    ASSERT_EQ(pictures.size(), 4u);
    EXPECT_EQ(pictures[0].size(), QSize(320, 120));
    EXPECT_NE(pictures[0], pictures[3]);                    // the chain moved
    EXPECT_EQ(pictures[1], pictures[2]);                    // the same state
    EXPECT_EQ(view.playback(), ChainView::Playback::Live);  // the view left as it was
    // Outside the stored range: an error naming the trace.
    EXPECT_FALSE(view.renderReplay({120.0}, QSize(320, 120), 96.0, keep(pictures), &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("Trace:"))) << error.toStdString();
}

TEST(ChainViewHost, DrawsThroughTheWindowlessHostCHAINLAB_GL_HOSTNames) {
    const QByteArray forced = qgetenv("CHAINLAB_GL_HOST").toLower();
    ChainView view;
    const QString info = view.rendererInfo();
    std::printf("%s\n", qPrintable(info));
    if (forced == "egl" || forced == "osmesa") {
        EXPECT_EQ(view.host(), forced == "egl" ? ChainView::Host::Egl : ChainView::Host::OSMesa);
        EXPECT_TRUE(info.startsWith(forced == "egl" ? QStringLiteral("EGL host (")
                                                    : QStringLiteral("OSMesa host (")))
            << info.toStdString();
    }
    EXPECT_FALSE(view.renderImage(golden::goldenSize()).isNull()) << info.toStdString();
}
