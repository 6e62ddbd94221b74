// The chain model of the paper: non-dimensional coefficients of Eq. 7, the dimensional data of
// Eq. 6 and their conversion (SPEC §2), the uniform chain of Eq. 31 with the misprint of the
// last link corrected (SPEC §3: α_{n,n-1} = 2α), the excitation X_0 = a0 cos(Ωτ), the smoothed
// dry friction of Eq. 43, and the Scenario that carries all of it with the run settings.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace chainlab {

// Coefficients of Eq. 7 for oscillators i = 1..n, stored at index i-1. "Left" is the link to
// oscillator i-1 (the exciter for i = 1), "right" the link to i+1 (zero for i = n).
struct Chain {
    std::vector<double> alphaLeft, alphaRight;
    std::vector<double> betaLeft, betaRight;
    std::vector<double> gammaLeft, gammaRight;

    std::size_t size() const { return alphaLeft.size(); }
    // ω_i² = α_{i,i-1} + α_{i,i+1} (Eq. 7), index i-1.
    double omegaSquared(std::size_t index) const { return alphaLeft[index] + alphaRight[index]; }
};
// Every coefficient equal: the same chain.
bool sameChain(const Chain& a, const Chain& b);

// Eq. 31 as corrected in SPEC §3: every coefficient equals α, β, γ except the last oscillator's
// left link, which is doubled.
Chain uniformChain(std::size_t n, double alpha, double beta, double gamma);

// Dimensional data of Eq. 6: m_i, k_i, k'_i, c_i for i = 1..n (link i joins i-1 and i).
struct DimensionalChain {
    std::vector<double> m, k, kp, c;
    double g = 9.81;
};

// ω_r = sqrt(k_1/m_1), x_st = m_1 g / k_1 (SPEC §2).
struct ReferenceScales {
    double omegaR = 0.0;
    double xSt = 0.0;
};
ReferenceScales referenceScales(const DimensionalChain& dimensional);
Chain chainFromDimensional(const DimensionalChain& dimensional);

// X_0(τ) = a0 cos(Ωτ + phase). The phase is zero in the paper; it becomes non-zero when Ω is
// changed during a live run, so that the exciter keeps moving continuously.
struct Excitation {
    double a0 = 0.5;
    double Omega = 2.0736;
    double phase = 0.0;

    double period() const;
};
// a0 = A0/x_st, Ω = ω_ex/ω_r.
Excitation excitationFromDimensional(const DimensionalChain& dimensional, double A0,
                                     double omegaEx);

// f_i = −(2μ/π) arctan(η X_i') (Eq. 43) when enabled.
struct Friction {
    bool enabled = false;
    double mu = 0.05;
    double eta = 1e5;
};

enum class Method {
    Automatic,    // dop853 without friction, rosenbrock4 with it (stiff for large η)
    Dopri5,       // explicit Runge-Kutta-Dormand-Prince 5(4), dense output
    Rosenbrock4,  // implicit (linearly) Rosenbrock 4(3), dense output, analytic Jacobian
    Dop853,       // explicit Dormand-Prince 8(5,3) (Hairer's DOP853), 7th-order dense output
};
const char* methodName(Method method);
bool methodFromName(const std::string& name, Method& method);

struct RunSettings {
    double tauEnd = 3000.0;
    int samplesPerPeriod = 200;
    double rtol = 1e-8;
    double atol = 1e-10;
    Method method = Method::Automatic;
};

struct AnalysisSettings {
    int windowPeriods = 20;  // the steady-state window: the last K whole periods of the run
};

enum class ChainKind { Uniform, Links, Dimensional };

// How the chain was specified: the form is kept so that a sweep over n or α can rebuild it and
// a saved scenario reads as the user wrote it.
struct ChainDefinition {
    ChainKind kind = ChainKind::Uniform;
    std::size_t n = 3;
    double alpha = 1.0, beta = 0.1, gamma = 0.02;  // ChainKind::Uniform
    Chain links;                                   // ChainKind::Links
    DimensionalChain dimensional;                  // ChainKind::Dimensional
};

struct Scenario {
    std::string title;
    std::string note;
    std::string figure;                         // the paper's figure this reproduces, e.g. "6b"
    std::vector<std::size_t> shownOscillators;  // those the figure plots (empty: all)
    ChainDefinition chain;
    Excitation excitation;
    Friction friction;
    std::vector<double> initialX{0.25};  // one value for all oscillators, or one per oscillator
    std::vector<double> initialV{0.0};   // V_i0 = X_i'(0), in the same form as initialX
    RunSettings run;
    AnalysisSettings analysis;

    std::size_t size() const { return chain.n; }
    Chain buildChain() const;
    std::vector<double> initialDisplacements() const;  // X_i0, i = 1..n
    std::vector<double> initialVelocities() const;     // V_i0, i = 1..n
    std::vector<double> initialState() const;          // [X_10..X_n0, V_10..V_n0]
    Method resolvedMethod() const;                     // Automatic resolved by friction
};

// The paper's basic data set, Eqs. 33–34, with Ω at the anti-phase prediction of Eq. 35.
Scenario basicScenario(std::size_t n = 3);

struct Problem {
    std::string field;    // e.g. "chain.uniform.alpha", "excitation.Omega"
    std::string message;  // what is wrong, for a person
};
std::string toString(const Problem& problem);

// Every problem with the scenario, by field name; empty when it can be simulated.
std::vector<Problem> validate(const Scenario& scenario);

// Limits that validate() enforces.
constexpr std::size_t kMaxOscillators = 100000;
// The sharpest dry-friction law (SPEC §1: F = μ (2/π) arctan(η dX/dτ)) that still integrates.
constexpr double kMaxFrictionEta = 1e10;

}  // namespace chainlab
