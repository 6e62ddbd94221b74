// The response class of a run's steady-state window (analysis.hpp): the window's stroboscopic
// points against closed forms and against the section of the same motion taken by dense output
// (section.hpp), for a linear chain and for harmonic, subharmonic and chaotic responses of
// Ueda's oscillator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/lyapunov.hpp"
#include "chainlab/analyse/section.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/model/modes.hpp"
#include "one_oscillator.hpp"

namespace chainlab {
namespace {

// One oscillator with only a left link: u = X_1 − X_0 obeys
// u'' + γ u' + α u + β u³ = a0 Ω² cos Ωτ.
Scenario singleOscillator(double alpha, double beta, double gamma, double force, double Omega,
                          double u0) {
    Scenario s = oneOscillatorScenario(alpha, beta, gamma, force / (Omega * Omega), Omega);
    s.initialX = {u0 + s.excitation.a0};  // X_0(0) = a0
    s.run.rtol = 1e-10;
    s.run.atol = 1e-12;
    return s;
}

// Ueda's oscillator u'' + k u' + u³ = B cos τ from u = 2.5, u' = 0, with the window's last
// periods analysed.
Scenario ueda(double k, double B, int periods, int windowPeriods) {
    Scenario s = singleOscillator(0.0, 1.0, k, B, 1.0, 2.5);
    s.run.tauEnd = periods * s.excitation.period();
    s.analysis.windowPeriods = windowPeriods;
    return s;
}

TEST(WindowResponse, LinearChainIsPeriodOneOnTheLinearAmplitudeScale) {
    Scenario s = basicScenario(3);
    s.chain.beta = 0.0;
    s.chain.gamma = 0.2;
    s.excitation.Omega = 1.3;
    s.run.tauEnd = 300 * s.excitation.period();
    s.run.rtol = 1e-11;
    s.run.atol = 1e-13;
    const BatchResult r = runAnalysed(s);
    ASSERT_EQ(r.outcome.status, RunStatus::Finished) << r.outcome.message;
    const ResponseClassification& c = r.summary.response;
    EXPECT_EQ(responseLabel(c), "period-1");
    EXPECT_LT(c.mismatch, 1e-9);
    // 200 samples per period: the quarter-period sample is V/Ω exactly, so the scale is the
    // largest complex amplitude of the closed form.
    double largest = s.excitation.a0;
    for (const std::complex<double>& z :
         linearResponse(s.buildChain(), s.excitation.a0, s.excitation.Omega)) {
        largest = std::max(largest, std::abs(z));
    }
    EXPECT_NEAR(c.scale, largest, 1e-8);
}

TEST(WindowResponse, HarmonicAndSubharmonicResponsesOfUedasOscillator) {
    // The harmonic response, the 1/2 subharmonic and the 1/3 subharmonic of Ueda's chart.
    struct Case {
        double k, B;
        const char* label;
    };
    for (const Case& c :
         {Case{0.1, 4.0, "period-1"}, Case{0.05, 5.0, "period-2"}, Case{0.1, 6.0, "period-3"}}) {
        const Scenario s = ueda(c.k, c.B, 400, 32);
        const BatchResult r = runAnalysed(s);
        ASSERT_EQ(r.outcome.status, RunStatus::Finished) << r.outcome.message;
        EXPECT_EQ(responseLabel(r.summary.response), c.label) << "k = " << c.k << ", B = " << c.B;
        // The section of the same motion by dense output, a whole number of periods on.
        SectionSettings settings;
        settings.transientPeriods = 400 - 32;
        settings.periods = 32;
        const StroboscopicSection section = stroboscopicSection(s, settings);
        EXPECT_EQ(responseLabel(classifyResponse(section)), c.label)
            << "k = " << c.k << ", B = " << c.B;
    }
}

TEST(WindowResponse, EverySweepCellKeepsItsClass) {
    SweepDefinition d;
    d.base = ueda(0.1, 4.0, 400, 32);
    d.axes = {{"a0", {4.0, 6.0}}};  // B = a0 at Ω = 1
    d.oscillators = {1};
    const SweepResult r = runSweep(d);
    ASSERT_EQ(r.count(CellStatus::Ok), 2u);
    ASSERT_TRUE(r.cells[0].response && r.cells[1].response);
    EXPECT_EQ(responseLabel(*r.cells[0].response), "period-1");
    EXPECT_EQ(responseLabel(*r.cells[1].response), "period-3");
}

TEST(WindowResponse, SweepCellsThatAreNotPeriodicAreToldChaoticByTheirExponent) {
    // Ueda's k = 0.05: B = 5 the 1/2 subharmonic (no exponent needed), B = 7.5 the chaotic
    // attractor (λ1 ≈ 0.10, Sprott 2003).
    SweepDefinition d;
    d.base = ueda(0.05, 5.0, 300, 32);
    d.axes = {{"a0", {5.0, 7.5}}};
    d.oscillators = {1};
    d.lyapunovPeriods = 1000;
    const SweepResult r = runSweep(d);
    ASSERT_EQ(r.count(CellStatus::Ok), 2u);
    EXPECT_EQ(responseLabel(*r.cells[0].response), "period-2");
    EXPECT_FALSE(r.cells[0].response->largestLyapunov.has_value());
    EXPECT_EQ(responseLabel(*r.cells[1].response), "chaotic");
    ASSERT_TRUE(r.cells[1].response->largestLyapunov.has_value());
    EXPECT_NEAR(*r.cells[1].response->largestLyapunov, 0.10, 0.02);
    // Kept in the files.
    const Parsed<SweepResult> back = sweepResultFromJson(sweepResultToJson(r));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->definition.lyapunovPeriods, 1000);
    EXPECT_EQ(responseLabel(*back.value->cells[1].response), "chaotic");
    EXPECT_EQ(sweepCsv(*back.value), sweepCsv(r));
}

TEST(ContinuedScenario, ContinuesTheRunWhereItEnded) {
    // From the state at a time that is no whole number of periods, the exciter keeps its phase.
    Scenario s = ueda(0.1, 4.0, 0, 20);
    s.run.tauEnd = 37.3;
    const BatchResult first = runAnalysedTrace(s);
    ASSERT_EQ(first.outcome.status, RunStatus::Finished);
    Scenario continued = continuedScenario(s, first.endState, s.run.tauEnd);
    continued.run.tauEnd = 20.0;
    Scenario whole = s;
    whole.run.tauEnd = 57.3;
    const std::vector<double> a = runAnalysedTrace(continued).endState;
    const std::vector<double> b = runAnalysedTrace(whole).endState;
    ASSERT_EQ(a.size(), 2u);
    ASSERT_EQ(b.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(a[k], b[k], 1e-7) << k;
    Scenario unphased = continued;
    unphased.excitation.phase = 0.0;
    EXPECT_GT(std::fabs(runAnalysedTrace(unphased).endState[0] - b[0]), 1e-3);
}

TEST(WindowResponse, UedaAttractorIsNotPeriodic) {
    // u'' + 0.05 u' + u³ = 7.5 cos τ, chaotic (largest exponent 0.1): without the exponent the
    // window's points neither repeat nor contract.
    const BatchResult r = runAnalysed(ueda(0.05, 7.5, 300, 40));
    ASSERT_EQ(r.outcome.status, RunStatus::Finished) << r.outcome.message;
    EXPECT_NE(r.summary.response.kind, ResponseKind::Periodic) << responseLabel(r.summary.response);
    EXPECT_GT(r.summary.response.mismatch, 1e-2);
}

TEST(WindowResponse, TracedAndWindowOnlyRunsAgree) {
    const Scenario s = ueda(0.1, 6.0, 300, 20);
    const ResponseClassification a = runAnalysed(s).summary.response;
    const ResponseClassification b = runAnalysedTrace(s).summary.response;
    EXPECT_EQ(responseLabel(a), responseLabel(b));
    EXPECT_DOUBLE_EQ(a.mismatch, b.mismatch);
    EXPECT_DOUBLE_EQ(a.scale, b.scale);
}

}  // namespace
}  // namespace chainlab
