// chainlab.spacetime: X_i(τ) of one run over a τ window reduced to a grid of τ columns and
// oscillator bins (spacetime_run.hpp), as `chainlab-cli spacetime --csv`.
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/analyse/spacetime_run.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "interruptible.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

py::dict spaceTimeToPython(const SpaceTimeRun& run) {
    const SpaceTimeAccumulator& grid = run.grid;
    const std::size_t n = grid.n(), bins = grid.oscillatorBins();
    std::vector<double> from, to, X;
    X.reserve(grid.columns().size() * bins);
    for (const SpaceTimeColumn& column : grid.columns()) {
        from.push_back(column.tauFrom);
        to.push_back(column.tauTo);
        X.insert(X.end(), column.X.begin(), column.X.end());
    }
    py::list oscillators;
    for (std::size_t b = 0; b < bins; ++b) {
        oscillators.append(
            py::make_tuple(oscillatorBinFirst(n, bins, b) + 1, oscillatorBinFirst(n, bins, b + 1)));
    }
    py::dict d;
    const auto columns = static_cast<py::ssize_t>(from.size());
    d["tau_from"] = adoptVector(std::move(from));
    d["tau_to"] = adoptVector(std::move(to));
    d["X"] = adoptVector(std::move(X), {columns, static_cast<py::ssize_t>(bins)});
    d["oscillators"] = oscillators;
    d["samples_per_column"] = grid.samplesPerColumn();
    d["from"] = run.from;
    d["to"] = run.to;
    d["status"] = runStatusName(run.outcome.status);
    d["message"] = run.outcome.message;
    d["tau_reached"] = run.outcome.tau;
    d["steps"] = run.steps;
    d["csv"] = spaceTimeCsv(grid);
    return d;
}

const char* const kSpaceTimeDoc = R"doc(
The space-time picture of a run, as ``chainlab-cli spacetime --csv``: X_i(tau) over the window
[tau_from, tau_to] (defaults: the analysis window at the end of run.tau_end) reduced to at most
``columns`` tau columns and ``rows`` oscillator bins, each cell the signed sample of largest
|X_i| in it (a wave or an oscillation finer than a cell keeps its amplitude). The transient
before the window runs unsampled, so long chains and long runs stay cheap.

Returns a dict: ``X`` (columns, bins) NumPy array, ``tau_from`` and ``tau_to`` (columns) each
column's first and last sample time, ``oscillators`` the (first, last) oscillator of each bin
(1-based), samples_per_column, from, to, status ("finished", "failed", "cancelled"), message,
tau_reached, steps and ``csv``, the CLI's CSV text. A solver failure raises
:class:`SolverError` with the columns so far in ``.result``. The GIL is released; Ctrl+C
cancels (KeyboardInterrupt).
)doc";

}  // namespace

void bindSpaceTime(py::module_& m) {
    const SpaceTimeWindow defaults{};
    m.def(
        "spacetime",
        [](py::handle scenario, std::optional<double> tauFrom, std::optional<double> tauTo,
           long long columns, long long rows, py::handle preset, py::handle set,
           const py::kwargs& overrides) {
            std::vector<Problem> problems;
            SpaceTimeWindow window;
            window.from = tauFrom;
            window.to = tauTo;
            const auto side = static_cast<long long>(kMaxSpaceTimeSide);
            window.columns =
                static_cast<std::size_t>(countArgument(columns, "columns", 1, side, problems));
            window.rows = static_cast<std::size_t>(countArgument(rows, "rows", 1, side, problems));
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            if (problems.empty()) {
                for (Problem p : validateSpaceTime(s, window)) {
                    p.field = "tau_" + p.field;  // from, to: this function's names
                    if (p.field == "tau_columns" || p.field == "tau_rows") p.field.erase(0, 4);
                    problems.push_back(p);
                }
            }
            if (!problems.empty()) raiseProblems(problems);
            const SpaceTimeRun run = runInterruptible<SpaceTimeRun>(
                [&](const std::atomic<bool>& cancel) { return runSpaceTime(s, window, &cancel); });
            py::dict d = spaceTimeToPython(run);
            if (run.outcome.status == RunStatus::Failed) {
                raiseSolverError("solver failed: " + run.outcome.message +
                                     " (columns up to tau = " + formatDouble(run.outcome.tau) +
                                     " in .result)",
                                 d);
            }
            return d;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("tau_from") = py::none(),
        py::arg("tau_to") = py::none(), py::arg("columns") = defaults.columns,
        py::arg("rows") = defaults.rows, py::arg("preset") = py::none(),
        py::arg("set") = py::none(), (std::string(kSpaceTimeDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
