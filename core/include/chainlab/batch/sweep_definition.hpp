// What a sweep or map runs: the swept parameters and their axes, the oscillators reported, the
// Ω rule, and the scenario of each cell (with the problems of a definition, by field).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "chainlab/model/model.hpp"
#include "chainlab/model/parsed.hpp"

namespace chainlab {

// A number a cell did not compute (empty in CSV, null in JSON).
constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

// A swept scenario parameter, by the name used on the command line and in files:
//   a0, Omega, alpha, beta, gamma (uniform chains only), mu, eta (turn friction on), n (uniform
//   chains with one common X_i0 and V_i0), X0 (all initial displacements X_i0), X0.<i> (X_i0 of
//   one i), V0 (all initial velocities V_i0), V0.<i> (V_i0 of one i).
struct SweepParameter {
    enum class Kind { A0, Omega, Alpha, Beta, Gamma, Mu, Eta, N, X0All, X0One, V0All, V0One };
    Kind kind = Kind::A0;
    std::size_t index = 0;  // i (1-based) for X0One, V0One
    std::string name;       // canonical: "a0", "Omega", ..., "X0.3", "V0.2"
};
// The accepted names, for help texts.
const std::vector<std::string>& sweepParameterNames();
std::optional<SweepParameter> parseSweepParameter(const std::string& name,
                                                  std::string* error = nullptr);
// The quantity as printed on axes: "a0", "Ω", "α", "β", "γ", "μ", "η", "n", "X_i0", "V_i0",
// "X_i0 (i = 3)".
std::string sweepParameterSymbol(const SweepParameter& parameter);
// Writes value into the scenario (X0.<i> and V0.<i> expand one common value to all n first). A
// problem names the field when the value cannot be applied (e.g. n not a whole number).
std::optional<Problem> applySweepParameter(Scenario& scenario, const SweepParameter& parameter,
                                           double value);

struct SweepAxis {
    std::string parameter;       // a name accepted by parseSweepParameter
    std::vector<double> values;  // in the order of the cells
};
// from, from + step, ... up to `to` inclusive (within 1e-9 of a step); values are computed as
// from + k·step, not accumulated. Empty when step ≤ 0, to < from or the count exceeds 1e7.
std::vector<double> rangeValues(double from, double to, double step);
// "name:from:to:step" (a range) or "name=v1,v2,..." (a list), as in `map --x alpha:0.1:3:0.05`.
Parsed<SweepAxis> parseAxisSpec(const std::string& spec);

enum class OmegaRule {
    Fixed,                // Ω of the base scenario (or the swept Ω)
    AntiPhasePrediction,  // Ω = antiPhasePrediction(cell scenario): Eq. 35 / mean of Eq. 29
};
const char* omegaRuleName(OmegaRule rule);  // "fixed", "prediction"
bool omegaRuleFromName(const std::string& name, OmegaRule& rule);

// Oscillator i of a cell, 1-based; kLastOscillator means i = n of that cell (n may be swept).
constexpr std::size_t kLastOscillator = 0;
std::string oscillatorLabel(std::size_t oscillator);  // "3" or "last"
// "1,2,3", "last", "8,9,last".
Parsed<std::vector<std::size_t>> parseOscillatorList(const std::string& text);

struct SweepDefinition {
    Scenario base;
    std::vector<SweepAxis> axes;  // one: a sweep; two: a map (axes[0] = x, axes[1] = y)
    OmegaRule omegaRule = OmegaRule::Fixed;
    std::vector<std::size_t> oscillators{kLastOscillator};
    // > 0: a cell whose response is not periodic is told chaotic, quasi-periodic or not settled
    // by its largest Lyapunov exponent over this many periods, continuing its run.
    int lyapunovPeriods = 0;

    bool isMap() const { return axes.size() == 2; }
    std::size_t cellCount() const;
};

// Every problem of the definition as a whole (unknown parameter, α swept on a non-uniform
// chain, Ω both swept and predicted, oscillator beyond n, ...), by field name. Problems of
// single values (e.g. a negative α) are not listed: they fail their cell only.
std::vector<Problem> validateSweep(const SweepDefinition& definition);

// The values of cell `index` on each axis; maps are stored row by row: index = ix + nx·iy.
std::vector<double> cellValues(const SweepDefinition& definition, std::size_t index);
// The scenario cell `index` runs (its title names the values), or the problem that prevents it.
Parsed<Scenario> cellScenario(const SweepDefinition& definition, std::size_t index);

}  // namespace chainlab
