// Contract between the main window and the chain view (issue #7 implements it).
// The animated picture of the chain: exciter, masses, springs, dampers, ground; masses coloured
// by phase relative to the exciter (Palette::phaseColour). Hosts the GL renderer in a
// QOpenGLWidget on a real display, or an OSMesa context into a QImage offscreen.
#pragma once

#include <QWidget>
#include <cstddef>
#include <functional>
#include <vector>

#include "chainlab/model.hpp"

namespace chainlab::ui {

// One instant of the chain, as the view draws it.
struct ChainFrame {
    double tau = 0.0;
    double x0 = 0.0;             // exciter position X_0
    std::vector<double> X;       // X_1..X_n
    std::vector<double> V;       // dX_i/dτ
    std::vector<double> phase;   // phase of X_i relative to X_0 (radians), empty if unknown
    std::vector<double> amplitude;  // steady amplitude per oscillator, empty if unknown
    bool frictionEnabled = false;
};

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

    // The current picture (for export, screenshots and tests).
    QImage renderImage(const QSize& size);

signals:
    void frictionChanged(const chainlab::Friction& friction);  // user toggled or edited μ, η

private:
    struct Impl;
    Impl* impl_;
};

}  // namespace chainlab::ui
