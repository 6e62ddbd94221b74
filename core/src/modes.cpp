#include "chainlab/modes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

namespace chainlab {

Eigen::MatrixXd stiffnessMatrix(const Chain& c) {
    const auto n = static_cast<Eigen::Index>(c.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        K(i, i) = c.omegaSquared(static_cast<std::size_t>(i));
        if (i > 0) K(i, i - 1) = -c.alphaLeft[static_cast<std::size_t>(i)];
        if (i + 1 < n) K(i, i + 1) = -c.alphaRight[static_cast<std::size_t>(i)];
    }
    return K;
}

Eigen::MatrixXd dampingMatrix(const Chain& c) {
    const auto n = static_cast<Eigen::Index>(c.size());
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        G(i, i) = c.gammaLeft[k] + c.gammaRight[k];
        if (i > 0) G(i, i - 1) = -c.gammaLeft[k];
        if (i + 1 < n) G(i, i + 1) = -c.gammaRight[k];
    }
    return G;
}

namespace {

void normaliseShape(std::vector<double>& shape) {
    double largest = 0.0;
    for (double v : shape) {
        if (std::fabs(v) > std::fabs(largest)) largest = v;
    }
    if (largest == 0.0) return;
    // Sign convention: the largest component is positive.
    for (double& v : shape) v /= largest;
}

NaturalModes fromEigen(const Eigen::VectorXd& eigenvalues, const Eigen::MatrixXd& vectors) {
    const Eigen::Index n = eigenvalues.size();
    std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](Eigen::Index a, Eigen::Index b) { return eigenvalues(a) < eigenvalues(b); });
    NaturalModes modes;
    for (Eigen::Index k : order) {
        modes.frequencies.push_back(std::sqrt(std::max(0.0, eigenvalues(k))));
        std::vector<double> shape(static_cast<std::size_t>(n));
        for (Eigen::Index i = 0; i < n; ++i) shape[static_cast<std::size_t>(i)] = vectors(i, k);
        normaliseShape(shape);
        modes.shapes.push_back(std::move(shape));
    }
    return modes;
}

}  // namespace

NaturalModes naturalModes(const Chain& c) {
    const std::size_t n = c.size();
    if (n == 0) return {};
    bool symmetrisable = true;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        if (!(c.alphaRight[i] * c.alphaLeft[i + 1] > 0.0)) symmetrisable = false;
    }
    if (symmetrisable) {
        // S = D K D⁻¹ with d_{i+1}/d_i = sqrt(α_{i,i+1}/α_{i+1,i}) is symmetric tridiagonal,
        // with off-diagonal −sqrt(α_{i,i+1} α_{i+1,i}); K's eigenvectors are D⁻¹ u.
        Eigen::VectorXd diagonal(static_cast<Eigen::Index>(n));
        Eigen::VectorXd offDiagonal(static_cast<Eigen::Index>(n > 1 ? n - 1 : 0));
        Eigen::VectorXd d(static_cast<Eigen::Index>(n));
        d(0) = 1.0;
        for (std::size_t i = 0; i < n; ++i) {
            diagonal(static_cast<Eigen::Index>(i)) = c.omegaSquared(i);
            if (i + 1 < n) {
                offDiagonal(static_cast<Eigen::Index>(i)) =
                    -std::sqrt(c.alphaRight[i] * c.alphaLeft[i + 1]);
                d(static_cast<Eigen::Index>(i + 1)) =
                    d(static_cast<Eigen::Index>(i)) * std::sqrt(c.alphaRight[i] / c.alphaLeft[i + 1]);
            }
        }
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
        solver.computeFromTridiagonal(diagonal, offDiagonal, Eigen::ComputeEigenvectors);
        Eigen::MatrixXd vectors = d.cwiseInverse().asDiagonal() * solver.eigenvectors();
        return fromEigen(solver.eigenvalues(), vectors);
    }
    Eigen::EigenSolver<Eigen::MatrixXd> solver(stiffnessMatrix(c));
    return fromEigen(solver.eigenvalues().real(), solver.eigenvectors().real());
}

std::vector<std::complex<double>> linearResponse(const Chain& c, double a0, double Omega) {
    // Tridiagonal complex system A Z = b, A = K − Ω² I + iΩ G, solved by the Thomas algorithm
    // (O(n), stable here: A is diagonally dominant for positive damping or Ω away from modes).
    using cd = std::complex<double>;
    const std::size_t n = c.size();
    std::vector<cd> lower(n), diag(n), upper(n), rhs(n, cd(0.0, 0.0));
    const cd iW(0.0, Omega);
    for (std::size_t i = 0; i < n; ++i) {
        diag[i] = c.omegaSquared(i) - Omega * Omega + iW * (c.gammaLeft[i] + c.gammaRight[i]);
        lower[i] = -(c.alphaLeft[i] + iW * c.gammaLeft[i]);
        upper[i] = -(c.alphaRight[i] + iW * c.gammaRight[i]);
    }
    if (n == 0) return {};
    rhs[0] = (c.alphaLeft[0] + iW * c.gammaLeft[0]) * a0;
    for (std::size_t i = 1; i < n; ++i) {
        const cd m = lower[i] / diag[i - 1];
        diag[i] -= m * upper[i - 1];
        rhs[i] -= m * rhs[i - 1];
    }
    std::vector<cd> Z(n);
    Z[n - 1] = rhs[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) Z[i] = (rhs[i] - upper[i] * Z[i + 1]) / diag[i];
    return Z;
}

ResponseCurve linearResponseCurve(const Chain& c, double a0, double from, double to, int points) {
    ResponseCurve curve;
    const std::size_t n = c.size();
    curve.amplitude.assign(n, {});
    curve.phase.assign(n, {});
    for (int k = 0; k < points; ++k) {
        const double W = points > 1 ? from + (to - from) * k / (points - 1) : from;
        curve.Omega.push_back(W);
        const auto Z = linearResponse(c, a0, W);
        for (std::size_t i = 0; i < n; ++i) {
            curve.amplitude[i].push_back(std::abs(Z[i]));
            curve.phase[i].push_back(std::arg(Z[i]));
        }
    }
    return curve;
}

}  // namespace chainlab
