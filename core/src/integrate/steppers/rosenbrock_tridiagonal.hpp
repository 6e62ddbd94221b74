// Internal: odeint's rosenbrock4 (the 4(3) L-stable method with odeint's default coefficients
// and its 3rd-order dense output) for the chain, with the linear algebra of its structure.
// J = [[0, I], [A, B]] with tridiagonal A = ∂V'/∂X, B = ∂V'/∂V, so the stage matrix
// M = I/(γh) − J reduces, by eliminating the X block (Schur complement), to the tridiagonal
// S = c² I − c B − A, c = 1/(γh): one O(n) factorisation per step and O(n) per stage instead
// of the dense O(n³) LU of odeint's version. The class has rosenbrock4's stepper interface, so
// odeint's own rosenbrock4_controller and rosenbrock4_dense_output drive it unchanged.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>
#include <boost/numeric/odeint/util/resizer.hpp>
#include <boost/numeric/odeint/util/state_wrapper.hpp>

#include "integrate/rosenbrock_coefficients.hpp"
#include "integrate/steppers/chain_kernel.hpp"

namespace chainlab::detail {

class TridiagonalRosenbrock4 {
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

    // The system: the kernel (right-hand side and tridiagonal Jacobian) and evaluation counters.
    struct System {
        const ChainKernel* kernel;
        std::uint64_t* rhsCount;
        std::uint64_t* jacobianCount;
    };

    order_type order() const { return stepper_order; }

    void do_step(const System& sys, const state_type& x, double t, state_type& xout, double dt,
                 state_type& xerr) {
        const auto& co = coef_;
        const std::size_t m = x.size(), n = m / 2;
        resize(m);
        const ChainKernel& k = *sys.kernel;
        k.rhs<0>(x.data(), dxdt_.data(), t);
        k.jacobian(x.data(), t, aSub_.data(), aDiag_.data(), aSup_.data(), bSub_.data(),
                   bDiag_.data(), bSup_.data(), dV1dt_);
        *sys.rhsCount += 1;
        *sys.jacobianCount += 1;
        factorise(1.0 / (co.gamma * dt), n);
        auto fdt = [&](std::size_t i) { return i == n ? dV1dt_ : 0.0; };  // ∂f/∂τ
        for (std::size_t i = 0; i < m; ++i) g1_[i] = dxdt_[i] + dt * co.d1 * fdt(i);
        solve(g1_, n);

        for (std::size_t i = 0; i < m; ++i) xtmp_[i] = x[i] + co.a21 * g1_[i];
        evaluate(sys, xtmp_, t + co.c2 * dt);
        for (std::size_t i = 0; i < m; ++i)
            g2_[i] = dxdtnew_[i] + dt * co.d2 * fdt(i) + co.c21 * g1_[i] / dt;
        solve(g2_, n);

        for (std::size_t i = 0; i < m; ++i) xtmp_[i] = x[i] + co.a31 * g1_[i] + co.a32 * g2_[i];
        evaluate(sys, xtmp_, t + co.c3 * dt);
        for (std::size_t i = 0; i < m; ++i)
            g3_[i] = dxdtnew_[i] + dt * co.d3 * fdt(i) + (co.c31 * g1_[i] + co.c32 * g2_[i]) / dt;
        solve(g3_, n);

        for (std::size_t i = 0; i < m; ++i)
            xtmp_[i] = x[i] + co.a41 * g1_[i] + co.a42 * g2_[i] + co.a43 * g3_[i];
        evaluate(sys, xtmp_, t + co.c4 * dt);
        for (std::size_t i = 0; i < m; ++i)
            g4_[i] = dxdtnew_[i] + dt * co.d4 * fdt(i) +
                     (co.c41 * g1_[i] + co.c42 * g2_[i] + co.c43 * g3_[i]) / dt;
        solve(g4_, n);

        for (std::size_t i = 0; i < m; ++i)
            xtmp_[i] = x[i] + co.a51 * g1_[i] + co.a52 * g2_[i] + co.a53 * g3_[i] + co.a54 * g4_[i];
        evaluate(sys, xtmp_, t + dt);
        for (std::size_t i = 0; i < m; ++i)
            g5_[i] = dxdtnew_[i] +
                     (co.c51 * g1_[i] + co.c52 * g2_[i] + co.c53 * g3_[i] + co.c54 * g4_[i]) / dt;
        solve(g5_, n);

        for (std::size_t i = 0; i < m; ++i) xtmp_[i] += g5_[i];
        evaluate(sys, xtmp_, t + dt);
        for (std::size_t i = 0; i < m; ++i)
            xerr[i] = dxdtnew_[i] + (co.c61 * g1_[i] + co.c62 * g2_[i] + co.c63 * g3_[i] +
                                     co.c64 * g4_[i] + co.c65 * g5_[i]) /
                                        dt;
        solve(xerr, n);
        for (std::size_t i = 0; i < m; ++i) xout[i] = xtmp_[i] + xerr[i];
    }

    void prepare_dense_output() {
        const auto& co = coef_;
        for (std::size_t i = 0; i < g1_.size(); ++i) {
            cont3_[i] = co.d21 * g1_[i] + co.d22 * g2_[i] + co.d23 * g3_[i] + co.d24 * g4_[i] +
                        co.d25 * g5_[i];
            cont4_[i] = co.d31 * g1_[i] + co.d32 * g2_[i] + co.d33 * g3_[i] + co.d34 * g4_[i] +
                        co.d35 * g5_[i];
        }
    }

    void calc_state(double t, state_type& x, const state_type& xOld, double tOld,
                    const state_type& xNew, double tNew) const {
        const double s = (t - tOld) / (tNew - tOld), s1 = 1.0 - s;
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = xOld[i] * s1 + s * (xNew[i] + s1 * (cont3_[i] + s * cont4_[i]));
    }

    template <class StateType>
    void adjust_size(const StateType& x) {
        resize(x.size());
    }

  private:
    void evaluate(const System& sys, const state_type& y, double t) {
        sys.kernel->rhs<0>(y.data(), dxdtnew_.data(), t);
        *sys.rhsCount += 1;
    }

    void resize(std::size_t m) {
        if (g1_.size() == m) return;
        for (auto* v : {&dxdt_, &dxdtnew_, &xtmp_, &g1_, &g2_, &g3_, &g4_, &g5_, &cont3_, &cont4_})
            v->assign(m, 0.0);
        const std::size_t n = m / 2;
        for (auto* v : {&aSub_, &aDiag_, &aSup_, &bSub_, &bDiag_, &bSup_, &lower_, &pivotInv_,
                        &upper_, &cont4Scratch_})
            v->assign(n, 0.0);
    }

    // LU (Thomas) of S = c² I − c B − A. S is strictly diagonally dominant for non-negative
    // chain coefficients (validate() enforces them), so no pivoting is needed.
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

    // Solves M g = r in place (r = [rX; rV]): c gX − gV = rX, −A gX + (c − B) gV = rV gives
    // S gV = c rV + A rX and gX = (rX + gV)/c.
    void solve(state_type& r, std::size_t n) {
        double* rX = r.data();
        double* rV = r.data() + n;
        const double c = c_;
        // right-hand side c rV + A rX, then forward substitution
        double prev = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            double b = c * rV[i] + aDiag_[i] * rX[i];
            if (i > 0) b += aSub_[i] * rX[i - 1];
            if (i + 1 < n) b += aSup_[i] * rX[i + 1];
            b -= lower_[i] * prev;
            xtmpSolve(i) = b;
            prev = b;
        }
        // back substitution into rV
        double next = 0.0;
        for (std::size_t i = n; i-- > 0;) {
            const double v = (xtmpSolve(i) - (i + 1 < n ? upper_[i] * next : 0.0)) * pivotInv_[i];
            rV[i] = v;
            next = v;
        }
        for (std::size_t i = 0; i < n; ++i) rX[i] = (rX[i] + rV[i]) / c;
    }
    double& xtmpSolve(std::size_t i) { return cont4Scratch_[i]; }

    CorrectedRosenbrockCoefficients coef_;  // odeint's d4 has the wrong sign (see there)
    state_type dxdt_, dxdtnew_, xtmp_, g1_, g2_, g3_, g4_, g5_, cont3_, cont4_;
    std::vector<double> aSub_, aDiag_, aSup_, bSub_, bDiag_, bSup_, lower_, pivotInv_, upper_;
    std::vector<double> cont4Scratch_;
    double dV1dt_ = 0.0, c_ = 1.0;
};

}  // namespace chainlab::detail
