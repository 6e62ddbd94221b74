// The flow of the equations of motion (Eq. 7 with the friction of Eq. 43, dynamics.hpp) from
// τ0 to τ1 and its Jacobian ∂y(τ1)/∂y(τ0), the fundamental matrix of the variational equations
// δy' = J(y, τ) δy with δy(τ0) = I integrated with the state (tangent_system.hpp): the building
// block of shooting (periodic_orbit.hpp). Without friction an explicit Runge–Kutta–Fehlberg
// 7(8) pair, with it the linearly implicit Rosenbrock 4(3) of the Lyapunov exponents (the
// tangent dynamics is stiff, ∂f/∂X' ≈ 2μη/π), both adaptive on the whole system in the max
// norm with the given rtol and atol, ending exactly at τ1.
//
// The 2n columns are integrated in a fixed number of blocks, each with its own copy of the
// state, in parallel with OpenMP: the partition depends on tangentBlocks only, so the results
// do not depend on the number of threads. The end state is that of the first block.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "chainlab/model/dynamics.hpp"

namespace chainlab {

struct FlowSettings {
    double rtol = 1e-11;
    double atol = 1e-12;
    int tangentBlocks = 2;  // the columns' partition (clamped to 1..2n)
    int threads = 0;        // 0: OpenMP's default
};

struct FlowMap {
    bool ok = false;
    std::string message;        // why not ok (integrator failure, non-finite state)
    std::vector<double> state;  // y(τ1) = [X_1..X_n, V_1..V_n]
    Eigen::MatrixXd jacobian;   // ∂y(τ1)/∂y(τ0), 2n × 2n; empty without withJacobian
    std::uint64_t steps = 0;    // accepted steps, summed over the blocks
};

// One integration task of a flow map: the state from `from` to `to` with the columns
// first..first + count − 1 of the Jacobian (count = 0: the state alone).
struct FlowTask {
    std::vector<double> start;
    double from = 0.0, to = 0.0;
    std::size_t first = 0, count = 0;
};
struct FlowTaskResult {
    bool ok = false;
    std::string message;
    std::vector<double> state;
    Eigen::MatrixXd columns;  // 2n × count
    std::uint64_t steps = 0;
};
FlowTaskResult runFlowTask(const ChainDynamics& dynamics, const FlowTask& task,
                           const FlowSettings& settings);
// Independent tasks at once (OpenMP, one task per iteration, results in the tasks' order).
std::vector<FlowTaskResult> runFlowTasks(const ChainDynamics& dynamics,
                                         const std::vector<FlowTask>& tasks,
                                         const FlowSettings& settings);
// The blocks of columns of one flow map, as tangentBlocks partitions them.
std::vector<FlowTask> flowMapTasks(const std::vector<double>& start, double from, double to,
                                   const FlowSettings& settings);
// Assembles the blocks' results (in flowMapTasks' order) into the map.
FlowMap assembleFlowMap(std::vector<FlowTaskResult>::const_iterator first, std::size_t blocks);

// The states y(τ_k) at the ascending times τ_0 = from, τ_1, ... of one integration (the state
// alone, as flowMap without the Jacobian): samples along an orbit. Empty when it fails.
std::vector<std::vector<double>> sampledFlow(const ChainDynamics& dynamics,
                                             const std::vector<double>& start,
                                             const std::vector<double>& times,
                                             const FlowSettings& settings = {});

// The flow map of one interval; the state alone without withJacobian.
FlowMap flowMap(const ChainDynamics& dynamics, const std::vector<double>& start, double from,
                double to, bool withJacobian, const FlowSettings& settings = {});

}  // namespace chainlab
