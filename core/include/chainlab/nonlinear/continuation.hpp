// Pseudo-arclength continuation of F(u, p) = 0, u in R^N, one scalar parameter p (Keller's
// method, as in AUTO and MatCont): from a point x_k = (u_k, p_k) with unit tangent t_k, the
// predictor x_k + h t_k is corrected by Newton on the bordered system
//   F(u, p) = 0,   t_k · (x − x_k) − h = 0,
// whose Jacobian [F_u F_p; t_k^T] stays regular through simple folds. The next tangent solves
// [F_u F_p; t_k^T] t = [0; 1] (normalised), which keeps the orientation along the branch.
//
// Events are sign changes between consecutive points, located by bisection in arclength:
//   fold            the tangent's p-component (a saddle-node: one real eigenvalue or
//                   multiplier through 0 or +1)
//   branch_point    det [F_u F_p; t^T] (a simple bifurcation: two branches cross)
//   hopf            prod_{i<j} (λ_i + λ_j) over the eigenvalues (a complex pair through the
//                   imaginary axis; a neutral saddle λ_i = −λ_j is told apart and dropped)
//   period_doubling prod (μ_i + 1) over the multipliers (a real multiplier through −1)
//   neimark_sacker  prod_{i<j} (μ_i μ_j − 1) (a complex pair through the unit circle; real
//                   neutral saddles μ_i μ_j = 1 dropped)
//   a named test function supplied by the problem.
// Only signs are formed (from the spectrum, never the products), so nothing overflows.
//
// The problem is a set of callbacks and knows nothing of the chain: the slow flow's equilibria
// (steady_states.hpp) and periodic orbits of the full equations use the same engine.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace chainlab {

// How the spectrum of a point decides stability: eigenvalues of an equilibrium (stable when
// every Re λ < 0) or multipliers of a periodic orbit's period map (stable when every |μ| < 1).
enum class SpectrumKind { None, Eigenvalues, Multipliers };

struct ContinuationTestFunction {
    std::string name;  // the event type reported at its sign changes
    std::function<double(const Eigen::VectorXd& u, double p)> value;
};

struct ContinuationProblem {
    std::size_t dimension = 0;  // N
    // F(u, p) into F (size N); when Fu is not null, ∂F/∂u (N x N) into *Fu; when Fp is not null
    // and analyticParameterDerivative, ∂F/∂p into *Fp. Returns false where F cannot be
    // evaluated (the engine then shortens the step).
    std::function<bool(const Eigen::VectorXd& u, double p, Eigen::VectorXd& F, Eigen::MatrixXd* Fu,
                       Eigen::VectorXd* Fp)>
        evaluate;
    // false: ∂F/∂p by central differences of F with step parameterStep · max(1, |p|).
    bool analyticParameterDerivative = false;
    double parameterStep = 1e-7;

    SpectrumKind spectrumKind = SpectrumKind::None;
    // The spectrum at a converged point, given F_u there. Optional for Eigenvalues (the engine
    // then takes the eigenvalues of F_u); required for Multipliers. Returns false on failure.
    std::function<bool(const Eigen::VectorXd& u, double p, const Eigen::MatrixXd& Fu,
                       Eigen::VectorXcd& spectrum)>
        spectrum;

    std::vector<ContinuationTestFunction> testFunctions;
};

enum class ContinuationEventType {
    Fold,
    Hopf,
    PeriodDoubling,
    NeimarkSacker,
    BranchPoint,
    TestFunction,
};
// "fold", "hopf", "period_doubling", "neimark_sacker", "branch_point", "test_function".
const char* continuationEventTypeName(ContinuationEventType type);

struct ContinuationPoint {
    Eigen::VectorXd u;
    double p = 0.0;
    double arclength = 0.0;     // along the branch from its first point
    Eigen::VectorXd tangent;    // unit, N + 1 components, p last
    Eigen::VectorXcd spectrum;  // empty for SpectrumKind::None
    bool stable = false;        // false as well when the spectrum is not known
    int unstableCount = 0;      // eigenvalues with Re λ > 0, or multipliers with |μ| > 1
    int newtonIterations = 0;
    std::string event;  // the event type's name (or the test function's) at located points
};

struct ContinuationEvent {
    ContinuationEventType type = ContinuationEventType::Fold;
    std::string name;  // continuationEventTypeName(type), or the test function's name
    double parameter = 0.0;
    Eigen::VectorXd u;
    std::size_t index = 0;  // of the located point in ContinuationBranch::points
    // For hopf / neimark_sacker: the critical pair's imaginary part (the frequency) or angle.
    double frequency = 0.0;
};

enum class ContinuationStatus {
    ReachedEnd,          // left [parameterMin, parameterMax]; the last point is on the bound
    MaxPoints,           // maxPoints regular points
    StepTooSmall,        // the corrector failed down to minStep
    InitialPointFailed,  // Newton at the start parameter did not converge
    Cancelled,
};
const char* continuationStatusName(ContinuationStatus status);  // "reached_end", ...

struct ContinuationBranch {
    std::vector<ContinuationPoint> points;  // in arclength order, located events included
    std::vector<ContinuationEvent> events;  // in arclength order
    ContinuationStatus status = ContinuationStatus::ReachedEnd;
    std::string message;
    long newtonIterations = 0;      // every corrector iteration, rejected steps and location too
    long jacobianEvaluations = 0;   // evaluations of F_u (with F_p), all of them too
    std::size_t regularPoints = 0;  // points that are neither located events nor the end point
    std::size_t rejectedSteps = 0;

    // Newton iterations of the accepted regular points divided by their number.
    double newtonIterationsPerPoint() const;
};

struct ContinuationProgress {
    std::size_t points = 0;
    double parameter = 0.0;
};

struct ContinuationOptions {
    double parameterMin = 0.0, parameterMax = 1.0;  // the branch stops on leaving this interval
    int direction = +1;  // the initial tangent's p-component has this sign
    double initialStep = 0.01, minStep = 1e-7, maxStep = 0.1;  // arclength, in (u, p) together
    // > 0: the largest step grows to this fraction of |x|_∞ where that exceeds maxStep, so a
    // branch through large states (a resonance bent far over) is not walked at the small
    // states' resolution; the tangent-angle limit still bounds the turning per step.
    double maxStepRelative = 0.0;
    double stepGrowth = 1.5;  // after a corrector that took ≤ fastIterations
    int fastIterations = 3;
    int maxNewtonIterations = 8;
    // Newton–chord corrector: the iterations keep the bordered matrix [F_u F_p; t^T] of the
    // point the step starts from (factorised once for all the steps from it) and evaluate F
    // alone; F_u and F_p are evaluated once, at the converged point, for its tangent and
    // spectrum. For problems whose F_u costs many evaluations of F (periodic orbits: the
    // variational equations). A chord that stalls (a step not below chordContraction times the
    // last) is retried with full Newton before the step is shortened.
    bool chordCorrector = false;
    // The chord's matrix improved by Broyden's rank-one secant updates within a corrector (one
    // solve with the factorised matrix per iteration still): superlinear instead of linear.
    bool broydenUpdates = false;
    int maxChordIterations = 12;
    double chordContraction = 0.5;
    // Step growth after a chord corrector that took ≤ fastChordIterations (linear convergence
    // takes more iterations than Newton for the same predictor error).
    int fastChordIterations = 5;
    double newtonTolerance = 1e-10;  // on |Δx|_∞ relative to max(1, |x|_∞), and on |F|_∞
    // > 0: steps shrink near the critical set: the next step is at most this fraction of the
    // arclength in which any eigenvalue's Re λ (multiplier's |μ| − 1) would reach zero at its
    // rate over the last step, but not below spectralStepFloor times the largest step. A
    // crossing is then approached (and left) in short steps, so that two close together (a
    // complex pair out through the unit circle and back) are not stepped over, and the steps
    // far from any can be long (maxStepRelative).
    double spectralStepControl = 0.0;
    double spectralStepFloor = 1.0 / 16.0;
    // A step whose tangent turns by more than this (radians) is retried shorter: it may have
    // jumped to another branch.
    double maxTangentAngle = 0.5;
    // > 0: the next step is at most the last one scaled by this angle over the last turn of
    // the tangent (radians): curved stretches of the branch are drawn in turns of about it.
    double targetTangentAngle = 0.0;
    std::size_t maxPoints = 5000;
    double locateTolerance = 1e-9;  // arclength bracket of a located event
    // Re λ > tolerance (or |μ| > 1 + tolerance) counts as unstable.
    double stabilityTolerance = 1e-9;
    bool detectFolds = true, detectBranchPoints = true, detectSpectrumEvents = true;
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(const ContinuationProgress&)> progress;  // after every regular point
};

// Newton on F(u, p) = 0 at fixed p from u. Returns the iterations taken, or −1 when it did not
// converge within maxNewtonIterations · 4.
int correctAtFixedParameter(const ContinuationProblem& problem, Eigen::VectorXd& u, double p,
                            const ContinuationOptions& options);

// Continues the branch through (u0, p0): u0 is corrected at p0 first, then followed in the
// direction of options.direction until it leaves the parameter interval (or a limit).
ContinuationBranch continueBranch(const ContinuationProblem& problem, const Eigen::VectorXd& u0,
                                  double p0, const ContinuationOptions& options);

// Stability counts from a spectrum, as the engine does them.
int unstableCount(const Eigen::VectorXcd& spectrum, SpectrumKind kind, double tolerance);

}  // namespace chainlab
