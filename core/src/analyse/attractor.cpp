#include "chainlab/analyse/attractor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace chainlab {

std::vector<Problem> validateAttractorSettings(const AttractorSettings& s) {
    std::vector<Problem> problems;
    if (s.maxPeriods < 4 || s.maxPeriods > 10000000) {
        problems.push_back(
            {"max_periods", "must be between 4 and 1e7 (is " + std::to_string(s.maxPeriods) + ")"});
    }
    if (s.checkEvery < 1) problems.push_back({"check_every", "must be at least 1"});
    if (s.maxCycle < 1 || s.maxCycle > 64) {
        problems.push_back({"max_cycle", "must be between 1 and 64"});
    }
    if (s.points < 4 || s.points < 2 * s.maxCycle || s.points > 100000) {
        problems.push_back({"points", "must be at least 4 and twice max_cycle (at most 1e5)"});
    } else if (s.maxPeriods >= 4 && s.points > s.maxPeriods) {
        problems.push_back({"points", "must not exceed max_periods"});
    }
    if (!(s.settleTolerance > 0.0 && s.settleTolerance < 1.0)) {
        problems.push_back({"settle_tolerance", "must be in (0, 1)"});
    }
    if (!(s.matchTolerance > 0.0 && s.matchTolerance < 10.0)) {
        problems.push_back({"match_tolerance", "must be in (0, 10)"});
    }
    if (!(s.divergenceBound > 0.0) || !std::isfinite(s.divergenceBound)) {
        problems.push_back({"divergence_bound", "must be a positive number"});
    }
    if (!(s.extrapolationTolerance >= 0.0 && s.extrapolationTolerance < 1.0)) {
        problems.push_back({"extrapolation_tolerance", "must be in [0, 1) (0: off)"});
    }
    if (!(s.recurrenceRadius >= 0.0 && s.recurrenceRadius <= 10.0)) {
        problems.push_back({"recurrence_radius", "must be in [0, 10] (0: off)"});
    }
    if (s.recurrencePeriods < 1 || s.recurrencePeriods > 100000) {
        problems.push_back({"recurrence_periods", "must be between 1 and 1e5"});
    }
    if (!(s.linearityTolerance > 0.0 && s.linearityTolerance < 1.0)) {
        problems.push_back({"linearity_tolerance", "must be in (0, 1)"});
    }
    if (s.scoutStride < 0 || s.scoutStride > 1000000) {
        problems.push_back({"scout_stride", "must be between 0 and 1e6 (< 2: no recurrence)"});
    }
    return problems;
}

const char* attractorKindName(AttractorKind kind) {
    switch (kind) {
        case AttractorKind::Periodic:
            return "periodic";
        case AttractorKind::NotSettled:
            return "not settled";
        case AttractorKind::Diverged:
            return "diverged";
    }
    return "not settled";
}

AttractorTracker::AttractorTracker(std::size_t n, double Omega, double a0,
                                   const AttractorSettings& settings,
                                   const std::vector<KnownAttractor>* known)
    : n_(n),
      Omega_(Omega),
      a0_(a0),
      settings_(settings),
      known_(known != nullptr && !known->empty() && settings.recurrenceRadius > 0.0 ? known
                                                                                    : nullptr) {}

bool AttractorTracker::add(std::int64_t k, const double* state) {
    if (k <= last_) {  // the run started over
        decided_ = false;
        verdict_ = RunAttractor();
        extrapolated_.clear();
        extrapolatedAt_ = 0;
        agreements_ = 0;
        recurrences_.clear();
    }
    const std::int64_t previous = last_;
    last_ = k;
    if (decided_) return true;
    const auto points = static_cast<std::int64_t>(settings_.points);
    // Held while the run goes on only: a map has many more cells than running ones.
    if (ring_.empty()) ring_.assign(static_cast<std::size_t>(points) * 2 * n_, 0.0);
    double* slot = ring_.data() + static_cast<std::size_t>(k % points) * 2 * n_;
    bool bounded = true;
    for (std::size_t i = 0; i < 2 * n_; ++i) {
        slot[i] = state[i];
        const double value = i < n_ ? state[i] : state[i] / Omega_;
        bounded = bounded && std::fabs(value) <= settings_.divergenceBound;
    }
    if (!bounded) {
        verdict_.kind = AttractorKind::Diverged;
        verdict_.settledAt = k;
        verdict_.detail = "left the divergence bound";
        decided_ = true;
    } else if (known_ != nullptr && k >= 2 && previous == k - 1 && recur(k, state)) {
        decided_ = true;
    } else if (k >= points && k % settings_.checkEvery == 0) {
        decided_ = classifyLast();
    }
    if (decided_) std::vector<double>().swap(ring_);
    return decided_;
}

// The last `points` states in order; periodic within the settle tolerance: settled.
bool AttractorTracker::classifyLast() {
    const auto points = static_cast<std::size_t>(settings_.points);
    const std::size_t width = 2 * n_;
    std::vector<double> ordered(points * width);
    for (std::size_t j = 0; j < points; ++j) {
        const std::int64_t k = last_ - static_cast<std::int64_t>(points - 1 - j);
        const double* from = ring_.data() + static_cast<std::size_t>(k % settings_.points) * width;
        std::copy(from, from + width, ordered.begin() + static_cast<std::ptrdiff_t>(j * width));
    }
    SectionPoints section;
    section.n = n_;
    section.Omega = Omega_;
    section.a0 = a0_;
    section.count = points;
    section.states = ordered.data();
    ClassificationSettings classification;
    classification.maxPeriod = settings_.maxCycle;
    classification.tolerance = settings_.settleTolerance;
    const ResponseClassification c = classifyResponse(section, classification);
    verdict_.settledAt = last_;
    verdict_.scale = c.scale;
    if (c.kind != ResponseKind::Periodic) {
        verdict_.kind = AttractorKind::NotSettled;
        verdict_.detail = responseKindName(c.kind);
        return settings_.extrapolationTolerance > 0.0 && extrapolate(ordered, c.scale);
    }
    verdict_.kind = AttractorKind::Periodic;
    verdict_.period = c.period;
    verdict_.detail.clear();
    const auto p = static_cast<std::size_t>(c.period);
    verdict_.cycle.assign(ordered.end() - static_cast<std::ptrdiff_t>(p * width), ordered.end());
    return true;
}

namespace {

// Minimal polynomial extrapolation (Cabay & Jackson; Sidi): for points z_k of a linear
// contraction z_{k+1} − z* = J (z_k − z*), the differences u_k = z_{k+1} − z_k obey
// Σ_j c_j u_{k+j} = 0 with the coefficients of J's minimal polynomial (c_m = 1), and
// z* = Σ_j c_j z_{k+j} / Σ_j c_j. The c_j by least squares over `rows` shifts; m ≤ 2n modes.
bool minimalPolynomialExtrapolation(const std::vector<double>& points, std::size_t width,
                                    std::vector<double>& limit) {
    const std::size_t count = points.size() / width;
    const std::size_t m = std::min<std::size_t>(width, 6);
    const std::size_t rows = std::max<std::size_t>(m, 4);
    if (count < m + rows + 1) return false;
    const std::size_t first = count - (m + rows + 1);  // the oldest point used
    const auto z = [&](std::size_t k, std::size_t i) { return points[(first + k) * width + i]; };
    Eigen::MatrixXd A(static_cast<Eigen::Index>(rows * width), static_cast<Eigen::Index>(m));
    Eigen::VectorXd b(static_cast<Eigen::Index>(rows * width));
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t i = 0; i < width; ++i) {
            const auto row = static_cast<Eigen::Index>(r * width + i);
            for (std::size_t j = 0; j < m; ++j) {
                A(row, static_cast<Eigen::Index>(j)) = z(r + j + 1, i) - z(r + j, i);
            }
            b(row) = -(z(r + m + 1, i) - z(r + m, i));
        }
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
    double sum = 1.0;
    for (Eigen::Index j = 0; j < c.size(); ++j) sum += c(j);
    if (!std::isfinite(sum) || std::fabs(sum) < 1e-12) return false;
    // The last m + 1 points, weighted.
    limit.assign(width, 0.0);
    for (std::size_t j = 0; j <= m; ++j) {
        const double w = (j < m ? c(static_cast<Eigen::Index>(j)) : 1.0) / sum;
        for (std::size_t i = 0; i < width; ++i) limit[i] += w * z(rows + j, i);
    }
    for (double v : limit) {
        if (!std::isfinite(v)) return false;
    }
    return true;
}

}  // namespace

// Chains up to this many oscillators keep the recurrence's deviations on the stack.
constexpr std::size_t kMaxRecurrenceWidth = 8;

// Over the classified points, the last third's distance from the extrapolated fixed point is
// at most this fraction of the first third's.
constexpr double kClosingFactor = 0.9;

// The extrapolated fixed point agreeing with the last two checks' within the tolerance:
// settled on it (period 1).
bool AttractorTracker::extrapolate(const std::vector<double>& ordered, double scale) {
    if (last_ == extrapolatedAt_) return false;  // this check was counted
    std::vector<double> limit;
    if (!minimalPolynomialExtrapolation(ordered, 2 * n_, limit)) {
        agreements_ = 0;
        extrapolated_.clear();
        return false;
    }
    double moved = extrapolated_.empty() ? INFINITY : 0.0;
    for (std::size_t i = 0; i < n_ && !extrapolated_.empty(); ++i) {
        moved = std::max(moved, std::fabs(limit[i] - extrapolated_[i]));
        moved = std::max(moved, std::fabs(limit[n_ + i] - extrapolated_[n_ + i]) / Omega_);
    }
    // The points must close in on it: around a torus (quasi-periodic) or a centre the
    // extrapolation also finds a fixed point, but the points keep their distance.
    const std::size_t count = ordered.size() / (2 * n_), third = count / 3;
    double early = 0.0, late = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
        double d = 0.0;
        for (std::size_t i = 0; i < n_; ++i) {
            d = std::max(d, std::fabs(ordered[j * 2 * n_ + i] - limit[i]));
            d = std::max(d, std::fabs(ordered[j * 2 * n_ + n_ + i] - limit[n_ + i]) / Omega_);
        }
        if (j < third) early += d;
        if (j >= count - third) late += d;
    }
    const bool closing = late <= kClosingFactor * early;
    agreements_ =
        closing && moved <= settings_.extrapolationTolerance * scale ? agreements_ + 1 : 0;
    extrapolated_ = limit;
    extrapolatedAt_ = last_;
    if (agreements_ < 2) return false;
    verdict_.kind = AttractorKind::Periodic;
    verdict_.period = 1;
    verdict_.cycle = limit;
    verdict_.detail = "extrapolated";
    return true;
}

// The point k against each known orbit: near it and on its linearisation for
// recurrencePeriods periods in a row settles the run on it (AttractorSettings).
bool AttractorTracker::recur(std::int64_t k, const double* state) {
    const std::size_t width = 2 * n_;
    const auto points = static_cast<std::int64_t>(settings_.points);
    const double* before = ring_.data() + static_cast<std::size_t>((k - 1) % points) * width;
    const auto norm = [&](const double* v) {
        double d = 0.0;
        for (std::size_t i = 0; i < n_; ++i) {
            d = std::max(d, std::fabs(v[i]));
            d = std::max(d, std::fabs(v[n_ + i]) / Omega_);
        }
        return d;
    };
    recurrences_.resize(known_->size(), 0);
    double e[2 * kMaxRecurrenceWidth], e0[2 * kMaxRecurrenceWidth];
    std::vector<double> heapE, heapE0;
    double* now = e;
    double* then = e0;
    if (width > 2 * kMaxRecurrenceWidth) {
        heapE.resize(width);
        heapE0.resize(width);
        now = heapE.data();
        then = heapE0.data();
    }
    for (std::size_t a = 0; a < known_->size(); ++a) {
        const KnownAttractor& orbit = (*known_)[a];
        int& run = recurrences_[a];
        for (std::size_t i = 0; i < width; ++i) {
            now[i] = state[i] - orbit.state[i];
            then[i] = before[i] - orbit.state[i];
        }
        const double distance = norm(now), distanceBefore = norm(then);
        bool linear = distance <= settings_.recurrenceRadius * orbit.scale;
        if (linear) {
            // now − J then, in place of now.
            for (std::size_t i = 0; i < width; ++i) {
                const double* row = orbit.monodromy.data() + i * width;
                double predicted = 0.0;
                for (std::size_t j = 0; j < width; ++j) predicted += row[j] * then[j];
                now[i] -= predicted;
            }
            linear = norm(now) <= settings_.linearityTolerance * distanceBefore;
        }
        run = linear ? run + 1 : 0;
        if (run >= settings_.recurrencePeriods) {
            verdict_.kind = AttractorKind::Periodic;
            verdict_.period = 1;
            verdict_.cycle = orbit.cycle;
            verdict_.scale = orbit.scale;
            verdict_.settledAt = k;
            verdict_.detail = "recurrence";
            return true;
        }
    }
    return false;
}

RunAttractor AttractorTracker::finish(const BatchResult& result) {
    if (result.outcome.status == RunStatus::Failed) {
        verdict_ = RunAttractor();
        verdict_.kind = AttractorKind::Diverged;
        verdict_.settledAt = last_;
        verdict_.detail = result.outcome.message;
        return verdict_;
    }
    if (!decided_ && result.outcome.status == RunStatus::Finished &&
        result.endState.size() == 2 * n_) {
        // The end state at τ_end = maxPeriods T is the last point.
        const std::int64_t end = std::max<std::int64_t>(last_ + 1, settings_.maxPeriods);
        decided_ = add(end, result.endState.data());
        if (!decided_ && end >= settings_.points) decided_ = classifyLast();
        if (!decided_) {
            decided_ = true;  // the last classification stands: not settled
            if (verdict_.detail.empty()) verdict_.detail = "too few periods";
            verdict_.kind = AttractorKind::NotSettled;
        }
    }
    return verdict_;
}

Scenario attractorRunScenario(const Scenario& scenario, const AttractorSettings& settings) {
    Scenario run = scenario;
    run.run.tauEnd = static_cast<double>(settings.maxPeriods) * scenario.excitation.period();
    run.analysis.windowPeriods = 1;
    return run;
}

namespace {

double pointDistance(const double* a, const double* b, std::size_t n, double Omega) {
    double d = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        d = std::max(d, std::fabs(a[i] - b[i]));
        d = std::max(d, std::fabs(a[n + i] - b[n + i]) / Omega);
    }
    return d;
}

}  // namespace

double cycleDistance(const RunAttractor& a, const RunAttractor& b, std::size_t n, double Omega) {
    const auto p = static_cast<std::size_t>(a.period);
    if (a.period != b.period || p == 0 || a.cycle.size() != p * 2 * n ||
        b.cycle.size() != p * 2 * n) {
        return std::numeric_limits<double>::infinity();
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t shift = 0; shift < p; ++shift) {
        double worst = 0.0;
        for (std::size_t j = 0; j < p && worst < best; ++j) {
            worst = std::max(worst,
                             pointDistance(a.cycle.data() + j * 2 * n,
                                           b.cycle.data() + ((j + shift) % p) * 2 * n, n, Omega));
        }
        best = std::min(best, worst);
    }
    const double scale = std::max({a.scale, b.scale, 1e-300});
    return best / scale;
}

AttractorCatalogue catalogueAttractors(const std::vector<RunAttractor>& runs,
                                       const std::vector<char>& cancelled, std::size_t n,
                                       double Omega, double matchTolerance) {
    AttractorCatalogue catalogue;
    std::vector<RunAttractor> representatives;
    Attractor notSettled, diverged;
    notSettled.id = kNotSettledId;
    notSettled.label = "not settled";
    notSettled.kind = AttractorKind::NotSettled;
    diverged.id = kDivergedId;
    diverged.label = "diverged";
    diverged.kind = AttractorKind::Diverged;
    catalogue.runIds.assign(runs.size(), kCancelledId);
    std::size_t ended = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        if (r < cancelled.size() && cancelled[r]) continue;
        ++ended;
        const RunAttractor& run = runs[r];
        if (run.kind != AttractorKind::Periodic) {
            Attractor& c = run.kind == AttractorKind::Diverged ? diverged : notSettled;
            if (c.cells++ == 0) c.firstRun = r;
            catalogue.runIds[r] = c.id;
            continue;
        }
        int id = -1;
        for (std::size_t a = 0; a < representatives.size() && id < 0; ++a) {
            if (cycleDistance(run, representatives[a], n, Omega) <= matchTolerance) {
                id = static_cast<int>(a);
            }
        }
        if (id < 0) {
            id = static_cast<int>(representatives.size());
            representatives.push_back(run);
            Attractor a;
            a.id = id;
            a.label = "A" + std::to_string(id + 1);
            a.period = run.period;
            a.cycle = run.cycle;
            a.scale = run.scale;
            a.firstRun = r;
            catalogue.attractors.push_back(a);
        }
        ++catalogue.attractors[static_cast<std::size_t>(id)].cells;
        catalogue.runIds[r] = id;
    }
    catalogue.attractors.push_back(notSettled);
    catalogue.attractors.push_back(diverged);
    for (Attractor& a : catalogue.attractors) {
        a.fraction = ended > 0 ? static_cast<double>(a.cells) / static_cast<double>(ended) : 0.0;
    }
    return catalogue;
}

void measureAttractorAmplitudes(std::vector<Attractor>& attractors, const Scenario& scenario,
                                int threads) {
    std::vector<Scenario> runs;
    std::vector<std::size_t> which;
    const std::size_t n = scenario.size();
    for (std::size_t a = 0; a < attractors.size(); ++a) {
        const Attractor& attractor = attractors[a];
        if (attractor.kind != AttractorKind::Periodic || attractor.cycle.size() < 2 * n) continue;
        Scenario s = scenario;
        const bool onOrbit = attractor.orbit.matched && attractor.orbit.state.size() == 2 * n;
        const std::vector<double>& start = onOrbit ? attractor.orbit.state : attractor.cycle;
        s.initialX.assign(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(n));
        s.initialV.assign(start.begin() + static_cast<std::ptrdiff_t>(n),
                          start.begin() + static_cast<std::ptrdiff_t>(2 * n));
        // Whole cycles, at least 8 periods, in the window.
        const int cycles = std::max(1, (8 + attractor.period - 1) / attractor.period);
        s.analysis.windowPeriods = cycles * attractor.period;
        s.run.tauEnd = static_cast<double>(s.analysis.windowPeriods + 2) * s.excitation.period();
        runs.push_back(s);
        which.push_back(a);
    }
    const std::vector<BatchResult> results = runBatch(runs, threads);
    for (std::size_t r = 0; r < results.size(); ++r) {
        Attractor& attractor = attractors[which[r]];
        attractor.amplitude.clear();
        attractor.harmonicAmplitude.clear();
        if (results[r].outcome.status != RunStatus::Finished || !results[r].summary.valid) continue;
        for (const OscillatorSummary& o : results[r].summary.oscillators) {
            attractor.amplitude.push_back(o.amplitude);
            attractor.harmonicAmplitude.push_back(o.harmonicAmplitude);
        }
    }
}

}  // namespace chainlab
