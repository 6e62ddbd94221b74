// The steady-state analysis' fast paths against the reference ones: runAnalysed (the window in
// one column block, no trace) against runAnalysedTrace (every sample through chunks and a
// WindowCollector) on a long chain (n = 1000, W4's set on a shorter run), and the analysis'
// correlations (X_0 in closed form when it is the exciter's cosine, the neighbours with one
// transform per series) against crossCorrelation, the pairwise reference, also when X_0 is not
// the exciter's cosine (Ω changed during the window).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "analyse/correlation_engine.hpp"
#include "chainlab/analyse/analysis.hpp"
#include "chainlab/analyse/correlation.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/model/dynamics.hpp"
#include "integrate/steppers/dop853_chain.hpp"

namespace chainlab {
namespace {

void expectSameSummary(const SteadyStateSummary& a, const SteadyStateSummary& b, double tol) {
    ASSERT_EQ(a.valid, b.valid);
    ASSERT_EQ(a.oscillators.size(), b.oscillators.size());
    EXPECT_EQ(a.windowSamples, b.windowSamples);
    EXPECT_EQ(a.chainRegime, b.chainRegime);
    for (std::size_t i = 0; i < a.oscillators.size(); ++i) {
        const OscillatorSummary &x = a.oscillators[i], &y = b.oscillators[i];
        EXPECT_NEAR(x.amplitude, y.amplitude, tol) << i;
        EXPECT_NEAR(x.minX, y.minX, tol) << i;
        EXPECT_NEAR(x.maxX, y.maxX, tol) << i;
        EXPECT_NEAR(x.harmonicAmplitude, y.harmonicAmplitude, tol) << i;
        EXPECT_NEAR(x.harmonicPhase, y.harmonicPhase, tol) << i;
        EXPECT_NEAR(x.dtauMax, y.dtauMax, tol) << i;
        EXPECT_NEAR(x.rMax, y.rMax, tol) << i;
        EXPECT_NEAR(x.dtauMaxNeighbour, y.dtauMaxNeighbour, tol) << i;
        EXPECT_NEAR(x.rMaxNeighbour, y.rMaxNeighbour, tol) << i;
        EXPECT_EQ(x.regime, y.regime) << i;
        EXPECT_EQ(x.regimeVsExciter, y.regimeVsExciter) << i;
    }
}

TEST(WindowAnalysis, LongChainWindowRunEqualsTheTraceRun) {
    Scenario s = basicScenario(1000);  // W4: α 1, β 0.1, γ 0.02, a0 0.5, X_i0 0.25
    s.excitation.Omega = 1.0;
    s.run.rtol = 1e-8;
    s.run.atol = 1e-10;
    s.run.samplesPerPeriod = 200;
    s.run.tauEnd = 160.0;  // the window (21 periods) plus a transient of 4.5 periods
    const BatchResult fast = runAnalysed(s), full = runAnalysedTrace(s);
    ASSERT_EQ(fast.outcome.status, RunStatus::Finished);
    ASSERT_EQ(full.outcome.status, RunStatus::Finished);
    EXPECT_EQ(fast.outcome.stats.steps, full.outcome.stats.steps);
    EXPECT_EQ(fast.outcome.tau, full.outcome.tau);
    EXPECT_EQ(fast.endState, full.endState);
    ASSERT_TRUE(fast.summary.valid);
    EXPECT_EQ(fast.summary.windowSamples, 4000u);
    expectSameSummary(fast.summary, full.summary, 1e-12);
    // Not trivially equal: the chain moves and its oscillators differ.
    const OscillatorSummary &first = fast.summary.oscillators.front(),
                            &last = fast.summary.oscillators.back();
    EXPECT_GT(first.amplitude, 1e-3);
    EXPECT_NE(first.rMax, last.rMax);
}

// A chain of the wavefront stepper with a window of one period: the window-only run takes a
// step's samples at once into its columns (the dense output of a batch of times), the traced run
// one state at a time; the same samples, so the same summary, bit for bit.
TEST(WindowAnalysis, WavefrontChainWindowRunEqualsTheTraceRun) {
    Scenario s = basicScenario(5000);  // three blocks of the wavefront, the last a short one
    s.excitation.Omega = 1.0;
    s.run.samplesPerPeriod = 200;
    s.analysis.windowPeriods = 1;
    s.run.tauEnd = 3 * s.excitation.period();
    const BatchResult fast = runAnalysed(s), full = runAnalysedTrace(s);
    ASSERT_EQ(fast.outcome.status, RunStatus::Finished);
    ASSERT_EQ(full.outcome.status, RunStatus::Finished);
    EXPECT_EQ(fast.outcome.stats.steps, full.outcome.stats.steps);
    EXPECT_EQ(fast.endState, full.endState);
    ASSERT_TRUE(fast.summary.valid);
    EXPECT_EQ(fast.summary.windowSamples, 200u);
    expectSameSummary(fast.summary, full.summary, 0.0);
    EXPECT_GT(fast.summary.oscillators.front().amplitude, 1e-3);
}

// A chain-like window: X_i = A_i cos(ψ − φ_i) + a second harmonic, ψ = Ωτ + phase; X_0 the
// exciter a0 cos ψ plus `other` cos(1.1 Ωτ) (not the exciter's cosine, as after a live change of
// Ω, when other ≠ 0).
SeriesWindow syntheticWindow(std::size_t n, std::size_t count, double h, double Omega, double phase,
                             double other) {
    SeriesWindow w;
    w.h = h;
    w.X.assign(n + 1, {});
    for (std::size_t I = 0; I < count; ++I) {
        const double tau = 37.0 * h * 200 + static_cast<double>(I) * h;  // not at τ = 0
        w.tau.push_back(tau);
        w.X[0].push_back(0.5 * std::cos(Omega * tau + phase) + other * std::cos(1.1 * Omega * tau));
        for (std::size_t i = 1; i <= n; ++i) {
            const double d = static_cast<double>(i);
            const double psi = Omega * tau + phase;
            w.X[i].push_back((0.3 + 0.01 * d) * std::cos(psi - 0.37 * d) +
                             0.05 * std::cos(2 * psi + 0.2 * d) + 0.01 * d);
        }
    }
    return w;
}

// A window of more than 4 MB is mapped on its own, and its thread keeps the mapping for the
// next window (ColumnBlock): a run on a reused mapping, which still holds another run's samples,
// gives bit for bit what the same run gives on a fresh thread.
TEST(WindowAnalysis, AReusedWindowMappingGivesTheResultsOfAFreshOne) {
    const auto scenario = [](std::size_t n, double x0) {
        Scenario s = basicScenario(n);  // 4200 samples of n + 1 columns: 5.1 and 4.7 MB
        s.excitation.Omega = 1.0;
        s.run.samplesPerPeriod = 200;
        s.run.tauEnd = 140.0;
        s.initialX = {x0};
        return s;
    };
    const Scenario first = scenario(150, 0.4), second = scenario(140, 0.25);
    BatchResult fresh;
    std::thread([&] { fresh = runAnalysed(second); }).join();
    const BatchResult before = runAnalysed(first);  // leaves its mapping to this thread
    const BatchResult reused = runAnalysed(second);
    ASSERT_EQ(before.outcome.status, RunStatus::Finished);
    ASSERT_EQ(reused.outcome.status, RunStatus::Finished);
    ASSERT_TRUE(reused.summary.valid);
    EXPECT_EQ(reused.summary.windowSamples, 4000u);  // 20 periods of the 21 held
    EXPECT_EQ(reused.endState, fresh.endState);
    expectSameSummary(reused.summary, fresh.summary, 0.0);
    // The two runs differ, so stale samples would show.
    EXPECT_NE(before.summary.oscillators[1].amplitude, reused.summary.oscillators[1].amplitude);
}

void expectCorrelationsAsPairwise(const SeriesWindow& w, int lags, int periods, double Omega,
                                  double phase) {
    const SteadyStateSummary summary = analyseSteadyState(w, lags, periods, Omega, phase);
    ASSERT_TRUE(summary.valid);
    const std::size_t count = w.samples(), W = summary.windowSamples;
    for (std::size_t i = 1; i < w.X.size(); ++i) {
        const OscillatorSummary& o = summary.oscillators[i - 1];
        const CorrelationCurve vs0 = crossCorrelation(w.X[i].data(), w.X[0].data(), count, W,
                                                      static_cast<std::size_t>(lags));
        const CorrelationCurve vsN = crossCorrelation(w.X[i].data(), w.X[i - 1].data(), count, W,
                                                      static_cast<std::size_t>(lags));
        EXPECT_NEAR(o.dtauMax, vs0.dtauMax, 1e-12) << i;
        EXPECT_NEAR(o.rMax, vs0.rMax, 1e-12) << i;
        EXPECT_NEAR(o.dtauMaxNeighbour, vsN.dtauMax, 1e-12) << i;
        EXPECT_NEAR(o.rMaxNeighbour, vsN.rMax, 1e-12) << i;
    }
}

// The collector takes exactly the samples with τ ≥ its start (within 1e-6 of a grid step), in
// the order given, from chunks in time order (appended series by series) and from a chunk whose
// samples are not (sample by sample): the same window as a plain per-sample selection.
TEST(WindowAnalysis, CollectorTakesTheSamplesFromItsStartOn) {
    const std::size_t n = 4;
    const double h = 0.1, from = 1.0;
    auto chunkOf = [&](const std::vector<double>& taus) {
        TraceChunk c;
        c.n = n;
        c.tau = taus;
        for (double t : taus) {
            c.x0.push_back(std::cos(t));
            for (std::size_t i = 0; i < n; ++i) {
                c.X.push_back(t + 0.01 * double(i));
                c.V.push_back(-t - 0.01 * double(i));
            }
        }
        return c;
    };
    const std::vector<std::vector<double>> chunks = {
        {0.5, 0.6},                   // before the start: nothing
        {0.9, 1.0 - 1e-8, 1.1, 1.2},  // straddles it (1 − 1e-8 is within 1e-6 h)
        {1.3, 1.4},                   // all in
        {1.5, 0.95, 1.6}};            // out of order: 0.95 is left out
    WindowCollector collector(n, from, h);
    std::vector<double> expected;
    for (const auto& taus : chunks) {
        collector.add(chunkOf(taus));
        for (double t : taus)
            if (t >= from - 1e-6 * h) expected.push_back(t);
    }
    const SeriesWindow& w = collector.window();
    ASSERT_EQ(w.tau, expected);
    ASSERT_EQ(w.X.size(), n + 1);
    for (std::size_t s = 0; s < expected.size(); ++s) {
        EXPECT_EQ(w.X[0][s], std::cos(expected[s]));
        EXPECT_EQ(w.V[0][s], 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_EQ(w.X[i + 1][s], expected[s] + 0.01 * double(i)) << s << " " << i;
            EXPECT_EQ(w.V[i + 1][s], -expected[s] - 0.01 * double(i)) << s << " " << i;
        }
    }
}

TEST(WindowAnalysis, CorrelationsEqualThePairwiseOnes) {
    const int lags = 200, periods = 20;
    const double Omega = 1.3, phase = 0.4, h = 2 * M_PI / Omega / lags;
    const std::size_t count = (periods + 1) * lags + 1;
    // X_0 is the exciter's cosine: the closed form. Twelve oscillators: the direct sums; twenty:
    // the transforms.
    expectCorrelationsAsPairwise(syntheticWindow(12, count, h, Omega, phase, Omega), lags, periods,
                                 Omega, phase);
    expectCorrelationsAsPairwise(syntheticWindow(20, count, h, Omega, phase, Omega), lags, periods,
                                 Omega, phase);
    expectCorrelationsAsPairwise(syntheticWindow(20, count, h, Omega, phase, 1.1 * Omega), lags,
                                 periods, Omega, phase);
    // X_0 at another frequency (as after a live change of Ω): X_0 transformed as any series.
    expectCorrelationsAsPairwise(syntheticWindow(12, count, h, Omega, phase, 1.1 * Omega), lags,
                                 periods, Omega, phase);
    // No excitation (a0 = 0 gives X_0 ≡ 0): zero curves against X_0.
    SeriesWindow still = syntheticWindow(3, count, h, Omega, phase, 0.0);
    for (double& x : still.X[0]) x = 0.0;
    expectCorrelationsAsPairwise(still, lags, periods, Omega, phase);
    // A window of one and of three periods (each series transformed in both of its roles).
    for (const int few : {1, 3}) {
        const std::size_t shortCount = static_cast<std::size_t>((few + 1) * lags + 2);
        expectCorrelationsAsPairwise(syntheticWindow(6, shortCount, h, Omega, phase, Omega), lags,
                                     few, Omega, phase);
        expectCorrelationsAsPairwise(syntheticWindow(6, shortCount, h, Omega, phase, 1.1 * Omega),
                                     lags, few, Omega, phase);
    }
    // A short window (direct sums, no transforms).
    const int few = 16;
    const double hFew = 2 * M_PI / Omega / few;
    expectCorrelationsAsPairwise(syntheticWindow(5, (periods + 1) * few, hFew, Omega, phase, 0.0),
                                 few, periods, Omega, phase);
}

// A long chain's oscillators analysed in two halves on two threads (a run alone) give bit for
// bit the results of one pass, with X_0 the exciter's cosine (its closed form) and without.
TEST(WindowAnalysis, TwoThreadsGiveTheResultsOfOne) {
    const int lags = 200, periods = 20;
    const double Omega = 1.3, phase = 0.4, h = 2 * M_PI / Omega / lags;
    const std::size_t count = (periods + 1) * lags + 1;
    for (const double other : {0.0, 0.2}) {
        const SeriesWindow w = syntheticWindow(150, count, h, Omega, phase, other);
        detail::WindowView view;
        view.count = count;
        view.tau = w.tau.data();
        for (const std::vector<double>& x : w.X) view.X.push_back(x.data());
        const SteadyStateSummary one =
            detail::analyseWindow(view, lags, periods, Omega, phase, false);
        const SteadyStateSummary two =
            detail::analyseWindow(view, lags, periods, Omega, phase, true);
        ASSERT_TRUE(one.valid);
        expectSameSummary(one, two, 0.0);
        EXPECT_EQ(one.response.kind, two.response.kind);
    }
}

// The first harmonic (2/W) Σ X e^{−iψ} with e^{−iψ} by fastmath's sincos (vectorised) equals the
// sums with libm's cos and sin within 1e-12, also where the phase is beyond fastmath's range (libm
// there), and the closed-form correlation against X_0 still equals the pairwise one.
TEST(WindowAnalysis, HarmonicWithFastSinCosEqualsLibmSums) {
    const int lags = 200, periods = 20;
    const double Omega = 2.0736, phase = 0.3;
    const double h = 2 * M_PI / Omega / lags;
    const std::size_t count = (periods + 1) * lags + 1;
    for (double tau0 : {2900.0, 2.5e5, 1.6e6 / Omega - 60.0}) {  // the last one straddles 1.6e6
        SCOPED_TRACE(tau0);
        SeriesWindow w = syntheticWindow(4, count, h, Omega, phase, 0.0);
        for (std::size_t I = 0; I < count; ++I) {
            w.tau[I] = tau0 + static_cast<double>(I) * h;
            const double psi = Omega * w.tau[I] + phase;
            w.X[0][I] = 0.5 * std::cos(psi);
            for (std::size_t i = 1; i < w.X.size(); ++i) {
                const double d = static_cast<double>(i);
                w.X[i][I] = (0.3 + 0.01 * d) * std::cos(psi - 0.37 * d) +
                            0.05 * std::sin(2 * psi + 0.2 * d) + 0.01 * d;
            }
        }
        const SteadyStateSummary summary = analyseSteadyState(w, lags, periods, Omega, phase);
        ASSERT_TRUE(summary.valid);
        const std::size_t W = summary.windowSamples, first = count - W;
        for (std::size_t i = 1; i < w.X.size(); ++i) {
            double C = 0.0, S = 0.0;
            for (std::size_t q = first; q < count; ++q) {
                const double psi = Omega * w.tau[q] + phase;
                C += w.X[i][q] * std::cos(psi);
                S += w.X[i][q] * std::sin(psi);
            }
            const double amplitude = 2.0 / static_cast<double>(W) * std::hypot(C, S);
            const OscillatorSummary& o = summary.oscillators[i - 1];
            EXPECT_NEAR(o.harmonicAmplitude, amplitude, 1e-12) << i;
            EXPECT_NEAR(o.harmonicPhase, std::atan2(-S, C), 1e-12) << i;
            EXPECT_NEAR(o.harmonicAmplitude, 0.3 + 0.01 * static_cast<double>(i), 1e-6) << i;
            // (At τ ~ 1e5 and beyond, the closed form's θ_J = Ω (τ_first − τ_{first−J}) differs
            // from the grid's J h by the rounding of τ, with libm's sincos as well: not here.)
            if (tau0 > 1e4) continue;
            const CorrelationCurve vs0 = crossCorrelation(w.X[i].data(), w.X[0].data(), count, W,
                                                          static_cast<std::size_t>(lags));
            EXPECT_NEAR(o.rMax, vs0.rMax, 1e-12) << i;
            EXPECT_NEAR(o.dtauMax, vs0.dtauMax, 1e-12) << i;
        }
    }
}

// The window's samples from the dense output of the positions only (prepareDenseWith(n), then
// calcComponents) are calc_state's positions bit for bit, and a calc_state after them still
// gives the whole state (the coefficients are completed).
template <std::size_t N>
void expectPositionsAsFullDenseOutput(std::size_t n) {
    const Scenario s = basicScenario(n);
    const ChainDynamics dynamics(s.buildChain(), s.excitation, s.friction);
    std::uint64_t count = 0;
    detail::KernelSystem<N> system{detail::ChainKernel(dynamics), &count};
    detail::Dop853Dense<2 * N> a(1e-10, 1e-8, 1.0), b(1e-10, 1e-8, 1.0);
    a.bind(&system);
    b.bind(&system);
    std::vector<double> y0(2 * n, 0.0);
    const std::vector<double> x0 = s.initialDisplacements();
    std::copy(x0.begin(), x0.end(), y0.begin());
    a.initialize(y0, 0.0, 0.01);
    b.initialize(y0, 0.0, 0.01);
    std::vector<double> positions(n), full(2 * n), again(2 * n);
    // calcComponentsAt: 20 times of a step at once into columns of stride 23.
    const std::size_t times = 20, stride = 23;
    std::vector<double> ts(times), columns(n * stride);
    for (int k = 0; k < 40; ++k) {
        const std::pair<double, double> span = a.do_step(system);
        b.do_step(system);
        for (std::size_t j = 0; j < times; ++j) {
            ts[j] = span.first + (span.second - span.first) * static_cast<double>(j + 1) / times;
        }
        a.prepareDenseWith(system, n);
        a.calcComponentsAt(ts.data(), times, columns.data(), stride, n);
        for (std::size_t j = 0; j < times; ++j) {
            a.calcComponents(ts[j], positions.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                ASSERT_EQ(columns[i * stride + j], positions[i]) << k << " " << j << " " << i;
            }
        }
        // calcRowsAt: the whole states of those times as rows, calc_state's bit for bit, for
        // counts on either side of its tiles of 8 and 16 times; no row beyond the count written.
        b.prepareDenseWith(system);
        for (std::size_t rows = 1; rows <= times; ++rows) {
            std::vector<double> rowsX((rows + 1) * n, -7.0), rowsV((rows + 1) * n, -7.0);
            b.calcRowsAt(ts.data(), rows, rowsX.data(), rowsV.data());
            for (std::size_t j = 0; j < rows; ++j) {
                b.calc_state(ts[j], full);
                for (std::size_t i = 0; i < n; ++i) {
                    ASSERT_EQ(rowsX[j * n + i], full[i])
                        << k << " " << rows << " " << j << " " << i;
                    ASSERT_EQ(rowsV[j * n + i], full[n + i])
                        << k << " " << rows << " " << j << " " << i;
                }
            }
            for (std::size_t i = 0; i < n; ++i) {
                ASSERT_EQ(rowsX[rows * n + i], -7.0) << rows;
                ASSERT_EQ(rowsV[rows * n + i], -7.0) << rows;
            }
        }
        for (double f : {0.2, 0.5, 0.9}) {
            const double t = span.first + f * (span.second - span.first);
            a.prepareDenseWith(system, n);
            a.calcComponents(t, positions.data(), n);
            b.calc_state(t, full);
            EXPECT_EQ(positions, std::vector<double>(full.begin(), full.begin() + n)) << k;
            a.calc_state(t, again);
            EXPECT_EQ(again, full) << k;
        }
    }
    EXPECT_GT(std::fabs(full[n]), 0.0);  // the chain moves
}

TEST(WindowAnalysis, PositionsOnlyDenseOutputEqualsTheFullOne) {
    expectPositionsAsFullDenseOutput<3>(3);
    expectPositionsAsFullDenseOutput<0>(12);
    expectPositionsAsFullDenseOutput<0>(21);  // tiles of 8 components and a remainder
}

}  // namespace
}  // namespace chainlab
