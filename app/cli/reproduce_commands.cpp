// reproduce FIG: the paper's experiments at the paper's ranges (SPEC §8), or coarse versions of
// them for quick runs, written as CSV (+ JSON for sweeps) and PNG figures into one directory.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>

#include "chainlab/analyse/analysis.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/modes.hpp"
#include "chainlab/model/parsed.hpp"
#include "chainlab/model/predictions.hpp"
#include "chainlab/model/presets.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "provenance.hpp"
#ifdef CHAINLAB_CLI_PLOTS
#include "figure_writers.hpp"
#endif

namespace chainlab::cli {

namespace {

struct Context {
    std::filesystem::path out;
    bool coarse = false, png = true, quiet = false;
    int threads = 0;
    bool interrupted = false;
};

// One sweep of an experiment: its file stem, definition and the quantities drawn as PNGs.
struct Experiment {
    std::string stem;
    SweepDefinition definition;
    std::vector<std::string> quantities;  // one PNG each: STEM_<quantity>.png
    double yMax = 0.0;                    // > 0: also a clipped PNG (Fig. 16b)
};

SweepAxis axis(const std::string& parameter, double from, double to, double step) {
    return {parameter, rangeValues(from, to, step)};
}

int runExperiments(const std::vector<Experiment>& experiments, Context& c) {
    bool anyOk = false;
    for (const Experiment& e : experiments) {
        std::vector<Problem> problems = validateSweep(e.definition);
        if (!problems.empty()) return reportProblems(problems);
        const SweepRunReport report =
            runSweepWithProgress(e.definition, c.threads, c.quiet, e.stem);
        const SweepResult& r = report.result;
        anyOk = anyOk || r.count(CellStatus::Ok) > 0;
        std::string error;
        const std::string base = (c.out / e.stem).string();
        if (!writeFileAtomically(base + ".csv", sweepCsv(r), &error) ||
            !writeJsonWithProvenance(base + ".json", sweepResultToJson(r), r.definition.base,
                                     &error, 1)) {
            return reportProblems({{base, error}});
        }
        if (c.png) {
            for (const std::string& q : e.quantities) {
                if (!writePng(r, base + "_" + q + ".png", q, e.definition.base.title, error)) {
                    return reportProblems({{base + "_" + q + ".png", error}});
                }
            }
#ifdef CHAINLAB_CLI_PLOTS
            if (e.yMax > 0) {
                const FigureWriters* writers = figureWriters(&error);
                if (writers == nullptr) return reportProblems({{base + "_clipped.png", error}});
                ui::FigureOptions clipped;
                writers->sweepQuantityFromName(e.quantities.front(), clipped.quantity);
                clipped.title = e.definition.base.title + " (clipped)";
                clipped.yMax = e.yMax;
                if (!writers->writeSweepPng(r, clipped, base + "_clipped.png", &error)) {
                    return reportProblems({{base + "_clipped.png", error}});
                }
            }
#endif
        }
        if (!report.firstFailure.empty()) {
            std::cerr << e.stem << ": first failed cell: " << report.firstFailure << "\n";
        }
        if (report.interrupted) {
            c.interrupted = true;
            return 130;
        }
    }
    return anyOk ? kExitOk : kExitSolverFailed;
}

Scenario basic(std::size_t n, double tauEnd) {
    Scenario s = basicScenario(n);
    s.run.tauEnd = tauEnd;
    return s;
}

// Figs. 9–11: one parameter varied at a time around Eq. 33, Ω from Eq. 35 for a0, α, β.
std::vector<Experiment> fourSweeps(const std::string& fig, std::size_t n, double tauEnd,
                                   std::vector<std::size_t> oscillators,
                                   std::vector<std::string> quantities, bool coarse) {
    // Full: the paper's ranges and steps (Section 4.1); coarse: about 8 values per sweep for
    // n = 10 (1.5 s a cell), 20–40 for n = 3.
    const double f = coarse ? (n > 3 ? 25.0 : 5.0) : 1.0;
    struct Range {
        const char* letter;
        const char* parameter;
        double from, to, step;
        bool predicted;
    };
    const Range ranges[] = {{"a", "a0", 0.05, 2.0, 0.01, true},
                            {"b", "alpha", 0.1, 3.0, 0.02, true},
                            {"c", "beta", 0.0, 0.5, 0.005, true},
                            {"d", "gamma", 0.002, 0.2, 0.002, false}};
    std::vector<Experiment> out;
    for (const Range& r : ranges) {
        Experiment e;
        e.stem = fig + r.letter + "_" + r.parameter;
        e.definition.base = basic(n, tauEnd);
        e.definition.base.title = "Fig. " + fig.substr(3) + r.letter +
                                  " — n = " + std::to_string(n) + ", " + r.parameter + " swept";
        e.definition.axes.push_back(axis(r.parameter, r.from, r.to, r.step * f));
        e.definition.omegaRule = r.predicted ? OmegaRule::AntiPhasePrediction : OmegaRule::Fixed;
        e.definition.oscillators = oscillators;
        e.quantities = quantities;
        out.push_back(e);
    }
    return out;
}

std::vector<Experiment> fig13(bool coarse) {
    std::vector<Experiment> out;
    const double fx = coarse ? 4.0 : 1.0, fy = coarse ? 5.0 : 1.0;
    for (const auto& [letter, parameter, from, to, step] :
         {std::tuple<const char*, const char*, double, double, double>{"a", "alpha", 0.1, 3.0,
                                                                       0.05},
          {"b", "beta", 0.0, 0.5, 0.01}}) {
        Experiment e;
        e.stem = std::string("fig13") + letter + "_" + parameter + "_Omega";
        e.definition.base = basic(3, 3000.0);
        e.definition.base.title =
            std::string("Fig. 13") + letter + " — Δτ_max(X3 vs X0), n = 3, (" + parameter + ", Ω)";
        e.definition.axes = {axis(parameter, from, to, step * fx),
                             axis("Omega", 0.1, 3.0, 0.02 * fy)};
        e.definition.oscillators = {3};
        e.quantities = {"dtau_max"};
        out.push_back(e);
    }
    return out;
}

std::vector<Experiment> fig14(bool coarse) {
    Experiment e;
    e.stem = "fig14_n";
    e.definition.base = basic(10, 2e4);
    e.definition.base.excitation.Omega = 2.074;
    e.definition.base.title = "Fig. 14 — X_n vs X_0 over even n, Ω = 2.074";
    e.definition.axes = {coarse ? SweepAxis{"n", {2, 6, 10, 14, 20}} : axis("n", 2, 40, 2)};
    e.definition.oscillators = {kLastOscillator};
    e.quantities = {"dtau_max", "r_max"};
    return {e};
}

std::optional<Scenario> frictionBase(std::string& error) {
    const Parsed<Scenario> preset = loadPreset("fig16");
    if (!preset.ok()) {
        error = preset.problems.empty() ? "preset fig16 missing" : toString(preset.problems[0]);
        return std::nullopt;
    }
    return preset.value;
}

std::vector<Experiment> fig16(bool coarse, const Scenario& base) {
    Experiment e;
    e.stem = "fig16_a0";
    e.definition.base = base;
    e.definition.base.title = "Fig. 16 — displacement range ΔX_i vs a0, n = 10, μ = 0.05, Ω = 0.1";
    e.definition.axes = {coarse ? SweepAxis{"a0", {1.0, 2.0, 2.5, 3.5, 5.0}}
                                : axis("a0", 0.5, 5.0, 0.05)};
    e.definition.oscillators = {6, 8, 10};
    e.quantities = {"range"};
    e.yMax = 0.5;
    return {e};
}

std::vector<Experiment> fig18(bool coarse, const Scenario& base) {
    Experiment e;
    e.stem = "fig18_mu";
    e.definition.base = base;
    e.definition.base.excitation.a0 = 2.5;
    e.definition.base.title = "Fig. 18 — X_10 vs X_0 over μ, a0 = 2.5, Ω = 0.1";
    e.definition.axes = {coarse ? SweepAxis{"mu", {0.02, 0.05, 0.08}}
                                : axis("mu", 0.005, 0.1, 0.005)};
    e.definition.oscillators = {10};
    e.quantities = {"dtau_max", "r_max"};
    return {e};
}

// Fig. 5: the linear (β = 0) response of n = 3, read as signed amplitudes under the in-phase
// (θ_i = 0, a_i = A_i) and anti-phase (θ_i = π, a_i = (−1)^i A_i) assumptions; A_i = |Z_i| with
// the sign of Re Z_i (the undamped amplitudes are real).
int fig5(Context& c) {
    Scenario s = basicScenario(3);
    s.chain.beta = 0.0;
    const Chain chain = s.buildChain();
    const ResponseCurve curve =
        linearResponseCurve(chain, s.excitation.a0, 0.01, 3.0, c.coarse ? 300 : 3000);
    std::string text =
        "Omega,a1_inphase,a2_inphase,a3_inphase,a1_antiphase,a2_antiphase,"
        "a3_antiphase\n";
#ifdef CHAINLAB_CLI_PLOTS
    std::vector<ui::Curve> inPhase(3), antiPhase(3);
#endif
    for (std::size_t k = 0; k < curve.Omega.size(); ++k) {
        std::string row = formatDouble(curve.Omega[k]);
        double a[3];
        for (std::size_t i = 0; i < 3; ++i) {
            a[i] = curve.amplitude[i][k] * (std::cos(curve.phase[i][k]) < 0 ? -1.0 : 1.0);
            row += "," + formatDouble(a[i]);
        }
        for (std::size_t i = 0; i < 3; ++i) row += "," + formatDouble(i % 2 == 0 ? -a[i] : a[i]);
        text += row + "\n";
#ifdef CHAINLAB_CLI_PLOTS
        for (std::size_t i = 0; i < 3; ++i) {
            inPhase[i].x.push_back(curve.Omega[k]);
            inPhase[i].y.push_back(a[i]);
            antiPhase[i].x.push_back(curve.Omega[k]);
            antiPhase[i].y.push_back(i % 2 == 0 ? -a[i] : a[i]);
        }
#endif
    }
    std::string error;
    const std::string base = (c.out / "fig5").string();
    if (!writeFileAtomically(base + ".csv", text, &error)) return reportProblems({{base, error}});
#ifdef CHAINLAB_CLI_PLOTS
    if (c.png) {
        for (std::size_t i = 0; i < 3; ++i) {
            for (auto* set : {&inPhase, &antiPhase}) {
                (*set)[i].label = "a" + std::to_string(i + 1);
                (*set)[i].oscillator = i + 1;
                (*set)[i].n = 3;
                (*set)[i].style = static_cast<int>(i);
            }
        }
        const FigureWriters* writers = figureWriters(&error);
        if (writers == nullptr) return reportProblems({{base + "a.png", error}});
        ui::FigureOptions figure;
        figure.yMin = -3;
        figure.yMax = 3;
        figure.title = "Fig. 5a — linear response, in-phase assumption (n = 3, β = 0)";
        if (!writers->writeCurvesPng(inPhase, "Ω", "a_i", figure, base + "a.png", &error)) {
            return reportProblems({{base + "a.png", error}});
        }
        figure.title = "Fig. 5b — linear response, anti-phase assumption (n = 3, β = 0)";
        if (!writers->writeCurvesPng(antiPhase, "Ω", "a_i", figure, base + "b.png", &error)) {
            return reportProblems({{base + "b.png", error}});
        }
    }
#endif
    return kExitOk;
}

// A single-run figure from its preset: the last periods of X_0 and the shown oscillators.
int singleRun(const std::string& name, Context& c) {
    const Parsed<Scenario> preset = loadPreset(name);
    if (!preset.ok()) return reportProblems(preset.problems);
    const Scenario& s = *preset.value;
    const double period = s.excitation.period();
    const double from = std::max(0.0, s.run.tauEnd - 5.0 * period);
    Simulator simulator(s);
    WindowCollector window(s.size(), from, simulator.gridStep());
    const RunOutcome outcome =
        simulator.advanceTo(s.run.tauEnd, [&](TraceChunkPtr chunk) { window.add(*chunk); });
    if (outcome.status != RunStatus::Finished) {
        std::cerr << "chainlab-cli: " << name << ": " << outcome.message << "\n";
        return kExitSolverFailed;
    }
    const SeriesWindow& w = window.window();
    std::vector<std::size_t> shown = s.shownOscillators;
    if (shown.empty()) {
        for (std::size_t i = 1; i <= s.size(); ++i) shown.push_back(i);
    }
    std::string text = "tau,X0";
    for (std::size_t i : shown) text += ",X" + std::to_string(i);
    text += "\n";
    for (std::size_t k = 0; k < w.samples(); ++k) {
        text += formatDouble(w.tau[k]) + "," + formatDouble(w.X[0][k]);
        for (std::size_t i : shown) text += "," + formatDouble(w.X[i][k]);
        text += "\n";
    }
    std::string error;
    const std::string base = (c.out / name).string();
    if (!writeFileAtomically(base + ".csv", text, &error)) return reportProblems({{base, error}});
#ifdef CHAINLAB_CLI_PLOTS
    if (c.png) {
        std::vector<ui::Curve> curves;
        ui::Curve exciter{"X0", w.tau, w.X[0], 0, s.size(), 0};
        curves.push_back(exciter);
        int style = 0;
        for (std::size_t i : shown) {
            curves.push_back({"X" + std::to_string(i), w.tau, w.X[i], i, s.size(), style++ % 3});
        }
        const FigureWriters* writers = figureWriters(&error);
        if (writers == nullptr) return reportProblems({{base + ".png", error}});
        ui::FigureOptions figure;
        figure.title = s.title;
        if (!writers->writeCurvesPng(curves, "τ", "X_i", figure, base + ".png", &error)) {
            return reportProblems({{base + ".png", error}});
        }
    }
#endif
    if (!c.quiet) std::fprintf(stderr, "%s: written %s.csv\n", name.c_str(), base.c_str());
    return kExitOk;
}

}  // namespace

int reproduceCommand(const Arguments& args) {
    if (helpRequested("reproduce", args)) return kExitOk;
    if (args.empty() || args[0].rfind("--", 0) == 0) {
        std::cerr << "chainlab-cli: reproduce needs a figure (see reproduce --help)\n";
        return kExitBadInput;
    }
    const std::string fig = args[0];
    Options options;
    int code = kExitOk;
    if (!parseOrReport(options, Arguments(args.begin() + 1, args.end()), {"out", "threads"},
                       {"coarse", "no-png", "quiet"}, code)) {
        return code;
    }
    std::vector<Problem> problems;
    Context c;
    c.out = options.get("out", ".");
    c.coarse = options.has("coarse");
    c.quiet = options.has("quiet");
    c.threads = static_cast<int>(options.integer("threads", problems).value_or(0));
#ifdef CHAINLAB_CLI_PLOTS
    c.png = !options.has("no-png");
#else
    c.png = false;
#endif
    if (!problems.empty()) return reportProblems(problems);
    // Refuse an unknown figure before --out is created: bad input leaves nothing behind.
    const bool experiment = fig == "fig5" || fig == "fig9" || fig == "fig10" || fig == "fig11" ||
                            fig == "fig13" || fig == "fig14" || fig == "fig16" || fig == "fig18";
    if (!experiment && !findPreset(fig)) {
        std::cerr << "chainlab-cli: unknown figure \"" << fig
                  << "\" (fig5, fig9, fig10, fig11, fig13, fig14, fig16, fig18, or a preset)\n";
        return kExitBadInput;
    }
    std::error_code ec;
    std::filesystem::create_directories(c.out, ec);
    if (ec) return reportProblems({{"--out", ec.message()}});

    if (fig == "fig5") return fig5(c);
    if (fig == "fig9")
        return runExperiments(fourSweeps(fig, 3, 3e3, {1, 2, 3}, {"dtau_max"}, c.coarse), c);
    if (fig == "fig10") {
        return runExperiments(fourSweeps(fig, 10, 2e4, {8, 9, 10}, {"dtau_max"}, c.coarse), c);
    }
    if (fig == "fig11") {
        return runExperiments(fourSweeps(fig, 10, 2e4, {10}, {"r_max"}, c.coarse), c);
    }
    if (fig == "fig13") return runExperiments(fig13(c.coarse), c);
    if (fig == "fig14") return runExperiments(fig14(c.coarse), c);
    if (fig == "fig16" || fig == "fig18") {
        std::string error;
        const std::optional<Scenario> base = frictionBase(error);
        if (!base) return reportProblems({{"fig16 preset", error}});
        return runExperiments(fig == "fig16" ? fig16(c.coarse, *base) : fig18(c.coarse, *base), c);
    }
    return singleRun(fig, c);
}

}  // namespace chainlab::cli
