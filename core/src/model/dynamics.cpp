#include "chainlab/model/dynamics.hpp"

#include <algorithm>

namespace chainlab {

ChainDynamics::ChainDynamics(const Chain& chain, const Excitation& excitation,
                             const Friction& friction)
    : chain_(chain), excitation_(excitation), friction_(friction) {}

void ChainDynamics::accelerations(const double* X, const double* V, double tau, double* acc) const {
    const std::size_t n = chain_.size();
    const double* aL = chain_.alphaLeft.data();
    const double* aR = chain_.alphaRight.data();
    const double* bL = chain_.betaLeft.data();
    const double* bR = chain_.betaRight.data();
    const double* gL = chain_.gammaLeft.data();
    const double* gR = chain_.gammaRight.data();
    // Written as link forces: the stretch of the left link of i is the right link of i-1,
    // so each link's cubic is evaluated once per oscillator side.
    double xPrev = exciterPosition(tau);
    double vPrev = exciterVelocity(tau);
    for (std::size_t i = 0; i < n; ++i) {
        const double x = X[i], v = V[i];
        const bool last = i + 1 == n;
        const double xNext = last ? x : X[i + 1];
        const double vNext = last ? v : V[i + 1];
        const double dl = x - xPrev, dr = xNext - x;
        const double vl = v - vPrev, vr = vNext - v;
        acc[i] = -aL[i] * dl + aR[i] * dr - bL[i] * dl * dl * dl + bR[i] * dr * dr * dr -
                 gL[i] * vl + gR[i] * vr;
        xPrev = x;
        vPrev = v;
    }
    if (friction_.enabled) {
        const double scale = -(2.0 * friction_.mu / M_PI);
        for (std::size_t i = 0; i < n; ++i) acc[i] += scale * std::atan(friction_.eta * V[i]);
    }
}

void ChainDynamics::rhs(const double* y, double* dydt, double tau) const {
    ++rhsEvaluations_;
    const std::size_t n = chain_.size();
    std::copy(y + n, y + 2 * n, dydt);
    accelerations(y, y + n, tau, dydt + n);
}

void ChainDynamics::jacobian(const double* y, double tau, double* J, double* dfdt) const {
    ++jacobianEvaluations_;
    const std::size_t n = chain_.size();
    const std::size_t m = 2 * n;
    std::fill(J, J + m * m, 0.0);
    const double* X = y;
    const double* V = y + n;
    auto at = [&](std::size_t row, std::size_t col) -> double& { return J[row * m + col]; };
    for (std::size_t i = 0; i < n; ++i) at(i, n + i) = 1.0;
    const double x0 = exciterPosition(tau);
    for (std::size_t i = 0; i < n; ++i) {
        const double xPrev = i == 0 ? x0 : X[i - 1];
        const bool last = i + 1 == n;
        const double dl = X[i] - xPrev;
        const double dr = last ? 0.0 : X[i + 1] - X[i];
        // ∂(−α_L dl − β_L dl³)/∂dl and ∂(α_R dr + β_R dr³)/∂dr
        const double kl = chain_.alphaLeft[i] + 3.0 * chain_.betaLeft[i] * dl * dl;
        const double kr = chain_.alphaRight[i] + 3.0 * chain_.betaRight[i] * dr * dr;
        const std::size_t row = n + i;
        at(row, i) = -kl - kr;
        if (i > 0) at(row, i - 1) = kl;
        if (!last) at(row, i + 1) = kr;
        double dv = -chain_.gammaLeft[i] - chain_.gammaRight[i];
        if (friction_.enabled) {
            const double ev = friction_.eta * V[i];
            dv -= (2.0 * friction_.mu / M_PI) * friction_.eta / (1.0 + ev * ev);
        }
        at(row, n + i) = dv;
        if (i > 0) at(row, n + i - 1) = chain_.gammaLeft[i];
        if (!last) at(row, n + i + 1) = chain_.gammaRight[i];
    }
    // Explicit time dependence only through X_0, X_0' in the first oscillator's left link.
    std::fill(dfdt, dfdt + m, 0.0);
    if (n > 0) {
        const double w = excitation_.Omega;
        const double v0 = exciterVelocity(tau);
        const double acc0 = -w * w * x0;  // X_0''
        const double dl = X[0] - x0;
        const double kl = chain_.alphaLeft[0] + 3.0 * chain_.betaLeft[0] * dl * dl;
        dfdt[n] = kl * v0 + chain_.gammaLeft[0] * acc0;
    }
}

}  // namespace chainlab
