#include "chainlab/model/modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

// The eigenvalues of K are those of the symmetric tridiagonal matrix with K's diagonal and
// off-diagonal −sqrt(α_{i,i+1} α_{i+1,i}) whenever every product is ≥ 0 (a zero product splits
// the chain into blocks, which the zero off-diagonal does too).
bool eigenvaluesSymmetrisable(const Chain& c) {
    for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        if (!(c.alphaRight[i] * c.alphaLeft[i + 1] >= 0.0)) return false;
    }
    return true;
}

// How many eigenvalues of that symmetric tridiagonal matrix are below x (Sturm sequence of the
// LDLᵀ pivots).
std::size_t eigenvaluesBelow(const Chain& c, double x) {
    std::size_t count = 0;
    double pivot = 1.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        const double coupling = i > 0 ? c.alphaRight[i - 1] * c.alphaLeft[i] : 0.0;
        pivot = c.omegaSquared(i) - x - (coupling == 0.0 ? 0.0 : coupling / pivot);
        // An exact zero pivot: perturb it as LAPACK's dstebz does, to the next representable.
        if (pivot == 0.0) pivot = -std::numeric_limits<double>::min();
        if (pivot < 0.0) ++count;
    }
    return count;
}

}  // namespace

std::vector<double> naturalFrequencies(const Chain& c) {
    const std::size_t n = c.size();
    if (n == 0) return {};
    Eigen::VectorXd eigenvalues;
    if (eigenvaluesSymmetrisable(c)) {
        Eigen::VectorXd diagonal(static_cast<Eigen::Index>(n));
        Eigen::VectorXd offDiagonal(static_cast<Eigen::Index>(n - 1));
        for (std::size_t i = 0; i < n; ++i) {
            diagonal(static_cast<Eigen::Index>(i)) = c.omegaSquared(i);
            if (i + 1 < n) {
                offDiagonal(static_cast<Eigen::Index>(i)) =
                    -std::sqrt(c.alphaRight[i] * c.alphaLeft[i + 1]);
            }
        }
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
        solver.computeFromTridiagonal(diagonal, offDiagonal, Eigen::EigenvaluesOnly);
        eigenvalues = solver.eigenvalues();
    } else {
        Eigen::EigenSolver<Eigen::MatrixXd> solver(stiffnessMatrix(c), false);
        eigenvalues = solver.eigenvalues().real();
    }
    std::vector<double> frequencies(static_cast<std::size_t>(eigenvalues.size()));
    for (Eigen::Index k = 0; k < eigenvalues.size(); ++k) {
        frequencies[static_cast<std::size_t>(k)] = std::sqrt(std::max(0.0, eigenvalues(k)));
    }
    std::sort(frequencies.begin(), frequencies.end());
    return frequencies;
}

double naturalFrequency(const Chain& c, std::size_t k) {
    const std::size_t n = c.size();
    if (k < 1 || k > n || !eigenvaluesSymmetrisable(c)) return std::nan("");
    // Gershgorin bounds of the symmetric form.
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (std::size_t i = 0; i < n; ++i) {
        double radius = 0.0;
        if (i > 0) radius += std::sqrt(c.alphaRight[i - 1] * c.alphaLeft[i]);
        if (i + 1 < n) radius += std::sqrt(c.alphaRight[i] * c.alphaLeft[i + 1]);
        low = std::min(low, c.omegaSquared(i) - radius);
        high = std::max(high, c.omegaSquared(i) + radius);
    }
    // Invariant: fewer than k eigenvalues below low, at least k below high.
    high += std::max(1.0, std::fabs(high)) * 1e-12;
    low -= std::max(1.0, std::fabs(low)) * 1e-12;
    for (int iteration = 0; iteration < 200; ++iteration) {
        const double middle = 0.5 * (low + high);
        if (middle <= low || middle >= high) break;
        if (eigenvaluesBelow(c, middle) >= k) {
            high = middle;
        } else {
            low = middle;
        }
    }
    return std::sqrt(std::max(0.0, 0.5 * (low + high)));
}

double lowestNaturalFrequency(const Chain& c) {
    if (c.size() == 0) return std::nan("");
    if (eigenvaluesSymmetrisable(c)) return naturalFrequency(c, 1);
    return naturalFrequencies(c).front();
}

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
                    d(static_cast<Eigen::Index>(i)) *
                    std::sqrt(c.alphaRight[i] / c.alphaLeft[i + 1]);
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

ResponseCurve linearResponseCurve(const Chain& c, double a0, double from, double to, int points,
                                  const std::vector<std::size_t>& oscillators) {
    ResponseCurve curve;
    curve.amplitude.assign(oscillators.size(), {});
    curve.phase.assign(oscillators.size(), {});
    for (int k = 0; k < points; ++k) {
        const double W = points > 1 ? from + (to - from) * k / (points - 1) : from;
        curve.Omega.push_back(W);
        const auto Z = linearResponse(c, a0, W);
        for (std::size_t j = 0; j < oscillators.size(); ++j) {
            const std::size_t i = oscillators[j];
            const std::complex<double> z = i >= 1 && i <= Z.size() ? Z[i - 1] : 0.0;
            curve.amplitude[j].push_back(std::abs(z));
            curve.phase[j].push_back(std::arg(z));
        }
    }
    return curve;
}

}  // namespace chainlab
