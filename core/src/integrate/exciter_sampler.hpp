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
        return atIndex(I);
    }
    // X_0 at τ_I for I = first .. first + count − 1 into x0[0 .. count): what operator() gives
    // at τ_I = I h (the same h), without recovering each I from its τ.
    // The rotation in locals: stores into x0 could alias the members, which would then go
    // through memory at every sample of the recurrence.
    void onGrid(std::int64_t first, std::size_t count, double* x0) {
        if (count == 0) return;
        x0[0] = atIndex(first);
        double c = c_, s = s_;
        const double cd = cd_, sd = sd_, a0 = a0_;
        for (std::size_t k = 1; k < count; ++k) {
            const std::int64_t I = first + static_cast<std::int64_t>(k);
            if (I % kAnchor == 0) {
                c_ = c, s_ = s;
                x0[k] = atIndex(I);
                c = c_, s = s_;
                continue;
            }
            const double rotated = c * cd - s * sd;
            s = s * cd + c * sd;
            c = rotated;
            x0[k] = a0 * c;
        }
        c_ = c, s_ = s;
        next_ = first + static_cast<std::int64_t>(count);
    }

  private:
    static constexpr std::int64_t kAnchor = 64;
    double atIndex(std::int64_t I) {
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
