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

#include <complex>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "chainlab/analyse/response.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/model/model.hpp"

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
    // Each periodic attractor of a map refined to the periodic orbit through it by shooting,
    // with its Floquet multipliers (attractor_orbits.hpp).
    bool shootOrbits = true;
    // Recurrence to a known attractor (as Attractors.jl labels a run once it stays near an
    // attractor found before): a map first runs its scout cells (every scoutStride-th cell along
    // each axis) as above, shoots the period-1 orbits they reached, and every other cell is
    // settled on such a stable orbit z* (monodromy J) once, for recurrencePeriods periods in a
    // row, its point z_k is within recurrenceRadius × A of z* and the step obeys the orbit's
    // linearisation, |(z_k − z*) − J (z_{k−1} − z*)| ≤ linearityTolerance |z_{k−1} − z*|: the run
    // is then inside the region where the period map is the contraction J about z*, which
    // converges to z*. Near another attractor, or still far off, the linear step fails. The
    // scouts are fixed by the grid, so the map does not depend on the threads or on how its
    // cells are shared. recurrenceRadius 0 or scoutStride < 2: off.
    double recurrenceRadius = 0.5;
    int recurrencePeriods = 5;
    double linearityTolerance = 0.05;
    int scoutStride = 4;
};

// Every problem of the settings by option name ("max_periods", "check_every", "points",
// "max_cycle", "settle_tolerance", "match_tolerance", "divergence_bound",
// "extrapolation_tolerance", "recurrence_radius", "recurrence_periods", "linearity_tolerance",
// "scout_stride").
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

// A stable period-1 orbit a run may be recognised on by recurrence (AttractorSettings).
struct KnownAttractor {
    std::vector<double> state;      // z*, 2n values at τ = 0 mod T
    std::vector<double> monodromy;  // J, 2n × 2n row by row
    double scale = 0.0;             // its amplitude scale A
    std::vector<double> cycle;      // the verdict's cycle: the attractor's as catalogued
};

// The stroboscopic points of one run as the batch's probe delivers them (batch.hpp), and the
// verdict: add() says when the run can stop. Reusable: a run that starts over (k = 1 again)
// resets it.
class AttractorTracker {
  public:
    AttractorTracker() = default;
    // known: the attractors recognised by recurrence (none: nullptr); it must outlive the
    // tracker.
    AttractorTracker(std::size_t n, double Omega, double a0, const AttractorSettings& settings,
                     const std::vector<KnownAttractor>* known = nullptr);
    // The point at period k; true when the run has settled or diverged (it can stop).
    bool add(std::int64_t k, const double* state);
    // The verdict of a run that ended: stopped by add(), or run to its end (the end state at
    // period k = maxPeriods is the last point), or failed (diverged).
    RunAttractor finish(const BatchResult& result);

  private:
    bool classifyLast();
    bool extrapolate(const std::vector<double>& ordered, double scale);
    bool recur(std::int64_t k, const double* state);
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
    const std::vector<KnownAttractor>* known_ = nullptr;
    std::vector<int> recurrences_;  // per known attractor: periods in a row near it
};

// The scenario of an attractor run: τ_end = maxPeriods T, the analysis window one period (the
// tracker classifies; the window's analysis is not used).
Scenario attractorRunScenario(const Scenario& scenario, const AttractorSettings& settings);

// The distance between two p-cycles of the same n and Ω (max over the points, the smallest over
// the cyclic shifts), relative to the larger of the two scales; +inf for different periods.
double cycleDistance(const RunAttractor& a, const RunAttractor& b, std::size_t n, double Omega);

// The periodic orbit of the full equations through an attractor's section point, by shooting
// (attractor_orbits.hpp): the exact orbit the runs approached, and its stability.
struct AttractorOrbit {
    bool converged = false;
    std::string message;                            // why shooting did not converge
    std::vector<double> state;                      // [X_1..X_n, V_1..V_n] at τ = 0 mod pT
    std::vector<std::complex<double>> multipliers;  // Floquet, by decreasing modulus
    bool stable = false;                            // every |μ| < 1
    // max(|ΔX_i|, |ΔV_i|/Ω) from the attractor's first section point, over its scale; matched
    // when within the match tolerance.
    double distance = 0.0;
    bool matched = false;
    double residual = 0.0;  // the shooting's largest matching error
    int iterations = 0;
    std::vector<double> monodromy;  // ∂P/∂x at `state`, 2n × 2n row by row (not in the JSON)
};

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
    // From the matched orbit's state when there is one, else from the cycle's first point.
    std::vector<double> amplitude, harmonicAmplitude;
    AttractorOrbit orbit;   // periodic attractors with AttractorSettings::shootOrbits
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

// The amplitudes of each periodic attractor of the catalogue from a run started on its matched
// orbit's state, or else on its first cycle point (a whole number of periods from τ = 0: the
// exciter's phase is the same). One batch; a failed run leaves them empty.
void measureAttractorAmplitudes(std::vector<Attractor>& attractors, const Scenario& scenario,
                                int threads = 0);

}  // namespace chainlab
