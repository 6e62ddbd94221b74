// Internal: the Rosenbrock coefficients of odeint's rosenbrock4 with Boost 1.74's misprint
// corrected. odeint prints d4 = +0.0362; Hairer & Wanner's RODAS (rodas.f, ROCOE, METH = 1)
// has D4 = −0.0362. The d_i multiply ∂f/∂τ, so the error only shows on non-autonomous systems
// such as this forced chain: with +0.0362 a forced linear oscillator needs ~50× more steps at
// rtol 1e-10 and converges to the wrong solution (order ~1); with −0.0362 it is 4th order.
// The test Simulator.ImplicitAndExplicitMethodsAgreeOnASmoothProblem guards this.
#pragma once

#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>

namespace chainlab::detail {

struct CorrectedRosenbrockCoefficients
    : boost::numeric::odeint::default_rosenbrock_coefficients<double> {
    // Shadows the base's d4; rosenbrock4 reads m_coef.d4 through this type.
    const double d4 = -0.3620000000000023e-01;
};

}  // namespace chainlab::detail
