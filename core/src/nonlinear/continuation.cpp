#include "chainlab/nonlinear/continuation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace chainlab {

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

const char* continuationEventTypeName(ContinuationEventType type) {
    switch (type) {
        case ContinuationEventType::Fold:
            return "fold";
        case ContinuationEventType::Hopf:
            return "hopf";
        case ContinuationEventType::PeriodDoubling:
            return "period_doubling";
        case ContinuationEventType::NeimarkSacker:
            return "neimark_sacker";
        case ContinuationEventType::BranchPoint:
            return "branch_point";
        case ContinuationEventType::TestFunction:
            return "test_function";
    }
    return "unknown";
}

const char* continuationStatusName(ContinuationStatus status) {
    switch (status) {
        case ContinuationStatus::ReachedEnd:
            return "reached_end";
        case ContinuationStatus::MaxPoints:
            return "max_points";
        case ContinuationStatus::StepTooSmall:
            return "step_too_small";
        case ContinuationStatus::InitialPointFailed:
            return "initial_point_failed";
        case ContinuationStatus::Cancelled:
            return "cancelled";
    }
    return "unknown";
}

double ContinuationBranch::newtonIterationsPerPoint() const {
    long sum = 0;
    std::size_t count = 0;
    for (const ContinuationPoint& point : points) {
        if (!point.event.empty()) continue;
        sum += point.newtonIterations;
        ++count;
    }
    return count == 0 ? 0.0 : static_cast<double>(sum) / static_cast<double>(count);
}

int unstableCount(const VectorXcd& spectrum, SpectrumKind kind, double tolerance) {
    int count = 0;
    for (Eigen::Index k = 0; k < spectrum.size(); ++k) {
        if (kind == SpectrumKind::Eigenvalues && spectrum[k].real() > tolerance) ++count;
        if (kind == SpectrumKind::Multipliers && std::abs(spectrum[k]) > 1.0 + tolerance) ++count;
    }
    return count;
}

namespace {

int signOf(double v) {
    return v < 0.0 ? -1 : 1;
}

bool isReal(const std::complex<double>& z) {
    return z.imag() == 0.0;
}

// A test function's sign and, for locating its zero, the factor of the product nearest zero:
// sign · smallest is continuous where that factor changes sign.
struct Signed {
    int sign = 1;
    double smallest = std::numeric_limits<double>::infinity();
    void times(double factor) {
        sign *= signOf(factor);
        smallest = std::min(smallest, std::fabs(factor));
    }
    double value() const { return sign * smallest; }
};

// The spectral test functions, from the spectrum (real eigenvalues of a real matrix come out
// with an imaginary part of exactly zero; complex ones in conjugate pairs, each pair counted
// once by its member with Im > 0). Conjugate factors multiply to positive numbers.
Signed hopfSign(const VectorXcd& lambda) {
    Signed s;
    for (Eigen::Index i = 0; i < lambda.size(); ++i) {
        if (isReal(lambda[i])) {
            for (Eigen::Index j = i + 1; j < lambda.size(); ++j) {
                if (isReal(lambda[j])) s.times(lambda[i].real() + lambda[j].real());
            }
        } else if (lambda[i].imag() > 0.0) {
            s.times(lambda[i].real());
        }
    }
    return s;
}

Signed periodDoublingSign(const VectorXcd& mu) {
    Signed s;
    for (Eigen::Index i = 0; i < mu.size(); ++i) {
        if (isReal(mu[i])) s.times(mu[i].real() + 1.0);
    }
    return s;
}

Signed neimarkSackerSign(const VectorXcd& mu) {
    Signed s;
    for (Eigen::Index i = 0; i < mu.size(); ++i) {
        if (isReal(mu[i])) {
            for (Eigen::Index j = i + 1; j < mu.size(); ++j) {
                if (isReal(mu[j])) s.times(mu[i].real() * mu[j].real() - 1.0);
            }
        } else if (mu[i].imag() > 0.0) {
            s.times(std::norm(mu[i]) - 1.0);
        }
    }
    return s;
}

// Whether the zero of a located spectral test function is a complex pair on the critical set
// (imaginary axis, unit circle) rather than a real neutral saddle; the pair's frequency out.
bool criticalPairIsComplex(const VectorXcd& s, SpectrumKind kind, double& frequency) {
    double bestComplex = std::numeric_limits<double>::infinity();
    double bestReal = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < s.size(); ++i) {
        if (isReal(s[i])) {
            for (Eigen::Index j = i + 1; j < s.size(); ++j) {
                if (!isReal(s[j])) continue;
                const double d = kind == SpectrumKind::Eigenvalues
                                     ? std::fabs(s[i].real() + s[j].real())
                                     : std::fabs(s[i].real() * s[j].real() - 1.0);
                bestReal = std::min(bestReal, d);
            }
        } else if (s[i].imag() > 0.0) {
            const double d = kind == SpectrumKind::Eigenvalues ? std::fabs(s[i].real())
                                                               : std::fabs(std::abs(s[i]) - 1.0);
            if (d < bestComplex) {
                bestComplex = d;
                frequency = kind == SpectrumKind::Eigenvalues ? s[i].imag() : std::arg(s[i]);
            }
        }
    }
    return bestComplex < bestReal;
}

// What changes sign between neighbouring points.
struct Signature {
    double tangentP = 1.0;  // the tangent's p-component
    int bordered = 1;       // sign of det [F_u F_p; t^T]
    Signed hopf, periodDoubling, neimarkSacker;
    std::vector<double> tests;
};

struct Node {
    VectorXd x;  // [u; p]
    ContinuationPoint point;
    Signature signature;
    MatrixXd Fu;  // at x, for chord steps from the node
    VectorXd Fp;
    // [F_u F_p; t^T] factorised, made by the first chord step from the node.
    mutable std::shared_ptr<const Eigen::PartialPivLU<MatrixXd>> chord;
};

int determinantSign(const Eigen::PartialPivLU<MatrixXd>& lu) {
    int sign = static_cast<int>(std::lround(lu.permutationP().determinant()));
    const MatrixXd& m = lu.matrixLU();
    for (Eigen::Index k = 0; k < m.rows(); ++k) sign *= signOf(m(k, k));
    return sign;
}

double scaledNorm(const VectorXd& v) {
    return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

bool allFinite(const VectorXd& v) {
    return v.allFinite();
}

class Engine {
  public:
    Engine(const ContinuationProblem& problem, const ContinuationOptions& options,
           ContinuationBranch& branch)
        : problem_(problem), options_(options), branch_(branch), n_(problem.dimension) {}

    // F, F_u and F_p at x = [u; p].
    bool evaluate(const VectorXd& x, VectorXd& F, MatrixXd& Fu, VectorXd& Fp) const {
        const VectorXd u = x.head(n_);
        const double p = x[n_];
        F.resize(n_);
        Fu.resize(n_, n_);
        Fp.resize(n_);
        if (problem_.analyticParameterDerivative) {
            if (!problem_.evaluate(u, p, F, &Fu, &Fp)) return false;
        } else {
            if (!problem_.evaluate(u, p, F, &Fu, nullptr)) return false;
            const double h = problem_.parameterStep * std::max(1.0, std::fabs(p));
            VectorXd Fplus(n_), Fminus(n_);
            if (!problem_.evaluate(u, p + h, Fplus, nullptr, nullptr) ||
                !problem_.evaluate(u, p - h, Fminus, nullptr, nullptr)) {
                return false;
            }
            Fp = (Fplus - Fminus) / (2.0 * h);
        }
        return allFinite(F) && Fu.allFinite() && allFinite(Fp);
    }

    // Newton on the bordered system from x_ref + s t_ref; on success x, F_u and F_p (at the
    // last iterate before a step below tolerance) and the iterations.
    bool correct(const VectorXd& xRef, const VectorXd& tRef, double s, VectorXd& x, MatrixXd& Fu,
                 VectorXd& Fp, int& iterations) {
        x = xRef + s * tRef;
        VectorXd F;
        MatrixXd A(n_ + 1, n_ + 1);
        VectorXd rhs(n_ + 1);
        for (iterations = 1; iterations <= options_.maxNewtonIterations; ++iterations) {
            ++branch_.newtonIterations;
            ++branch_.jacobianEvaluations;
            if (!evaluate(x, F, Fu, Fp)) return false;
            A.topLeftCorner(n_, n_) = Fu;
            A.topRightCorner(n_, 1) = Fp;
            A.bottomRows(1) = tRef.transpose();
            rhs.head(n_) = -F;
            rhs[n_] = -(tRef.dot(x - xRef) - s);
            const VectorXd dx = A.partialPivLu().solve(rhs);
            if (!allFinite(dx)) return false;
            x += dx;
            if (scaledNorm(dx) <= options_.newtonTolerance * std::max(1.0, scaledNorm(x))) {
                return true;
            }
        }
        return false;
    }

    const Eigen::PartialPivLU<MatrixXd>& chordOf(const Node& node) const {
        if (!node.chord) {
            MatrixXd A(n_ + 1, n_ + 1);
            A.topLeftCorner(n_, n_) = node.Fu;
            A.topRightCorner(n_, 1) = node.Fp;
            A.bottomRows(1) = node.point.tangent.transpose();
            node.chord = std::make_shared<const Eigen::PartialPivLU<MatrixXd>>(A);
        }
        return *node.chord;
    }

    // Newton–chord on the bordered system from `from`'s x + s t with its matrix, with Broyden's
    // updates when asked: F alone per iteration. Where it stalls, the matrix is evaluated once more
    // at the iterate (the step went where F_u differs too much from `from`'s). False when it fails,
    // stalls again or does not converge within maxChordIterations.
    bool correctChord(const Node& from, double s, VectorXd& x, int& iterations) {
        const VectorXd& xRef = from.x;
        const VectorXd& tRef = from.point.tangent;
        const Eigen::PartialPivLU<MatrixXd>* lu = &chordOf(from);
        Eigen::PartialPivLU<MatrixXd> refreshed;
        bool refresh = true, haveF = false;
        x = xRef + s * tRef;
        VectorXd u(n_), F(n_), rhs(n_ + 1);
        std::vector<VectorXd> steps;  // since B_0 was factorised
        double last = std::numeric_limits<double>::infinity();
        for (iterations = 1; iterations <= options_.maxChordIterations; ++iterations) {
            ++branch_.newtonIterations;
            u = x.head(n_);
            if (!haveF && (!problem_.evaluate(u, x[n_], F, nullptr, nullptr) || !allFinite(F))) {
                return false;
            }
            haveF = false;
            rhs.head(n_) = -F;
            rhs[n_] = -(tRef.dot(x - xRef) - s);
            VectorXd dx = lu->solve(rhs);
            if (options_.broydenUpdates && !steps.empty()) {
                // Broyden's update B_{k+1} = B_k + G_{k+1} s_k^T / |s_k|² applied through the
                // earlier steps (Kelley's form, Sherman–Morrison): only B_0 is factorised.
                for (std::size_t j = 0; j + 1 < steps.size(); ++j) {
                    dx += steps[j + 1] * (steps[j].dot(dx) / steps[j].squaredNorm());
                }
                const VectorXd& sn = steps.back();
                dx /= 1.0 - sn.dot(dx) / sn.squaredNorm();
            }
            if (!allFinite(dx)) return false;
            steps.push_back(dx);
            x += dx;
            const double size = scaledNorm(dx);
            if (size <= options_.newtonTolerance * std::max(1.0, scaledNorm(x))) return true;
            if (size > options_.chordContraction * last) {
                if (!refresh) return false;
                refresh = false;
                steps.clear();
                VectorXd Fp;
                MatrixXd Fu;
                ++branch_.jacobianEvaluations;
                if (!evaluate(x, F, Fu, Fp)) return false;
                haveF = true;
                MatrixXd A(n_ + 1, n_ + 1);
                A.topLeftCorner(n_, n_) = Fu;
                A.topRightCorner(n_, 1) = Fp;
                A.bottomRows(1) = tRef.transpose();
                refreshed.compute(A);
                lu = &refreshed;
                last = std::numeric_limits<double>::infinity();
                continue;
            }
            last = size;
        }
        return false;
    }

    // The unit tangent oriented by t_ref and the sign of det [F_u F_p; t^T] (equal to that with
    // t_ref in the last row, as t_ref · t > 0).
    bool tangent(const MatrixXd& Fu, const VectorXd& Fp, const VectorXd& tRef, VectorXd& t,
                 int& detSign) const {
        MatrixXd A(n_ + 1, n_ + 1);
        A.topLeftCorner(n_, n_) = Fu;
        A.topRightCorner(n_, 1) = Fp;
        A.bottomRows(1) = tRef.transpose();
        const Eigen::PartialPivLU<MatrixXd> lu(A);
        VectorXd e = VectorXd::Zero(n_ + 1);
        e[n_] = 1.0;
        t = lu.solve(e);
        const double norm = t.norm();
        if (!std::isfinite(norm) || norm == 0.0) return false;
        t /= norm;
        detSign = determinantSign(lu);
        return true;
    }

    // A node at a converged x: tangent, spectrum, stability, test-function signs.
    bool makeNode(const VectorXd& x, const MatrixXd& Fu, const VectorXd& Fp, const VectorXd& tRef,
                  int iterations, Node& node) const {
        node.x = x;
        node.Fu = Fu;
        node.Fp = Fp;
        node.chord.reset();
        ContinuationPoint& point = node.point;
        point.u = x.head(n_);
        point.p = x[n_];
        point.newtonIterations = iterations;
        int detSign = 1;
        if (!tangent(Fu, Fp, tRef, point.tangent, detSign)) return false;
        Signature& sig = node.signature;
        sig.tangentP = point.tangent[n_];
        sig.bordered = detSign;
        sig.hopf = sig.periodDoubling = sig.neimarkSacker = Signed{};
        point.spectrum.resize(0);
        point.stable = false;
        point.unstableCount = 0;
        if (problem_.spectrumKind != SpectrumKind::None) {
            bool ok = true;
            if (problem_.spectrum) {
                ok = problem_.spectrum(point.u, point.p, Fu, point.spectrum);
            } else if (problem_.spectrumKind == SpectrumKind::Eigenvalues) {
                Eigen::EigenSolver<MatrixXd> solver(Fu, false);
                ok = solver.info() == Eigen::Success;
                if (ok) point.spectrum = solver.eigenvalues();
            } else {
                ok = false;
            }
            if (ok) {
                point.unstableCount = unstableCount(point.spectrum, problem_.spectrumKind,
                                                    options_.stabilityTolerance);
                point.stable = point.unstableCount == 0;
                if (problem_.spectrumKind == SpectrumKind::Eigenvalues) {
                    sig.hopf = hopfSign(point.spectrum);
                } else {
                    sig.periodDoubling = periodDoublingSign(point.spectrum);
                    sig.neimarkSacker = neimarkSackerSign(point.spectrum);
                }
            } else {
                point.spectrum.resize(0);
            }
        }
        sig.tests.clear();
        for (const ContinuationTestFunction& test : problem_.testFunctions) {
            sig.tests.push_back(test.value ? test.value(point.u, point.p) : 0.0);
        }
        return true;
    }

    // The corrected node at arclength s along the step from `from`.
    bool nodeAt(const Node& from, double s, Node& node) {
        VectorXd x, F, Fp;
        MatrixXd Fu;
        int iterations = 0;
        if (options_.chordCorrector && from.Fu.size() > 0) {
            if (correctChord(from, s, x, iterations)) {
                ++branch_.jacobianEvaluations;
                return evaluate(x, F, Fu, Fp) &&
                       makeNode(x, Fu, Fp, from.point.tangent, iterations, node);
            }
            const int chordIterations = iterations;
            if (!correct(from.x, from.point.tangent, s, x, Fu, Fp, iterations)) return false;
            iterations += chordIterations;
        } else if (!correct(from.x, from.point.tangent, s, x, Fu, Fp, iterations)) {
            return false;
        }
        return makeNode(x, Fu, Fp, from.point.tangent, iterations, node);
    }

    struct Change {
        ContinuationEventType type;
        std::size_t test = 0;  // for TestFunction
    };

    static int component(const Signature& sig, const Change& change) {
        switch (change.type) {
            case ContinuationEventType::Fold:
                return signOf(sig.tangentP);
            case ContinuationEventType::BranchPoint:
                return sig.bordered;
            case ContinuationEventType::Hopf:
                return sig.hopf.sign;
            case ContinuationEventType::PeriodDoubling:
                return sig.periodDoubling.sign;
            case ContinuationEventType::NeimarkSacker:
                return sig.neimarkSacker.sign;
            case ContinuationEventType::TestFunction:
                return change.test < sig.tests.size() ? signOf(sig.tests[change.test]) : 1;
        }
        return 1;
    }

    // A continuous value with the component's sign, for regula falsi; not finite where there
    // is none (the bordered determinant, which is bisected).
    static double componentValue(const Signature& sig, const Change& change) {
        switch (change.type) {
            case ContinuationEventType::Fold:
                return sig.tangentP;
            case ContinuationEventType::BranchPoint:
                return std::numeric_limits<double>::infinity();
            case ContinuationEventType::Hopf:
                return sig.hopf.value();
            case ContinuationEventType::PeriodDoubling:
                return sig.periodDoubling.value();
            case ContinuationEventType::NeimarkSacker:
                return sig.neimarkSacker.value();
            case ContinuationEventType::TestFunction:
                return change.test < sig.tests.size() ? sig.tests[change.test] : 1.0;
        }
        return 1.0;
    }

    std::vector<Change> changes(const Signature& a, const Signature& b) const {
        std::vector<Change> out;
        auto check = [&](ContinuationEventType type, bool enabled) {
            const Change c{type, 0};
            if (enabled && component(a, c) != component(b, c)) out.push_back(c);
        };
        check(ContinuationEventType::Fold, options_.detectFolds);
        check(ContinuationEventType::BranchPoint, options_.detectBranchPoints);
        const bool spectral = options_.detectSpectrumEvents;
        check(ContinuationEventType::Hopf, spectral);
        check(ContinuationEventType::PeriodDoubling, spectral);
        check(ContinuationEventType::NeimarkSacker, spectral);
        for (std::size_t k = 0; k < a.tests.size() && k < b.tests.size(); ++k) {
            const Change c{ContinuationEventType::TestFunction, k};
            if (component(a, c) != component(b, c)) out.push_back(c);
        }
        return out;
    }

    // The sign change of one component on [0, sEnd] in arclength, to locateTolerance: the
    // Illinois variant of regula falsi on the component's value (bisection where it has none
    // or the secant leaves the bracket), each trial point corrected onto the branch. A trial
    // within half the tolerance of an end moves to half the tolerance, so that the bracket
    // closes once the root is found.
    std::optional<std::pair<double, Node>> locate(const Node& from, const Node& to, double sEnd,
                                                  const Change& change) {
        const int left = component(from.signature, change);
        const double tolerance = options_.locateTolerance;
        double lo = 0.0, hi = sEnd;
        double fLo = componentValue(from.signature, change);
        double fHi = componentValue(to.signature, change);
        int lastSide = 0;
        std::optional<Node> best;
        double bestS = 0.0;
        for (int trial = 0; trial < 60 && hi - lo > tolerance; ++trial) {
            double mid = 0.5 * (lo + hi);
            if (std::isfinite(fLo) && std::isfinite(fHi) && fLo != fHi) {
                const double secant = lo + fLo * (hi - lo) / (fLo - fHi);
                if (secant > lo && secant < hi) {
                    mid = std::clamp(secant, lo + 0.5 * tolerance, hi - 0.5 * tolerance);
                }
            }
            Node node;
            if (!nodeAt(from, mid, node)) break;
            const double f = componentValue(node.signature, change);
            if (component(node.signature, change) == left) {
                lo = mid;
                fLo = f;
                if (lastSide < 0) fHi *= 0.5;
                lastSide = -1;
            } else {
                hi = mid;
                fHi = f;
                if (lastSide > 0) fLo *= 0.5;
                lastSide = +1;
            }
            best = std::move(node);
            bestS = mid;
        }
        if (!best) return std::nullopt;
        ContinuationPoint& point = best->point;
        if (change.type == ContinuationEventType::Hopf ||
            change.type == ContinuationEventType::NeimarkSacker) {
            double frequency = 0.0;
            if (!criticalPairIsComplex(point.spectrum, problem_.spectrumKind, frequency)) {
                return std::nullopt;  // a neutral saddle
            }
            locatedFrequency_ = frequency;
        }
        return std::make_pair(bestS, std::move(*best));
    }

    // Events between `from` and `to` (sTo along from's tangent), appended in arclength order.
    void addEventsBetween(const Node& from, const Node& to, double sTo) {
        struct Located {
            double s;
            Node node;
            ContinuationEvent event;
        };
        std::vector<Located> located;
        for (const Change& change : changes(from.signature, to.signature)) {
            locatedFrequency_ = 0.0;
            auto found = locate(from, to, sTo, change);
            if (!found) continue;
            ContinuationEvent event;
            event.type = change.type;
            event.name = change.type == ContinuationEventType::TestFunction
                             ? problem_.testFunctions[change.test].name
                             : continuationEventTypeName(change.type);
            event.parameter = found->second.point.p;
            event.u = found->second.point.u;
            event.frequency = locatedFrequency_;
            found->second.point.event = event.name;
            located.push_back({found->first, std::move(found->second), std::move(event)});
        }
        std::sort(located.begin(), located.end(),
                  [](const Located& a, const Located& b) { return a.s < b.s; });
        const double arclength = from.point.arclength;
        for (Located& l : located) {
            l.node.point.arclength = arclength + l.s;
            l.event.index = branch_.points.size();
            branch_.points.push_back(std::move(l.node.point));
            branch_.events.push_back(std::move(l.event));
        }
    }

    // The point where the branch leaves the interval, on the bound, from a step that crossed it.
    bool endNode(const Node& from, const Node& beyond, double bound, Node& node) {
        const double pFrom = from.x[n_], pBeyond = beyond.x[n_];
        const double f = pBeyond == pFrom ? 1.0 : (bound - pFrom) / (pBeyond - pFrom);
        VectorXd u = from.point.u + f * (beyond.point.u - from.point.u);
        ContinuationOptions fixed = options_;
        const int iterations = correctAtFixedParameter(problem_, u, bound, fixed);
        if (iterations < 0) return false;
        branch_.newtonIterations += iterations;
        branch_.jacobianEvaluations += iterations + 1;
        VectorXd x(n_ + 1), F, Fp;
        x.head(n_) = u;
        x[n_] = bound;
        MatrixXd Fu;
        if (!evaluate(x, F, Fu, Fp)) return false;
        return makeNode(x, Fu, Fp, from.point.tangent, iterations, node);
    }

    void run(const VectorXd& u0, double p0) {
        const ContinuationOptions& o = options_;
        VectorXd u = u0;
        const int startIterations = correctAtFixedParameter(problem_, u, p0, o);
        if (startIterations < 0) {
            branch_.status = ContinuationStatus::InitialPointFailed;
            branch_.message = "Newton did not converge at the start parameter";
            return;
        }
        branch_.newtonIterations += startIterations;
        branch_.jacobianEvaluations += startIterations + 1;
        VectorXd x(n_ + 1), F, Fp;
        x.head(n_) = u;
        x[n_] = p0;
        MatrixXd Fu;
        if (!evaluate(x, F, Fu, Fp)) {
            branch_.status = ContinuationStatus::InitialPointFailed;
            branch_.message = "F cannot be evaluated at the start point";
            return;
        }
        // The initial tangent has a p-component of the requested sign.
        VectorXd ep = VectorXd::Zero(n_ + 1);
        ep[n_] = o.direction < 0 ? -1.0 : 1.0;
        Node current;
        if (!makeNode(x, Fu, Fp, ep, startIterations, current)) {
            branch_.status = ContinuationStatus::InitialPointFailed;
            branch_.message = "the start point is singular (no tangent)";
            return;
        }
        branch_.points.push_back(current.point);
        ++branch_.regularPoints;

        double h = std::clamp(o.initialStep, o.minStep, o.maxStep);
        const double cosMax = std::cos(o.maxTangentAngle);
        while (true) {
            if (o.cancel != nullptr && o.cancel->load(std::memory_order_relaxed)) {
                branch_.status = ContinuationStatus::Cancelled;
                branch_.message = "cancelled";
                return;
            }
            if (branch_.regularPoints >= o.maxPoints) {
                branch_.status = ContinuationStatus::MaxPoints;
                branch_.message = "reached the maximum number of points";
                return;
            }
            Node next;
            const bool ok =
                nodeAt(current, h, next) && next.point.tangent.dot(current.point.tangent) >= cosMax;
            if (!ok) {
                ++branch_.rejectedSteps;
                h *= 0.5;
                if (h < o.minStep) {
                    branch_.status = ContinuationStatus::StepTooSmall;
                    branch_.message = "the corrector failed at the minimum step";
                    return;
                }
                continue;
            }
            const double p = next.x[n_];
            bool atEnd = false;
            double sNext = h;
            if (p < o.parameterMin || p > o.parameterMax) {
                const double bound = p < o.parameterMin ? o.parameterMin : o.parameterMax;
                Node end;
                if (endNode(current, next, bound, end)) {
                    next = std::move(end);
                    sNext = current.point.tangent.dot(next.x - current.x);
                }
                atEnd = true;
            }
            addEventsBetween(current, next, sNext);
            next.point.arclength = current.point.arclength + sNext;
            branch_.points.push_back(next.point);
            if (!atEnd) ++branch_.regularPoints;
            if (o.progress) o.progress({branch_.points.size(), next.point.p});
            if (atEnd) {
                branch_.status = ContinuationStatus::ReachedEnd;
                branch_.message = "reached the end of the parameter interval";
                return;
            }
            const int fast = o.chordCorrector ? o.fastChordIterations : o.fastIterations;
            const double largest =
                std::max(o.maxStep, o.maxStepRelative * next.x.lpNorm<Eigen::Infinity>());
            if (next.point.newtonIterations <= fast) h = std::min(h * o.stepGrowth, largest);
            if (o.targetTangentAngle > 0.0) {
                const double cosine =
                    std::clamp(next.point.tangent.dot(current.point.tangent), -1.0, 1.0);
                const double angle = std::acos(cosine);
                if (angle > 0.0) {
                    h = std::min(h, std::max(o.minStep, sNext * o.targetTangentAngle / angle));
                }
            }
            if (o.spectralStepControl > 0.0) {
                h = std::min(h, spectralStep(current, next, sNext, o.spectralStepFloor * largest));
            }
            current = std::move(next);
        }
    }

  private:
    // The step spectralStepControl allows after a step of length s from a to b. The spectrum's
    // distances to the critical set (|μ| − 1 or Re λ), sorted, are continuous along the branch
    // (order statistics of continuous functions), so each is compared with itself one point
    // back, without matching eigenvalues between points.
    double spectralStep(const Node& a, const Node& b, double s, double floor) const {
        double step = std::numeric_limits<double>::infinity();
        const std::vector<double> before = criticalDistances(a.point.spectrum);
        const std::vector<double> after = criticalDistances(b.point.spectrum);
        if (!(s > 0.0) || before.size() != after.size()) return step;
        for (std::size_t k = 0; k < after.size(); ++k) {
            const double rate = std::fabs(after[k] - before[k]) / s;
            if (rate > 0.0) {
                step = std::min(step, options_.spectralStepControl * std::fabs(after[k]) / rate);
            }
        }
        return std::max(step, std::max(floor, options_.minStep));
    }

    std::vector<double> criticalDistances(const VectorXcd& spectrum) const {
        std::vector<double> d(static_cast<std::size_t>(spectrum.size()));
        for (Eigen::Index k = 0; k < spectrum.size(); ++k) {
            d[static_cast<std::size_t>(k)] = problem_.spectrumKind == SpectrumKind::Multipliers
                                                 ? std::abs(spectrum[k]) - 1.0
                                                 : spectrum[k].real();
        }
        std::sort(d.begin(), d.end());
        return d;
    }

    const ContinuationProblem& problem_;
    const ContinuationOptions& options_;
    ContinuationBranch& branch_;
    const Eigen::Index n_;
    double locatedFrequency_ = 0.0;
};

}  // namespace

int correctAtFixedParameter(const ContinuationProblem& problem, VectorXd& u, double p,
                            const ContinuationOptions& options) {
    const Eigen::Index n = static_cast<Eigen::Index>(problem.dimension);
    if (u.size() != n || !problem.evaluate) return -1;
    VectorXd F(n);
    MatrixXd Fu(n, n);
    const int limit = 4 * std::max(1, options.maxNewtonIterations);
    for (int it = 1; it <= limit; ++it) {
        if (!problem.evaluate(u, p, F, &Fu, nullptr) || !F.allFinite() || !Fu.allFinite()) {
            return -1;
        }
        const VectorXd du = Fu.partialPivLu().solve(-F);
        if (!du.allFinite()) return -1;
        u += du;
        if (scaledNorm(du) <= options.newtonTolerance * std::max(1.0, scaledNorm(u))) return it;
    }
    return -1;
}

ContinuationBranch continueBranch(const ContinuationProblem& problem, const VectorXd& u0, double p0,
                                  const ContinuationOptions& options) {
    ContinuationBranch branch;
    if (!problem.evaluate || static_cast<std::size_t>(u0.size()) != problem.dimension) {
        branch.status = ContinuationStatus::InitialPointFailed;
        branch.message = "the problem has no F or the start point has the wrong size";
        return branch;
    }
    Engine engine(problem, options, branch);
    engine.run(u0, p0);
    return branch;
}

}  // namespace chainlab
