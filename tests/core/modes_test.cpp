// SPEC §4 natural frequencies, mode shapes, and the linear damped response (complex solve).
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "chainlab/modes.hpp"

namespace chainlab {
namespace {

Chain randomPhysicalChain(std::size_t n, std::mt19937& rng) {
    // From random masses and springs, so that the coefficients are those of a real chain.
    std::uniform_real_distribution<double> u(0.5, 2.0);
    DimensionalChain d;
    for (std::size_t i = 0; i < n; ++i) {
        d.m.push_back(u(rng));
        d.k.push_back(10 * u(rng));
        d.kp.push_back(u(rng));
        d.c.push_back(0.1 * u(rng));
    }
    return chainFromDimensional(d);
}

TEST(NaturalFrequencies, UniformN3MatchesPaperEq38) {
    const NaturalModes m = naturalModes(uniformChain(3, 1.0, 0.1, 0.02));
    ASSERT_EQ(m.frequencies.size(), 3u);
    EXPECT_NEAR(m.frequencies[0], 0.5176, 5e-5);
    EXPECT_NEAR(m.frequencies[1], 1.4142, 5e-5);
    EXPECT_NEAR(m.frequencies[2], 1.9319, 5e-5);
}

TEST(NaturalFrequencies, UniformN10MatchesSpec) {
    const double expected[] = {0.1569, 0.4669, 0.7654, 1.0450, 1.2989,
                               1.5208, 1.7053, 1.8478, 1.9447, 1.9938};
    const NaturalModes m = naturalModes(uniformChain(10, 1.0, 0.1, 0.02));
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(m.frequencies[k], expected[k], 5e-5) << k;
}

TEST(NaturalFrequencies, SymmetrisedPathAgreesWithGeneralEigenSolver) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
        const Chain c = randomPhysicalChain(8, rng);
        const NaturalModes m = naturalModes(c);
        const Eigen::MatrixXd K = stiffnessMatrix(c);
        Eigen::EigenSolver<Eigen::MatrixXd> general(K);
        std::vector<double> reference;
        for (int k = 0; k < 8; ++k) {
            EXPECT_NEAR(general.eigenvalues()(k).imag(), 0.0, 1e-9);
            reference.push_back(std::sqrt(general.eigenvalues()(k).real()));
        }
        std::sort(reference.begin(), reference.end());
        for (int k = 0; k < 8; ++k) EXPECT_NEAR(m.frequencies[k], reference[k], 1e-9);
        // Each shape is an eigenvector of the (non-symmetric) K: K v = Ω² v.
        for (int k = 0; k < 8; ++k) {
            const Eigen::Map<const Eigen::VectorXd> v(m.shapes[k].data(), 8);
            const Eigen::VectorXd residual = K * v - m.frequencies[k] * m.frequencies[k] * v;
            EXPECT_LT(residual.norm(), 1e-9);
        }
    }
}

TEST(ModeShapes, LowestInPhaseHighestAlternating) {
    const NaturalModes m = naturalModes(uniformChain(6, 1.0, 0.0, 0.0));
    for (double v : m.shapes.front()) EXPECT_GT(v, 0.0);  // in-phase mode
    for (std::size_t i = 1; i < 6; ++i) {
        EXPECT_LT(m.shapes.back()[i] * m.shapes.back()[i - 1], 0.0);  // out-of-phase mode
    }
}

TEST(LinearResponse, ThomasSolveAgreesWithDenseComplexSolve) {
    std::mt19937 rng(11);
    const Chain c = randomPhysicalChain(12, rng);
    for (double W : {0.3, 1.1, 2.7}) {
        const auto Z = linearResponse(c, 0.7, W);
        const Eigen::MatrixXcd A = stiffnessMatrix(c).cast<std::complex<double>>() -
                                   W * W * Eigen::MatrixXcd::Identity(12, 12) +
                                   std::complex<double>(0, W) * dampingMatrix(c);
        Eigen::VectorXcd b = Eigen::VectorXcd::Zero(12);
        b(0) = (c.alphaLeft[0] + std::complex<double>(0, W) * c.gammaLeft[0]) * 0.7;
        const Eigen::VectorXcd reference = A.partialPivLu().solve(b);
        for (int i = 0; i < 12; ++i) EXPECT_LT(std::abs(Z[i] - reference(i)), 1e-10);
    }
}

TEST(LinearResponse, SlowExcitationMovesTheChainRigidlyWithTheExciter) {
    const auto Z = linearResponse(uniformChain(10, 1.0, 0.0, 0.02), 0.5, 1e-4);
    for (const auto& z : Z) EXPECT_NEAR(std::abs(z), 0.5, 1e-4);
}

}  // namespace
}  // namespace chainlab
