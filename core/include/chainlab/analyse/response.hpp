// Classification of a forced response from its stroboscopic points (one state per forcing
// period T = 2π/Ω): period-p (p ≤ 16) when every point returns to within `tolerance` of itself
// after p periods, the distance measured per oscillator as max(|ΔX_i|, |ΔV_i|/Ω) relative to the
// orbit's amplitude scale A = max over points and i of sqrt(X_i² + (V_i/Ω)²) (for a harmonic
// motion X_i = a_i cos(Ωτ + φ_i) exactly max a_i; a0 when larger, so that a chain at rest has a
// scale) and, for p > 1, the p points of the cycle are at least 10 tolerances apart (closer ones
// are a transient still spiralling into a shorter cycle). Otherwise: not settled while the
// points still contract towards a cycle (or spiral into one): their successor distances halve
// over the points, or the exponential fitted to them falls by a fifth or more; quasi-periodic
// when they do not;
// telling chaos from quasi-periodicity needs the largest Lyapunov exponent, which the
// classification takes when known.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace chainlab {

enum class ResponseKind { Periodic, QuasiPeriodic, Chaotic, NotSettled };

struct ClassificationSettings {
    int maxPeriod = 16;
    double tolerance = 1e-4;  // relative to the amplitude scale A
    // With a largest Lyapunov exponent (per unit τ): chaotic above this, a torus (λ ≈ 0) within
    // ± it, a still-converging (or longer-period) attractor below −it.
    double lyapunovThreshold = 1e-3;
};

struct ResponseClassification {
    ResponseKind kind = ResponseKind::NotSettled;
    int period = 0;                // p for Periodic, else 0
    double mismatch = 0.0;         // max distance of the points from their p-th successor / A
    double scale = 0.0;            // A
    double tolerance = 0.0;        // the one applied (relative)
    double contraction = 1.0;      // successor distances, last third / first third of the points
    double decayPerPeriod = 1.0;   // q of the exponential d_k ≈ d_0 q^k fitted to them
    double separation = INFINITY;  // closest two points of the last p-cycle / A (p > 1)
    std::optional<double> largestLyapunov;
};

// Stroboscopic points as the classification reads them: `count` states of 2n values
// [X_1..X_n, V_1..V_n], one forcing period apart, at `states`.
struct SectionPoints {
    std::size_t n = 0;
    double Omega = 0.0;
    double a0 = 0.0;
    std::size_t count = 0;
    const double* states = nullptr;
};

ResponseClassification classifyResponse(const SectionPoints& points,
                                        const ClassificationSettings& settings = {},
                                        std::optional<double> largestLyapunov = std::nullopt);

// A response that is not periodic, told apart by its largest Lyapunov exponent λ: chaotic above
// the threshold, quasi-periodic (a torus) within ± it, not settled (still converging, or a longer
// period) below; λ is recorded. A periodic class stays.
void applyLargestLyapunov(ResponseClassification& classification, double lambda,
                          const ClassificationSettings& settings = {});

// "period-1", "period-3", "quasi-periodic", "chaotic", "not settled".
std::string responseLabel(const ResponseClassification& classification);
const char* responseKindName(ResponseKind kind);  // "periodic", "quasi-periodic", ...

// {"class", "period", "mismatch", "tolerance", "amplitude_scale", "contraction",
// "largest_lyapunov"} and back (false when the JSON names no known class).
nlohmann::json classificationToJson(const ResponseClassification& classification);
bool classificationFromJson(const nlohmann::json& json, ResponseClassification& classification);

}  // namespace chainlab
