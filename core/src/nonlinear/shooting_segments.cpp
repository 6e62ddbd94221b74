#include "nonlinear/shooting_segments.hpp"

#include <algorithm>
#include <cmath>

namespace chainlab::detail {

SegmentEvaluation evaluateSegments(const ChainDynamics& dynamics,
                                   const std::vector<std::vector<double>>& x, double period,
                                   const FlowSettings& flow, bool withJacobians) {
    SegmentEvaluation e;
    const std::size_t segments = x.size();
    const double length = period / static_cast<double>(segments);
    std::vector<FlowTask> tasks;
    std::size_t blocks = 1;
    for (std::size_t j = 0; j < segments; ++j) {
        const double from = static_cast<double>(j) * length;
        const double to = j + 1 == segments ? period : static_cast<double>(j + 1) * length;
        if (withJacobians) {
            const std::vector<FlowTask> segment = flowMapTasks(x[j], from, to, flow);
            blocks = segment.size();
            tasks.insert(tasks.end(), segment.begin(), segment.end());
        } else {
            tasks.push_back({x[j], from, to, 0, 0});
        }
    }
    const std::vector<FlowTaskResult> results = runFlowTasks(dynamics, tasks, flow);
    for (std::size_t j = 0; j < segments; ++j) {
        const auto first = results.begin() + static_cast<long>(j * blocks);
        if (withJacobians) {
            e.maps.push_back(assembleFlowMap(first, blocks));
        } else {
            FlowMap map;
            map.ok = first->ok;
            map.message = first->message;
            map.state = first->state;
            map.steps = first->steps;
            e.maps.push_back(std::move(map));
        }
        e.steps += e.maps.back().steps;
        if (!e.maps.back().ok) {
            e.message = e.maps.back().message;
            return e;
        }
    }
    for (std::size_t j = 0; j < segments; ++j) {
        const std::vector<double>& end = e.maps[j].state;
        const std::vector<double>& next = x[(j + 1) % segments];
        std::vector<double> d(end.size());
        for (std::size_t i = 0; i < d.size(); ++i) {
            d[i] = end[i] - next[i];
            e.error = std::max(e.error, std::abs(d[i]));
        }
        e.mismatch.push_back(std::move(d));
    }
    e.ok = true;
    return e;
}

Eigen::MatrixXd matchingJacobian(const SegmentEvaluation& e) {
    const std::size_t segments = e.maps.size();
    const auto m = static_cast<Eigen::Index>(e.mismatch.front().size());
    const Eigen::Index size = m * static_cast<Eigen::Index>(segments);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(size, size);
    for (std::size_t j = 0; j < segments; ++j) {
        const Eigen::Index row = m * static_cast<Eigen::Index>(j);
        const Eigen::Index next = m * static_cast<Eigen::Index>((j + 1) % segments);
        J.block(row, row, m, m) += e.maps[j].jacobian;
        J.block(row, next, m, m) -= Eigen::MatrixXd::Identity(m, m);
    }
    return J;
}

}  // namespace chainlab::detail
