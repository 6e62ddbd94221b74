// The scenario parameter a branch of steady states or periodic orbits is continued in: a
// sweep parameter of sweep.hpp that varies continuously (a0, Omega; alpha, beta, gamma of a
// uniform chain; mu, eta of the friction law, Eq. 43) or one link coefficient of Eq. 7,
// "alpha_left.<i>", "alpha_right.<i>", "beta_left.<i>", ..., "gamma_right.<i>" (i = 1..n, the
// link of oscillator i to i-1 or i+1), which turns any chain into a `links` chain first.
// n and the initial state are not parameters of a steady state and are refused.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "chainlab/batch/sweep.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

struct ContinuationParameter {
    enum class Kind { Sweep, Link };
    Kind kind = Kind::Sweep;
    SweepParameter sweep;     // Kind::Sweep
    std::string coefficient;  // Kind::Link: "alpha_left", ..., "gamma_right"
    std::size_t index = 0;    // Kind::Link: oscillator i, 1-based
    std::string name;         // canonical, as parsed: "Omega", "beta_right.2"

    bool isFriction() const;  // mu or eta
};

const std::vector<std::string>& continuationParameterNames();  // for help texts
std::optional<ContinuationParameter> parseContinuationParameter(const std::string& name,
                                                                std::string* error = nullptr);
// The parameter's value in a scenario (a link coefficient from its built chain).
double continuationParameterValue(const Scenario& scenario, const ContinuationParameter& parameter);
// Writes the value into the scenario; a problem names the field when it cannot be applied (a
// uniform-chain parameter on another chain, an oscillator beyond n).
std::optional<Problem> applyContinuationParameter(Scenario& scenario,
                                                  const ContinuationParameter& parameter,
                                                  double value);
// The symbol on an axis: "Ω", "a0", "α", "β_{2,3}" (oscillator 2's right link), ...
std::string continuationParameterSymbol(const ContinuationParameter& parameter);

}  // namespace chainlab
