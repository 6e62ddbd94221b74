// Internal: the dense-output engine a scenario's method and size call for (simulate.cpp, where
// the stepper's instruction-set clones live). Shared by the Simulator and the window-only runs
// of batches.
#pragma once

#include <cstdint>
#include <memory>

#include "chainlab/model/dynamics.hpp"
#include "chainlab/model/model.hpp"
#include "integrate/any_engine.hpp"
#include "integrate/steppers/chain_kernel.hpp"

namespace chainlab::detail {

// Evaluations made by the fast paths, which ChainDynamics does not count.
struct EvaluationCounters {
    std::uint64_t rhs = 0, jacobian = 0;
};

// DOP853 on the inline kernel (n fixed at compile time for n ≤ 4), odeint's dopri5 on
// ChainDynamics, or Rosenbrock 4 with the tridiagonal Jacobian (kernel is then filled and must
// outlive the engine). dynamics must outlive the engine. The vector width of a long chain's
// kernels is chosen here, once.
std::unique_ptr<AnyEngine> makeEngine(Method method, const ChainDynamics* dynamics,
                                      const RunSettings& run, double maxStep,
                                      EvaluationCounters& counters, ChainKernel& kernel);

}  // namespace chainlab::detail
