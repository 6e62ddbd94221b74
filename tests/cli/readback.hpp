// Reading back what chainlab-cli wrote: its CSV files parsed to numbers, and the same scenario
// run in-process through the core (Simulator, WindowCollector, analyseSteadyState, as the
// simulate command composes them), so that a file can be compared value by value with the
// core's own numbers. CSV fields are shortest round-trip text, JSON numbers too: equal doubles.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/integrate/simulate.hpp"

namespace chainlab::readback {

struct Csv {
    std::string header;
    std::vector<std::vector<double>> rows;
    std::size_t badFields = 0;  // fields that were not a whole number

    std::vector<double> column(std::size_t c) const {
        std::vector<double> out;
        for (const auto& row : rows) out.push_back(row.at(c));
        return out;
    }
};

inline Csv parseCsv(const std::string& text) {
    Csv csv;
    const char* p = text.data();
    const char* const end = p + text.size();
    const char* eol = std::find(p, end, '\n');
    csv.header.assign(p, eol);
    p = eol == end ? end : eol + 1;
    while (p < end) {
        eol = std::find(p, end, '\n');
        std::vector<double> row;
        while (true) {
            double value = 0.0;
            const auto [next, status] = std::from_chars(p, eol, value);
            if (status != std::errc() || (next != eol && *next != ',')) ++csv.badFields;
            row.push_back(value);
            p = std::find(next, eol, ',');
            if (p == eol) break;
            ++p;
        }
        csv.rows.push_back(std::move(row));
        p = eol == end ? end : eol + 1;
    }
    return csv;
}

// Traces are tens of MB: read in one piece.
inline Csv readCsv(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    EXPECT_TRUE(in.good()) << path;
    std::string text(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
    in.seekg(0);
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    return parseCsv(text);
}

// A run of the scenario in-process: its outcome, summary, final state and every trace row
// as simulate --csv writes it (tau, X0, X1..Xn, V1..Vn).
struct CoreRun {
    RunOutcome outcome;
    SteadyStateSummary summary;
    std::vector<double> finalState;  // at finalTau: τ_end by dense output for a finished run
    double finalTau = 0.0;
    std::vector<std::vector<double>> rows;
    // The solver's counts of the window-only run (simulate without --csv): the same steps and
    // end state, fewer evaluations (no dense output before the analysis window).
    SolverStats windowOnlyStats;
};

inline CoreRun runCore(const Scenario& s) {
    CoreRun run;
    Simulator simulator(s);
    WindowCollector collector(s.size(), analysisWindowStart(s), simulator.gridStep());
    run.outcome = simulator.advanceTo(s.run.tauEnd, [&](TraceChunkPtr chunk) {
        collector.add(*chunk);
        for (std::size_t k = 0; k < chunk->samples(); ++k) {
            std::vector<double> row{chunk->tau[k], chunk->x0[k]};
            for (std::size_t i = 0; i < chunk->n; ++i) row.push_back(chunk->position(k, i));
            for (std::size_t i = 0; i < chunk->n; ++i) row.push_back(chunk->velocity(k, i));
            run.rows.push_back(std::move(row));
        }
    });
    run.summary =
        analyseSteadyState(collector.window(), s.run.samplesPerPeriod, s.analysis.windowPeriods,
                           simulator.excitation().Omega, simulator.excitation().phase);
    run.finalTau = run.outcome.tau;
    if (run.outcome.status == RunStatus::Finished &&
        simulator.stateAt(s.run.tauEnd, run.finalState)) {
        run.finalTau = s.run.tauEnd;
    } else {
        run.finalState = simulator.state();
    }
    run.outcome.stats = simulator.stats();  // with the steps to τ_end
    run.windowOnlyStats = runAnalysed(s).outcome.stats;
    return run;
}

// The rows equal, value for value; the first difference is reported.
inline void expectSameRows(const std::vector<std::vector<double>>& file,
                           const std::vector<std::vector<double>>& core) {
    ASSERT_EQ(file.size(), core.size());
    std::size_t differences = 0;
    for (std::size_t r = 0; r < core.size(); ++r) {
        if (file[r] == core[r]) continue;
        if (differences++ == 0) {
            ADD_FAILURE() << "row " << r << " differs (first of the differing rows)";
        }
    }
    EXPECT_EQ(differences, 0u);
}

// Which path the CLI took: every sample computed (--csv) or the analysis window only.
enum class CliPath { Traced, WindowOnly };

// simulate --json against the core's run of the same scenario, key by key.
inline void expectSummaryMatches(const nlohmann::json& j, const CoreRun& core,
                                 CliPath path = CliPath::Traced) {
    const SolverStats& stats = path == CliPath::Traced ? core.outcome.stats : core.windowOnlyStats;
    const SteadyStateSummary& s = core.summary;
    ASSERT_EQ(j.at("oscillators").size(), s.oscillators.size());
    for (std::size_t k = 0; k < s.oscillators.size(); ++k) {
        const nlohmann::json& x = j["oscillators"][k];
        const OscillatorSummary& o = s.oscillators[k];
        EXPECT_EQ(x.at("i").get<std::size_t>(), o.i);
        const std::pair<const char*, double> numbers[] = {
            {"amplitude", o.amplitude},
            {"harmonic_amplitude", o.harmonicAmplitude},
            {"harmonic_phase", o.harmonicPhase},
            {"min", o.minX},
            {"max", o.maxX},
            {"range", o.range},
            {"dtau_max", o.dtauMax},
            {"r_max", o.rMax},
            {"dtau_max_neighbour", o.dtauMaxNeighbour},
            {"r_max_neighbour", o.rMaxNeighbour}};
        for (const auto& [key, value] : numbers) {
            EXPECT_DOUBLE_EQ(x.at(key).get<double>(), value) << "X" << o.i << " " << key;
        }
        EXPECT_EQ(x.at("regime"), regimeName(o.regime)) << "X" << o.i;
        EXPECT_EQ(x.at("regime_vs_exciter"), regimeName(o.regimeVsExciter)) << "X" << o.i;
        // Eq. 44 and the half peak-to-peak amplitude, from the file's own numbers.
        const double lo = x["min"].get<double>(), hi = x["max"].get<double>();
        EXPECT_DOUBLE_EQ(x["range"].get<double>(), hi - lo) << "X" << o.i;
        EXPECT_DOUBLE_EQ(x["amplitude"].get<double>(), 0.5 * (hi - lo)) << "X" << o.i;
    }
    EXPECT_EQ(j.at("regime"), regimeName(s.chainRegime));
    EXPECT_EQ(j.at("analysis_valid").get<bool>(), s.valid);
    EXPECT_EQ(j.at("window_samples").get<std::size_t>(), s.windowSamples);
    EXPECT_EQ(j.at("status"), runStatusName(core.outcome.status));
    const nlohmann::json& solver = j.at("solver");
    EXPECT_EQ(solver.at("method"), methodName(stats.method));
    EXPECT_EQ(solver.at("steps").get<std::uint64_t>(), stats.steps);
    EXPECT_EQ(solver.at("rhs_evaluations").get<std::uint64_t>(), stats.rhsEvaluations);
    EXPECT_EQ(solver.at("jacobian_evaluations").get<std::uint64_t>(), stats.jacobianEvaluations);
    const std::size_t n = core.finalState.size() / 2;
    const nlohmann::json& final = j.at("final");
    EXPECT_EQ(final.at("tau").get<double>(), core.finalTau);
    ASSERT_EQ(final.at("X").size(), n);
    ASSERT_EQ(final.at("V").size(), n);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(final["X"][i].get<double>(), core.finalState[i]) << "X" << i + 1;
        EXPECT_EQ(final["V"][i].get<double>(), core.finalState[n + i]) << "V" << i + 1;
    }
}

// The steady-state window of a written trace (tau, X0, X1..Xn, V1..Vn), as the run collected it.
inline SeriesWindow windowOfTrace(const Csv& csv, const Scenario& s, double gridStep) {
    const std::size_t n = s.size();
    WindowCollector collector(n, analysisWindowStart(s), gridStep);
    TraceChunk chunk;
    chunk.n = n;
    const double from = analysisWindowStart(s) - gridStep;
    for (const auto& row : csv.rows) {
        if (row[0] < from) continue;  // the collector's own selection follows
        chunk.tau.push_back(row[0]);
        chunk.x0.push_back(row[1]);
        chunk.X.insert(chunk.X.end(), row.begin() + 2, row.begin() + 2 + long(n));
        chunk.V.insert(chunk.V.end(), row.begin() + 2 + long(n), row.end());
    }
    collector.add(chunk);
    return collector.window();
}

}  // namespace chainlab::readback
