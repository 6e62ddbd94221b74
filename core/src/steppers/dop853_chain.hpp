// Internal: the chain's inline kernel as a Dop853Dense system with stage hooks: the exciter X_0,
// X_0' at the 16 stage times of a step from one sincos (ChainKernel::exciterAt), the kernel on
// raw arrays. Shared by the scalar engine (simulate.cpp) and the SIMD lanes' exact end step
// (dop853_lanes.cpp), so that both compute the same numbers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "chain_kernel.hpp"
#include "dop853.hpp"

namespace chainlab::detail {

template <std::size_t N>
struct KernelSystem {
    ChainKernel kernel;
    std::uint64_t* count;
    double xe[16] = {}, ve[16] = {};  // X_0, X_0' at the stage times of the current step
    void operator()(const std::vector<double>& y, std::vector<double>& dydt, double tau) const {
        kernel.rhs<N>(y.data(), dydt.data(), tau);
        ++*count;
    }
    void beginStep(double t, double h) { kernel.exciterAt(t, h, Dop853Tableau::c, 16, xe, ve); }
    void stage(const std::vector<double>& y, std::vector<double>& dydt, int s) const {
        kernel.rhsWithExciter<N>(y.data(), dydt.data(), xe[s], ve[s]);
        ++*count;
    }
    void stageRaw(const double* y, double* dydt, int s) const {
        kernel.rhsWithExciter<N>(y, dydt, xe[s], ve[s]);
        ++*count;
    }
};

}  // namespace chainlab::detail
