// The fixed chain states of the golden-image and host-agreement tests: analytic snapshots
// X_i = a_i cos(θ + φ_i), dX_i/dτ = −a_i Ω sin(θ + φ_i) at θ = Ωτ, with the phases and
// amplitudes given, so that every frame is deterministic (no time, no solver).
#pragma once

#include <QSize>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "ChainView.hpp"

namespace chainlab::ui::golden {

constexpr int kWidth = 1280;
constexpr int kHeight = 360;
inline QSize goldenSize() {
    return QSize(kWidth, kHeight);
}

struct GoldenState {
    std::string name;  // reference file: tests/golden/<name>.png
    ChainFrame frame;
    chainlab::Friction friction;
    DisplacementScale scale = DisplacementScale::Auto;
};

// gtest prints a parameter by its name, not its bytes.
inline void PrintTo(const GoldenState& state, std::ostream* os) {
    *os << state.name;
}

inline ChainFrame harmonicFrame(double tau, double a0, double Omega,
                                const std::vector<double>& amplitude,
                                const std::vector<double>& phase) {
    ChainFrame f;
    f.tau = tau;
    const double theta = Omega * tau;
    f.x0 = a0 * std::cos(theta);
    f.amplitude.push_back(a0);
    for (std::size_t i = 0; i < amplitude.size(); ++i) {
        f.X.push_back(amplitude[i] * std::cos(theta + phase[i]));
        f.V.push_back(-amplitude[i] * Omega * std::sin(theta + phase[i]));
        f.amplitude.push_back(amplitude[i]);
    }
    f.phase = phase;
    return f;
}

inline std::vector<GoldenState> goldenStates() {
    std::vector<GoldenState> states;
    // n = 3, Ω = 0.4: the whole chain in phase with X_0, amplitudes above a0 (SPEC §8).
    states.push_back({"n3_inphase",
                      harmonicFrame(3.0, 0.5, 0.4, {0.961, 1.273, 1.383}, {0.04, 0.09, 0.12}),
                      {},
                      DisplacementScale::Auto});
    // n = 3, Ω = 2.074: the paper's anti-phase regime, X_3 about half a period behind X_0.
    states.push_back({"n3_antiphase",
                      harmonicFrame(1.3, 0.5, 2.074, {0.3586, 0.2738, 0.2472},
                                    {0.45, 2.0 * M_PI * 0.92, M_PI + 0.12}),
                      {},
                      DisplacementScale::Auto});
    // n = 10 with friction on: the first masses move, the far ones are stuck (dX/dτ = 0).
    {
        std::vector<double> a, phi;
        for (int i = 1; i <= 10; ++i) {
            a.push_back(2.3 * std::exp(-0.35 * i));
            phi.push_back(0.25 * i);
        }
        ChainFrame f = harmonicFrame(8.0, 2.5, 0.1, a, phi);
        for (int i = 5; i < 10; ++i) f.V[static_cast<std::size_t>(i)] = 0.0;
        f.V[2] = 2e-4;  // below the threshold too: stuck
        f.frictionEnabled = true;
        chainlab::Friction friction;
        friction.enabled = true;
        friction.mu = 0.05;
        friction.eta = 1e5;
        states.push_back({"n10_friction_stuck", f, friction, DisplacementScale::True});
    }
    // n = 1000: a wave of phase along the chain and amplitudes over three decades.
    {
        std::vector<double> a, phi;
        for (int i = 1; i <= 1000; ++i) {
            a.push_back(0.5 * std::exp(-i / 150.0) + 1e-4);
            phi.push_back(std::fmod(0.021 * i * i / 40.0, 2.0 * M_PI));
        }
        states.push_back(
            {"n1000", harmonicFrame(4.2, 0.5, 2.074, a, phi), {}, DisplacementScale::Auto});
    }
    return states;
}

// Puts a state into a view exactly as the tests render it.
inline void applyState(ChainView& view, const GoldenState& state) {
    view.setFriction(state.friction);
    view.setDisplacementScale(state.scale, 10.0);
    view.setPlayback(ChainView::Playback::Live);
    view.showFrame(state.frame);
}

}  // namespace chainlab::ui::golden
