// Internal: the flow maps of multiple shooting's segments, shared by the shooting's Newton
// (periodic_orbit.cpp) and the orbits' continuation (orbit_continuation.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "chainlab/integrate/flow_map.hpp"

namespace chainlab::detail {

// Φ_j over [jL/M, (j + 1)L/M] from x_j, j = 0..M−1 (M = x.size()), with G_j when asked.
struct SegmentEvaluation {
    bool ok = false;
    std::string message;
    std::vector<FlowMap> maps;                  // Φ_j and G_j
    std::vector<std::vector<double>> mismatch;  // Φ_j(x_j) − x_{j+1 mod M}
    double error = 0.0;                         // the largest |mismatch| component
    std::uint64_t steps = 0;
};
// Segments × column blocks in one parallel loop (no nested parallel regions).
SegmentEvaluation evaluateSegments(const ChainDynamics& dynamics,
                                   const std::vector<std::vector<double>>& x, double period,
                                   const FlowSettings& flow, bool withJacobians = true);

// The block-cyclic Jacobian of the matching conditions: G_j at (j, j), −I at (j, j + 1 mod M);
// G − I for M = 1.
Eigen::MatrixXd matchingJacobian(const SegmentEvaluation& e);

}  // namespace chainlab::detail
