// One instant of the chain as the chain view draws it (part of the ChainView contract; kept in
// its own header so that ChainScene, which has no widget, can use it).
#pragma once

#include <vector>

namespace chainlab::ui {

// One instant of the chain, as the view draws it.
struct ChainFrame {
    double tau = 0.0;
    double x0 = 0.0;                // exciter position X_0
    std::vector<double> X;          // X_1..X_n
    std::vector<double> V;          // dX_i/dτ
    std::vector<double> phase;      // phase of X_i relative to X_0 (radians), empty if unknown
    std::vector<double> amplitude;  // steady amplitude per oscillator, empty if unknown
    bool frictionEnabled = false;
};

}  // namespace chainlab::ui
