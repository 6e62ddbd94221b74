#include "chainlab/nonlinear/steady_state_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "chainlab/files/trace_csv.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

std::string shortValue(double v) {
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

}  // namespace

ContinuationOptions slowFlowContinuationDefaults() {
    ContinuationOptions options;
    options.initialStep = 0.01;
    options.maxStep = 0.05;
    options.maxStepRelative = 0.04;
    return options;
}

ContinuationProblem slowFlowContinuationProblem(const Scenario& base,
                                                const ContinuationParameter& parameter) {
    ContinuationProblem problem;
    problem.dimension = 2 * base.size();
    problem.spectrumKind = SpectrumKind::Eigenvalues;  // of F_u, the slow flow's Jacobian
    const bool excitationOnly = parameter.kind == ContinuationParameter::Kind::Sweep &&
                                (parameter.sweep.kind == SweepParameter::Kind::Omega ||
                                 parameter.sweep.kind == SweepParameter::Kind::A0);
    const Chain chain = base.buildChain();
    problem.evaluate = [base, parameter, chain, excitationOnly](
                           const VectorXd& u, double p, VectorXd& F, MatrixXd* Fu, VectorXd*) {
        if (!std::isfinite(p)) return false;
        Scenario s = base;
        if (applyContinuationParameter(s, parameter, p)) return false;
        if (excitationOnly && s.excitation.Omega <= 0.0) return false;
        const CartesianSlowFlow flow(excitationOnly ? chain : s.buildChain(), s.excitation);
        flow.rhs(u, F);
        if (Fu != nullptr) flow.jacobian(u, *Fu);
        return true;
    };
    return problem;
}

SteadyStateBranch continueSteadyStateBranch(const Scenario& base,
                                            const ContinuationParameter& parameter,
                                            const VectorXd& start, double from, double to,
                                            ContinuationOptions options) {
    options.parameterMin = std::min(from, to);
    options.parameterMax = std::max(from, to);
    options.direction = to >= from ? +1 : -1;
    const ContinuationProblem problem = slowFlowContinuationProblem(base, parameter);
    const ContinuationBranch branch = continueBranch(problem, start, from, options);
    SteadyStateBranch out;
    out.status = branch.status;
    out.message = branch.message;
    out.events = branch.events;
    out.newtonIterations = branch.newtonIterations;
    out.newtonIterationsPerPoint = branch.newtonIterationsPerPoint();
    out.points.reserve(branch.points.size());
    for (const ContinuationPoint& point : branch.points) {
        SteadyStateBranchPoint b;
        b.parameter = point.p;
        b.cartesian = point.u;
        polarFromCartesian(point.u, b.a, b.phi);
        b.stable = point.stable;
        b.stability =
            classifySteadyState(point.spectrum, options.stabilityTolerance, &b.unstableCount);
        b.newtonIterations = point.newtonIterations;
        b.event = point.event;
        out.points.push_back(std::move(b));
    }
    return out;
}

std::size_t SteadyStateContinuationResult::points() const {
    std::size_t count = 0;
    for (const SteadyStateBranch& b : branches) count += b.points.size();
    return count;
}

long SteadyStateContinuationResult::newtonIterations() const {
    long count = 0;
    for (const SteadyStateBranch& b : branches) count += b.newtonIterations;
    return count;
}

SteadyStateContinuationResult continueSteadyStates(const Scenario& base,
                                                   const std::string& parameterName, double from,
                                                   double to,
                                                   const SteadyStateContinuationOptions& options) {
    SteadyStateContinuationResult result;
    result.from = from;
    result.to = to;
    std::string error;
    const std::optional<ContinuationParameter> parameter =
        parseContinuationParameter(parameterName, &error);
    if (!parameter) {
        result.problems.push_back({"--param", error});
        return result;
    }
    result.parameter = *parameter;
    if (parameter->isFriction()) {
        result.problems.push_back(
            {"--param", parameter->name + ": the averaged slow flow (Eqs. 18-19) has no friction "
                                          "term (continue orbits of the full equations instead)"});
        return result;
    }
    if (!std::isfinite(from) || !std::isfinite(to) || from == to) {
        result.problems.push_back({"--from/--to", "need two different finite values"});
        return result;
    }
    Scenario atFrom = base, atTo = base;
    for (auto [scenario, value, field] :
         {std::tuple{&atFrom, from, "--from"}, std::tuple{&atTo, to, "--to"}}) {
        if (auto problem = applyContinuationParameter(*scenario, *parameter, value)) {
            result.problems.push_back(*problem);
            continue;
        }
        for (const Problem& p : slowFlowSteadyStateProblems(*scenario)) {
            result.problems.push_back(
                {p.field, p.message + " (at " + field + " " + shortValue(value) + ")"});
        }
    }
    if (!result.problems.empty()) return result;

    // A start already on a computed branch: the branches end exactly on the interval's bounds,
    // so a state at a bound is on a branch when it equals that branch's point there.
    auto reached = [&](const VectorXd& u, double bound) {
        for (const SteadyStateBranch& b : result.branches) {
            for (const SteadyStateBranchPoint& point : b.points) {
                if (point.parameter != bound) continue;
                const double scale = std::max(1.0, u.lpNorm<Eigen::Infinity>());
                if ((point.cartesian - u).lpNorm<Eigen::Infinity>() <= 1e-6 * scale) return true;
            }
        }
        return false;
    };
    auto cancelled = [&] {
        const std::atomic<bool>* c = options.continuation.cancel;
        return c != nullptr && c->load(std::memory_order_relaxed);
    };
    struct End {
        const Scenario* scenario;
        double value, other;
    };
    std::vector<End> ends{{&atFrom, from, to}};
    if (options.fromBothEnds) ends.push_back({&atTo, to, from});
    for (const End& end : ends) {
        SteadyStateOptions search = options.search;
        search.cancel = options.continuation.cancel;
        const SteadyStatesResult states = findSteadyStates(*end.scenario, search);
        for (std::size_t k = 0; k < states.states.size(); ++k) {
            if (result.branches.size() >= options.maxBranches) break;
            if (cancelled()) break;
            const VectorXd& u = states.states[k].cartesian;
            if (reached(u, end.value)) continue;
            SteadyStateBranch branch = continueSteadyStateBranch(base, *parameter, u, end.value,
                                                                 end.other, options.continuation);
            branch.start = "state " + std::to_string(k + 1) + " of " +
                           std::to_string(states.states.size()) + " at " + parameter->name + " = " +
                           shortValue(end.value);
            result.branches.push_back(std::move(branch));
        }
    }
    result.cancelled = cancelled();
    return result;
}

Parsed<Scenario> scenarioAtSteadyState(const Scenario& base, const ContinuationParameter& parameter,
                                       double value, const VectorXd& cartesian) {
    Parsed<Scenario> out;
    Scenario s = base;
    if (auto problem = applyContinuationParameter(s, parameter, value)) {
        out.problems.push_back(*problem);
        return out;
    }
    const std::size_t n = s.size();
    if (static_cast<std::size_t>(cartesian.size()) != 2 * n) {
        out.problems.push_back({"state", "has " + std::to_string(cartesian.size()) +
                                             " components, the slow flow of n = " +
                                             std::to_string(n) + " has " + std::to_string(2 * n)});
        return out;
    }
    s.initialX.assign(n, 0.0);
    s.initialV.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        s.initialX[i] = cartesian[static_cast<Eigen::Index>(2 * i)];
        s.initialV[i] = -s.excitation.Omega * cartesian[static_cast<Eigen::Index>(2 * i + 1)];
    }
    s.excitation.phase = 0.0;
    out.value = s;
    return out;
}

std::string steadyStateContinuationCsv(const SteadyStateContinuationResult& result) {
    std::size_t n = 0;
    for (const SteadyStateBranch& b : result.branches) {
        if (!b.points.empty()) n = b.points.front().a.size();
    }
    std::string text = "branch,parameter";
    for (std::size_t i = 1; i <= n; ++i) text += ",a" + std::to_string(i);
    text += ",stable,stability,newton_iterations,event\n";
    for (std::size_t k = 0; k < result.branches.size(); ++k) {
        for (const SteadyStateBranchPoint& point : result.branches[k].points) {
            text += std::to_string(k + 1) + "," + formatDouble(point.parameter);
            for (double a : point.a) text += "," + formatDouble(a);
            text += std::string(",") + (point.stable ? "1" : "0") + "," +
                    steadyStabilityName(point.stability) + "," +
                    std::to_string(point.newtonIterations) + "," + point.event + "\n";
        }
    }
    return text;
}

namespace {

nlohmann::json eventToJson(const ContinuationEvent& event, const SteadyStateBranch& branch) {
    nlohmann::json j{{"type", event.name}, {"parameter", event.parameter}, {"index", event.index}};
    if (event.index < branch.points.size()) {
        j["a"] = branch.points[event.index].a;
        j["phi"] = branch.points[event.index].phi;
    }
    if (event.type == ContinuationEventType::Hopf) j["frequency"] = event.frequency;
    return j;
}

}  // namespace

nlohmann::json steadyStateContinuationToJson(const SteadyStateContinuationResult& result) {
    nlohmann::json branches = nlohmann::json::array(), events = nlohmann::json::array();
    for (std::size_t k = 0; k < result.branches.size(); ++k) {
        const SteadyStateBranch& b = result.branches[k];
        nlohmann::json points = nlohmann::json::array(), own = nlohmann::json::array();
        for (const SteadyStateBranchPoint& point : b.points) {
            points.push_back({{"parameter", point.parameter},
                              {"a", point.a},
                              {"phi", point.phi},
                              {"stable", point.stable},
                              {"stability", steadyStabilityName(point.stability)},
                              {"unstable_count", point.unstableCount},
                              {"newton_iterations", point.newtonIterations},
                              {"event", point.event}});
        }
        for (const ContinuationEvent& event : b.events) {
            own.push_back(eventToJson(event, b));
            nlohmann::json e = eventToJson(event, b);
            e["branch"] = k + 1;
            events.push_back(e);
        }
        branches.push_back({{"start", b.start},
                            {"status", continuationStatusName(b.status)},
                            {"message", b.message},
                            {"newton_iterations", b.newtonIterations},
                            {"newton_iterations_per_point", b.newtonIterationsPerPoint},
                            {"points", points},
                            {"events", own}});
    }
    return {{"schema", 1},
            {"kind", "chainlab-continuation"},
            {"method", "slowflow"},
            {"parameter", result.parameter.name},
            {"symbol", continuationParameterSymbol(result.parameter)},
            {"from", result.from},
            {"to", result.to},
            {"cancelled", result.cancelled},
            {"points", result.points()},
            {"newton_iterations", result.newtonIterations()},
            {"branches", branches},
            {"events", events}};
}

namespace {

using nlohmann::json;

bool isNumberArray(const json& j, std::size_t size) {
    if (!j.is_array() || j.size() != size) return false;
    return std::all_of(j.begin(), j.end(), [](const json& x) { return x.is_number(); });
}

// The enumerations by the names their writers give them.
template <class E, class Name>
bool enumFromName(const json& j, std::initializer_list<E> values, Name name, E& out) {
    if (!j.is_string()) return false;
    for (E value : values) {
        if (j.get<std::string>() == name(value)) {
            out = value;
            return true;
        }
    }
    return false;
}

bool pointFromJson(const json& j, std::size_t n, SteadyStateBranchPoint& p) {
    if (!j.is_object() || !j.value("parameter", json()).is_number() ||
        !isNumberArray(j.value("a", json()), n) || !isNumberArray(j.value("phi", json()), n) ||
        !j.value("stable", json()).is_boolean() ||
        !j.value("unstable_count", json()).is_number_integer() ||
        !j.value("newton_iterations", json()).is_number_integer() ||
        !j.value("event", json()).is_string())
        return false;
    if (!enumFromName(j["stability"],
                      {SteadyStability::Stable, SteadyStability::Saddle, SteadyStability::Unstable},
                      steadyStabilityName, p.stability))
        return false;
    p.parameter = j["parameter"].get<double>();
    p.a = j["a"].get<std::vector<double>>();
    p.phi = j["phi"].get<std::vector<double>>();
    p.cartesian = cartesianFromPolar(p.a, p.phi);
    p.stable = j["stable"].get<bool>();
    p.unstableCount = j["unstable_count"].get<int>();
    p.newtonIterations = j["newton_iterations"].get<int>();
    p.event = j["event"].get<std::string>();
    return true;
}

bool eventFromJson(const json& j, const SteadyStateBranch& branch, ContinuationEvent& e) {
    if (!j.is_object() || !j.value("type", json()).is_string() ||
        !j.value("parameter", json()).is_number() || !j.value("index", json()).is_number_unsigned())
        return false;
    e.name = j["type"].get<std::string>();
    if (!enumFromName(j["type"],
                      {ContinuationEventType::Fold, ContinuationEventType::Hopf,
                       ContinuationEventType::PeriodDoubling, ContinuationEventType::NeimarkSacker,
                       ContinuationEventType::BranchPoint},
                      continuationEventTypeName, e.type))
        e.type = ContinuationEventType::TestFunction;  // a test function's own name
    e.parameter = j["parameter"].get<double>();
    e.index = j["index"].get<std::size_t>();
    if (e.index >= branch.points.size()) return false;
    e.u = branch.points[e.index].cartesian;
    if (j.contains("frequency")) {
        if (!j["frequency"].is_number()) return false;
        e.frequency = j["frequency"].get<double>();
    }
    return true;
}

}  // namespace

Parsed<SteadyStateContinuationResult> steadyStateContinuationFromJson(const json& j) {
    Parsed<SteadyStateContinuationResult> out;
    if (!j.is_object() || j.value("kind", std::string()) != "chainlab-continuation" ||
        j.value("method", std::string()) != "slowflow") {
        out.problems.push_back(
            {"kind", "is not a slow-flow continuation (\"kind\": \"chainlab-continuation\")"});
        return out;
    }
    if (j.value("schema", 0) != 1) {
        out.problems.push_back({"schema", "must be 1"});
        return out;
    }
    SteadyStateContinuationResult r;
    std::string error;
    const auto parameter = parseContinuationParameter(j.value("parameter", std::string()), &error);
    if (!parameter) {
        out.problems.push_back({"parameter", error.empty() ? "unknown parameter" : error});
        return out;
    }
    r.parameter = *parameter;
    if (!j.value("from", json()).is_number() || !j.value("to", json()).is_number() ||
        !j.value("cancelled", json()).is_boolean()) {
        out.problems.push_back({"from", "from, to (numbers) and cancelled (boolean) are needed"});
        return out;
    }
    r.from = j["from"].get<double>();
    r.to = j["to"].get<double>();
    r.cancelled = j["cancelled"].get<bool>();
    const json branches = j.value("branches", json());
    if (!branches.is_array()) {
        out.problems.push_back({"branches", "must be an array"});
        return out;
    }
    for (std::size_t k = 0; k < branches.size(); ++k) {
        const json& b = branches[k];
        const std::string where = "branches[" + std::to_string(k) + "]";
        SteadyStateBranch branch;
        const json points = b.is_object() ? b.value("points", json()) : json();
        const json events = b.is_object() ? b.value("events", json()) : json();
        if (!points.is_array() || !events.is_array() || !b.value("start", json()).is_string() ||
            !b.value("message", json()).is_string() ||
            !b.value("newton_iterations", json()).is_number_integer() ||
            !b.value("newton_iterations_per_point", json()).is_number() ||
            !enumFromName(b.value("status", json()),
                          {ContinuationStatus::ReachedEnd, ContinuationStatus::MaxPoints,
                           ContinuationStatus::StepTooSmall, ContinuationStatus::InitialPointFailed,
                           ContinuationStatus::Cancelled},
                          continuationStatusName, branch.status)) {
            out.problems.push_back({where, "is not a branch"});
            return out;
        }
        branch.start = b["start"].get<std::string>();
        branch.message = b["message"].get<std::string>();
        branch.newtonIterations = b["newton_iterations"].get<long>();
        branch.newtonIterationsPerPoint = b["newton_iterations_per_point"].get<double>();
        const std::size_t n = points.empty() || !points[0].is_object()
                                  ? 0
                                  : points[0].value("a", json::array()).size();
        for (std::size_t i = 0; i < points.size(); ++i) {
            SteadyStateBranchPoint p;
            if (!pointFromJson(points[i], n, p)) {
                out.problems.push_back(
                    {where + ".points[" + std::to_string(i) + "]", "is not a branch point"});
                return out;
            }
            branch.points.push_back(std::move(p));
        }
        for (std::size_t i = 0; i < events.size(); ++i) {
            ContinuationEvent e;
            if (!eventFromJson(events[i], branch, e)) {
                out.problems.push_back(
                    {where + ".events[" + std::to_string(i) + "]", "is not an event of it"});
                return out;
            }
            branch.events.push_back(std::move(e));
        }
        r.branches.push_back(std::move(branch));
    }
    out.value = std::move(r);
    return out;
}

}  // namespace chainlab
