// The full right-hand side of the equations of motion, Eq. 7 with the friction of Eq. 43,
// written as a first-order system y = [X_1..X_n, V_1..V_n], V_i = dX_i/dτ:
//   X_i' = V_i
//   V_i' = −ω_i² X_i + α_{i,i-1} X_{i-1} + α_{i,i+1} X_{i+1}
//          − β_{i,i-1}(X_i − X_{i-1})³ + β_{i,i+1}(X_{i+1} − X_i)³
//          − γ_{i,i-1}(V_i − V_{i-1}) + γ_{i,i+1}(V_{i+1} − V_i) − (2μ/π) arctan(η V_i)
// with X_0 = a0 cos(Ωτ + phase) imposed. O(n), allocation-free; the analytic Jacobian has the
// block structure [[0, I], [∂V'/∂X, ∂V'/∂V]] with tridiagonal lower blocks.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "chainlab/model/model.hpp"

namespace chainlab {

class ChainDynamics {
  public:
    ChainDynamics(const Chain& chain, const Excitation& excitation, const Friction& friction);

    std::size_t size() const { return chain_.size(); }
    std::size_t stateSize() const { return 2 * chain_.size(); }
    const Chain& chain() const { return chain_; }
    const Excitation& excitation() const { return excitation_; }
    const Friction& friction() const { return friction_; }

    double exciterPosition(double tau) const {
        return excitation_.a0 * std::cos(excitation_.Omega * tau + excitation_.phase);
    }
    double exciterVelocity(double tau) const {
        return -excitation_.a0 * excitation_.Omega *
               std::sin(excitation_.Omega * tau + excitation_.phase);
    }

    // dydt = f(y, τ); y and dydt hold stateSize() doubles and may not alias.
    void rhs(const double* y, double* dydt, double tau) const;

    // Accelerations V_i' at given X, V (used by the averaging checks and energy balance).
    void accelerations(const double* X, const double* V, double tau, double* acceleration) const;

    // J = ∂f/∂y (row-major, stateSize()² entries, fully written) and ∂f/∂τ.
    void jacobian(const double* y, double tau, double* J, double* dfdt) const;

    // Odeint system interface: (const state&, state&, t) for any contiguous state.
    template <class State>
    void operator()(const State& y, State& dydt, double tau) const {
        rhs(&y[0], &dydt[0], tau);
    }

    std::uint64_t rhsEvaluations() const { return rhsEvaluations_; }
    std::uint64_t jacobianEvaluations() const { return jacobianEvaluations_; }

  private:
    Chain chain_;
    Excitation excitation_;
    Friction friction_;
    mutable std::uint64_t rhsEvaluations_ = 0;
    mutable std::uint64_t jacobianEvaluations_ = 0;
};

// −(2μ/π) arctan(η v): the smoothed Coulomb law of Eq. 43.
inline double smoothedFriction(double mu, double eta, double velocity) {
    return -(2.0 * mu / M_PI) * std::atan(eta * velocity);
}

}  // namespace chainlab
