// Internal: the chain's inline kernel as a Dop853Dense system with stage hooks: the exciter X_0,
// X_0' at the stage times of a step from one sincos (ChainKernel::exciterAt), the kernel on
// raw arrays. Shared by the scalar engine (simulate.cpp) and the SIMD lanes' exact end step
// (dop853_lanes.cpp), so that both compute the same numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/dop853.hpp"

namespace chainlab::detail {

template <std::size_t N>
struct KernelSystem {
    ChainKernel kernel;
    std::uint64_t* count;
    double xe[16] = {}, ve[16] = {};  // X_0, X_0' at the stage times of the current step
    double tStep = 0.0, hStep = 0.0, S = 0.0, C = 1.0;  // the last try and its phase
    void operator()(const std::vector<double>& y, std::vector<double>& dydt, double tau) const {
        kernel.rhs<N>(y.data(), dydt.data(), tau);
        ++*count;
    }
    // The stages of a try: 1..11, and 12 (c_12 = c_11 = 1, the same values); stage 0 is FSAL's.
    void beginStep(double t, double h) {
        kernel.exciterPhase(t, S, C);
        tStep = t;
        hStep = h;
        kernel.exciterOffsets(h, Dop853Tableau::c + 1, 11, C, S, xe + 1, ve + 1);
        xe[12] = xe[11];
        ve[12] = ve[11];
    }
    // The dense output's stages 13..15 of the step (t, h), from the try's phase when that was
    // the last try (as after an accepted step).
    void beginDense(double t, double h) {
        if (t != tStep || h != hStep) {
            kernel.exciterPhase(t, S, C);
            tStep = t;
            hStep = h;
        }
        kernel.exciterOffsets(h, Dop853Tableau::c + 13, 3, C, S, xe + 13, ve + 13);
    }
    void stage(const std::vector<double>& y, std::vector<double>& dydt, int s) const {
        kernel.rhsWithExciter<N>(y.data(), dydt.data(), xe[s], ve[s]);
        ++*count;
    }
    void stageSecondOrder(const double* X, const double* V, double* A, int s) const {
        kernel.accelerations<N>(X, V, A, xe[s], ve[s]);
        ++*count;
    }
    // Counted once per stage: at the block that ends the chain.
    void stageSecondOrderRange(const double* X, const double* V, double* A, std::size_t lo,
                               std::size_t hi, int s) const {
        kernel.accelerationsRange(X, V, A, lo, hi, xe[s], ve[s]);
        if (hi == kernel.n) ++*count;
    }
    void stageRaw(const double* y, double* dydt, int s) const {
        kernel.rhsWithExciter<N>(y, dydt, xe[s], ve[s]);
        ++*count;
    }
};

}  // namespace chainlab::detail
