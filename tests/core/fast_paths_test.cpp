// The fast paths give the reference path's results within the tolerance: the inline kernel
// equals ChainDynamics (rhs, Jacobian), DOP853 matches odeint's dopri5 on the sampled grid and
// in the steady-state analysis, the tridiagonal Rosenbrock4 reproduces odeint's rosenbrock4 with
// the dense LU step for step, and batch runs do not depend on the number of threads. DOP853's
// stages on raw arrays equal those through vectors, the end of a run is a step of its own, and
// the FFTW cross-correlation equals the direct lag sum and the kissfft transform it replaced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <thread>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <unsupported/Eigen/FFT>

#include "analyse/correlation_engine.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/dynamics.hpp"
#include "integrate/exciter_sampler.hpp"
#include "integrate/rosenbrock_coefficients.hpp"
#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/dop853.hpp"
#include "testing_support.hpp"

namespace chainlab {
namespace {

ChainDynamics frictionChain(std::size_t n) {
    Chain c = uniformChain(n, 1.0, 0.1, 0.02);
    c.alphaLeft[1] = 1.7;  // non-uniform, so that A is not symmetric
    c.betaRight[0] = 0.3;
    Excitation e;
    e.a0 = 2.5;
    e.Omega = 0.1;
    e.phase = 0.4;
    Friction f;
    f.enabled = true;
    f.eta = 30.0;
    return ChainDynamics(c, e, f);
}

TEST(FastPaths, KernelEqualsReferenceRhsAndJacobian) {
    for (std::size_t n : {1u, 2u, 3u, 7u}) {
        const ChainDynamics d = frictionChain(std::max<std::size_t>(n, 2));
        const std::size_t m = d.stateSize(), k = d.size();
        std::vector<double> y(m), f0(m), f1(m), J(m * m), dfdt(m);
        for (std::size_t i = 0; i < m; ++i) y[i] = 0.4 * std::sin(1.0 + 1.7 * double(i));
        const detail::ChainKernel kernel(d);
        d.rhs(y.data(), f0.data(), 0.9);
        kernel.rhs<0>(y.data(), f1.data(), 0.9);
        for (std::size_t i = 0; i < m; ++i) EXPECT_NEAR(f1[i], f0[i], 1e-14) << i;
        d.jacobian(y.data(), 0.9, J.data(), dfdt.data());
        std::vector<double> as(k), ad(k), au(k), bs(k), bd(k), bu(k);
        double dV1dt = 0.0;
        kernel.jacobian(y.data(), 0.9, as.data(), ad.data(), au.data(), bs.data(), bd.data(),
                        bu.data(), dV1dt);
        for (std::size_t i = 0; i < k; ++i) {
            const double* row = &J[(k + i) * m];
            EXPECT_NEAR(ad[i], row[i], 1e-14);
            EXPECT_NEAR(bd[i], row[k + i], 1e-14);
            if (i > 0) {
                EXPECT_NEAR(as[i], row[i - 1], 1e-14);
                EXPECT_NEAR(bs[i], row[k + i - 1], 1e-14);
            }
            if (i + 1 < k) {
                EXPECT_NEAR(au[i], row[i + 1], 1e-14);
                EXPECT_NEAR(bu[i], row[k + i + 1], 1e-14);
            }
        }
        EXPECT_NEAR(dV1dt, dfdt[k], 1e-14);
    }
    // The compile-time size gives the same numbers.
    const ChainDynamics d = frictionChain(3);
    std::vector<double> y{0.1, -0.2, 0.3, 0.05, 0.0, -0.4}, a(6), b(6);
    detail::ChainKernel(d).rhs<3>(y.data(), a.data(), 2.0);
    d.rhs(y.data(), b.data(), 2.0);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(a[i], b[i], 1e-14);
}

// A uniform chain's interior loop reads its coefficients from registers: the same numbers as the
// loop over the coefficient arrays, bit for bit, and the flag only where every interior link is
// the same.
TEST(FastPaths, UniformInteriorKernelEqualsTheGeneralLoop) {
    Excitation e;
    e.a0 = 0.5;
    e.Omega = 1.3;
    for (std::size_t n : {3u, 10u, 1000u}) {
        const ChainDynamics uniform(uniformChain(n, 1.0, 0.1, 0.02), e, Friction{});
        detail::ChainKernel kernel(uniform);
        ASSERT_TRUE(kernel.uniformInterior) << n;
        std::vector<double> y(2 * n), fast(2 * n), general(2 * n), reference(2 * n);
        for (std::size_t i = 0; i < 2 * n; ++i) y[i] = 0.4 * std::sin(1.0 + 1.7 * double(i));
        kernel.rhs<0>(y.data(), fast.data(), 0.9);
        kernel.uniformInterior = false;
        kernel.rhs<0>(y.data(), general.data(), 0.9);
        uniform.rhs(y.data(), reference.data(), 0.9);
        for (std::size_t i = 0; i < 2 * n; ++i) {
            EXPECT_EQ(fast[i], general[i]) << n << " " << i;
            EXPECT_NEAR(fast[i], reference[i], 1e-14) << n << " " << i;
        }
        // One interior link different (its right coefficient, the next one's left): not uniform.
        Chain c = uniformChain(n, 1.0, 0.1, 0.02);
        c.gammaRight[n / 2] = c.gammaLeft[n / 2 + 1] = 0.03;
        const ChainDynamics perturbed(c, e, Friction{});
        EXPECT_FALSE(detail::ChainKernel(perturbed).uniformInterior) << n;
    }
    // The end links (to the exciter, the free end) may differ: still uniform inside.
    Chain c = uniformChain(5, 1.0, 0.1, 0.02);
    c.alphaLeft[0] = 3.0;
    c.betaLeft[4] = 0.7;
    EXPECT_TRUE(detail::ChainKernel(ChainDynamics(c, e, Friction{})).uniformInterior);
}

struct Sampled {
    std::vector<double> X;
    RunOutcome outcome;
    SteadyStateSummary summary;
};

Sampled runWith(Scenario s, Method method) {
    s.run.method = method;
    const testing::AnalysedRun run = testing::runAndAnalyse(s);
    Sampled out{{}, run.outcome, run.summary};
    for (std::size_t i = 1; i < run.window.X.size(); ++i)
        out.X.insert(out.X.end(), run.window.X[i].begin(), run.window.X[i].end());
    return out;
}

TEST(FastPaths, Dop853MatchesDopri5OnTheGridAndInTheAnalysis) {
    for (std::size_t n : {3u, 10u}) {
        Scenario s = basicScenario(n);
        s.run.tauEnd = n == 3 ? 600.0 : 300.0;
        const Sampled ref = runWith(s, Method::Dopri5);
        const Sampled fast = runWith(s, Method::Dop853);
        ASSERT_EQ(fast.outcome.status, RunStatus::Finished);
        EXPECT_EQ(fast.outcome.stats.method, Method::Dop853);
        ASSERT_EQ(ref.X.size(), fast.X.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < ref.X.size(); ++i)
            worst = std::max(worst, std::fabs(ref.X[i] - fast.X[i]));
        EXPECT_LT(worst, 1e-6) << "n = " << n;  // both at rtol 1e-8: global errors ~1e-8..1e-7
        // Far fewer evaluations is the point of the fast path.
        EXPECT_LT(fast.outcome.stats.rhsEvaluations, ref.outcome.stats.rhsEvaluations / 2 + 1);
        ASSERT_TRUE(fast.summary.valid);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_NEAR(fast.summary.oscillators[i].dtauMax, ref.summary.oscillators[i].dtauMax,
                        1e-5);
            EXPECT_NEAR(fast.summary.oscillators[i].amplitude, ref.summary.oscillators[i].amplitude,
                        1e-7);
        }
        // Automatic now means the fast path without friction.
        EXPECT_EQ(s.resolvedMethod(), Method::Dop853);
    }
}

TEST(FastPaths, Dop853ConvergesAtHighOrderWithAccurateDenseOutput) {
    // Against the exact solution of a harmonic oscillator, through odeint's integrate_times.
    auto system = [](const std::vector<double>& y, std::vector<double>& f, double) {
        f[0] = y[1];
        f[1] = -4.0 * y[0];
    };
    detail::Dop853Dense<2> stepper(1e-12, 1e-12, 0.0);
    stepper.bind(&system);
    std::vector<double> y{1.0, 0.0}, times;
    for (int i = 0; i <= 400; ++i) times.push_back(0.0173 * i);
    double worst = 0.0;
    boost::numeric::odeint::integrate_times(stepper, system, y, times.begin(), times.end(), 0.01,
                                            [&](const std::vector<double>& x, double t) {
                                                worst = std::max(
                                                    worst, std::fabs(x[0] - std::cos(2.0 * t)));
                                            });
    EXPECT_LT(worst, 1e-10);
}

TEST(FastPaths, TridiagonalRosenbrockReproducesOdeintRosenbrock4StepForStep) {
    namespace odeint = boost::numeric::odeint;
    namespace ublas = boost::numeric::ublas;
    Scenario s = basicScenario(10);
    s.friction.enabled = true;
    // η = 1e3: still stiff (∂f/∂X' ≈ 32) but without the η = 1e5 stick-slip sensitivity that
    // amplifies rounding differences between two LU orderings into different step sequences.
    s.friction.eta = 1e3;
    s.excitation.a0 = 2.5;
    s.excitation.Omega = 0.1;
    s.initialX = {0.0};
    s.run.tauEnd = 12.0;
    // Reference: odeint's rosenbrock4 with the dense uBLAS LU on ChainDynamics, same grid.
    const ChainDynamics d(s.buildChain(), s.excitation, s.friction);
    auto rhs = [&](const ublas::vector<double>& y, ublas::vector<double>& f, double t) {
        d.rhs(&y[0], &f[0], t);
    };
    auto jac = [&](const ublas::vector<double>& y, ublas::matrix<double>& J, double t,
                   ublas::vector<double>& dfdt) { d.jacobian(&y[0], t, &J.data()[0], &dfdt[0]); };
    // odeint's rosenbrock4 with the d4 sign corrected (rosenbrock_coefficients.hpp).
    auto stepper = odeint::make_dense_output(
        s.run.atol, s.run.rtol, s.excitation.period() / 4.0,
        odeint::rosenbrock4<double, detail::CorrectedRosenbrockCoefficients>());
    ublas::vector<double> y0(20, 0.0), out(20);
    Simulator simulator(s);
    stepper.initialize(y0, 0.0, simulator.gridStep() / 16.0);
    std::vector<double> last;
    std::uint64_t steps = 0;
    const double h = simulator.gridStep();
    const auto lastSample = static_cast<long>(std::floor(s.run.tauEnd / h + 1e-9));
    double worst = 0.0;
    std::vector<double> refSamples;
    // The sample at τ = 0 is the initial state: before the first step the dense output has no
    // interval to interpolate in (its previous state is uninitialised uBLAS storage).
    for (std::size_t i = 0; i < 10; ++i) refSamples.push_back(y0[i]);
    for (long k = 1; k <= lastSample; ++k) {
        while (stepper.current_time() < k * h) {
            stepper.do_step(std::make_pair(rhs, jac));
            ++steps;
        }
        stepper.calc_state(k * h, out);
        for (std::size_t i = 0; i < 10; ++i) refSamples.push_back(out[i]);
    }
    std::size_t at = 0;
    const RunOutcome outcome = simulator.advanceTo(s.run.tauEnd, [&](TraceChunkPtr chunk) {
        for (double x : chunk->X) worst = std::max(worst, std::fabs(x - refSamples.at(at++)));
    });
    EXPECT_EQ(at, refSamples.size());
    // Same method, same steps: only the two LU orderings round differently (seen: 2e-12).
    EXPECT_LT(worst, 1e-9);
    EXPECT_NEAR(double(outcome.stats.steps), double(steps), 0.002 * double(steps));
}

TEST(FastPaths, BatchDoesNotDependOnThreadsAndEqualsSingleRuns) {
    std::vector<Scenario> cells;
    for (double Omega : {0.4, 1.2, 2.0736}) {
        Scenario s = basicScenario(3);
        s.excitation.Omega = Omega;
        s.run.tauEnd = 150.0;
        cells.push_back(s);
    }
    const std::vector<BatchResult> one = runBatch(cells, 1), two = runBatch(cells, 2);
    ASSERT_EQ(one.size(), 3u);
    for (std::size_t k = 0; k < cells.size(); ++k) {
        EXPECT_EQ(one[k].endState, two[k].endState);
        EXPECT_EQ(one[k].outcome.stats.steps, two[k].outcome.stats.steps);
        ASSERT_TRUE(one[k].summary.valid);
        const testing::AnalysedRun single = testing::runAndAnalyse(cells[k]);
        EXPECT_EQ(single.summary.oscillators[2].dtauMax, one[k].summary.oscillators[2].dtauMax);
        // The end state is at τ_end exactly: one grid step beyond the last sample at most.
        Simulator sim(cells[k]);
        sim.advanceTo(cells[k].run.tauEnd, nullptr);
        EXPECT_LE(cells[k].run.tauEnd - sim.tau(), sim.gridStep());
        std::vector<double> y;
        EXPECT_TRUE(sim.stateAt(cells[k].run.tauEnd, y));
        EXPECT_EQ(y, one[k].endState);
        EXPECT_FALSE(sim.stateAt(cells[k].run.tauEnd + sim.gridStep(), y));
    }
}

// The state between the last sample and the next: at the start, before any step, the initial
// state itself; after a slice, at the last sample's time, that sample (the same dense output),
// for each method.
TEST(FastPaths, StateAtTheLastSampleIsThatSample) {
    for (const Method method : {Method::Dop853, Method::Dopri5, Method::Rosenbrock4}) {
        Scenario s = basicScenario(3);
        s.run.method = method;
        s.initialX = {0.25, -0.1, 0.05};
        s.initialV = {0.0, 0.3, -0.2};
        s.run.tauEnd = 40.0;
        Simulator sim(s);
        std::vector<double> y;
        ASSERT_TRUE(sim.stateAt(0.0, y)) << methodName(method);
        const std::vector<double> initial{0.25, -0.1, 0.05, 0.0, 0.3, -0.2};
        EXPECT_EQ(y, initial) << methodName(method);
        std::vector<double> last;
        double lastTau = -1.0;
        sim.advanceTo(20.0, [&](TraceChunkPtr chunk) {
            const std::size_t k = chunk->samples() - 1;
            lastTau = chunk->tau[k];
            last.assign(chunk->X.begin() + static_cast<long>(3 * k),
                        chunk->X.begin() + static_cast<long>(3 * k + 3));
            last.insert(last.end(), chunk->V.begin() + static_cast<long>(3 * k),
                        chunk->V.begin() + static_cast<long>(3 * k + 3));
        });
        ASSERT_EQ(sim.tau(), lastTau) << methodName(method);
        ASSERT_TRUE(sim.stateAt(lastTau, y)) << methodName(method);
        EXPECT_EQ(y, last) << methodName(method);
        EXPECT_FALSE(sim.stateAt(lastTau - sim.gridStep(), y)) << methodName(method);
    }
}

// runAnalysed skips the samples before the window; it must give what the full trace gives.
TEST(FastPaths, WindowOnlyRunEqualsTheFullTraceRun) {
    for (std::size_t n : {3u, 12u}) {
        Scenario s = basicScenario(n);
        s.run.tauEnd = 200.0;
        for (bool friction : {false, true}) {
            s.friction.enabled = friction;
            const BatchResult fast = runAnalysed(s), full = runAnalysedTrace(s);
            ASSERT_EQ(fast.outcome.status, RunStatus::Finished);
            EXPECT_EQ(fast.outcome.stats.steps, full.outcome.stats.steps);
            // DOP853's dense output costs evaluations; Rosenbrock4's does not.
            if (!friction) {
                EXPECT_LT(fast.outcome.stats.rhsEvaluations, full.outcome.stats.rhsEvaluations);
            }
            EXPECT_EQ(fast.outcome.tau, full.outcome.tau);
            EXPECT_EQ(fast.endState, full.endState);
            ASSERT_TRUE(fast.summary.valid);
            EXPECT_EQ(fast.summary.windowSamples, full.summary.windowSamples);
            for (std::size_t i = 0; i < n; ++i) {
                const OscillatorSummary &a = fast.summary.oscillators[i],
                                        &b = full.summary.oscillators[i];
                EXPECT_EQ(a.amplitude, b.amplitude);
                EXPECT_EQ(a.harmonicAmplitude, b.harmonicAmplitude);
                EXPECT_EQ(a.dtauMax, b.dtauMax);
                EXPECT_EQ(a.rMaxNeighbour, b.rMaxNeighbour);
            }
        }
    }
    // A long chain, whose window takes a step's samples at once too.
    Scenario s = basicScenario(5000);
    s.run.tauEnd = 12.0;
    s.analysis.windowPeriods = 1;
    const BatchResult fast = runAnalysed(s), full = runAnalysedTrace(s);
    ASSERT_EQ(fast.outcome.status, RunStatus::Finished);
    EXPECT_EQ(fast.endState, full.endState);
    ASSERT_TRUE(fast.summary.valid);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const OscillatorSummary &a = fast.summary.oscillators[i], &b = full.summary.oscillators[i];
        differ += a.amplitude != b.amplitude || a.harmonicAmplitude != b.harmonicAmplitude ||
                  a.minX != b.minX || a.maxX != b.maxX;
    }
    EXPECT_EQ(differ, 0u);
    Scenario bad = basicScenario(3);
    bad.run.tauEnd = -1.0;
    EXPECT_EQ(runAnalysed(bad).outcome.status, RunStatus::Failed);
}

// The exciter at the stage times from one sincos per step: within a few ulp of libm.
TEST(FastPaths, ExciterAtStageTimesEqualsDirectEvaluation) {
    const ChainDynamics d = frictionChain(3);
    detail::ChainKernel kernel(d);
    kernel.Omega = 2.0736;
    double xe[16], ve[16], worst = 0.0;
    for (double t : {0.0, 1.3, 2999.7, 2.0e4}) {
        for (double h : {1e-4, 0.05, 0.3, M_PI / 2 / kernel.Omega, 1.0}) {
            kernel.exciterAt(t, h, detail::Dop853Tableau::c, 16, xe, ve);
            for (int s = 0; s < 16; ++s) {
                const double psi =
                    kernel.Omega * (t + detail::Dop853Tableau::c[s] * h) + kernel.phase;
                worst = std::max(worst, std::fabs(xe[s] - kernel.a0 * std::cos(psi)));
                worst =
                    std::max(worst, std::fabs(ve[s] + kernel.a0 * kernel.Omega * std::sin(psi)));
            }
        }
    }
    // Both are only as good as the rounding of Ω τ: at τ = 2e4 an ulp of Ω τ is 7e-12.
    EXPECT_LT(worst, 1e-10);
    kernel.exciterAt(0.0, 0.3, detail::Dop853Tableau::c, 16, xe, ve);
    for (int s = 0; s < 16; ++s) {
        const double psi = kernel.Omega * detail::Dop853Tableau::c[s] * 0.3 + kernel.phase;
        EXPECT_NEAR(xe[s], kernel.a0 * std::cos(psi), 4e-16 * kernel.a0) << s;
    }
}

// The chain kernel as a DOP853 system four ways: stages on raw arrays (the fast path), with the
// second-order hook, through vectors, and a plain f(y, t) without hooks.
template <std::size_t N>
struct HookedKernel {
    detail::ChainKernel kernel;
    double xe[16] = {}, ve[16] = {};
    void operator()(const std::vector<double>& y, std::vector<double>& f, double t) const {
        kernel.rhs<N>(y.data(), f.data(), t);
    }
    void beginStep(double t, double h) {
        kernel.exciterAt(t, h, detail::Dop853Tableau::c, 16, xe, ve);
    }
    void stage(const std::vector<double>& y, std::vector<double>& f, int s) const {
        kernel.rhsWithExciter<N>(y.data(), f.data(), xe[s], ve[s]);
    }
};
template <std::size_t N>
struct RawKernel : HookedKernel<N> {
    void stageRaw(const double* y, double* f, int s) const {
        this->kernel.template rhsWithExciter<N>(y, f, this->xe[s], this->ve[s]);
    }
};

// With the second-order hook: the stepper writes the stage's velocities as the positions'
// derivatives itself (long states).
template <std::size_t N>
struct SecondOrderKernel : RawKernel<N> {
    void stageSecondOrder(const double* X, const double* V, double* A, int s) const {
        this->kernel.template accelerations<N>(X, V, A, this->xe[s], this->ve[s]);
    }
};

template <std::size_t N, class A, class B>
void expectSameTrajectory(std::size_t n, A a, B b) {
    detail::Dop853Dense<2 * N> sa(1e-10, 1e-8, 0.7), sb(1e-10, 1e-8, 0.7);
    sa.bind(&a);
    sb.bind(&b);
    std::vector<double> y0(2 * n, 0.0), ya(2 * n), yb(2 * n);
    for (std::size_t i = 0; i < n; ++i) y0[i] = 0.25 - 0.01 * static_cast<double>(i);
    sa.initialize(y0, 0.0, 0.01);
    sb.initialize(y0, 0.0, 0.01);
    for (int k = 0; k < 300; ++k) {
        const auto spanA = sa.do_step(a);
        const auto spanB = sb.do_step(b);
        ASSERT_EQ(spanA, spanB) << k;
        ASSERT_EQ(sa.current_state(), sb.current_state()) << k;
        if (k % 7 == 0) {
            const double t = 0.5 * (spanA.first + spanA.second);
            sa.calc_state(t, ya);
            sb.calc_state(t, yb);
            ASSERT_EQ(ya, yb) << k;
        }
    }
}

// X_0 of a step's grid samples at once (onGrid, by index) is X_0 sample by sample (by τ), bit
// for bit: runs of samples across the recurrence's anchors, one that starts where the last
// ended, a jump back, single samples, and none.
TEST(FastPaths, ExciterOnGridEqualsItsSamplesOneByOne) {
    Excitation e;
    e.a0 = 2.5;
    e.Omega = 2.0736;
    e.phase = 0.4;
    const double h = e.period() / 200.0;
    detail::ExciterSampler byTau(e, h), byIndex(e, h);
    const std::vector<std::pair<std::int64_t, std::size_t>> runs = {
        {0, 1}, {1, 13}, {14, 50}, {64, 0}, {64, 1}, {65, 200}, {3, 7}, {100000, 130}, {100130, 2}};
    std::size_t anchors = 0;
    for (const auto& [first, count] : runs) {
        std::vector<double> atOnce(count + 1, -9.0);
        byIndex.onGrid(first, count, atOnce.data());
        for (std::size_t k = 0; k < count; ++k) {
            const std::int64_t I = first + static_cast<std::int64_t>(k);
            anchors += I % 64 == 0;
            ASSERT_EQ(atOnce[k], byTau(static_cast<double>(I) * h)) << I;
        }
        EXPECT_EQ(atOnce[count], -9.0) << first;
    }
    EXPECT_GE(anchors, 4u);
    // And on from there one by one, both in the same state.
    for (std::int64_t I = 100132; I < 100200; ++I) {
        const double tau = static_cast<double>(I) * h;
        ASSERT_EQ(byIndex(tau), byTau(tau)) << I;
    }
    EXPECT_NEAR(byTau(70.0 * h), e.a0 * std::cos(e.Omega * 70.0 * h + e.phase), 1e-13);
}

TEST(FastPaths, Dop853StagesOnRawArraysEqualTheVectorInterfaces) {
    Scenario s = basicScenario(10);
    const ChainDynamics d10(s.buildChain(), s.excitation, s.friction);
    const ChainDynamics d3(basicScenario(3).buildChain(), s.excitation, s.friction);
    // n = 10 at run time, n = 3 fixed at compile time.
    expectSameTrajectory<0>(10, RawKernel<0>{{detail::ChainKernel(d10)}},
                            HookedKernel<0>{detail::ChainKernel(d10)});
    expectSameTrajectory<3>(3, RawKernel<3>{{detail::ChainKernel(d3)}},
                            HookedKernel<3>{detail::ChainKernel(d3)});
    // n = 100 and 10: velocities written by the stepper (from 128 components) or copied.
    for (std::size_t n : {100u, 10u}) {
        const ChainDynamics dn(basicScenario(n).buildChain(), s.excitation, s.friction);
        expectSameTrajectory<0>(n, SecondOrderKernel<0>{{{detail::ChainKernel(dn)}}},
                                HookedKernel<0>{detail::ChainKernel(dn)});
    }
    // Without hooks the exciter comes from libm at every stage: other roundings, other steps,
    // so equal within the (tight) tolerance only.
    detail::Dop853Dense<6> hooked(1e-13, 1e-13, 0.7), plain(1e-13, 1e-13, 0.7);
    HookedKernel<3> h{detail::ChainKernel(d3)};
    auto f = [&](const std::vector<double>& y, std::vector<double>& dy, double t) { h(y, dy, t); };
    hooked.bind(&h);
    plain.bind(&f);
    const std::vector<double> y0{0.25, 0.25, 0.25, 0.0, 0.0, 0.0};
    hooked.initialize(y0, 0.0, 0.01);
    plain.initialize(y0, 0.0, 0.01);
    while (hooked.current_time() < 50.0) hooked.do_step(h);
    while (plain.current_time() < hooked.current_time()) plain.do_step(f);
    std::vector<double> a(6), b(6);
    hooked.calc_state(50.0, a);
    plain.calc_state(50.0, b);
    for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], 1e-10);
}

// exactStateAt is one step of its own from the start of the last step: the same numbers as a
// fresh stepper's first step of that size, and far more accurate than the interpolant there.
TEST(FastPaths, Dop853StateAtTheEndOfARunIsAStepNotTheInterpolant) {
    auto system = [](const std::vector<double>& y, std::vector<double>& f, double) {
        f[0] = y[1];
        f[1] = -4.0 * y[0];
    };
    detail::Dop853Dense<2> stepper(1e-6, 1e-6, 0.0);
    stepper.bind(&system);
    stepper.initialize(std::vector<double>{1.0, 0.0}, 0.0, 0.4);
    std::pair<double, double> span;
    do {
        span = stepper.do_step(system);
    } while (span.second - span.first < 0.3);  // a long step, where the interpolant is weakest
    const double t = span.first + 0.55 * (span.second - span.first);
    std::vector<double> exact(2), dense(2), fresh(2);
    stepper.exactStateAt(t, exact);
    stepper.calc_state(t, dense);
    const double errExact = std::fabs(exact[0] - std::cos(2.0 * t));
    const double errDense = std::fabs(dense[0] - std::cos(2.0 * t));
    EXPECT_LT(errExact, 0.2 * errDense);
    // The same step by a new stepper started at the last step's start (accepted: smaller).
    std::vector<double> x0(2);
    stepper.calc_state(span.first, x0);
    detail::Dop853Dense<2> again(1e-6, 1e-6, t - span.first);
    again.bind(&system);
    again.initialize(x0, span.first, t - span.first);
    again.do_step(system);
    EXPECT_EQ(again.current_state(), exact);
    // The state at t_new is the step's own.
    stepper.exactStateAt(span.second, exact);
    EXPECT_EQ(exact, stepper.current_state());
    // The stepper goes on as if nothing happened: the dense output still describes its step.
    stepper.calc_state(t, fresh);
    EXPECT_EQ(fresh, dense);
}

// Signals with several harmonics and a slow drift, so that no lag is special.
std::vector<double> testSignal(std::size_t count, double phase) {
    std::vector<double> x(count);
    for (std::size_t I = 0; I < count; ++I) {
        const double t = 2.0 * M_PI * static_cast<double>(I) / 200.0;
        x[I] = 0.7 * std::cos(t + phase) + 0.2 * std::sin(3.0 * t - 2.0 * phase) +
               1e-5 * static_cast<double>(I) + 0.05 * std::cos(0.37 * t);
    }
    return x;
}

// r(J) as the kissfft path before FFTW: N a power of two ≥ W + lags − 1 (any such N is exact).
std::vector<double> kissCorrelation(const std::vector<double>& xi, const std::vector<double>& xj,
                                    std::size_t W, std::size_t lags) {
    const std::size_t count = xi.size(), span = W + lags - 1, start = count - span;
    std::size_t N = 4;
    while (N < span) N *= 2;
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    fft.SetFlag(Eigen::FFT<double>::Unscaled);
    std::vector<double> a(N, 0.0), b(N, 0.0), r(N);
    std::copy(xi.begin() + static_cast<long>(start + lags - 1), xi.end(),
              a.begin() + static_cast<long>(lags - 1));
    std::copy(xj.begin() + static_cast<long>(start), xj.end(), b.begin());
    std::vector<std::complex<double>> A(N / 2 + 1), B(N / 2 + 1);
    fft.fwd(A.data(), a.data(), static_cast<long>(N));
    fft.fwd(B.data(), b.data(), static_cast<long>(N));
    for (std::size_t k = 0; k < A.size(); ++k) A[k] *= std::conj(B[k]);
    fft.inv(r.data(), A.data(), static_cast<long>(N));
    r.resize(lags);
    for (double& v : r) v /= static_cast<double>(N) * static_cast<double>(W);
    return r;
}

TEST(FastPaths, FftwCorrelationEqualsTheDirectSumAndTheKissfftTransform) {
    const std::size_t lags = 200, W = 20 * lags, count = W + 3 * lags;
    const std::vector<double> x0 = testSignal(count, 0.0), x1 = testSignal(count, 1.1),
                              x2 = testSignal(count, 2.3);
    detail::CrossCorrelator correlator(count, W, lags);
    // The analysis' order: (X_1, X_0), (X_1, X_0 again), (X_2, X_0), (X_2, X_1), (X_1, X_2).
    const std::vector<std::pair<const std::vector<double>*, const std::vector<double>*>> pairs{
        {&x1, &x0}, {&x1, &x0}, {&x2, &x0}, {&x2, &x1}, {&x1, &x2}};
    for (const auto& [xi, xj] : pairs) {
        const CorrelationCurve c = correlator.correlate(xi->data(), xj->data());
        ASSERT_EQ(c.r.size(), lags);
        const std::vector<double> kiss = kissCorrelation(*xi, *xj, W, lags);
        for (std::size_t J = 0; J < lags; ++J) {
            long double sum = 0.0L;
            for (std::size_t I = count - W; I < count; ++I) {
                sum += static_cast<long double>((*xi)[I]) * (*xj)[I - J];
            }
            EXPECT_NEAR(c.r[J], static_cast<double>(sum / W), 1e-12) << J;
            EXPECT_NEAR(c.r[J], kiss[J], 1e-12) << J;
        }
        // crossCorrelation (the cheapest method for one curve: here the direct sums) agrees to
        // rounding.
        const CorrelationCurve single = crossCorrelation(xi->data(), xj->data(), count, W, lags);
        ASSERT_EQ(single.r.size(), lags);
        for (std::size_t J = 0; J < lags; ++J) EXPECT_NEAR(single.r[J], c.r[J], 1e-12) << J;
        EXPECT_NEAR(single.dtauMax, c.dtauMax, 1e-10);
    }
}

// X_0..X_n of a W1-like chain (n = 3, Ω = 2.0736, 200 samples a period) over its whole run.
SeriesWindow chainTrajectory(double tauEnd) {
    Scenario s = basicScenario(3);
    s.excitation.a0 = 0.5;
    s.excitation.Omega = 2.0736;
    s.run.samplesPerPeriod = 200;
    s.run.tauEnd = tauEnd;
    Simulator simulator(s);
    WindowCollector collector(s.size(), 0.0, simulator.gridStep());
    simulator.advanceTo(s.run.tauEnd, [&](TraceChunkPtr chunk) { collector.add(*chunk); });
    return collector.window();
}

// The direct sums (no transform) on a real trajectory: bit for bit the plain loop over I in
// order, within 1e-12 of max |r| of the exact (long double) sums and of both transform paths,
// and the same maximum.
TEST(FastPaths, DirectCorrelationIsThePlainSumAndAgreesWithTheTransforms) {
    const SeriesWindow w = chainTrajectory(80.0);  // 26 periods
    const std::size_t lags = 200, W = 20 * lags, count = w.samples();
    ASSERT_GE(count, W + lags);
    const std::size_t first = count - W;
    detail::DirectCorrelator direct(count, W, lags);
    detail::CrossCorrelator cross(count, W, lags);
    detail::SegmentCorrelator segment(count, W, lags);
    for (std::size_t i = 1; i <= 3; ++i) {
        const double *xi = w.X[i].data(), *xj = w.X[i - 1].data();
        const CorrelationCurve d = direct.correlate(xi, xj);
        const CorrelationCurve c = cross.correlate(xi, xj);
        const CorrelationCurve g = segment.correlate(xi, xj);
        ASSERT_EQ(d.r.size(), lags);
        ASSERT_EQ(d.shift, c.shift);
        double scale = 0.0;
        for (double v : d.r) scale = std::max(scale, std::fabs(v));
        ASSERT_GT(scale, 1e-3);
        for (std::size_t J = 0; J < lags; ++J) {
            double plain = 0.0;
            long double exact = 0.0L;
            for (std::size_t I = first; I < count; ++I) {
                plain += xi[I] * xj[I - J];
                exact += static_cast<long double>(xi[I]) * xj[I - J];
            }
            EXPECT_EQ(d.r[J], plain * (1.0 / static_cast<double>(W))) << i << " " << J;
            EXPECT_NEAR(d.r[J], static_cast<double>(exact / W), 1e-13 * scale) << i << " " << J;
            EXPECT_NEAR(d.r[J], c.r[J], 1e-12 * scale) << i << " " << J;
            EXPECT_NEAR(d.r[J], g.r[J], 1e-12 * scale) << i << " " << J;
        }
        EXPECT_NEAR(d.dtauMax, c.dtauMax, 1e-10) << i;
        EXPECT_NEAR(d.rMax, c.rMax, 1e-12 * scale) << i;
        EXPECT_NEAR(d.dtauMax, g.dtauMax, 1e-10) << i;
    }
}

// X_i = A cos(θ − 2πs), X_j = B cos θ over whole periods of L samples: r_J = (AB/2) cos(2π(J/L −
// s)) at every lag. Lag counts below, at and across the sums' blocks of 32 and of 40 lags.
TEST(FastPaths, DirectCorrelationIsTheClosedFormOfTwoSinusoids) {
    const double A = 0.8, B = 1.3;
    for (const std::size_t L : {7u, 32u, 45u, 80u, 200u}) {
        for (const double s : {0.0, 0.137, 0.5, 0.861}) {
            const std::size_t periods = 12, W = periods * L, count = W + L + 3;
            std::vector<double> xi(count), xj(count);
            for (std::size_t I = 0; I < count; ++I) {
                const double theta = 2 * M_PI * static_cast<double>(I) / static_cast<double>(L);
                xi[I] = A * std::cos(theta - 2 * M_PI * s);
                xj[I] = B * std::cos(theta);
            }
            detail::DirectCorrelator direct(count, W, L);
            const CorrelationCurve c = direct.correlate(xi.data(), xj.data());
            ASSERT_EQ(c.r.size(), L);
            for (std::size_t J = 0; J < L; ++J) {
                const double expected =
                    0.5 * A * B * std::cos(2 * M_PI * (static_cast<double>(J) / L - s));
                EXPECT_NEAR(c.r[J], expected, 1e-12) << L << " " << s << " " << J;
                EXPECT_EQ(c.shift[J], static_cast<double>(J) / static_cast<double>(L));
            }
            // The parabola through the samples around the maximum: within its error of s.
            EXPECT_NEAR(std::remainder(c.dtauMax - s, 1.0), 0.0, L >= 45 ? 2e-4 : 2e-2) << L;
        }
    }
    // The same geometry conditions as the transforms: too short a series gives no curve.
    std::vector<double> x(250, 1.0);
    EXPECT_TRUE(detail::DirectCorrelator(250, 200, 100).correlate(x.data(), x.data()).r.empty());
}

// The one choice of method: the direct sums while their cost over all the curves stays below
// making the plans (so the curves are the plain sums bit for bit), the transforms beyond, with
// the segment transforms once the window holds several periods.
TEST(FastPaths, CorrelatorChoosesTheMethodFromTheCostOfAllItsCurves) {
    const std::size_t lags = 200, W = 20 * lags, count = W + 2 * lags;
    const std::vector<double> xi = testSignal(count, 0.4), xj = testSignal(count, 1.7);
    const CorrelationCurve direct =
        detail::DirectCorrelator(count, W, lags).correlate(xi.data(), xj.data());
    const CorrelationCurve segment =
        detail::SegmentCorrelator(count, W, lags).correlate(xi.data(), xj.data());
    const CorrelationCurve cross =
        detail::CrossCorrelator(count, 3 * lags, lags).correlate(xi.data(), xj.data());
    ASSERT_NE(direct.r, segment.r);  // they differ by rounding, so the choice shows
    // n = 3 and 12 (W1, W5) sum directly, n = 1000 (W4) transforms.
    for (const std::size_t curves : {1u, 3u, 12u}) {
        EXPECT_EQ(detail::Correlator(count, W, lags, curves).correlate(xi.data(), xj.data()).r,
                  direct.r)
            << curves;
    }
    EXPECT_EQ(detail::Correlator(count, W, lags, 1000).correlate(xi.data(), xj.data()).r,
              segment.r);
    EXPECT_EQ(detail::Correlator(count, 3 * lags, lags, 1000).correlate(xi.data(), xj.data()).r,
              cross.r);
    // A short window's single curve: the sums are cheaper than its transforms at any count.
    const CorrelationCurve shortDirect =
        detail::DirectCorrelator(count, 100, 100).correlate(xi.data(), xj.data());
    EXPECT_EQ(detail::Correlator(count, 100, 100, 100000).correlate(xi.data(), xj.data()).r,
              shortDirect.r);
}

// Sweeps analyse cells on several threads: plans of several sizes made at once, same results.
TEST(FastPaths, FftwCorrelationOnSeveralThreadsGivesTheSerialResults) {
    const std::vector<std::size_t> periods{7, 11, 13, 20, 23, 29};
    std::vector<std::vector<double>> serial(periods.size()), parallel(periods.size());
    auto run = [&](std::size_t k, std::vector<std::vector<double>>& out) {
        const std::size_t lags = 150, W = periods[k] * lags, count = W + lags;
        const std::vector<double> a = testSignal(count, 0.3), b = testSignal(count, 0.9);
        out[k] = detail::CrossCorrelator(count, W, lags).correlate(a.data(), b.data()).r;
    };
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < periods.size(); ++k)
        threads.emplace_back(run, k, std::ref(parallel));
    for (std::thread& t : threads) t.join();
    for (std::size_t k = 0; k < periods.size(); ++k) run(k, serial);
    for (std::size_t k = 0; k < periods.size(); ++k) {
        ASSERT_EQ(serial[k].size(), 150u);
        EXPECT_EQ(parallel[k], serial[k]) << periods[k];
    }
}

// The step control's powers (dop853::piFactor): log2Approx within 3.5e-3 of log2 on the normal
// doubles (0 and denormals far below every clamp), exp2Approx within 6e-5 relative
// on the range the factors take, and the factors clamped to [1/6, 1/0.333] as Hairer's.
TEST(FastPaths, StepFactorPowersHoldTheirBounds) {
    double worstLog = 0.0;
    for (double x = 2.3e-308; x < 1e308; x *= 1.0137) {
        worstLog = std::max(worstLog, std::fabs(detail::fastmath::log2Approx(x) - std::log2(x)));
    }
    EXPECT_LT(worstLog, 3.5e-3);
    EXPECT_EQ(detail::fastmath::log2Approx(1.0), 0.0);
    EXPECT_EQ(detail::fastmath::log2Approx(0.25), -2.0);
    EXPECT_LT(detail::fastmath::log2Approx(0.0), -1000.0);
    EXPECT_LT(detail::fastmath::log2Approx(1e-310), -1000.0);
    double worstExp = 0.0;
    for (double y = -130.0; y <= 10.0; y += 0.0173) {
        worstExp =
            std::max(worstExp, std::fabs(detail::fastmath::exp2Approx(y) / std::exp2(y) - 1.0));
    }
    EXPECT_LT(worstExp, 6e-5);
    EXPECT_EQ(detail::fastmath::exp2Approx(-3.0), 0.125);
    const double divisor = detail::dop853::piLogDivisor(std::log2(0.3));
    for (double err : {0.0, 1e-300, 1e-12, 0.01, 0.3, 1.0, 50.0, 1e30}) {
        const double l = detail::fastmath::log2Approx(err);
        const double fac = detail::dop853::piFactor(l, divisor);
        EXPECT_GE(fac, (1.0 / 6.0) * (1.0 - 1e-4)) << err;
        EXPECT_LE(fac, (1.0 / 0.333) * (1.0 + 1e-4)) << err;
        // Against the powers themselves: err^(15/128) / err_old^β / safe, clamped.
        const double exact = std::pow(err, 15.0 / 128.0) / std::pow(0.3, 5.0 / 128.0) / 0.9;
        const double clamped = std::max(1.0 / 6.0, std::min(1.0 / 0.333, exact));
        EXPECT_NEAR(fac / clamped, 1.0, 1e-3) << err;
    }
    EXPECT_NEAR(detail::dop853::piRejectFactor(detail::fastmath::log2Approx(2.0)),
                std::pow(2.0, 15.0 / 128.0) / 0.9, 1e-3);
}

}  // namespace
}  // namespace chainlab
