#include "chainlab/integrate/flow_map.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/stepper/rosenbrock4_controller.hpp>

#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/tangent_rosenbrock.hpp"
#include "nonlinear/tangent_system.hpp"

namespace chainlab {

namespace odeint = boost::numeric::odeint;

namespace {

using StateVector = std::vector<double>;

// The smallest task (state and columns, in doubles) worth a thread: n = 8 in two blocks.
constexpr std::size_t kParallelTaskSize = 128;

}  // namespace

FlowTaskResult runFlowTask(const ChainDynamics& shared, const FlowTask& task,
                           const FlowSettings& settings) {
    FlowTaskResult result;
    // A copy per task: ChainDynamics counts its evaluations, which threads must not share.
    const ChainDynamics dynamics(shared.chain(), shared.excitation(), shared.friction());
    const std::size_t m = dynamics.stateSize();
    if (task.start.size() != m) {
        result.message = "the state has " + std::to_string(task.start.size()) +
                         " values, the chain needs 2n = " + std::to_string(m);
        return result;
    }
    const detail::TangentSystem system(dynamics, task.count);
    StateVector y(system.size(), 0.0);
    std::copy(task.start.begin(), task.start.end(), y.begin());
    for (std::size_t k = 0; k < task.count; ++k) y[(k + 1) * m + task.first + k] = 1.0;
    const double span = task.to - task.from;
    double dt = std::max(std::abs(span) / 200.0, 1e-12);
    try {
        if (!dynamics.friction().enabled) {
            auto stepper = odeint::make_controlled(settings.atol, settings.rtol,
                                                   odeint::runge_kutta_fehlberg78<StateVector>());
            result.steps = odeint::integrate_adaptive(stepper, system, y, task.from, task.to, dt);
        } else {
            const detail::ChainKernel kernel(dynamics);
            const detail::TangentRosenbrock4::System implicitSystem{&dynamics, &kernel, &system,
                                                                    task.count};
            odeint::rosenbrock4_controller<detail::TangentRosenbrock4> stepper(settings.atol,
                                                                               settings.rtol);
            result.steps =
                odeint::integrate_adaptive(stepper, implicitSystem, y, task.from, task.to, dt);
        }
    } catch (const std::exception& e) {
        result.message = std::string("integrator failed: ") + e.what();
        return result;
    }
    const std::size_t used = m * (1 + task.count);
    if (!std::all_of(y.begin(), y.begin() + static_cast<long>(used),
                     [](double v) { return std::isfinite(v); })) {
        result.message = "the state became non-finite between τ = " + std::to_string(task.from) +
                         " and " + std::to_string(task.to);
        return result;
    }
    result.state.assign(y.begin(), y.begin() + static_cast<long>(m));
    result.columns = Eigen::Map<const Eigen::MatrixXd>(y.data() + m, static_cast<Eigen::Index>(m),
                                                       static_cast<Eigen::Index>(task.count));
    result.ok = true;
    return result;
}

std::vector<FlowTaskResult> runFlowTasks(const ChainDynamics& dynamics,
                                         const std::vector<FlowTask>& tasks,
                                         const FlowSettings& settings) {
    std::vector<FlowTaskResult> results(tasks.size());
    const long count = static_cast<long>(tasks.size());
    const int threads = settings.threads > 0 ? settings.threads : 0;
    std::size_t smallest = std::numeric_limits<std::size_t>::max();
    for (const FlowTask& t : tasks) smallest = std::min(smallest, t.start.size() * (1 + t.count));
    // Short chains' tasks take microseconds: a parallel region would cost more than it saves,
    // and far more on a machine with more threads than cores.
    const bool parallel = threads != 1 && count > 1 && smallest >= kParallelTaskSize;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) if (parallel)
    for (long k = 0; k < count; ++k) {
        results[static_cast<std::size_t>(k)] =
            runFlowTask(dynamics, tasks[static_cast<std::size_t>(k)], settings);
    }
    return results;
}

std::vector<FlowTask> flowMapTasks(const std::vector<double>& start, double from, double to,
                                   const FlowSettings& settings) {
    const std::size_t m = start.size();
    const std::size_t blocks =
        std::clamp<std::size_t>(static_cast<std::size_t>(std::max(settings.tangentBlocks, 1)), 1,
                                std::max<std::size_t>(m, 1));
    std::vector<FlowTask> tasks;
    std::size_t first = 0;
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::size_t count = m / blocks + (b < m % blocks ? 1 : 0);
        tasks.push_back({start, from, to, first, count});
        first += count;
    }
    return tasks;
}

FlowMap assembleFlowMap(std::vector<FlowTaskResult>::const_iterator first, std::size_t blocks) {
    FlowMap map;
    for (std::size_t b = 0; b < blocks; ++b) {
        const FlowTaskResult& r = *(first + static_cast<long>(b));
        map.steps += r.steps;
        if (!r.ok) {
            map.message = r.message;
            return map;
        }
    }
    const FlowTaskResult& head = *first;
    map.state = head.state;
    const auto m = static_cast<Eigen::Index>(head.state.size());
    map.jacobian.resize(m, m);
    Eigen::Index column = 0;
    for (std::size_t b = 0; b < blocks; ++b) {
        const Eigen::MatrixXd& c = (first + static_cast<long>(b))->columns;
        map.jacobian.middleCols(column, c.cols()) = c;
        column += c.cols();
    }
    map.ok = column == m;
    if (!map.ok) map.message = "the blocks do not cover the Jacobian's columns";
    return map;
}

std::vector<std::vector<double>> sampledFlow(const ChainDynamics& shared,
                                             const std::vector<double>& start,
                                             const std::vector<double>& times,
                                             const FlowSettings& settings) {
    const ChainDynamics dynamics(shared.chain(), shared.excitation(), shared.friction());
    const std::size_t m = dynamics.stateSize();
    if (start.size() != m || times.empty()) return {};
    const detail::TangentSystem system(dynamics, 0);
    const bool explicitPath = !dynamics.friction().enabled;
    // The tangent system writes its trace integral after the state: room for it on both paths.
    StateVector y(system.size(), 0.0);
    std::copy(start.begin(), start.end(), y.begin());
    std::vector<std::vector<double>> samples;
    samples.reserve(times.size());
    const auto observe = [&](const StateVector& state, double) {
        samples.emplace_back(state.begin(), state.begin() + static_cast<long>(m));
    };
    double dt = std::max(std::abs(times.back() - times.front()) / 200.0, 1e-12);
    try {
        if (explicitPath) {
            auto stepper = odeint::make_controlled(settings.atol, settings.rtol,
                                                   odeint::runge_kutta_fehlberg78<StateVector>());
            odeint::integrate_times(stepper, system, y, times.begin(), times.end(), dt, observe);
        } else {
            const detail::ChainKernel kernel(dynamics);
            const detail::TangentRosenbrock4::System implicitSystem{&dynamics, &kernel, &system, 0};
            odeint::rosenbrock4_controller<detail::TangentRosenbrock4> stepper(settings.atol,
                                                                               settings.rtol);
            odeint::integrate_times(stepper, implicitSystem, y, times.begin(), times.end(), dt,
                                    observe);
        }
    } catch (const std::exception&) {
        return {};
    }
    for (const auto& sample : samples) {
        if (!std::all_of(sample.begin(), sample.end(), [](double v) { return std::isfinite(v); })) {
            return {};
        }
    }
    return samples.size() == times.size() ? samples : std::vector<std::vector<double>>{};
}

FlowMap flowMap(const ChainDynamics& dynamics, const std::vector<double>& start, double from,
                double to, bool withJacobian, const FlowSettings& settings) {
    if (!withJacobian) {
        const FlowTaskResult r = runFlowTask(dynamics, {start, from, to, 0, 0}, settings);
        FlowMap map;
        map.ok = r.ok;
        map.message = r.message;
        map.state = r.state;
        map.steps = r.steps;
        return map;
    }
    const std::vector<FlowTask> tasks = flowMapTasks(start, from, to, settings);
    const std::vector<FlowTaskResult> results = runFlowTasks(dynamics, tasks, settings);
    return assembleFlowMap(results.begin(), tasks.size());
}

}  // namespace chainlab
