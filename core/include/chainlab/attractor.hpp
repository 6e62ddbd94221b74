// Which attractor a run of the forced chain (Eq. 7) settles on, from its stroboscopic points
// (one state [X_1..X_n, V_1..V_n] per forcing period T = 2π/Ω, section.hpp): every few periods
// the last points are classified (response.hpp); once they are period-p within the settle
// tolerance the run has settled on a p-cycle of the section, which is the attractor. Two runs
// reach the same attractor when their cycles coincide point for point within the match
// tolerance, the distance measured as the classification measures it (max over oscillators of
// max(|ΔX_i|, |ΔV_i|/Ω)) relative to the larger amplitude scale of the two, and whatever point
// of its cycle each run landed on (the cycles are compared over every cyclic shift). A run that
// has no period ≤ maxCycle after maxPeriods periods (still converging, quasi-periodic or
// chaotic) is "not settled"; one whose state leaves the divergence bound or whose integration
// fails (blow-up) is "diverged". Both are classes of their own, never dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "chainlab/batch.hpp"
#include "chainlab/model.hpp"
#include "chainlab/response.hpp"

namespace chainlab {

struct AttractorSettings {
    int maxPeriods = 300;  // periods a run may take at most
    int checkEvery = 10;   // the points are classified every this many periods
    int points = 32;       // the last this many points are classified (≥ 2 maxCycle)
    int maxCycle = 8;      // period-p attractors up to this p
    // The classification's tolerance (response.hpp): the points return within this × A after
    // p periods, A the amplitude scale of the points.
    double settleTolerance = 1e-4;
    // Two cycles are one attractor within this × the larger amplitude scale; far above the
    // settle tolerance, far below the distance between the coexisting attractors of a Duffing
    // chain (a fraction of their amplitudes).
    double matchTolerance = 1e-2;
    // |X_i| or |V_i|/Ω above this: diverged (a blow-up is cut short rather than integrated
    // into the solver's failure).
    double divergenceBound = 1e4;
    // > 0: a run still converging onto a fixed point of the section (period 1) is settled once
    // the fixed point extrapolated from its last points (minimal polynomial extrapolation, exact
    // for a linear contraction) moves by less than this × A between three checks in a row while
    // the points close in on it (the last third of them at most 0.9 times as far as the first);
    // the extrapolated point is its attractor. Lightly damped chains then stop long before their
    // slowest free mode has decayed (the basic set from X_i0 = 0.5: 160 periods instead of
    // 1150); the point is only as good as the extrapolation (a few times this tolerance), so
    // keep it well below matchTolerance. 0: off.
    double extrapolationTolerance = 1e-3;
};

// Every problem of the settings by option name ("max_periods", "check_every", "points",
// "max_cycle", "settle_tolerance", "match_tolerance", "divergence_bound",
// "extrapolation_tolerance").
std::vector<Problem> validateAttractorSettings(const AttractorSettings& settings);

enum class AttractorKind { Periodic, NotSettled, Diverged };
const char* attractorKindName(AttractorKind kind);  // "periodic", "not settled", "diverged"

// What one run reached.
struct RunAttractor {
    AttractorKind kind = AttractorKind::NotSettled;
    int period = 0;              // p for Periodic
    std::vector<double> cycle;   // the last p points, p × 2n, in the order the run visited them
    double scale = 0.0;          // amplitude scale A of the classified points
    std::int64_t settledAt = 0;  // the period k at which it was identified (or the last one)
    std::string detail;          // for the other kinds: the classification or the failure
};

// The stroboscopic points of one run as the batch's probe delivers them (batch.hpp), and the
// verdict: add() says when the run can stop. Reusable: a run that starts over (k = 1 again)
// resets it.
class AttractorTracker {
  public:
    AttractorTracker() = default;
    AttractorTracker(std::size_t n, double Omega, double a0, const AttractorSettings& settings);
    // The point at period k; true when the run has settled or diverged (it can stop).
    bool add(std::int64_t k, const double* state);
    // The verdict of a run that ended: stopped by add(), or run to its end (the end state at
    // period k = maxPeriods is the last point), or failed (diverged).
    RunAttractor finish(const BatchResult& result);

  private:
    bool classifyLast();
    bool extrapolate(const std::vector<double>& ordered, double scale);
    std::size_t n_ = 0;
    double Omega_ = 1.0, a0_ = 0.0;
    AttractorSettings settings_;
    std::vector<double> ring_;  // the last `points` states, point k at (k mod points)
    std::int64_t last_ = 0;     // the last k added
    RunAttractor verdict_;
    bool decided_ = false;
    std::vector<double> extrapolated_;  // the fixed point extrapolated at the last check
    std::int64_t extrapolatedAt_ = 0;
    int agreements_ = 0;  // checks in a row whose extrapolations agreed
};

// The scenario of an attractor run: τ_end = maxPeriods T, the analysis window one period (the
// tracker classifies; the window's analysis is not used).
Scenario attractorRunScenario(const Scenario& scenario, const AttractorSettings& settings);

// The distance between two p-cycles of the same n and Ω (max over the points, the smallest over
// the cyclic shifts), relative to the larger of the two scales; +inf for different periods.
double cycleDistance(const RunAttractor& a, const RunAttractor& b, std::size_t n, double Omega);

// An attractor of a map: a distinct p-cycle, or the not-settled or diverged class.
struct Attractor {
    int id = 0;         // ≥ 0 for periodic attractors; kNotSettledId, kDivergedId
    std::string label;  // "A1", "A2", ... in the order first reached; "not settled", "diverged"
    AttractorKind kind = AttractorKind::Periodic;
    int period = 0;
    std::vector<double> cycle;  // its section points as the first run reaching it had them
    double scale = 0.0;
    // Per oscillator, over a run started on the cycle: half peak-to-peak of X_i and the first
    // harmonic at Ω (analysis.hpp). Empty for the other classes.
    std::vector<double> amplitude, harmonicAmplitude;
    std::size_t cells = 0;  // runs that reached it
    double fraction = 0.0;  // of the runs that ended (cancelled ones not counted)
    std::size_t firstRun = 0;
};
constexpr int kNotSettledId = -1;
constexpr int kDivergedId = -2;
constexpr int kCancelledId = -3;  // a cell not run (cancelled): in no class

// The periodic attractors among the runs' verdicts (matched in the order of the runs, so the ids
// do not depend on the order the runs finished in), each run's id, and the classes.
struct AttractorCatalogue {
    std::vector<Attractor> attractors;  // periodic ones by id, then not settled, diverged
    std::vector<int> runIds;
};
// cancelled[r]: run r did not end (kCancelledId). The amplitudes are not computed here.
AttractorCatalogue catalogueAttractors(const std::vector<RunAttractor>& runs,
                                       const std::vector<char>& cancelled, std::size_t n,
                                       double Omega, double matchTolerance);

// The amplitudes of each periodic attractor of the catalogue from a run of `periods` periods
// started on its first cycle point (a whole number of periods from τ = 0: the exciter's phase
// is the same). One batch; a failed run leaves them empty.
void measureAttractorAmplitudes(std::vector<Attractor>& attractors, const Scenario& scenario,
                                int threads = 0);

}  // namespace chainlab
