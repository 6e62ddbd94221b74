#include "chainlab/model/model.hpp"

#include <cmath>
#include <sstream>

#include "chainlab/model/predictions.hpp"

namespace chainlab {

bool sameChain(const Chain& a, const Chain& b) {
    return a.alphaLeft == b.alphaLeft && a.alphaRight == b.alphaRight && a.betaLeft == b.betaLeft &&
           a.betaRight == b.betaRight && a.gammaLeft == b.gammaLeft && a.gammaRight == b.gammaRight;
}

Chain uniformChain(std::size_t n, double alpha, double beta, double gamma) {
    Chain chain;
    chain.alphaLeft.assign(n, alpha);
    chain.alphaRight.assign(n, alpha);
    chain.betaLeft.assign(n, beta);
    chain.betaRight.assign(n, beta);
    chain.gammaLeft.assign(n, gamma);
    chain.gammaRight.assign(n, gamma);
    if (n == 0) return chain;
    // The last oscillator has no right neighbour; its left link is doubled (SPEC §3), which
    // gives every oscillator the same ω_i² = 2α and hence the identical detunings of Eq. 32.
    chain.alphaRight.back() = chain.betaRight.back() = chain.gammaRight.back() = 0.0;
    chain.alphaLeft.back() = 2.0 * alpha;
    chain.betaLeft.back() = 2.0 * beta;
    chain.gammaLeft.back() = 2.0 * gamma;
    return chain;
}

ReferenceScales referenceScales(const DimensionalChain& d) {
    ReferenceScales scales;
    if (d.m.empty() || d.k.empty()) return scales;
    scales.omegaR = std::sqrt(d.k[0] / d.m[0]);
    scales.xSt = d.m[0] * d.g / d.k[0];
    return scales;
}

Chain chainFromDimensional(const DimensionalChain& d) {
    const std::size_t n = d.m.size();
    const ReferenceScales s = referenceScales(d);
    const double w2 = s.omegaR * s.omegaR;
    const double x2 = s.xSt * s.xSt;
    Chain chain;
    chain.alphaLeft.resize(n);
    chain.alphaRight.resize(n);
    chain.betaLeft.resize(n);
    chain.betaRight.resize(n);
    chain.gammaLeft.resize(n);
    chain.gammaRight.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double mi = d.m[i];
        const bool hasRight = i + 1 < n;
        chain.alphaLeft[i] = d.k[i] / (mi * w2);
        chain.alphaRight[i] = hasRight ? d.k[i + 1] / (mi * w2) : 0.0;
        chain.betaLeft[i] = d.kp[i] * x2 / (mi * w2);
        chain.betaRight[i] = hasRight ? d.kp[i + 1] * x2 / (mi * w2) : 0.0;
        chain.gammaLeft[i] = d.c[i] / (mi * s.omegaR);
        chain.gammaRight[i] = hasRight ? d.c[i + 1] / (mi * s.omegaR) : 0.0;
    }
    return chain;
}

double Excitation::period() const {
    return 2.0 * M_PI / Omega;
}

Excitation excitationFromDimensional(const DimensionalChain& d, double A0, double omegaEx) {
    const ReferenceScales s = referenceScales(d);
    Excitation e;
    e.a0 = A0 / s.xSt;
    e.Omega = omegaEx / s.omegaR;
    return e;
}

const char* methodName(Method method) {
    switch (method) {
        case Method::Automatic:
            return "auto";
        case Method::Dopri5:
            return "dopri5";
        case Method::Rosenbrock4:
            return "rosenbrock4";
        case Method::Dop853:
            return "dop853";
    }
    return "auto";
}

bool methodFromName(const std::string& name, Method& method) {
    for (Method m : {Method::Automatic, Method::Dopri5, Method::Rosenbrock4, Method::Dop853}) {
        if (name == methodName(m)) {
            method = m;
            return true;
        }
    }
    return false;
}

Chain Scenario::buildChain() const {
    switch (chain.kind) {
        case ChainKind::Uniform:
            return uniformChain(chain.n, chain.alpha, chain.beta, chain.gamma);
        case ChainKind::Links:
            return chain.links;
        case ChainKind::Dimensional:
            return chainFromDimensional(chain.dimensional);
    }
    return {};
}

namespace {

// One value for every oscillator, or one per oscillator (missing ones zero).
std::vector<double> perOscillator(const std::vector<double>& values, std::size_t n) {
    if (values.size() == 1) return std::vector<double>(n, values.front());
    std::vector<double> out = values;
    out.resize(n, 0.0);
    return out;
}

}  // namespace

std::vector<double> Scenario::initialDisplacements() const {
    return perOscillator(initialX, chain.n);
}

std::vector<double> Scenario::initialVelocities() const {
    return perOscillator(initialV, chain.n);
}

std::vector<double> Scenario::initialState() const {
    std::vector<double> y = initialDisplacements();
    const std::vector<double> v = initialVelocities();
    y.insert(y.end(), v.begin(), v.end());
    return y;
}

Method Scenario::resolvedMethod() const {
    if (run.method != Method::Automatic) return run.method;
    return friction.enabled ? Method::Rosenbrock4 : Method::Dop853;
}

Scenario basicScenario(std::size_t n) {
    Scenario s;
    s.chain.n = n;
    s.excitation.Omega = antiPhasePredictionUniform(s.chain.alpha, s.chain.beta, s.excitation.a0);
    return s;
}

std::string toString(const Problem& problem) {
    return problem.field + ": " + problem.message;
}

namespace {

class ProblemList {
  public:
    void add(const std::string& field, const std::string& message) {
        problems.push_back({field, message});
    }
    void finite(const std::string& field, double v) {
        if (!std::isfinite(v)) add(field, "must be a finite number");
    }
    void nonNegative(const std::string& field, double v) {
        if (!std::isfinite(v))
            add(field, "must be a finite number");
        else if (v < 0)
            add(field, "must not be negative (is " + str(v) + ")");
    }
    void positive(const std::string& field, double v) {
        if (!std::isfinite(v))
            add(field, "must be a finite number");
        else if (v <= 0)
            add(field, "must be positive (is " + str(v) + ")");
    }
    void arrayOf(const std::string& field, const std::vector<double>& values, std::size_t n,
                 bool allowNegative) {
        if (values.size() != n) {
            add(field, "must have " + std::to_string(n) + " entries (has " +
                           std::to_string(values.size()) + ")");
            return;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::string name = field + "[" + std::to_string(i) + "]";
            if (allowNegative)
                finite(name, values[i]);
            else
                nonNegative(name, values[i]);
        }
    }
    // One number for all oscillators or one per oscillator, each finite.
    void initialValues(const std::string& field, const std::vector<double>& values, std::size_t n) {
        if (values.size() != 1 && values.size() != n) {
            add(field, "must be one number or " + std::to_string(n) + " numbers (has " +
                           std::to_string(values.size()) + ")");
            return;
        }
        for (std::size_t i = 0; i < values.size(); ++i) {
            finite(values.size() == 1 ? field : field + "[" + std::to_string(i) + "]", values[i]);
        }
    }
    static std::string str(double v) {
        std::ostringstream out;
        out << v;
        return out.str();
    }
    std::vector<Problem> problems;
};

void validateDimensional(const DimensionalChain& d, std::size_t n, ProblemList& p) {
    const std::string f = "chain.dimensional.";
    if (d.m.size() != n) {
        p.add(f + "m", "must have " + std::to_string(n) + " entries (has " +
                           std::to_string(d.m.size()) + ")");
    } else {
        for (std::size_t i = 0; i < n; ++i) p.positive(f + "m[" + std::to_string(i) + "]", d.m[i]);
    }
    p.arrayOf(f + "k", d.k, n, false);
    if (d.k.size() == n && n > 0 && std::isfinite(d.k[0]) && d.k[0] <= 0) {
        p.add(f + "k[0]", "must be positive: it sets the reference frequency ω_r");
    }
    p.arrayOf(f + "kp", d.kp, n, false);
    p.arrayOf(f + "c", d.c, n, false);
    p.positive(f + "g", d.g);
    if (!p.problems.empty()) return;
    // Each entry may be fine and the ratios of Eq. 7 still overflow (e.g. m = 1e-300, k = 1e300).
    const Chain c = chainFromDimensional(d);
    for (std::size_t i = 0; i < n; ++i) {
        const double coefficients[] = {c.alphaLeft[i], c.alphaRight[i], c.betaLeft[i],
                                       c.betaRight[i], c.gammaLeft[i],  c.gammaRight[i]};
        for (double v : coefficients) {
            if (!std::isfinite(v)) {
                p.add(f + "m[" + std::to_string(i) + "]",
                      "gives a non-finite coefficient of Eq. 7 (m, k, kp, c too far apart in "
                      "scale)");
                return;
            }
        }
    }
}

}  // namespace

std::vector<Problem> validate(const Scenario& s) {
    ProblemList p;
    const std::size_t n = s.chain.n;
    if (n < 1) p.add("chain.n", "must be at least 1");
    if (n > kMaxOscillators) {
        p.add("chain.n", "must be at most " + std::to_string(kMaxOscillators) + " (is " +
                             std::to_string(n) + ")");
    }
    const bool sizeOk = n >= 1 && n <= kMaxOscillators;
    switch (s.chain.kind) {
        case ChainKind::Uniform:
            p.nonNegative("chain.uniform.alpha", s.chain.alpha);
            p.nonNegative("chain.uniform.beta", s.chain.beta);
            p.nonNegative("chain.uniform.gamma", s.chain.gamma);
            break;
        case ChainKind::Links:
            if (sizeOk) {
                const Chain& c = s.chain.links;
                p.arrayOf("chain.links.alpha_left", c.alphaLeft, n, false);
                p.arrayOf("chain.links.alpha_right", c.alphaRight, n, false);
                p.arrayOf("chain.links.beta_left", c.betaLeft, n, false);
                p.arrayOf("chain.links.beta_right", c.betaRight, n, false);
                p.arrayOf("chain.links.gamma_left", c.gammaLeft, n, false);
                p.arrayOf("chain.links.gamma_right", c.gammaRight, n, false);
            }
            break;
        case ChainKind::Dimensional:
            if (sizeOk) validateDimensional(s.chain.dimensional, n, p);
            break;
    }
    p.nonNegative("excitation.a0", s.excitation.a0);
    p.positive("excitation.Omega", s.excitation.Omega);
    p.finite("excitation.phase", s.excitation.phase);
    if (s.friction.enabled) {
        p.nonNegative("friction.mu", s.friction.mu);
        p.positive("friction.eta", s.friction.eta);
        // Beyond this the smoothed law is sign(v) for every |v| > 1/η and each stick-slip switch
        // needs steps of order 1/η: the run would crawl instead of finishing (η = 1e5 in the
        // paper).
        if (std::isfinite(s.friction.eta) && s.friction.eta > kMaxFrictionEta) {
            p.add("friction.eta", "must be at most 1e10 (is " + ProblemList::str(s.friction.eta) +
                                      "): a sharper law is too stiff to integrate");
        }
    }
    p.initialValues("initial.X0", s.initialX, n);
    p.initialValues("initial.V0", s.initialV, n);
    p.positive("run.tau_end", s.run.tauEnd);
    if (s.run.samplesPerPeriod < 8 || s.run.samplesPerPeriod > 100000) {
        p.add("run.samples_per_period",
              "must be between 8 and 100000 (is " + std::to_string(s.run.samplesPerPeriod) + ")");
    }
    p.positive("run.rtol", s.run.rtol);
    p.positive("run.atol", s.run.atol);
    if (std::isfinite(s.run.rtol) && s.run.rtol >= 1.0) p.add("run.rtol", "must be below 1");
    if (s.analysis.windowPeriods < 1) p.add("analysis.window_periods", "must be at least 1");
    // Samples held for one run's window must stay bounded.
    if (sizeOk && s.run.samplesPerPeriod > 0 && s.analysis.windowPeriods > 0 &&
        static_cast<double>(s.analysis.windowPeriods + 1) * s.run.samplesPerPeriod *
                static_cast<double>(n) >
            5e8) {
        p.add("analysis.window_periods", "window too large for this n and sampling");
    }
    return p.problems;
}

}  // namespace chainlab
