// Internal: the system Benettin's method integrates, y = [state (m = 2n), m tangent vectors δ_k
// (m each), ∫ trace J dτ (1)], with its right-hand side and, for the implicit path, its dense
// Jacobian. The last component makes the sum rule Σλ = ⟨trace J⟩ checkable with friction too,
// where trace J = −Σ_i (γ_{i,i-1} + γ_{i,i+1} + (2μη/π)/(1 + (ηV_i)²)) varies along the orbit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "chainlab/analyse/lyapunov.hpp"
#include "chainlab/model/dynamics.hpp"

namespace chainlab::detail {

class TangentSystem {
  public:
    TangentSystem(const ChainDynamics& dynamics, std::size_t vectors)
        : dynamics_(&dynamics), vectors_(vectors) {}

    std::size_t size() const { return dynamics_->stateSize() * (1 + vectors_) + 1; }

    // Any contiguous state (std::vector, ublas::vector). The tangent vectors share J(y, τ):
    // its state-dependent entries (the links' stiffnesses, the friction slopes) are formed once
    // per evaluation, then applied to each vector (the arithmetic of tangentProduct's, in the
    // same order, so the two agree to the last bit).
    template <class State>
    void operator()(const State& y, State& dydt, double tau) const {
        const double* in = &y[0];
        double* out = &dydt[0];
        const std::size_t m = dynamics_->stateSize();
        dynamics_->rhs(in, out, tau);
        if (vectors_ > 0) {
            linearise(in, tau);
            for (std::size_t k = 1; k <= vectors_; ++k) applyJacobian(in + k * m, out + k * m);
        }
        out[m * (1 + vectors_)] = trace(in + m / 2);
    }

    // trace J at velocities V.
    double trace(const double* V) const {
        const Chain& c = dynamics_->chain();
        const Friction& f = dynamics_->friction();
        double sum = 0.0;
        for (std::size_t i = 0; i < c.size(); ++i) {
            sum -= c.gammaLeft[i] + c.gammaRight[i];
            if (f.enabled) sum -= frictionSlope(f, V[i]);
        }
        return sum;
    }

    // ∂(all of the above)/∂y into J (size()², fully written) and ∂/∂τ into dfdt: the dense
    // reference form of the blocks that steppers/tangent_rosenbrock.hpp solves with. A tangent
    // block's rows depend on the state through the second derivatives of f: the cubic links'
    // 6β s and the friction law's curvature.
    template <class Matrix, class Vector>
    void jacobian(const Vector& yv, Matrix& Jm, double tau, Vector& dfdtv) const {
        const double* y = &yv[0];
        const std::size_t m = dynamics_->stateSize(), n = m / 2, M = size();
        const Chain& c = dynamics_->chain();
        const Friction& f = dynamics_->friction();
        dense_.resize(m * m);
        dfdt_.resize(m);
        dynamics_->jacobian(y, tau, dense_.data(), dfdt_.data());
        for (std::size_t r = 0; r < M; ++r) {
            for (std::size_t col = 0; col < M; ++col) Jm(r, col) = 0.0;
            dfdtv[r] = 0.0;
        }
        const double* X = y;
        const double* V = y + n;
        const double x0 = dynamics_->exciterPosition(tau);
        const double v0 = dynamics_->exciterVelocity(tau);
        for (std::size_t block = 0; block <= vectors_; ++block) {
            const std::size_t at = block * m;
            for (std::size_t r = 0; r < m; ++r) {
                for (std::size_t col = 0; col < m; ++col)
                    Jm(at + r, at + col) = dense_[r * m + col];
            }
            if (block == 0) {
                for (std::size_t r = 0; r < m; ++r) dfdtv[r] = dfdt_[r];
                continue;
            }
            const double* dX = y + at;
            const double* dV = dX + n;
            for (std::size_t i = 0; i < n; ++i) {
                const bool last = i + 1 == n;
                const double dl = X[i] - (i == 0 ? x0 : X[i - 1]);
                const double dr = last ? 0.0 : X[i + 1] - X[i];
                const double stretchL = dX[i] - (i == 0 ? 0.0 : dX[i - 1]);
                const double stretchR = last ? 0.0 : dX[i + 1] - dX[i];
                const double hl = 6.0 * c.betaLeft[i] * dl * stretchL;
                const double hr = 6.0 * c.betaRight[i] * dr * stretchR;
                const std::size_t row = at + n + i;
                Jm(row, i) = -hl - hr;
                if (i > 0) Jm(row, i - 1) = hl;
                if (!last) Jm(row, i + 1) = hr;
                if (f.enabled) Jm(row, n + i) = -frictionCurvature(f, V[i]) * dV[i];
                if (i == 0) dfdtv[row] = hl * v0;  // through dl = X_1 − X_0(τ)
            }
        }
        for (std::size_t i = 0; i < n && f.enabled; ++i) {
            Jm(M - 1, n + i) = -frictionCurvature(f, V[i]);
        }
    }

  private:
    // J's acceleration rows at (y, τ): −kl (δX_i − δX_{i−1}) + kr (δX_{i+1} − δX_i) and the
    // links' damping, less the friction slope times δV_i.
    void linearise(const double* y, double tau) const {
        const Chain& c = dynamics_->chain();
        const Friction& friction = dynamics_->friction();
        const std::size_t n = c.size();
        const double* X = y;
        const double* V = y + n;
        kl_.resize(n);
        kr_.resize(n);
        slope_.assign(n, 0.0);
        double xPrev = dynamics_->exciterPosition(tau);
        for (std::size_t i = 0; i < n; ++i) {
            const bool last = i + 1 == n;
            const double dl = X[i] - xPrev;
            const double dr = last ? 0.0 : X[i + 1] - X[i];
            kl_[i] = c.alphaLeft[i] + 3.0 * c.betaLeft[i] * dl * dl;
            kr_[i] = c.alphaRight[i] + 3.0 * c.betaRight[i] * dr * dr;
            if (friction.enabled) {
                const double ev = friction.eta * V[i];
                slope_[i] = (2.0 * friction.mu / M_PI) * friction.eta / (1.0 + ev * ev);
            }
            xPrev = X[i];
        }
    }

    // out = J δ with the coefficients of the last linearise: [δV; acceleration rows].
    void applyJacobian(const double* dy, double* out) const {
        const Chain& c = dynamics_->chain();
        const bool friction = dynamics_->friction().enabled;
        const std::size_t n = c.size();
        const double* dX = dy;
        const double* dV = dy + n;
        std::copy(dV, dV + n, out);
        double* dA = out + n;
        double dxPrev = 0.0, dvPrev = 0.0;  // the exciter is prescribed
        for (std::size_t i = 0; i < n; ++i) {
            const bool last = i + 1 == n;
            const double dxNext = last ? dX[i] : dX[i + 1];
            const double dvNext = last ? dV[i] : dV[i + 1];
            dA[i] = -kl_[i] * (dX[i] - dxPrev) + kr_[i] * (dxNext - dX[i]) -
                    c.gammaLeft[i] * (dV[i] - dvPrev) + c.gammaRight[i] * (dvNext - dV[i]);
            if (friction) dA[i] -= slope_[i] * dV[i];
            dxPrev = dX[i];
            dvPrev = dV[i];
        }
    }

    // ∂/∂V of (2μ/π) arctan(ηV), and its derivative.
    static double frictionSlope(const Friction& f, double v) {
        const double ev = f.eta * v;
        return (2.0 * f.mu / M_PI) * f.eta / (1.0 + ev * ev);
    }
    static double frictionCurvature(const Friction& f, double v) {
        const double ev = f.eta * v;
        const double q = 1.0 + ev * ev;
        return -(2.0 * f.mu / M_PI) * 2.0 * f.eta * f.eta * ev / (q * q);
    }

    const ChainDynamics* dynamics_;
    std::size_t vectors_;
    mutable std::vector<double> dense_, dfdt_;
    mutable std::vector<double> kl_, kr_, slope_;  // linearise's, per evaluation
};

}  // namespace chainlab::detail
