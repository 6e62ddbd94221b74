#include "ResponseDiagram.hpp"

#include <cmath>

#include "chainlab/nonlinear/periodic_orbit.hpp"

namespace chainlab::ui {

ResponseDiagram diagramFromSlowFlow(const SteadyStateContinuationResult& result) {
    ResponseDiagram d;
    d.method = "slowflow";
    d.parameter = result.parameter;
    d.from = result.from;
    d.to = result.to;
    for (std::size_t b = 0; b < result.branches.size(); ++b) {
        const SteadyStateBranch& branch = result.branches[b];
        ResponseBranch out;
        for (const SteadyStateBranchPoint& p : branch.points) {
            ResponsePoint q;
            q.parameter = p.parameter;
            for (double a : p.a) q.amplitude.push_back(std::fabs(a));
            q.stable = p.stable;
            q.newtonIterations = p.newtonIterations;
            q.event = p.event;
            q.a = p.a;
            q.phi = p.phi;
            out.points.push_back(std::move(q));
        }
        for (const ContinuationEvent& e : branch.events) {
            d.events.push_back({e.name, e.parameter, b, e.index});
        }
        d.branches.push_back(std::move(out));
    }
    return d;
}

ResponseDiagram diagramFromOrbits(const OrbitContinuationResult& result, double from, double to) {
    ResponseDiagram d;
    d.method = "orbit";
    if (const auto parameter = parseContinuationParameter(result.parameter))
        d.parameter = *parameter;
    d.from = from;
    d.to = to;
    if (result.points.empty()) return d;
    ResponseBranch out;
    for (const OrbitBranchPoint& p : result.points) {
        ResponsePoint q;
        q.parameter = p.parameter;
        q.amplitude = p.amplitude;
        q.stable = p.stable;
        q.newtonIterations = p.newtonIterations;
        q.event = p.event;
        q.state = p.state;
        q.multipliers = p.multipliers;
        out.points.push_back(std::move(q));
    }
    d.branches.push_back(std::move(out));
    for (const ContinuationEvent& e : result.branch.events) {
        if (e.index < d.branches[0].points.size())
            d.events.push_back({e.name, e.parameter, 0, e.index});
    }
    return d;
}

std::optional<Scenario> scenarioAtPoint(const Scenario& base, const ResponseDiagram& diagram,
                                        std::size_t branch, std::size_t index) {
    if (branch >= diagram.branches.size() || index >= diagram.branches[branch].points.size()) {
        return std::nullopt;
    }
    const ResponsePoint& p = diagram.branches[branch].points[index];
    Scenario s = base;
    if (applyContinuationParameter(s, diagram.parameter, p.parameter)) return std::nullopt;
    const std::vector<double> state = p.state.empty() ? stateFromSlowFlow(s, p.a, p.phi) : p.state;
    const std::size_t n = s.size();
    if (state.size() != 2 * n) return std::nullopt;
    s.initialX.assign(state.begin(), state.begin() + static_cast<std::ptrdiff_t>(n));
    s.initialV.assign(state.begin() + static_cast<std::ptrdiff_t>(n), state.end());
    return s;
}

std::string eventAbbreviation(const std::string& type) {
    if (type == "fold") return "F";
    if (type == "hopf") return "H";
    if (type == "period_doubling") return "PD";
    if (type == "neimark_sacker") return "NS";
    if (type == "branch_point") return "BP";
    return type;
}

}  // namespace chainlab::ui
