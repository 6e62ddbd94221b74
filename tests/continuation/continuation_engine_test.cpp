// The generic continuation engine on algebraic problems whose branches and special points are
// known in closed form: the cubic's folds at p = ±2/(3√3), a circle's folds at p = ±1, the
// Hopf normal form's Hopf at p = 0 with frequency 1, a pitchfork's branch point, and synthetic
// multipliers through −1 and through the unit circle.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>

#include "chainlab/nonlinear/continuation.hpp"

namespace chainlab {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

std::vector<const ContinuationEvent*> eventsOf(const ContinuationBranch& branch,
                                               const std::string& name) {
    std::vector<const ContinuationEvent*> out;
    for (const ContinuationEvent& e : branch.events) {
        if (e.name == name) out.push_back(&e);
    }
    return out;
}

// u' = p + u − u³: the equilibria p = u³ − u fold at u = ∓1/√3, p = ±2/(3√3); the middle
// branch (|u| < 1/√3) is unstable.
ContinuationProblem cubicProblem(bool analyticFp) {
    ContinuationProblem problem;
    problem.dimension = 1;
    problem.analyticParameterDerivative = analyticFp;
    problem.evaluate = [](const VectorXd& u, double p, VectorXd& F, MatrixXd* Fu, VectorXd* Fp) {
        F[0] = p + u[0] - u[0] * u[0] * u[0];
        if (Fu != nullptr) (*Fu)(0, 0) = 1.0 - 3.0 * u[0] * u[0];
        if (Fp != nullptr) (*Fp)[0] = 1.0;
        return true;
    };
    problem.spectrumKind = SpectrumKind::Eigenvalues;
    return problem;
}

TEST(ContinuationEngine, CubicFoldsAtPlusMinusTwoOverThreeRootThree) {
    // With full Newton and with the chord corrector, with F_p analytic and by differences.
    for (int variant = 0; variant < 4; ++variant) {
        const bool analyticFp = variant % 2 == 0;
        ContinuationOptions options;
        options.chordCorrector = variant >= 2;
        options.parameterMin = -1.0;
        options.parameterMax = 1.0;
        options.initialStep = 0.05;
        const double u0 = -1.3, p0 = u0 * u0 * u0 - u0;
        const ContinuationBranch branch =
            continueBranch(cubicProblem(analyticFp), VectorXd::Constant(1, u0 + 0.01), p0, options);
        ASSERT_EQ(branch.status, ContinuationStatus::ReachedEnd) << branch.message;
        const double fold = 2.0 / (3.0 * std::sqrt(3.0));
        const auto folds = eventsOf(branch, "fold");
        ASSERT_EQ(folds.size(), 2u);
        EXPECT_NEAR(folds[0]->parameter, fold, 1e-10);
        EXPECT_NEAR(folds[0]->u[0], -1.0 / std::sqrt(3.0), 1e-4);
        EXPECT_NEAR(folds[1]->parameter, -fold, 1e-10);
        EXPECT_NEAR(folds[1]->u[0], 1.0 / std::sqrt(3.0), 1e-4);
        EXPECT_EQ(branch.events.size(), 2u);  // no Hopf or branch point on a scalar problem
        EXPECT_NEAR(branch.points.back().p, 1.0, 1e-14);
        EXPECT_NEAR(branch.points.front().p, p0, 1e-12);
        for (const ContinuationPoint& point : branch.points) {
            const double u = point.u[0];
            EXPECT_NEAR(point.p + u - u * u * u, 0.0, 1e-10);
            if (std::fabs(u) < 1.0 / std::sqrt(3.0) - 1e-3) {
                EXPECT_FALSE(point.stable) << u;
            }
            if (std::fabs(u) > 1.0 / std::sqrt(3.0) + 1e-3) {
                EXPECT_TRUE(point.stable) << u;
            }
        }
        EXPECT_EQ(branch.points[folds[0]->index].event, "fold");
        EXPECT_GT(branch.newtonIterationsPerPoint(), 0.9);
        // The chord converges linearly: more iterations, each F alone, one F_u per point.
        EXPECT_LT(branch.newtonIterationsPerPoint(), options.chordCorrector ? 10.0 : 5.0);
        if (options.chordCorrector) {
            EXPECT_LT(branch.jacobianEvaluations, 2 * static_cast<long>(branch.points.size()));
        }
    }
}

TEST(ContinuationEngine, CircleFoldsAtPlusMinusOneAndStaysOnIt) {
    ContinuationProblem problem;
    problem.dimension = 1;
    problem.analyticParameterDerivative = true;
    problem.evaluate = [](const VectorXd& u, double p, VectorXd& F, MatrixXd* Fu, VectorXd* Fp) {
        F[0] = u[0] * u[0] + p * p - 1.0;
        if (Fu != nullptr) (*Fu)(0, 0) = 2.0 * u[0];
        if (Fp != nullptr) (*Fp)[0] = 2.0 * p;
        return true;
    };
    ContinuationOptions options;
    options.parameterMin = -2.0;
    options.parameterMax = 2.0;
    options.maxPoints = 150;
    options.maxStep = 0.1;
    const ContinuationBranch branch =
        continueBranch(problem, VectorXd::Constant(1, -1.0), 0.0, options);
    EXPECT_EQ(branch.status, ContinuationStatus::MaxPoints);  // a closed curve never leaves
    const auto folds = eventsOf(branch, "fold");
    ASSERT_GE(folds.size(), 3u);
    EXPECT_NEAR(folds[0]->parameter, 1.0, 1e-12);
    EXPECT_NEAR(folds[1]->parameter, -1.0, 1e-12);
    EXPECT_NEAR(folds[2]->parameter, 1.0, 1e-12);
    for (const ContinuationPoint& point : branch.points) {
        EXPECT_NEAR(point.u[0] * point.u[0] + point.p * point.p, 1.0, 1e-10);
    }
    // One turn between the first and third folds is 2π long; the pseudo-arclength sums the
    // steps along each tangent, short of the arc by O(h²) per step (h ≤ 0.1 here).
    EXPECT_NEAR(branch.points[folds[2]->index].arclength - branch.points[folds[0]->index].arclength,
                2.0 * M_PI, 0.02);
}

// The Hopf normal form x' = px − y − x r², y' = x + py − y r²: the origin has eigenvalues
// p ± i, a Hopf bifurcation at p = 0 with frequency 1.
TEST(ContinuationEngine, HopfNormalFormAtZeroWithUnitFrequency) {
    ContinuationProblem problem;
    problem.dimension = 2;
    problem.evaluate = [](const VectorXd& u, double p, VectorXd& F, MatrixXd* Fu, VectorXd*) {
        const double x = u[0], y = u[1], r2 = x * x + y * y;
        F[0] = p * x - y - x * r2;
        F[1] = x + p * y - y * r2;
        if (Fu != nullptr) {
            *Fu << p - r2 - 2 * x * x, -1.0 - 2 * x * y, 1.0 - 2 * x * y, p - r2 - 2 * y * y;
        }
        return true;
    };
    problem.spectrumKind = SpectrumKind::Eigenvalues;
    problem.testFunctions.push_back({"p_half", [](const VectorXd&, double p) { return p - 0.5; }});
    ContinuationOptions options;
    options.parameterMin = -1.0;
    options.parameterMax = 1.0;
    const ContinuationBranch branch = continueBranch(problem, VectorXd::Zero(2), -1.0, options);
    ASSERT_EQ(branch.status, ContinuationStatus::ReachedEnd) << branch.message;
    const auto hopf = eventsOf(branch, "hopf");
    ASSERT_EQ(hopf.size(), 1u);
    EXPECT_NEAR(hopf[0]->parameter, 0.0, 1e-9);
    EXPECT_NEAR(hopf[0]->frequency, 1.0, 1e-8);
    EXPECT_EQ(hopf[0]->type, ContinuationEventType::Hopf);
    const auto half = eventsOf(branch, "p_half");
    ASSERT_EQ(half.size(), 1u);
    EXPECT_NEAR(half[0]->parameter, 0.5, 1e-9);
    EXPECT_EQ(eventsOf(branch, "fold").size(), 0u);
    for (const ContinuationPoint& point : branch.points) {
        if (!point.event.empty()) continue;
        EXPECT_EQ(point.stable, point.p < 0.0) << point.p;
        EXPECT_EQ(point.unstableCount, point.p > 0.0 ? 2 : 0) << point.p;
    }
}

// u' = pu − u³: the trivial branch u = 0 meets the pitchfork u² = p at the branch point p = 0.
TEST(ContinuationEngine, PitchforkBranchPointOnTheTrivialBranch) {
    ContinuationProblem problem;
    problem.dimension = 1;
    problem.evaluate = [](const VectorXd& u, double p, VectorXd& F, MatrixXd* Fu, VectorXd*) {
        F[0] = p * u[0] - u[0] * u[0] * u[0];
        if (Fu != nullptr) (*Fu)(0, 0) = p - 3 * u[0] * u[0];
        return true;
    };
    ContinuationOptions options;
    options.parameterMin = -1.0;
    options.parameterMax = 1.0;
    options.initialStep = 0.07;
    const ContinuationBranch branch = continueBranch(problem, VectorXd::Zero(1), -1.0, options);
    ASSERT_EQ(branch.status, ContinuationStatus::ReachedEnd) << branch.message;
    const auto bp = eventsOf(branch, "branch_point");
    ASSERT_EQ(bp.size(), 1u);
    EXPECT_NEAR(bp[0]->parameter, 0.0, 1e-8);
    EXPECT_EQ(eventsOf(branch, "fold").size(), 0u);
}

// F = u (u = 0 at every p) with multipliers supplied as functions of p: a real one
// −0.5 − p through −1 at p = 0.5; a complex pair (0.2 + p) e^{±0.7 i} through the circle at 0.8.
TEST(ContinuationEngine, PeriodDoublingAndNeimarkSackerFromTheMultipliers) {
    ContinuationProblem problem;
    problem.dimension = 3;
    problem.analyticParameterDerivative = true;
    problem.evaluate = [](const VectorXd& u, double, VectorXd& F, MatrixXd* Fu, VectorXd* Fp) {
        F = u;
        if (Fu != nullptr) Fu->setIdentity();
        if (Fp != nullptr) Fp->setZero();
        return true;
    };
    problem.spectrumKind = SpectrumKind::Multipliers;
    problem.spectrum = [](const VectorXd&, double p, const MatrixXd&, VectorXcd& mu) {
        mu.resize(3);
        mu[0] = -0.5 - p;
        mu[1] = std::polar(0.2 + p, 0.7);
        mu[2] = std::conj(mu[1]);
        return true;
    };
    ContinuationOptions options;
    options.parameterMin = 0.0;
    options.parameterMax = 1.0;
    const ContinuationBranch branch = continueBranch(problem, VectorXd::Zero(3), 0.0, options);
    ASSERT_EQ(branch.status, ContinuationStatus::ReachedEnd) << branch.message;
    const auto pd = eventsOf(branch, "period_doubling");
    const auto ns = eventsOf(branch, "neimark_sacker");
    ASSERT_EQ(pd.size(), 1u);
    ASSERT_EQ(ns.size(), 1u);
    EXPECT_NEAR(pd[0]->parameter, 0.5, 1e-9);
    EXPECT_NEAR(ns[0]->parameter, 0.8, 1e-9);
    EXPECT_NEAR(ns[0]->frequency, 0.7, 1e-12);
    EXPECT_LT(pd[0]->index, ns[0]->index);
    for (const ContinuationPoint& point : branch.points) {
        if (!point.event.empty()) continue;
        EXPECT_EQ(point.unstableCount, (point.p > 0.5 ? 1 : 0) + (point.p > 0.8 ? 2 : 0));
    }
}

TEST(ContinuationEngine, TargetTangentAngleBoundsTheTurnPerStepOnACircle) {
    // On the unit circle the tangent turns by the step's length: with steps of up to 0.5 the
    // target of 0.1 rad keeps every turn after the first step at 0.1 (to the rounding of the
    // pseudo-arclength step), with the folds still at p = ±1.
    ContinuationProblem problem;
    problem.dimension = 1;
    problem.analyticParameterDerivative = true;
    problem.evaluate = [](const VectorXd& u, double p, VectorXd& F, MatrixXd* Fu, VectorXd* Fp) {
        F[0] = u[0] * u[0] + p * p - 1.0;
        if (Fu != nullptr) (*Fu)(0, 0) = 2.0 * u[0];
        if (Fp != nullptr) (*Fp)[0] = 2.0 * p;
        return true;
    };
    ContinuationOptions options;
    options.parameterMin = -2.0;
    options.parameterMax = 2.0;
    options.maxPoints = 80;
    options.maxStep = 0.5;
    options.initialStep = 0.05;
    options.targetTangentAngle = 0.1;
    const ContinuationBranch branch =
        continueBranch(problem, VectorXd::Constant(1, -1.0), 0.0, options);
    const auto folds = eventsOf(branch, "fold");
    ASSERT_GE(folds.size(), 2u);
    EXPECT_NEAR(folds[0]->parameter, 1.0, 1e-12);
    EXPECT_NEAR(folds[1]->parameter, -1.0, 1e-12);
    double largest = 0.0;
    for (std::size_t k = 2; k < branch.points.size(); ++k) {
        const double turn = std::acos(
            std::clamp(branch.points[k].tangent.dot(branch.points[k - 1].tangent), -1.0, 1.0));
        largest = std::max(largest, turn);
    }
    EXPECT_LT(largest, 0.1 * 1.01);
    EXPECT_GT(largest, 0.09);  // the steps do grow to the target
}

TEST(ContinuationEngine, SpectralStepControlResolvesACloseNeimarkSackerPair) {
    // A complex pair of modulus 1.001 − (p − 0.5)² leaves the unit circle at 0.5 − √0.001 and
    // returns at 0.5 + √0.001, 0.063 apart, while steps may be 0.5 long: the control shortens
    // them as |μ| nears 1, and both crossings are located.
    ContinuationProblem problem;
    problem.dimension = 1;
    problem.analyticParameterDerivative = true;
    problem.evaluate = [](const VectorXd& u, double, VectorXd& F, MatrixXd* Fu, VectorXd* Fp) {
        F = u;
        if (Fu != nullptr) Fu->setIdentity();
        if (Fp != nullptr) Fp->setZero();
        return true;
    };
    problem.spectrumKind = SpectrumKind::Multipliers;
    problem.spectrum = [](const VectorXd&, double p, const MatrixXd&, VectorXcd& mu) {
        mu.resize(3);
        mu[0] = std::polar(1.001 - (p - 0.5) * (p - 0.5), 0.7);
        mu[1] = std::conj(mu[0]);
        mu[2] = 0.3;
        return true;
    };
    ContinuationOptions options;
    options.parameterMin = 0.0;
    options.parameterMax = 1.0;
    options.initialStep = 0.2;
    options.maxStep = 0.5;
    options.spectralStepControl = 0.5;
    const ContinuationBranch branch = continueBranch(problem, VectorXd::Zero(1), 0.0, options);
    ASSERT_EQ(branch.status, ContinuationStatus::ReachedEnd) << branch.message;
    const auto ns = eventsOf(branch, "neimark_sacker");
    ASSERT_EQ(ns.size(), 2u);
    EXPECT_NEAR(ns[0]->parameter, 0.5 - std::sqrt(0.001), 1e-8);
    EXPECT_NEAR(ns[1]->parameter, 0.5 + std::sqrt(0.001), 1e-8);
    EXPECT_NEAR(ns[0]->frequency, 0.7, 1e-12);
}

TEST(ContinuationEngine, CancelStopsAfterTheFirstPoint) {
    std::atomic<bool> cancel{true};
    ContinuationOptions options;
    options.parameterMin = -1.0;
    options.parameterMax = 1.0;
    options.cancel = &cancel;
    const ContinuationBranch branch =
        continueBranch(cubicProblem(true), VectorXd::Constant(1, -1.3), -0.897, options);
    EXPECT_EQ(branch.status, ContinuationStatus::Cancelled);
    EXPECT_EQ(branch.points.size(), 1u);
}

TEST(ContinuationEngine, NoSolutionAtTheStartIsReported) {
    ContinuationProblem problem;
    problem.dimension = 1;
    problem.evaluate = [](const VectorXd& u, double, VectorXd& F, MatrixXd* Fu, VectorXd*) {
        F[0] = u[0] * u[0] + 1.0;  // no real root
        if (Fu != nullptr) (*Fu)(0, 0) = 2 * u[0];
        return true;
    };
    const ContinuationBranch branch =
        continueBranch(problem, VectorXd::Constant(1, 0.3), 0.0, ContinuationOptions{});
    EXPECT_EQ(branch.status, ContinuationStatus::InitialPointFailed);
    EXPECT_TRUE(branch.points.empty());
    EXPECT_FALSE(branch.message.empty());
}

TEST(ContinuationEngine, DownwardDirectionAndMaxStep) {
    ContinuationOptions options;
    options.parameterMin = -1.0;
    options.parameterMax = 1.0;
    options.direction = -1;
    options.maxStep = 0.02;
    int calls = 0;
    options.progress = [&](const ContinuationProgress&) { ++calls; };
    // From the upper branch at p = 1 downwards: through the fold at p = −2/(3√3) and back.
    const double u0 = 1.3247179572447;  // u³ − u = 1
    const ContinuationBranch branch =
        continueBranch(cubicProblem(true), VectorXd::Constant(1, u0), 1.0, options);
    ASSERT_EQ(branch.status, ContinuationStatus::ReachedEnd);
    EXPECT_EQ(eventsOf(branch, "fold").size(), 2u);
    EXPECT_NEAR(branch.points.back().p, -1.0, 1e-14);  // the lower branch leaves at p = −1
    EXPECT_LT(branch.points.back().u[0], -1.0);
    for (std::size_t k = 1; k < branch.points.size(); ++k) {
        EXPECT_LE(branch.points[k].arclength - branch.points[k - 1].arclength, 0.02 + 1e-12);
    }
    EXPECT_EQ(static_cast<std::size_t>(calls), branch.points.size() - 1 - branch.events.size());
}

}  // namespace
}  // namespace chainlab
