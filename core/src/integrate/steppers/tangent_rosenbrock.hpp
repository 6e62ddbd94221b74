// Internal: rosenbrock4 (odeint's 4(3) method with the corrected coefficients) for Benettin's
// system y = [state, tangent vectors δ_1..δ_k, ∫ trace J] (tangent_system.hpp). Its Jacobian is
// block lower triangular, [[J, 0, 0], [H_k, J, 0], [t, 0, 0]], with the chain's J on every
// diagonal block, so the stage matrix c I − J_aug (c = 1/(γh)) is solved by one factorisation
// of c I − J, in O(n) by the chain's tridiagonal Schur complement as in
// rosenbrock_tridiagonal.hpp, and block forward substitution: g_0 = (cI − J)⁻¹ r_0,
// g_k = (cI − J)⁻¹ (r_k + H_k g_0), g_z = (r_z + t·g_0)/c. H_k g_0 is formed directly from the
// second derivatives (6β s of the cubic links, the friction law's curvature): O(n k) a solve
// instead of the dense O((n k)³) LU of odeint's own rosenbrock4.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>
#include <boost/numeric/odeint/util/resizer.hpp>
#include <boost/numeric/odeint/util/state_wrapper.hpp>

#include "integrate/rosenbrock_coefficients.hpp"
#include "integrate/steppers/chain_kernel.hpp"
#include "nonlinear/tangent_system.hpp"

namespace chainlab::detail {

class TangentRosenbrock4 {
  public:
    using value_type = double;
    using state_type = std::vector<double>;
    using deriv_type = state_type;
    using time_type = double;
    using wrapped_state_type = boost::numeric::odeint::state_wrapper<state_type>;
    using wrapped_deriv_type = wrapped_state_type;
    using resizer_type = boost::numeric::odeint::initially_resizer;
    using order_type = unsigned short;
    using stepper_category = boost::numeric::odeint::stepper_tag;
    static const order_type stepper_order = 4;
    static const order_type error_order = 3;

    struct System {
        const ChainDynamics* dynamics;
        const ChainKernel* kernel;
        const TangentSystem* tangent;
        std::size_t vectors;
    };

    order_type order() const { return stepper_order; }

    void do_step(const System& sys, const state_type& x, double t, state_type& xout, double dt,
                 state_type& xerr) {
        const auto& co = coef_;
        const std::size_t size = x.size();
        const std::size_t n = sys.dynamics->size();
        resize(size, n);
        (*sys.tangent)(x, dxdt_, t);
        sys.kernel->jacobian(x.data(), t, aSub_.data(), aDiag_.data(), aSup_.data(), bSub_.data(),
                             bDiag_.data(), bSup_.data(), dV1dt_);
        prepareSecondDerivatives(sys, x, t);
        factorise(1.0 / (co.gamma * dt), n);
        for (std::size_t i = 0; i < size; ++i) g1_[i] = dxdt_[i] + dt * co.d1 * fdt_[i];
        solve(sys, g1_);

        for (std::size_t i = 0; i < size; ++i) xtmp_[i] = x[i] + co.a21 * g1_[i];
        (*sys.tangent)(xtmp_, dxdtnew_, t + co.c2 * dt);
        for (std::size_t i = 0; i < size; ++i)
            g2_[i] = dxdtnew_[i] + dt * co.d2 * fdt_[i] + co.c21 * g1_[i] / dt;
        solve(sys, g2_);

        for (std::size_t i = 0; i < size; ++i) xtmp_[i] = x[i] + co.a31 * g1_[i] + co.a32 * g2_[i];
        (*sys.tangent)(xtmp_, dxdtnew_, t + co.c3 * dt);
        for (std::size_t i = 0; i < size; ++i)
            g3_[i] = dxdtnew_[i] + dt * co.d3 * fdt_[i] + (co.c31 * g1_[i] + co.c32 * g2_[i]) / dt;
        solve(sys, g3_);

        for (std::size_t i = 0; i < size; ++i)
            xtmp_[i] = x[i] + co.a41 * g1_[i] + co.a42 * g2_[i] + co.a43 * g3_[i];
        (*sys.tangent)(xtmp_, dxdtnew_, t + co.c4 * dt);
        for (std::size_t i = 0; i < size; ++i)
            g4_[i] = dxdtnew_[i] + dt * co.d4 * fdt_[i] +
                     (co.c41 * g1_[i] + co.c42 * g2_[i] + co.c43 * g3_[i]) / dt;
        solve(sys, g4_);

        for (std::size_t i = 0; i < size; ++i)
            xtmp_[i] = x[i] + co.a51 * g1_[i] + co.a52 * g2_[i] + co.a53 * g3_[i] + co.a54 * g4_[i];
        (*sys.tangent)(xtmp_, dxdtnew_, t + dt);
        for (std::size_t i = 0; i < size; ++i)
            g5_[i] = dxdtnew_[i] +
                     (co.c51 * g1_[i] + co.c52 * g2_[i] + co.c53 * g3_[i] + co.c54 * g4_[i]) / dt;
        solve(sys, g5_);

        for (std::size_t i = 0; i < size; ++i) xtmp_[i] += g5_[i];
        (*sys.tangent)(xtmp_, dxdtnew_, t + dt);
        for (std::size_t i = 0; i < size; ++i)
            xerr[i] = dxdtnew_[i] + (co.c61 * g1_[i] + co.c62 * g2_[i] + co.c63 * g3_[i] +
                                     co.c64 * g4_[i] + co.c65 * g5_[i]) /
                                        dt;
        solve(sys, xerr);
        for (std::size_t i = 0; i < size; ++i) xout[i] = xtmp_[i] + xerr[i];
    }

    template <class StateType>
    void adjust_size(const StateType&) {}

  private:
    void resize(std::size_t size, std::size_t n) {
        if (g1_.size() != size) {
            for (auto* v : {&dxdt_, &dxdtnew_, &xtmp_, &g1_, &g2_, &g3_, &g4_, &g5_, &fdt_})
                v->assign(size, 0.0);
        }
        if (aSub_.size() != n) {
            for (auto* v : {&aSub_, &aDiag_, &aSup_, &bSub_, &bDiag_, &bSup_, &lower_, &pivotInv_,
                            &upper_, &scratch_, &curvature_})
                v->assign(n, 0.0);
        }
    }

    // At the step's start: the blocks H_k (the link terms hl, hr of each oscillator and the
    // friction's −f''(V_i) δV_i), the trace row t = −f''(V) and ∂/∂τ of the whole system.
    void prepareSecondDerivatives(const System& sys, const state_type& x, double tau) {
        const ChainDynamics& d = *sys.dynamics;
        const Chain& c = d.chain();
        const Friction& f = d.friction();
        const std::size_t n = d.size(), m = 2 * n;
        hl_.assign(sys.vectors * n, 0.0);
        hr_.assign(sys.vectors * n, 0.0);
        hv_.assign(sys.vectors * n, 0.0);
        std::fill(fdt_.begin(), fdt_.end(), 0.0);
        fdt_[n] = dV1dt_;
        const double x0 = d.exciterPosition(tau);
        const double v0 = d.exciterVelocity(tau);
        for (std::size_t i = 0; i < n; ++i) {
            const double ev = f.eta * x[n + i];
            const double q = 1.0 + ev * ev;
            curvature_[i] =
                f.enabled ? -(2.0 * f.mu / M_PI) * 2.0 * f.eta * f.eta * ev / (q * q) : 0.0;
        }
        for (std::size_t k = 0; k < sys.vectors; ++k) {
            const double* dX = x.data() + (k + 1) * m;
            const double* dV = dX + n;
            for (std::size_t i = 0; i < n; ++i) {
                const bool last = i + 1 == n;
                const double dl = x[i] - (i == 0 ? x0 : x[i - 1]);
                const double dr = last ? 0.0 : x[i + 1] - x[i];
                const double stretchL = dX[i] - (i == 0 ? 0.0 : dX[i - 1]);
                const double stretchR = last ? 0.0 : dX[i + 1] - dX[i];
                hl_[k * n + i] = 6.0 * c.betaLeft[i] * dl * stretchL;
                hr_[k * n + i] = 6.0 * c.betaRight[i] * dr * stretchR;
                hv_[k * n + i] = -curvature_[i] * dV[i];
            }
            fdt_[(k + 1) * m + n] = hl_[k * n] * v0;  // through dl = X_1 − X_0(τ)
        }
    }

    // LU (Thomas) of S = c² I − c B − A, the Schur complement of c I − J (see
    // rosenbrock_tridiagonal.hpp; diagonally dominant for non-negative coefficients).
    void factorise(double c, std::size_t n) {
        c_ = c;
        double prevUpper = 0.0, prevPivotInv = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double sub = -c * bSub_[i] - aSub_[i];
            const double diag = c * c - c * bDiag_[i] - aDiag_[i];
            const double sup = -c * bSup_[i] - aSup_[i];
            const double l = i > 0 ? sub * prevPivotInv : 0.0;
            const double pivot = diag - l * prevUpper;
            lower_[i] = l;
            pivotInv_[i] = 1.0 / pivot;
            upper_[i] = sup;
            prevUpper = sup;
            prevPivotInv = pivotInv_[i];
        }
    }

    // Solves (c I − J) g = r in place for one block r = [rX; rV] of n + n.
    void solveBlock(double* rX, double* rV, std::size_t n) {
        const double c = c_;
        double prev = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            double b = c * rV[i] + aDiag_[i] * rX[i];
            if (i > 0) b += aSub_[i] * rX[i - 1];
            if (i + 1 < n) b += aSup_[i] * rX[i + 1];
            b -= lower_[i] * prev;
            scratch_[i] = b;
            prev = b;
        }
        double next = 0.0;
        for (std::size_t i = n; i-- > 0;) {
            const double v = (scratch_[i] - (i + 1 < n ? upper_[i] * next : 0.0)) * pivotInv_[i];
            rV[i] = v;
            next = v;
        }
        for (std::size_t i = 0; i < n; ++i) rX[i] = (rX[i] + rV[i]) / c;
    }

    void solve(const System& sys, state_type& r) {
        const std::size_t n = sys.dynamics->size(), m = 2 * n;
        double* g0 = r.data();
        solveBlock(g0, g0 + n, n);
        for (std::size_t k = 0; k < sys.vectors; ++k) {
            double* rk = r.data() + (k + 1) * m;
            const double* hl = hl_.data() + k * n;
            const double* hr = hr_.data() + k * n;
            const double* hv = hv_.data() + k * n;
            for (std::size_t i = 0; i < n; ++i) {  // r_k += H_k g_0 (V rows only)
                double h = -(hl[i] + hr[i]) * g0[i] + hv[i] * g0[n + i];
                if (i > 0) h += hl[i] * g0[i - 1];
                if (i + 1 < n) h += hr[i] * g0[i + 1];
                rk[n + i] += h;
            }
            solveBlock(rk, rk + n, n);
        }
        double traceRow = 0.0;
        for (std::size_t i = 0; i < n; ++i) traceRow -= curvature_[i] * g0[n + i];
        double& z = r[r.size() - 1];
        z = (z + traceRow) / c_;
    }

    CorrectedRosenbrockCoefficients coef_;
    state_type dxdt_, dxdtnew_, xtmp_, g1_, g2_, g3_, g4_, g5_, fdt_;
    std::vector<double> aSub_, aDiag_, aSup_, bSub_, bDiag_, bSup_, lower_, pivotInv_, upper_;
    std::vector<double> scratch_, curvature_, hl_, hr_, hv_;
    double dV1dt_ = 0.0, c_ = 1.0;
};

}  // namespace chainlab::detail
