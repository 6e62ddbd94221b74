// SPEC §4 natural frequencies, mode shapes, and the linear damped response (complex solve).
#include <gtest/gtest.h>

#include <complex>
#include <random>

#include <Eigen/Core>

#include "chainlab/model/modes.hpp"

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

// How many eigenvalues of the tridiagonal K lie below λ: the sign changes of the Sturm sequence
// of its leading minors, as ratios q_i = p_i / p_{i-1} (LAPACK's dstebz count). It holds for the
// non-symmetric K of a chain because K(i, i-1) K(i-1, i) > 0 makes it similar to a symmetric
// tridiagonal matrix; it uses K's entries only, not the symmetrised path under test.
int eigenvaluesBelow(const Eigen::MatrixXd& K, double lambda) {
    int count = 0;
    double q = 1.0;
    for (Eigen::Index i = 0; i < K.rows(); ++i) {
        q = K(i, i) - lambda - (i > 0 ? K(i, i - 1) * K(i - 1, i) / q : 0.0);
        if (q == 0.0) q = -1e-300;  // λ is an eigenvalue of a leading block: count it below
        if (q < 0.0) ++count;
    }
    return count;
}

TEST(NaturalFrequencies, SymmetrisedPathAgreesWithTheSturmCountOfK) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
        const Chain c = randomPhysicalChain(8, rng);
        const NaturalModes m = naturalModes(c);
        const Eigen::MatrixXd K = stiffnessMatrix(c);
        ASSERT_EQ(m.frequencies.size(), 8u);
        // Ω_k² is the k-th eigenvalue of K to 1e-10 (relative): exactly k below just under it,
        // k + 1 just above; so none is missed, repeated or out of order.
        for (int k = 0; k < 8; ++k) {
            const double lambda = m.frequencies[k] * m.frequencies[k];
            EXPECT_EQ(eigenvaluesBelow(K, lambda * (1 - 1e-10)), k) << trial << " " << k;
            EXPECT_EQ(eigenvaluesBelow(K, lambda * (1 + 1e-10)), k + 1) << trial << " " << k;
        }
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

TEST(LinearResponse, ThomasSolveSatisfiesTheDenseComplexSystem) {
    // (K − Ω² I + iΩ G) Z = b, b = (α_{1,0} + iΩ γ_{1,0}) a0 e_1, with K and G as dense
    // matrices: the residual of the tridiagonal solve, row by row over all n columns.
    std::mt19937 rng(11);
    const Chain c = randomPhysicalChain(12, rng);
    const Eigen::MatrixXd K = stiffnessMatrix(c), G = dampingMatrix(c);
    for (double W : {0.3, 1.1, 2.7}) {
        const auto Z = linearResponse(c, 0.7, W);
        ASSERT_EQ(Z.size(), 12u);
        const std::complex<double> iW(0.0, W);
        for (int i = 0; i < 12; ++i) {
            std::complex<double> r = i == 0 ? -(c.alphaLeft[0] + iW * c.gammaLeft[0]) * 0.7 : 0.0;
            for (int j = 0; j < 12; ++j) {
                r += (K(i, j) - (i == j ? W * W : 0.0) + iW * G(i, j)) * Z[j];
            }
            EXPECT_LT(std::abs(r), 1e-11) << W << " row " << i;
        }
    }
}

TEST(LinearResponse, SlowExcitationMovesTheChainRigidlyWithTheExciter) {
    const auto Z = linearResponse(uniformChain(10, 1.0, 0.0, 0.02), 0.5, 1e-4);
    for (const auto& z : Z) EXPECT_NEAR(std::abs(z), 0.5, 1e-4);
}

}  // namespace
}  // namespace chainlab
