// Internal: the exciter X_0 on the sampling grid, shared by the Simulator and the lane batches
// so that both deliver the same X_0 bit for bit.
#pragma once

#include <cmath>
#include <cstdint>

#include "chainlab/model/model.hpp"

namespace chainlab::detail {

// X_0 = a0 cos(Ωτ_I + φ) on the grid τ_I = I h by a rotation recurrence anchored with libm at
// every I that is a multiple of kAnchor (drift < 1e-14 relative): the value depends on I only,
// so runs that start sampling at different I give identical X_0.
class ExciterSampler {
  public:
    ExciterSampler() = default;
    ExciterSampler(const Excitation& e, double h)
        : a0_(e.a0),
          Omega_(e.Omega),
          phase_(e.phase),
          h_(h),
          cd_(std::cos(e.Omega * h)),
          sd_(std::sin(e.Omega * h)) {}
    double operator()(double tau) {
        const auto I = static_cast<std::int64_t>(std::llround(tau / h_));
        if (std::fabs(tau - static_cast<double>(I) * h_) > 1e-9 * h_) {  // off the grid
            next_ = -1;
            return a0_ * std::cos(Omega_ * tau + phase_);
        }
        if (I != next_ || I % kAnchor == 0) {
            const std::int64_t anchor = I - I % kAnchor;
            const double psi = Omega_ * (static_cast<double>(anchor) * h_) + phase_;
            c_ = std::cos(psi);
            s_ = std::sin(psi);
            for (std::int64_t k = anchor; k < I; ++k) rotate();
        } else {
            rotate();
        }
        next_ = I + 1;
        return a0_ * c_;
    }

  private:
    static constexpr std::int64_t kAnchor = 64;
    void rotate() {
        const double c = c_ * cd_ - s_ * sd_;
        s_ = s_ * cd_ + c_ * sd_;
        c_ = c;
    }
    double a0_ = 0.0, Omega_ = 1.0, phase_ = 0.0, h_ = 1.0, cd_ = 1.0, sd_ = 0.0;
    double c_ = 1.0, s_ = 0.0;
    std::int64_t next_ = -1;
};

}  // namespace chainlab::detail
