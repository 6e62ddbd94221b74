#include "chainlab/nonlinear/continuation_parameter.hpp"

#include <cstdlib>

namespace chainlab {

namespace {

using SweepKind = SweepParameter::Kind;

const std::vector<std::string>& linkCoefficients() {
    static const std::vector<std::string> names{"alpha_left", "alpha_right", "beta_left",
                                                "beta_right", "gamma_left",  "gamma_right"};
    return names;
}

std::vector<double>& linkArray(Chain& chain, const std::string& coefficient) {
    if (coefficient == "alpha_left") return chain.alphaLeft;
    if (coefficient == "alpha_right") return chain.alphaRight;
    if (coefficient == "beta_left") return chain.betaLeft;
    if (coefficient == "beta_right") return chain.betaRight;
    if (coefficient == "gamma_left") return chain.gammaLeft;
    return chain.gammaRight;
}

}  // namespace

bool ContinuationParameter::isFriction() const {
    return kind == Kind::Sweep && (sweep.kind == SweepKind::Mu || sweep.kind == SweepKind::Eta);
}

const std::vector<std::string>& continuationParameterNames() {
    static const std::vector<std::string> names{"a0",
                                                "Omega",
                                                "alpha",
                                                "beta",
                                                "gamma",
                                                "mu",
                                                "eta",
                                                "alpha_left.<i>",
                                                "alpha_right.<i>",
                                                "beta_left.<i>",
                                                "beta_right.<i>",
                                                "gamma_left.<i>",
                                                "gamma_right.<i>"};
    return names;
}

std::optional<ContinuationParameter> parseContinuationParameter(const std::string& name,
                                                                std::string* error) {
    auto fail = [&](const std::string& message) -> std::optional<ContinuationParameter> {
        if (error != nullptr) *error = message;
        return std::nullopt;
    };
    const std::string known =
        " (known: a0, Omega, alpha, beta, gamma, mu, eta, alpha_left.<i>, alpha_right.<i>, "
        "beta_left.<i>, beta_right.<i>, gamma_left.<i>, gamma_right.<i>)";
    for (const std::string& coefficient : linkCoefficients()) {
        const std::string prefix = coefficient + ".";
        if (name.rfind(prefix, 0) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        char* end = nullptr;
        const long i = std::strtol(digits.c_str(), &end, 10);
        if (digits.empty() || end == nullptr || *end != '\0' || i < 1) {
            return fail("\"" + name + "\": the oscillator after \"" + prefix +
                        "\" must be a whole number >= 1");
        }
        ContinuationParameter p;
        p.kind = ContinuationParameter::Kind::Link;
        p.coefficient = coefficient;
        p.index = static_cast<std::size_t>(i);
        p.name = prefix + std::to_string(i);
        return p;
    }
    std::string sweepError;
    const std::optional<SweepParameter> sweep = parseSweepParameter(name, &sweepError);
    if (!sweep) return fail("unknown continuation parameter \"" + name + "\"" + known);
    switch (sweep->kind) {
        case SweepKind::N:
        case SweepKind::X0All:
        case SweepKind::X0One:
        case SweepKind::V0All:
        case SweepKind::V0One:
            return fail("\"" + name +
                        "\" is not a parameter of a steady state (n and the initial state "
                        "select, they do not move, a branch)" +
                        known);
        default:
            break;
    }
    ContinuationParameter p;
    p.kind = ContinuationParameter::Kind::Sweep;
    p.sweep = *sweep;
    p.name = sweep->name;
    return p;
}

double continuationParameterValue(const Scenario& s, const ContinuationParameter& p) {
    if (p.kind == ContinuationParameter::Kind::Link) {
        Chain chain = s.buildChain();
        const std::vector<double>& values = linkArray(chain, p.coefficient);
        return p.index >= 1 && p.index <= values.size() ? values[p.index - 1] : 0.0;
    }
    switch (p.sweep.kind) {
        case SweepKind::A0:
            return s.excitation.a0;
        case SweepKind::Omega:
            return s.excitation.Omega;
        case SweepKind::Alpha:
            return s.chain.alpha;
        case SweepKind::Beta:
            return s.chain.beta;
        case SweepKind::Gamma:
            return s.chain.gamma;
        case SweepKind::Mu:
            return s.friction.mu;
        case SweepKind::Eta:
            return s.friction.eta;
        default:
            return 0.0;
    }
}

std::optional<Problem> applyContinuationParameter(Scenario& s, const ContinuationParameter& p,
                                                  double value) {
    if (p.kind == ContinuationParameter::Kind::Sweep) return applySweepParameter(s, p.sweep, value);
    if (p.index < 1 || p.index > s.size()) {
        return Problem{"--param",
                       p.name + ": the chain has oscillators 1.." + std::to_string(s.size())};
    }
    if (s.chain.kind != ChainKind::Links) {
        s.chain.links = s.buildChain();
        s.chain.kind = ChainKind::Links;
    }
    linkArray(s.chain.links, p.coefficient)[p.index - 1] = value;
    return std::nullopt;
}

std::string continuationParameterSymbol(const ContinuationParameter& p) {
    if (p.kind == ContinuationParameter::Kind::Sweep) return sweepParameterSymbol(p.sweep);
    const std::string letter = p.coefficient.rfind("alpha", 0) == 0  ? "α"
                               : p.coefficient.rfind("beta", 0) == 0 ? "β"
                                                                     : "γ";
    const bool left = p.coefficient.find("left") != std::string::npos;
    const std::size_t other = left ? p.index - 1 : p.index + 1;
    return letter + "_{" + std::to_string(p.index) + "," + std::to_string(other) + "}";
}

}  // namespace chainlab
