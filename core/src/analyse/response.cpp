#include "chainlab/analyse/response.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

namespace chainlab {

using nlohmann::json;

namespace {

// max_i max(|ΔX_i|, |ΔV_i|/Ω) between points a and b.
double pointDistance(const SectionPoints& s, std::size_t a, std::size_t b) {
    const double* pa = s.states + 2 * s.n * a;
    const double* pb = s.states + 2 * s.n * b;
    double d = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
        d = std::max(d, std::fabs(pa[i] - pb[i]));
        d = std::max(d, std::fabs(pa[s.n + i] - pb[s.n + i]) / s.Omega);
    }
    return d;
}

double amplitudeScale(const SectionPoints& s) {
    double scale = s.a0;
    for (std::size_t k = 0; k < s.count; ++k) {
        const double* p = s.states + 2 * s.n * k;
        for (std::size_t i = 0; i < s.n; ++i) {
            scale = std::max(scale, std::hypot(p[i], p[s.n + i] / s.Omega));
        }
    }
    return scale > 0.0 ? scale : 1.0;
}

// The points of a period-p cycle are this many tolerances apart at least.
constexpr double kSeparationFactor = 10.0;

double meanOf(const std::vector<double>& v, std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t k = from; k < to; ++k) sum += v[k];
    return to > from ? sum / static_cast<double>(to - from) : 0.0;
}

// q of the least-squares line through log d_k, d_k ≈ d_0 q^k (1 unless all are positive).
double decayPerPeriod(const std::vector<double>& distances) {
    const std::size_t m = distances.size();
    if (m < 3) return 1.0;
    double sk = 0.0, sy = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
        if (!(distances[k] > 0.0)) return 1.0;
        sk += static_cast<double>(k);
        sy += std::log(distances[k]);
    }
    const double meanK = sk / static_cast<double>(m), meanY = sy / static_cast<double>(m);
    double skk = 0.0, sky = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
        const double dk = static_cast<double>(k) - meanK;
        skk += dk * dk;
        sky += dk * (std::log(distances[k]) - meanY);
    }
    return std::exp(sky / skk);
}

// Successor distances that fall by more than this factor over the points along the fitted
// exponential are a transient.
constexpr double kDecayFactor = 0.8;

}  // namespace

void applyLargestLyapunov(ResponseClassification& c, double lambda,
                          const ClassificationSettings& settings) {
    c.largestLyapunov = lambda;
    if (c.kind == ResponseKind::Periodic) return;
    if (lambda > settings.lyapunovThreshold)
        c.kind = ResponseKind::Chaotic;
    else if (lambda >= -settings.lyapunovThreshold)
        c.kind = ResponseKind::QuasiPeriodic;
    else
        c.kind = ResponseKind::NotSettled;
}

const char* responseKindName(ResponseKind kind) {
    switch (kind) {
        case ResponseKind::Periodic:
            return "periodic";
        case ResponseKind::QuasiPeriodic:
            return "quasi-periodic";
        case ResponseKind::Chaotic:
            return "chaotic";
        case ResponseKind::NotSettled:
            return "not settled";
    }
    return "not settled";
}

std::string responseLabel(const ResponseClassification& c) {
    if (c.kind == ResponseKind::Periodic) return "period-" + std::to_string(c.period);
    return responseKindName(c.kind);
}

ResponseClassification classifyResponse(const SectionPoints& section,
                                        const ClassificationSettings& settings,
                                        std::optional<double> largestLyapunov) {
    ResponseClassification c;
    c.tolerance = settings.tolerance;
    c.largestLyapunov = largestLyapunov;
    const std::size_t K = section.count;
    if (K < 2 || section.n == 0 || !(section.Omega > 0)) return c;
    c.scale = amplitudeScale(section);
    // The smallest p whose successor distances are all within the tolerance; every p is
    // compared over at least p pairs of points.
    double bestMismatch = INFINITY;
    std::size_t bestP = 1;
    bool spiralling = false;
    const std::size_t maxP =
        std::min<std::size_t>(static_cast<std::size_t>(settings.maxPeriod), K / 2 > 0 ? K / 2 : 1);
    for (std::size_t p = 1; p <= maxP; ++p) {
        double mismatch = 0.0;
        for (std::size_t k = 0; k + p < K; ++k) {
            mismatch = std::max(mismatch, pointDistance(section, k, k + p));
        }
        mismatch /= c.scale;
        if (mismatch < bestMismatch) {
            bestMismatch = mismatch;
            bestP = p;
        }
        if (mismatch <= settings.tolerance) {
            // A true period-p cycle has p distinct points. Points that come back after p > 1
            // periods but lie close together are a transient still spiralling into a shorter
            // cycle (a Floquet multiplier near a p-th root of unity decays slowly).
            double separation = INFINITY;
            for (std::size_t j = 1; j < p; ++j) {
                separation =
                    std::min(separation, pointDistance(section, K - p, K - p + j) / c.scale);
            }
            c.separation = separation;
            if (separation >= kSeparationFactor * settings.tolerance) {
                c.kind = ResponseKind::Periodic;
                c.period = static_cast<int>(p);
                c.mismatch = mismatch;
                return c;
            }
            spiralling = true;
            break;
        }
    }
    c.mismatch = bestMismatch;
    // Still converging: the distances of the points from their successors shrink.
    std::vector<double> distances;
    for (std::size_t k = 0; k + bestP < K; ++k) {
        distances.push_back(pointDistance(section, k, k + bestP));
    }
    const std::size_t third = std::max<std::size_t>(1, distances.size() / 3);
    const double early = meanOf(distances, 0, third);
    const double late = meanOf(distances, distances.size() - third, distances.size());
    c.contraction = early > 0.0 ? late / early : 1.0;
    c.decayPerPeriod = decayPerPeriod(distances);
    // A weakly damped transient (beating modes, say) contracts by less than half over a short
    // window, yet its distances trend down: not settled either. An invariant torus or a
    // chaotic set has no trend.
    const bool decaying =
        std::pow(c.decayPerPeriod, static_cast<double>(distances.size() - 1)) < kDecayFactor;
    if (largestLyapunov) {
        applyLargestLyapunov(c, *largestLyapunov, settings);
        return c;
    }
    c.kind = spiralling || c.contraction < 0.5 || decaying ? ResponseKind::NotSettled
                                                           : ResponseKind::QuasiPeriodic;
    return c;
}

json classificationToJson(const ResponseClassification& c) {
    json j = {{"class", responseLabel(c)},
              {"period", c.period},
              {"mismatch", c.mismatch},
              {"tolerance", c.tolerance},
              {"amplitude_scale", c.scale},
              {"contraction", c.contraction},
              {"decay_per_period", c.decayPerPeriod}};
    j["largest_lyapunov"] = c.largestLyapunov ? json(*c.largestLyapunov) : json(nullptr);
    return j;
}

bool classificationFromJson(const json& j, ResponseClassification& c) {
    if (!j.is_object() || !j.contains("class") || !j["class"].is_string()) return false;
    const std::string label = j["class"].get<std::string>();
    ResponseClassification read;
    if (label.rfind("period-", 0) == 0) {
        read.kind = ResponseKind::Periodic;
        read.period = j.value("period", 0);
        if (read.period < 1 || label != "period-" + std::to_string(read.period)) return false;
    } else if (label == "quasi-periodic") {
        read.kind = ResponseKind::QuasiPeriodic;
    } else if (label == "chaotic") {
        read.kind = ResponseKind::Chaotic;
    } else if (label == "not settled") {
        read.kind = ResponseKind::NotSettled;
    } else {
        return false;
    }
    const auto number = [&j](const char* key, double fallback) {
        return j.contains(key) && j[key].is_number() ? j[key].get<double>() : fallback;
    };
    read.mismatch = number("mismatch", 0.0);
    read.tolerance = number("tolerance", 0.0);
    read.scale = number("amplitude_scale", 0.0);
    read.contraction = number("contraction", 1.0);
    read.decayPerPeriod = number("decay_per_period", 1.0);
    if (j.contains("largest_lyapunov") && j["largest_lyapunov"].is_number()) {
        read.largestLyapunov = j["largest_lyapunov"].get<double>();
    }
    c = read;
    return true;
}

}  // namespace chainlab
