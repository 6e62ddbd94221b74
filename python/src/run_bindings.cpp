// chainlab.simulate (the full equations of motion, simulate.hpp, with the steady-state summary
// of analysis.hpp, as `chainlab-cli simulate`) and chainlab.slowflow (the averaged Eqs. 18-19,
// averaging.hpp, with the averaging error of Eq. 21 on request, as `chainlab-cli slowflow`).
#include <chrono>
#include <cmath>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/analyse/analysis.hpp"
#include "chainlab/batch/batch.hpp"
#include "chainlab/files/run_summary_json.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "chainlab/integrate/simulate.hpp"
#include "chainlab/model/averaging.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

// The samples kept from a run (row-major, as the core's chunks).
struct Samples {
    std::vector<double> tau, x0, X, V;
};

struct FullRun {
    Samples samples;
    RunOutcome outcome;
    nlohmann::json summary;
};

struct SimulationResult {
    Scenario scenario;
    py::array_t<double> tau, X, V, x0;
    py::dict summary;
    std::string status, message;
};

struct SlowFlowRun {
    std::vector<double> tau, a, phi, error;
    RunOutcome outcome;
};

struct SlowFlowResult {
    Scenario scenario;
    py::array_t<double> tau, a, phi;
    py::object error;
    std::string status, message;
    py::dict solver;
};

// Samples a run keeps, to reserve the arrays once (no regrowth copies). Only a hint: more than
// 512 MB per array is not reserved up front but grows as the run delivers it.
std::size_t expectedSamples(const Scenario& s, double tauFrom) {
    const double h = s.excitation.period() / s.run.samplesPerPeriod;
    const double count = std::floor((s.run.tauEnd - std::max(tauFrom, 0.0)) / h) + 2;
    const double doubles = count * static_cast<double>(s.size());
    return count > 0 && doubles < double(1 << 26) ? static_cast<std::size_t>(count) : 0;
}

void append(Samples& kept, const TraceChunk& chunk, double tauFrom) {
    const std::size_t n = chunk.n;
    std::size_t first = 0;
    while (first < chunk.samples() && chunk.tau[first] < tauFrom) ++first;
    if (first == chunk.samples()) return;
    kept.tau.insert(kept.tau.end(), chunk.tau.begin() + long(first), chunk.tau.end());
    kept.x0.insert(kept.x0.end(), chunk.x0.begin() + long(first), chunk.x0.end());
    kept.X.insert(kept.X.end(), chunk.X.begin() + long(first * n), chunk.X.end());
    kept.V.insert(kept.V.end(), chunk.V.begin() + long(first * n), chunk.V.end());
}

FullRun runFull(const Scenario& s, bool keepTrace, double tauFrom,
                const std::atomic<bool>& cancel) {
    FullRun run;
    const auto start = std::chrono::steady_clock::now();
    // A summary needs only the analysis window; every sample is computed only when kept.
    BatchResult result;
    if (keepTrace) {
        const std::size_t expected = expectedSamples(s, tauFrom);
        run.samples.tau.reserve(expected);
        run.samples.x0.reserve(expected);
        run.samples.X.reserve(expected * s.size());
        run.samples.V.reserve(expected * s.size());
        result = runAnalysedTrace(
            s, &cancel, [&](TraceChunkPtr chunk) { append(run.samples, *chunk, tauFrom); });
    } else {
        result = runAnalysedAlone(s, &cancel);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.outcome = result.outcome;
    const double finalTau =
        run.outcome.status == RunStatus::Finished ? s.run.tauEnd : run.outcome.tau;
    run.summary = runSummaryToJson(result.summary, run.outcome, s.run.tauEnd, result.endState,
                                   finalTau, seconds);
    return run;
}

SlowFlowRun runSlowFlow(const Scenario& s, bool withError, const std::atomic<bool>& cancel) {
    SlowFlowRun run;
    const std::size_t n = s.size();
    run.outcome = simulateSlowFlow(
        s,
        [&](SlowFlowChunkPtr chunk) {
            run.tau.insert(run.tau.end(), chunk->tau.begin(), chunk->tau.end());
            run.a.insert(run.a.end(), chunk->a.begin(), chunk->a.end());
            run.phi.insert(run.phi.end(), chunk->phi.begin(), chunk->phi.end());
        },
        &cancel);
    if (!withError || cancel.load()) return run;
    // e_i = X_i − a_i cos(Ωτ + φ_i) (Eq. 21): the full solution on the same grid.
    run.error.assign(run.tau.size() * n, std::nan(""));
    std::size_t k = 0;
    Simulator full(s);
    full.advanceTo(
        run.outcome.tau,
        [&](TraceChunkPtr chunk) {
            for (std::size_t j = 0; j < chunk->samples() && k < run.tau.size(); ++j, ++k) {
                for (std::size_t i = 0; i < n; ++i) {
                    run.error[k * n + i] =
                        chunk->position(j, i) -
                        reconstructedPosition(run.a[k * n + i], run.phi[k * n + i],
                                              s.excitation.Omega, chunk->tau[j]);
                }
            }
        },
        &cancel);
    return run;
}

py::ssize_t rows(const std::vector<double>& data, std::size_t n) {
    return static_cast<py::ssize_t>(n == 0 ? 0 : data.size() / n);
}

PyObject* solverErrorType = nullptr;

}  // namespace

[[noreturn]] void raiseSolverError(const std::string& message, py::object result) {
    py::object error = py::reinterpret_borrow<py::object>(solverErrorType)(message);
    error.attr("result") = std::move(result);
    PyErr_SetObject(solverErrorType, error.ptr());
    throw py::error_already_set();
}

namespace {

const char* const kSimulateDoc = R"doc(
Integrates the full equations of motion (Eq. 7; Eq. 43 with friction) from tau = 0 to
run.tau_end, as ``chainlab-cli simulate`` does, and analyses the steady state over the last
analysis.window_periods whole periods.

Returns a :class:`SimulationResult`: ``tau`` (samples), ``X`` and ``V`` (samples x n: X_i and
dX_i/dtau of oscillator i in column i-1), ``x0`` (the exciter X_0), all NumPy arrays that own
the computed buffers, and ``summary``, the dict of the CLI's ``--json`` summary (per oscillator
amplitude, harmonic_amplitude, dtau_max, r_max, range, regime, ...; solver statistics; final
state; wall_time_s). ``keep_trace=False`` keeps only the summary (long runs); ``trace_from``
keeps only the samples with tau >= trace_from.

The GIL is released while integrating; Ctrl+C (KeyboardInterrupt) stops the run at its next
step. A solver failure raises :class:`SolverError` whose ``result`` holds the data so far.
)doc";

const char* const kSlowFlowDoc = R"doc(
Integrates the averaged slow-flow equations (Eqs. 18-19, with the Eq. 19 correction of SPEC 5)
from a_i(0) = X_i0, phi_i(0) = 0 on the grid of the full run, as ``chainlab-cli slowflow`` does
(Figs. 2, 4). X_i is approximated by a_i cos(Omega tau + phi_i) (Eq. 11).

Returns a :class:`SlowFlowResult` with ``tau``, ``a`` and ``phi`` (samples x n). With
``error=True`` the full equations are integrated too and ``error`` holds the averaging error
e_i = X_i - a_i cos(Omega tau + phi_i) (Eq. 21), samples x n. The GIL is released; Ctrl+C stops
the run; a failure raises :class:`SolverError`.
)doc";

}  // namespace

void bindRuns(py::module_& m) {
    static py::exception<std::runtime_error> solverError(m, "SolverError", PyExc_RuntimeError);
    solverErrorType = solverError.ptr();
    solverError.doc() =
        "The integrator failed (non-finite state, step-size underflow, too many steps). "
        "``result`` holds the result with the data computed up to the failure.";

    py::class_<SimulationResult>(m, "SimulationResult",
                                 "The trace and steady-state summary of :func:`simulate`.")
        .def_readonly("scenario", &SimulationResult::scenario, "The scenario that ran.")
        .def_readonly("tau", &SimulationResult::tau, "Sample times tau_I (grid step T/samples).")
        .def_readonly("X", &SimulationResult::X, "Displacements X_i, samples x n.")
        .def_readonly("V", &SimulationResult::V, "Velocities dX_i/dtau, samples x n.")
        .def_readonly("x0", &SimulationResult::x0, "The exciter X_0 = a0 cos(Omega tau).")
        .def_readonly("summary", &SimulationResult::summary,
                      "The CLI's JSON summary (simulate --json) as a dict.")
        .def_readonly("status", &SimulationResult::status, "\"finished\" or \"failed\".")
        .def_readonly("message", &SimulationResult::message, "Why the run failed, else empty.")
        .def_property_readonly(
            "harmonic_amplitudes",
            [](const SimulationResult& r) {
                std::vector<double> values;
                for (const py::handle o : r.summary["oscillators"]) {
                    values.push_back(o["harmonic_amplitude"].cast<double>());
                }
                return adoptVector(std::move(values));
            },
            "First-harmonic amplitude at Omega of each oscillator over the window (summary).")
        .def("__repr__", [](const SimulationResult& r) {
            return "<chainlab.SimulationResult " + r.status + ", " +
                   std::to_string(r.tau.shape(0)) + " samples, regime " +
                   r.summary["regime"].cast<std::string>() + ">";
        });

    py::class_<SlowFlowResult>(m, "SlowFlowResult", "The averaged amplitudes of :func:`slowflow`.")
        .def_readonly("scenario", &SlowFlowResult::scenario, "The scenario that ran.")
        .def_readonly("tau", &SlowFlowResult::tau, "Sample times, the grid of the full run.")
        .def_readonly("a", &SlowFlowResult::a, "Slow amplitudes a_i, samples x n.")
        .def_readonly("phi", &SlowFlowResult::phi, "Slow phases phi_i (radians), samples x n.")
        .def_readonly("error", &SlowFlowResult::error,
                      "Averaging error e_i (Eq. 21), samples x n, or None (error=False).")
        .def_readonly("status", &SlowFlowResult::status, "\"finished\" or \"failed\".")
        .def_readonly("message", &SlowFlowResult::message, "Why the run failed, else empty.")
        .def_readonly("solver", &SlowFlowResult::solver, "Solver statistics of the slow flow.");

    m.def(
        "simulate",
        [](py::handle scenario, py::handle preset, py::handle set, bool keepTrace, double traceFrom,
           const py::kwargs& overrides) {
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            FullRun run = runInterruptible<FullRun>([&](const std::atomic<bool>& cancel) {
                return runFull(s, keepTrace, traceFrom, cancel);
            });
            const std::size_t n = s.size();
            SimulationResult result;
            result.scenario = s;
            const py::ssize_t count = rows(run.samples.X, n);
            result.tau = adoptVector(std::move(run.samples.tau));
            result.x0 = adoptVector(std::move(run.samples.x0));
            result.X = adoptVector(std::move(run.samples.X), {count, py::ssize_t(n)});
            result.V = adoptVector(std::move(run.samples.V), {count, py::ssize_t(n)});
            result.summary = toPython(run.summary);
            result.status = runStatusName(run.outcome.status);
            result.message = run.outcome.message;
            if (run.outcome.status == RunStatus::Failed) {
                raiseSolverError("solver failed: " + run.outcome.message + " (data up to tau = " +
                                     formatDouble(run.outcome.tau) + " in .result)",
                                 py::cast(std::move(result)));
            }
            return result;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(), py::arg("keep_trace") = true, py::arg("trace_from") = 0.0,
        (std::string(kSimulateDoc) + kScenarioArgumentsDoc).c_str());

    m.def(
        "slowflow",
        [](py::handle scenario, py::handle preset, py::handle set, bool withError,
           const py::kwargs& overrides) {
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            SlowFlowRun run = runInterruptible<SlowFlowRun>(
                [&](const std::atomic<bool>& cancel) { return runSlowFlow(s, withError, cancel); });
            const std::size_t n = s.size();
            SlowFlowResult result;
            result.scenario = s;
            const py::ssize_t count = rows(run.a, n);
            result.tau = adoptVector(std::move(run.tau));
            result.a = adoptVector(std::move(run.a), {count, py::ssize_t(n)});
            result.phi = adoptVector(std::move(run.phi), {count, py::ssize_t(n)});
            result.error =
                withError ? py::object(adoptVector(std::move(run.error), {count, py::ssize_t(n)}))
                          : py::object(py::none());
            result.status = runStatusName(run.outcome.status);
            result.message = run.outcome.message;
            result.solver["method"] = methodName(run.outcome.stats.method);
            result.solver["steps"] = run.outcome.stats.steps;
            result.solver["tau"] = run.outcome.tau;
            if (run.outcome.status == RunStatus::Failed) {
                raiseSolverError("slow flow failed: " + run.outcome.message,
                                 py::cast(std::move(result)));
            }
            return result;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(), py::arg("error") = false,
        (std::string(kSlowFlowDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
