#include "chainlab/nonlinear/orbit_continuation.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/files/trace_csv.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "nonlinear/shooting_segments.hpp"

namespace chainlab {

namespace {

// Parameters that change the equations of motion (the initial state does not enter an orbit).
bool changesTheEquations(const ContinuationParameter& c) {
    if (c.kind == ContinuationParameter::Kind::Link) return true;
    const SweepParameter& p = c.sweep;
    using K = SweepParameter::Kind;
    return p.kind == K::A0 || p.kind == K::Omega || p.kind == K::Alpha || p.kind == K::Beta ||
           p.kind == K::Gamma || p.kind == K::Mu || p.kind == K::Eta;
}

struct OrbitProblemContext {
    Scenario base;
    ContinuationParameter parameter;
    ShootingSettings shooting;

    // The scenario at p, or nothing when p cannot be applied or makes it invalid.
    std::optional<Scenario> at(double p) const {
        Scenario s = base;
        if (applyContinuationParameter(s, parameter, p)) return std::nullopt;
        if (!validate(s).empty()) return std::nullopt;
        return s;
    }
};

std::vector<std::vector<double>> splitSegments(const Eigen::VectorXd& u, std::size_t segments) {
    const std::size_t m = static_cast<std::size_t>(u.size()) / segments;
    std::vector<std::vector<double>> x(segments);
    for (std::size_t j = 0; j < segments; ++j)
        x[j].assign(u.data() + j * m, u.data() + (j + 1) * m);
    return x;
}

Eigen::MatrixXd monodromyFromMatching(const Eigen::MatrixXd& Fu, std::size_t segments) {
    const Eigen::Index m = Fu.rows() / static_cast<Eigen::Index>(segments);
    if (segments == 1) return Fu + Eigen::MatrixXd::Identity(m, m);
    Eigen::MatrixXd monodromy = Eigen::MatrixXd::Identity(m, m);
    for (std::size_t j = 0; j < segments; ++j) {
        const Eigen::Index at = m * static_cast<Eigen::Index>(j);
        monodromy = Fu.block(at, at, m, m) * monodromy;
    }
    return monodromy;
}

nlohmann::json stateJson(const std::vector<double>& state) {
    const std::size_t n = state.size() / 2;
    return {{"X", std::vector<double>(state.begin(), state.begin() + static_cast<long>(n))},
            {"V", std::vector<double>(state.begin() + static_cast<long>(n), state.end())}};
}

nlohmann::json multipliersJson(const std::vector<std::complex<double>>& multipliers) {
    nlohmann::json j = nlohmann::json::array();
    for (const std::complex<double>& mu : multipliers) j.push_back({mu.real(), mu.imag()});
    return j;
}

}  // namespace

ContinuationOptions OrbitContinuationSettings::defaultContinuationOptions() {
    ContinuationOptions o;
    o.initialStep = 0.01;
    o.maxStep = 0.05;
    // On the large branches of a resonance bent over by the cubic links (amplitudes of tens):
    // steps up to 20 % of |u|∞ where no multiplier nears the unit circle, down to 2 % (the
    // slow flow's) where one does, so that close pairs of Neimark–Sacker points are resolved.
    o.maxStepRelative = 0.2;
    o.spectralStepControl = 0.5;
    o.spectralStepFloor = 0.1;
    // Long steps would draw the loops as polygons: turns of about 6° per step.
    o.targetTangentAngle = 0.1;
    o.minStep = 1e-6;
    // Above the period map's integration error (rtol 1e-11 over a period, amplified near a
    // fold by the conditioning of M − I).
    o.newtonTolerance = 1e-8;
    o.locateTolerance = 1e-6;
    o.stabilityTolerance = 1e-7;
    // F alone is the state's flow; F_u needs the 2n variational columns besides.
    o.chordCorrector = true;
    o.broydenUpdates = true;
    return o;
}

std::vector<Problem> validateOrbitContinuation(const Scenario& scenario,
                                               const OrbitContinuationSettings& settings) {
    std::vector<Problem> problems = validate(scenario);
    for (const Problem& p : validateShooting(settings.shooting)) problems.push_back(p);
    std::string error;
    const std::optional<ContinuationParameter> parameter =
        parseContinuationParameter(settings.parameter, &error);
    if (!parameter) {
        problems.push_back({"parameter", error});
    } else if (!changesTheEquations(*parameter)) {
        problems.push_back({"parameter", "'" + parameter->name +
                                             "' does not enter the equations of motion: continue "
                                             "in a0, Omega, alpha, beta, gamma, mu, eta or a "
                                             "link coefficient"});
    }
    if (!std::isfinite(settings.from)) problems.push_back({"from", "must be finite"});
    if (!std::isfinite(settings.to)) problems.push_back({"to", "must be finite"});
    if (std::isfinite(settings.from) && settings.from == settings.to) {
        problems.push_back({"to", "must differ from `from`"});
    }
    if (parameter && problems.empty()) {
        for (double value : {settings.from, settings.to}) {
            Scenario s = scenario;
            if (const auto p = applyContinuationParameter(s, *parameter, value)) {
                problems.push_back(*p);
                continue;
            }
            for (const Problem& p : validate(s)) {
                problems.push_back({value == settings.from ? "from" : "to",
                                    "gives an invalid scenario: " + toString(p)});
            }
        }
    }
    return problems;
}

ContinuationProblem orbitContinuationProblem(const Scenario& scenario,
                                             const ContinuationParameter& parameter,
                                             const ShootingSettings& shooting) {
    auto context = std::make_shared<const OrbitProblemContext>(
        OrbitProblemContext{scenario, parameter, shooting});
    const auto segments = static_cast<std::size_t>(std::max(shooting.segments, 1));
    ContinuationProblem problem;
    problem.dimension = segments * 2 * scenario.size();
    problem.analyticParameterDerivative = false;
    problem.parameterStep = 1e-6;
    problem.evaluate = [context, segments](const Eigen::VectorXd& u, double p, Eigen::VectorXd& F,
                                           Eigen::MatrixXd* Fu, Eigen::VectorXd*) {
        const std::optional<Scenario> s = context->at(p);
        if (!s || !u.allFinite()) return false;
        const ChainDynamics dynamics(s->buildChain(), s->excitation, s->friction);
        const double period = context->shooting.periods * s->excitation.period();
        const detail::SegmentEvaluation e = detail::evaluateSegments(
            dynamics, splitSegments(u, segments), period, context->shooting.flow, Fu != nullptr);
        if (!e.ok) return false;
        const std::size_t m = e.mismatch.front().size();
        F.resize(u.size());
        for (std::size_t j = 0; j < segments; ++j) {
            std::copy(e.mismatch[j].begin(), e.mismatch[j].end(), F.data() + j * m);
        }
        if (Fu != nullptr) *Fu = detail::matchingJacobian(e);
        return true;
    };
    problem.spectrumKind = SpectrumKind::Multipliers;
    problem.spectrum = [segments](const Eigen::VectorXd&, double, const Eigen::MatrixXd& Fu,
                                  Eigen::VectorXcd& spectrum) {
        const std::vector<std::complex<double>> mu =
            floquetMultipliers(monodromyFromMatching(Fu, segments));
        if (mu.empty()) return false;
        spectrum =
            Eigen::Map<const Eigen::VectorXcd>(mu.data(), static_cast<Eigen::Index>(mu.size()));
        return true;
    };
    return problem;
}

OrbitContinuationResult continueOrbits(const Scenario& scenario, std::vector<double> guess,
                                       const OrbitContinuationSettings& settings) {
    OrbitContinuationResult result;
    result.shooting = settings.shooting;
    result.newtonTolerance = settings.continuation.newtonTolerance;
    const std::vector<Problem> problems = validateOrbitContinuation(scenario, settings);
    if (!problems.empty()) {
        for (const Problem& p : problems) {
            result.message += (result.message.empty() ? "" : "; ") + toString(p);
        }
        return result;
    }
    const ContinuationParameter parameter = *parseContinuationParameter(settings.parameter);
    result.parameter = parameter.name;
    result.from = settings.from;
    result.to = settings.to;
    Scenario start = scenario;
    applyContinuationParameter(start, parameter, settings.from);
    if (guess.empty()) {
        const OrbitGuess fromRun = guessFromRun(start, settings.shooting.flow);
        if (fromRun.state.empty()) {
            result.message = fromRun.message;
            return result;
        }
        guess = fromRun.state;
    }
    result.start = shootPeriodicOrbit(start, guess, settings.shooting);
    if (!result.start.converged) {
        result.message = "the orbit at " + parameter.name + " = " + formatDouble(settings.from) +
                         " did not converge: " + result.start.message;
        return result;
    }
    // The segments' states of the start for u0.
    const std::size_t m = 2 * scenario.size();
    const auto segments = static_cast<std::size_t>(settings.shooting.segments);
    Eigen::VectorXd u0(static_cast<Eigen::Index>(segments * m));
    {
        const ChainDynamics dynamics(start.buildChain(), start.excitation, start.friction);
        std::vector<double> x = result.start.state;
        const double length = result.start.period / static_cast<double>(segments);
        for (std::size_t j = 0; j < segments; ++j) {
            std::copy(x.begin(), x.end(), u0.data() + j * m);
            if (j + 1 == segments) break;
            const FlowMap f =
                flowMap(dynamics, x, static_cast<double>(j) * length,
                        static_cast<double>(j + 1) * length, false, settings.shooting.flow);
            if (!f.ok) {
                result.message = f.message;
                return result;
            }
            x = f.state;
        }
    }
    ContinuationOptions options = settings.continuation;
    options.parameterMin = std::min(settings.from, settings.to);
    options.parameterMax = std::max(settings.from, settings.to);
    options.direction = settings.to > settings.from ? +1 : -1;
    const ContinuationProblem problem =
        orbitContinuationProblem(scenario, parameter, settings.shooting);
    result.branch = continueBranch(problem, u0, settings.from, options);
    result.message = result.branch.message;
    result.ok = result.branch.status == ContinuationStatus::ReachedEnd ||
                result.branch.status == ContinuationStatus::MaxPoints;

    const std::vector<ContinuationPoint>& points = result.branch.points;
    result.points.resize(points.size());
    const long count = static_cast<long>(points.size());
    const int threads = settings.shooting.flow.threads;
#pragma omp parallel for schedule(dynamic, 4) \
    num_threads(threads > 0 ? threads : 0) if (threads != 1)
    for (long k = 0; k < count; ++k) {
        const ContinuationPoint& c = points[static_cast<std::size_t>(k)];
        OrbitBranchPoint& o = result.points[static_cast<std::size_t>(k)];
        o.parameter = c.p;
        o.state.assign(c.u.data(), c.u.data() + m);
        o.multipliers.assign(c.spectrum.data(), c.spectrum.data() + c.spectrum.size());
        o.stable = c.stable;
        o.newtonIterations = c.newtonIterations;
        o.event = c.event;
        if (settings.amplitudeSamples >= 2) {
            Scenario s = scenario;
            applyContinuationParameter(s, parameter, c.p);
            PeriodicOrbit orbit;
            orbit.state = o.state;
            orbit.period = settings.shooting.periods * s.excitation.period();
            o.amplitude = orbitAmplitudes(s, orbit, settings.amplitudeSamples);
        }
    }
    return result;
}

std::string orbitContinuationCsv(const OrbitContinuationResult& result) {
    std::ostringstream out;
    const std::size_t n = result.points.empty() ? 0 : result.points.front().state.size() / 2;
    out << "parameter";
    for (std::size_t i = 1; i <= n; ++i) out << ",A" << i;
    out << ",stable,max_modulus,newton_iterations,event\n";
    for (const OrbitBranchPoint& p : result.points) {
        out << formatDouble(p.parameter);
        for (std::size_t i = 0; i < n; ++i) {
            out << ',' << (i < p.amplitude.size() ? formatDouble(p.amplitude[i]) : "");
        }
        const double largest = p.multipliers.empty() ? NAN : std::abs(p.multipliers.front());
        out << ',' << (p.stable ? 1 : 0) << ',' << formatDouble(largest) << ','
            << p.newtonIterations << ',' << p.event << '\n';
    }
    return out.str();
}

nlohmann::json orbitContinuationToJson(const Scenario& scenario,
                                       const OrbitContinuationResult& result) {
    nlohmann::json j;
    j["schema"] = 1;
    j["kind"] = "chainlab-continuation";
    j["method"] = "orbit";
    j["parameter"] = result.parameter;
    j["from"] = result.from;
    j["to"] = result.to;
    j["periods"] = result.shooting.periods;
    j["segments"] = result.shooting.segments;
    j["ok"] = result.ok;
    j["status"] = continuationStatusName(result.branch.status);
    if (!result.message.empty()) j["message"] = result.message;
    j["newton_iterations"] = result.branch.newtonIterations;
    j["newton_iterations_per_point"] = result.newtonIterationsPerPoint();
    j["rejected_steps"] = result.branch.rejectedSteps;
    nlohmann::json points = nlohmann::json::array();
    for (const OrbitBranchPoint& p : result.points) {
        nlohmann::json q;
        q["parameter"] = p.parameter;
        q["amplitude"] = p.amplitude;
        q["state"] = stateJson(p.state);
        q["multipliers"] = multipliersJson(p.multipliers);
        q["stable"] = p.stable;
        q["newton_iterations"] = p.newtonIterations;
        q["event"] = p.event;
        points.push_back(std::move(q));
    }
    j["branches"] = nlohmann::json::array({{{"points", std::move(points)}}});
    nlohmann::json events = nlohmann::json::array();
    for (const ContinuationEvent& e : result.branch.events) {
        nlohmann::json q;
        q["type"] = e.name;
        q["parameter"] = e.parameter;
        q["index"] = e.index;
        if (e.index < result.points.size()) {
            q["state"] = stateJson(result.points[e.index].state);
            q["multipliers"] = multipliersJson(result.points[e.index].multipliers);
        }
        if (e.type == ContinuationEventType::NeimarkSacker) q["angle"] = e.frequency;
        events.push_back(std::move(q));
    }
    j["events"] = std::move(events);
    j["solver"] = {{"method", scenario.friction.enabled ? "rosenbrock4" : "rkf78"},
                   {"rtol", result.shooting.flow.rtol},
                   {"atol", result.shooting.flow.atol},
                   {"newton_tolerance", result.newtonTolerance}};
    j["scenario"] = scenarioToJson(scenario);
    return j;
}

namespace {

using nlohmann::json;

// [X, V] of n oscillators from {"X": [...], "V": [...]}; empty when it is not one.
std::vector<double> stateFromJson(const json& j) {
    if (!j.is_object() || !j.value("X", json()).is_array() || !j.value("V", json()).is_array() ||
        j["X"].size() != j["V"].size() || j["X"].empty())
        return {};
    std::vector<double> state;
    for (const char* key : {"X", "V"}) {
        for (const json& x : j[key]) {
            if (!x.is_number()) return {};
            state.push_back(x.get<double>());
        }
    }
    return state;
}

bool multipliersFromJson(const json& j, std::vector<std::complex<double>>& out) {
    if (!j.is_array()) return false;
    for (const json& mu : j) {
        if (!mu.is_array() || mu.size() != 2 || !mu[0].is_number() || !mu[1].is_number())
            return false;
        out.emplace_back(mu[0].get<double>(), mu[1].get<double>());
    }
    return true;
}

bool isNumber(const json& j, const char* key) {
    return j.contains(key) && j[key].is_number();
}

}  // namespace

Parsed<OrbitContinuationResult> orbitContinuationFromJson(const json& j) {
    Parsed<OrbitContinuationResult> out;
    const auto fail = [&out](const std::string& field, const std::string& message) {
        out.problems.push_back({field, message});
        return out;
    };
    if (!j.is_object() || j.value("method", json()) != "orbit" ||
        (j.contains("kind") && j["kind"] != "chainlab-continuation"))
        return fail("kind",
                    "is not an orbit continuation (\"kind\": \"chainlab-continuation\", "
                    "\"method\": \"orbit\")");
    if (j.contains("schema") && j["schema"] != 1) return fail("schema", "must be 1");
    OrbitContinuationResult r;
    if (!j.value("parameter", json()).is_string()) return fail("parameter", "must be a string");
    r.parameter = j["parameter"].get<std::string>();
    std::string message;
    if (!parseContinuationParameter(r.parameter, &message))
        return fail("parameter", message.empty() ? "unknown parameter" : message);
    for (const auto& [key, value] : {std::pair<const char*, int*>{"periods", &r.shooting.periods},
                                     {"segments", &r.shooting.segments}}) {
        if (!j.value(key, json()).is_number_integer() || j[key].get<int>() < 1)
            return fail(key, "must be a positive integer");
        *value = j[key].get<int>();
    }
    if (!j.value("ok", json()).is_boolean()) return fail("ok", "must be true or false");
    r.ok = j["ok"].get<bool>();
    const std::string status =
        j.value("status", json()).is_string() ? j["status"].get<std::string>() : std::string();
    bool known = false;
    for (ContinuationStatus s :
         {ContinuationStatus::ReachedEnd, ContinuationStatus::MaxPoints,
          ContinuationStatus::StepTooSmall, ContinuationStatus::InitialPointFailed,
          ContinuationStatus::Cancelled}) {
        if (status == continuationStatusName(s)) {
            r.branch.status = s;
            known = true;
        }
    }
    if (!known) return fail("status", "unknown \"" + status + "\"");
    if (j.contains("message")) {
        if (!j["message"].is_string()) return fail("message", "must be a string");
        r.message = r.branch.message = j["message"].get<std::string>();
    }
    for (const auto& [key, value] :
         {std::pair<const char*, long*>{"newton_iterations", &r.branch.newtonIterations}}) {
        if (!j.value(key, json()).is_number_integer()) return fail(key, "must be an integer");
        *value = j[key].get<long>();
    }
    if (j.contains("rejected_steps")) {
        if (!j["rejected_steps"].is_number_unsigned())
            return fail("rejected_steps", "must be a count");
        r.branch.rejectedSteps = j["rejected_steps"].get<std::size_t>();
    }
    const json branches = j.value("branches", json());
    if (!branches.is_array() || branches.size() != 1 || !branches[0].is_object() ||
        !branches[0].value("points", json()).is_array())
        return fail("branches", "needs one branch with its \"points\"");
    const json& points = branches[0]["points"];
    std::size_t dimension = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const json& q = points[k];
        const std::string field = "branches[0].points[" + std::to_string(k) + "]";
        if (!q.is_object()) return fail(field, "must be an object");
        OrbitBranchPoint o;
        if (!isNumber(q, "parameter")) return fail(field + ".parameter", "must be a number");
        o.parameter = q["parameter"].get<double>();
        o.state = stateFromJson(q.value("state", json()));
        if (o.state.empty() || (dimension != 0 && o.state.size() != dimension))
            return fail(field + ".state", "needs X and V of the branch's n oscillators");
        dimension = o.state.size();
        const json amplitude = q.value("amplitude", json::array());
        if (!amplitude.is_array()) return fail(field + ".amplitude", "must be an array");
        for (const json& a : amplitude) {
            if (!a.is_number()) return fail(field + ".amplitude", "must be numbers");
            o.amplitude.push_back(a.get<double>());
        }
        if (!o.amplitude.empty() && o.amplitude.size() != dimension / 2)
            return fail(field + ".amplitude", "needs one per oscillator");
        if (!multipliersFromJson(q.value("multipliers", json()), o.multipliers))
            return fail(field + ".multipliers", "must be [re, im] pairs");
        if (!q.value("stable", json()).is_boolean())
            return fail(field + ".stable", "must be true or false");
        o.stable = q["stable"].get<bool>();
        if (!q.value("newton_iterations", json()).is_number_integer())
            return fail(field + ".newton_iterations", "must be an integer");
        o.newtonIterations = q["newton_iterations"].get<int>();
        if (!q.value("event", json()).is_string())
            return fail(field + ".event", "must be a string");
        o.event = q["event"].get<std::string>();
        ContinuationPoint c;
        c.p = o.parameter;
        c.u = Eigen::Map<const Eigen::VectorXd>(o.state.data(),
                                                static_cast<Eigen::Index>(o.state.size()));
        c.spectrum = Eigen::Map<const Eigen::VectorXcd>(
            o.multipliers.data(), static_cast<Eigen::Index>(o.multipliers.size()));
        c.stable = o.stable;
        c.newtonIterations = o.newtonIterations;
        c.event = o.event;
        r.branch.points.push_back(std::move(c));
        r.points.push_back(std::move(o));
    }
    const json events = j.value("events", json::array());
    if (!events.is_array()) return fail("events", "must be an array");
    for (std::size_t k = 0; k < events.size(); ++k) {
        const json& e = events[k];
        const std::string field = "events[" + std::to_string(k) + "]";
        if (!e.is_object() || !e.value("type", json()).is_string())
            return fail(field + ".type", "must be a string");
        ContinuationEvent event;
        event.name = e["type"].get<std::string>();
        bool named = false;
        for (ContinuationEventType t :
             {ContinuationEventType::Fold, ContinuationEventType::Hopf,
              ContinuationEventType::PeriodDoubling, ContinuationEventType::NeimarkSacker,
              ContinuationEventType::BranchPoint}) {
            if (event.name == continuationEventTypeName(t)) {
                event.type = t;
                named = true;
            }
        }
        if (!named) event.type = ContinuationEventType::TestFunction;
        if (!isNumber(e, "parameter")) return fail(field + ".parameter", "must be a number");
        event.parameter = e["parameter"].get<double>();
        if (!e.value("index", json()).is_number_unsigned() ||
            e["index"].get<std::size_t>() >= r.points.size())
            return fail(field + ".index", "must be the index of a point of the branch");
        event.index = e["index"].get<std::size_t>();
        event.u = r.branch.points[event.index].u;
        if (e.contains("angle")) {
            if (!e["angle"].is_number()) return fail(field + ".angle", "must be a number");
            event.frequency = e["angle"].get<double>();
        }
        r.branch.events.push_back(std::move(event));
    }
    r.from = r.points.empty() ? 0.0 : r.points.front().parameter;
    r.to = r.points.empty() ? 0.0 : r.points.back().parameter;
    for (const auto& [key, value] :
         {std::pair<const char*, double*>{"from", &r.from}, {"to", &r.to}}) {
        if (!j.contains(key)) continue;
        if (!j[key].is_number()) return fail(key, "must be a number");
        *value = j[key].get<double>();
    }
    const json solver = j.value("solver", json::object());
    if (!solver.is_object()) return fail("solver", "must be an object");
    for (const auto& [key, value] : {std::pair<const char*, double*>{"rtol", &r.shooting.flow.rtol},
                                     {"atol", &r.shooting.flow.atol},
                                     {"newton_tolerance", &r.newtonTolerance}}) {
        if (!solver.contains(key)) continue;
        if (!solver[key].is_number()) return fail(std::string("solver.") + key, "must be a number");
        *value = solver[key].get<double>();
    }
    if (!r.points.empty()) {
        r.start.converged = true;
        r.start.state = r.points.front().state;
        r.start.multipliers = r.points.front().multipliers;
        r.start.stable = r.points.front().stable;
    }
    out.value = std::move(r);
    return out;
}

}  // namespace chainlab
