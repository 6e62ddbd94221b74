// Contract between the main window and the chain view.
// The animated picture of the chain: exciter, masses, springs, dampers, ground; masses coloured
// by phase relative to the exciter (Palette::phaseColour). Hosts the GL renderer in a
// QOpenGLWidget on a real display, or a windowless EGL or OSMesa context into a QImage.
#pragma once

#include <QImage>
#include <QWidget>
#include <cstddef>
#include <functional>
#include <vector>

#include "ChainFrame.hpp"
#include "ChainScene.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

class ChainView : public QWidget {
    Q_OBJECT
  public:
    explicit ChainView(QWidget* parent = nullptr);
    ~ChainView() override;

    // Live: the latest frame of the running simulation (ignored while replaying).
    void showFrame(const ChainFrame& frame);

    // Replay: frameAt(tau, frame) fills the frame nearest τ from the stored trace and returns
    // false when there is none; [tauFirst, tauLast] is the stored range.
    using FrameSource = std::function<bool(double tau, ChainFrame& frame)>;
    void setReplaySource(FrameSource frameAt, double tauFirst, double tauLast);

    // Reflects the scenario's friction (one state with the parameter panel).
    void setFriction(const chainlab::Friction& friction);

    // The current picture, `size` pixels laid out as on a 96 dpi screen of its physical size
    // (size ÷ dpi inches), as the plots' figures are: at a higher dpi the captions and lines
    // keep their physical size and come out sharper. The image carries the resolution. For
    // export, screenshots and tests.
    QImage renderImage(const QSize& size, double dpi = 96.0);

    // --- Beyond the main window's contract: the view's own controls ---

    // Which GL host draws the picture. Auto: on the offscreen platform or when no OpenGL 3.3
    // core context can be had, a windowless one (EGL when it initialises, OSMesa otherwise);
    // the QOpenGLWidget otherwise. Env CHAINLAB_GL_HOST=egl|osmesa|widget forces one. The
    // picture is the same either way.
    enum class Host { Auto, Widget, OSMesa, Egl };
    explicit ChainView(Host host, QWidget* parent = nullptr);
    Host host() const;             // the resolved host, never Auto
    static Host availableHost();   // what Auto resolves to in this process
    QString rendererInfo() const;  // host, GL version and renderer

    // Ω and the exciter phase: lets the view compute each mass's phase relative to X_0 and its
    // amplitude from (X_i, dX_i/dτ) when a frame carries neither.
    void setExcitation(const chainlab::Excitation& excitation);

    void setDisplacementScale(DisplacementScale scale, double fixedFactor = 10.0);
    // The drawing's own type (captions, legend, numbers) relative to its normal size; the main
    // window's presentation mode enlarges it with the rest of the window's text.
    void setTextScale(double scale);
    double textScale() const;
    DisplacementScale displacementScale() const;
    double fixedFactor() const;

    enum class Playback { Live, Replay };
    void setPlayback(Playback playback);  // Replay needs a replay source
    Playback playback() const;
    void setReplayTau(double tau);
    double replayTau() const;
    void setReplaySpeed(double tauPerSecond);
    void setReplayPlaying(bool playing);

    chainlab::Friction friction() const;
    ChainFrame currentFrame() const;  // as drawn (phase filled in when it was computed)

    bool exportPng(const QString& path, const QSize& size, QString* error = nullptr);

    // The replay source's stored range and the replay's speed (τ per second).
    bool hasReplaySource() const;
    double replayFirstTau() const;
    double replayLastTau() const;
    double replaySpeed() const;
    // The stored trace's frames nearest each of `taus` drawn in turn as the replay draws them
    // (the amplitude envelopes carried from one to the next, starting afresh), each `size`
    // pixels at `dpi` as renderImage draws, without changing what the view shows. `take` gets
    // each picture and returns false to stop there (not an error). False, with a message naming
    // what is wrong, when there is no trace, no state near a τ or no picture.
    using ReplayPicture = std::function<bool(std::size_t index, const QImage& image)>;
    bool renderReplay(const std::vector<double>& taus, const QSize& size, double dpi,
                      const ReplayPicture& take, QString* error = nullptr);

    // Offscreen hosts draw on a render thread and the canvas shows each picture when it comes:
    // this draws the current frame now and shows it (before the window is grabbed).
    void finishRendering();

    QWidget* canvas() const;  // the drawing area (objectName "chainCanvas")

  signals:
    void frictionChanged(const chainlab::Friction& friction);  // user toggled or edited μ, η
    // Export → PNG image…: the main window asks for the file and the figure's size and dpi
    // (the plots' export dialog) and writes it (files/Exporter).
    void pngExportRequested();
    // Export → Frame sequence…: the main window asks for the folder, the range of τ and the
    // frames' size, and writes them (files/FrameSequence).
    void frameSequenceExportRequested();

  protected:
    // The header wraps onto more rows on a narrow view; the view's minimum height follows, so
    // that the chain under it keeps room to be drawn.
    void resizeEvent(QResizeEvent* event) override;
    bool event(QEvent* event) override;  // the header's rows change: LayoutRequest

  private:
    struct Impl;
    Impl* impl_;
};

}  // namespace chainlab::ui
