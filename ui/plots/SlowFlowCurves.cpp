#include "SlowFlowCurves.hpp"

#include <algorithm>
#include <cmath>

#include "chainlab/model/averaging.hpp"

namespace chainlab::ui {

namespace {

double wrappedPhase(double phase) {
    const double w = std::remainder(phase, 2.0 * M_PI);
    return w <= -M_PI ? w + 2.0 * M_PI : w;
}

// Keeps the points at even positions.
void keepEveryOther(QVector<double>& v) {
    qsizetype kept = 0;
    for (qsizetype j = 0; j < v.size(); j += 2) v[kept++] = v[j];
    v.resize(kept);
}

}  // namespace

void SlowFlowCurves::clear() {
    started_ = false;
    chosen_.clear();
    curves_.clear();
}

void SlowFlowCurves::start(const TraceStore& store, const std::vector<std::size_t>& chosen,
                           double Omega, double phase0) {
    started_ = true;
    chosen_ = chosen;
    curves_.assign(chosen.size(), {});
    cursors_.assign(chosen.size(), 0);
    Omega_ = Omega;
    phase0_ = phase0;
    n_ = store.n();
    slowSeen_ = store.slowSamples();
    slowStart_ = slowSeen_ > 0 ? store.slowTau(0) : 0.0;
    // The strides a long history already calls for, so that starting over on it costs
    // O(maxPoints) and not a pass over every sample.
    const std::size_t shown = store.slowUpperBound(store.lastTau());
    stride_ = 1;
    while (shown / stride_ > maxPoints_) stride_ *= 2;
    next_ = 0;
    step_ = store.gridStep() > 0.0 ? store.gridStep() : 1.0;
    const double range = store.empty() ? 0.0 : store.lastTau() - slowStart_;
    while (range / step_ > static_cast<double>(maxPoints_)) step_ *= 2.0;
    nextStep_ = 0;
}

void SlowFlowCurves::update(const TraceStore& store, const std::vector<std::size_t>& chosen,
                            double Omega, double phase0) {
    const std::size_t held = store.slowSamples();
    const bool another = !started_ || chosen != chosen_ || Omega != Omega_ || phase0 != phase0_ ||
                         store.n() != n_ || held < slowSeen_ ||
                         (held > 0 && store.slowTau(0) != slowStart_);
    if (another) start(store, chosen, Omega, phase0);
    slowSeen_ = held;
    if (held == 0 || store.empty()) return;
    extendSlowFlow(store, store.slowUpperBound(store.lastTau()));
    extendError(store, std::min(store.lastTau(), store.slowTau(held - 1)));
}

void SlowFlowCurves::extendSlowFlow(const TraceStore& store, std::size_t shown) {
    while (next_ < shown) {
        const std::size_t room =
            maxPoints_ + 1 - static_cast<std::size_t>(curves_.empty() ? 0 : curves_[0].t.size());
        const std::size_t end = std::min(shown, next_ + room * stride_);
        store.forEachSlowSample(next_, end, stride_,
                                [&](double tau, const double* amplitude, const double* phase) {
                                    for (std::size_t k = 0; k < chosen_.size(); ++k) {
                                        const std::size_t i = chosen_[k];
                                        Curve& c = curves_[k];
                                        c.t.push_back(tau);
                                        c.a.push_back(amplitude[i - 1]);
                                        const double before = i > 1 ? phase[i - 2] : 0.0;
                                        c.theta.push_back(wrappedPhase(phase[i - 1] - before));
                                    }
                                });
        next_ += (end - next_ + stride_ - 1) / stride_ * stride_;
        if (!curves_.empty() && static_cast<std::size_t>(curves_[0].t.size()) > maxPoints_) {
            for (Curve& c : curves_) {
                keepEveryOther(c.t);
                keepEveryOther(c.a);
                keepEveryOther(c.theta);
            }
            stride_ *= 2;
            next_ = (next_ + stride_ - 1) / stride_ * stride_;
        }
    }
}

void SlowFlowCurves::extendError(const TraceStore& store, double until) {
    double tau = 0.0, x0 = 0.0;
    std::vector<double> X, V;
    while (slowStart_ + static_cast<double>(nextStep_) * step_ <= until) {
        const double wanted = slowStart_ + static_cast<double>(nextStep_) * step_;
        ++nextStep_;
        if (!store.sampleNear(wanted, tau, x0, X, V)) break;
        // A decimated stretch of the history answers several times with one sample.
        if (!curves_.empty() && !curves_[0].errorT.isEmpty() && tau <= curves_[0].errorT.back())
            continue;
        for (std::size_t k = 0; k < chosen_.size(); ++k) {
            const std::size_t i = chosen_[k];
            double a = 0.0, phi = 0.0;
            if (!store.slowFlowAt(tau, i, a, phi, &cursors_[k])) continue;
            curves_[k].errorT.push_back(tau);
            curves_[k].error.push_back(X[i - 1] -
                                       reconstructedPosition(a, phi + phase0_, Omega_, tau));
        }
        if (!curves_.empty() && static_cast<std::size_t>(curves_[0].errorT.size()) > maxPoints_) {
            for (Curve& c : curves_) {
                keepEveryOther(c.errorT);
                keepEveryOther(c.error);
            }
            step_ *= 2.0;
            nextStep_ = (nextStep_ + 1) / 2;
        }
    }
}

}  // namespace chainlab::ui
