// chainlab.bifurcation: a bifurcation diagram over one parameter swept up and down with
// continuation (bifurcation.hpp), as `chainlab-cli bifurcation`: per cell the stroboscopic
// section of the chosen oscillators and the response class; the directions in parallel without
// the GIL, an optional progress callback, Ctrl+C cancelling.
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/batch/bifurcation.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "progress_relay.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

// Every cell that ran, the up sweep's first, each in the order its direction ran.
std::vector<const BifurcationCell*> cellsOf(const BifurcationResult& r) {
    std::vector<const BifurcationCell*> cells;
    for (const BifurcationCell& c : r.upCells) cells.push_back(&c);
    for (const BifurcationCell& c : r.downCells) cells.push_back(&c);
    return cells;
}

py::dict cellToPython(const BifurcationCell& c) {
    py::dict d;
    d["value"] = c.value;
    d["direction"] = directionName(c.direction);
    d["status"] = cellStatusName(c.status);
    d["message"] = c.message;
    d["continued"] = c.continued;
    d["label"] = c.status == CellStatus::Ok ? responseLabel(c.response) : std::string();
    d["period"] = c.status == CellStatus::Ok ? c.response.period : 0;
    d["classification"] = classificationToPython(c.response);
    // (chosen oscillators, section points): row j for the j-th chosen oscillator.
    d["X"] = matrixFromRows(c.X);
    d["V"] = matrixFromRows(c.V);
    return d;
}

const char* const kBifurcationDoc = R"doc(
A bifurcation diagram, as ``chainlab-cli bifurcation``: for each of ``values`` of
``parameter`` (a0, Omega, alpha, beta, gamma, mu, eta, X0, X0.<i>) the stroboscopic section of
:func:`section` after ``transient_periods``, reduced to the ``oscillators`` chosen ("1,2,last",
[1, "last"], default "last") and classified. ``direction`` "up" runs the values increasing,
"down" decreasing, "both" both (in parallel); each cell continues from the previous cell's end
state, so a Duffing resonance's jumps and its hysteresis loop show at different values for the
two directions. A failed cell is recorded and the next starts from the last good state.

Returns a :class:`BifurcationResult`; its ``cells`` are dicts with value, direction, status,
message, continued, label, period, classification and ``X``, ``V`` (oscillators, periods)
arrays. ``progress(done, total, failed, elapsed_s, remaining_s)`` is called as cells finish.
Bad arguments raise :class:`ScenarioError` naming the argument. The GIL is released; Ctrl+C
cancels (KeyboardInterrupt).
)doc";

}  // namespace

void bindBifurcation(py::module_& m) {
    py::class_<BifurcationResult>(m, "BifurcationResult", "The cells of :func:`bifurcation`.")
        .def_property_readonly(
            "parameter", [](const BifurcationResult& r) { return r.definition.parameter; },
            "The swept parameter.")
        .def_property_readonly(
            "oscillators",
            [](const BifurcationResult& r) {
                std::vector<std::string> labels;
                for (std::size_t i : r.definition.oscillators) labels.push_back(oscillatorLabel(i));
                return labels;
            },
            "Labels of the chosen oscillators (\"3\", \"last\"), the rows of each cell's X, V.")
        .def_property_readonly(
            "up", [](const BifurcationResult& r) { return adoptVector(std::vector(r.up)); },
            "The values in the order the up sweep ran them (empty for direction=\"down\").")
        .def_property_readonly(
            "down", [](const BifurcationResult& r) { return adoptVector(std::vector(r.down)); },
            "The values in the order the down sweep ran them.")
        .def_property_readonly(
            "cells",
            [](const BifurcationResult& r) {
                py::list cells;
                for (const BifurcationCell* c : cellsOf(r)) cells.append(cellToPython(*c));
                return cells;
            },
            "Every cell as a dict, the up sweep's first, each direction in the order it ran.")
        .def_property_readonly(
            "values",
            [](const BifurcationResult& r) {
                std::vector<double> values;
                for (const BifurcationCell* c : cellsOf(r)) values.push_back(c->value);
                return adoptVector(std::move(values));
            },
            "Per cell (the order of ``cells``) its parameter value.")
        .def_property_readonly(
            "directions",
            [](const BifurcationResult& r) {
                std::vector<std::string> names;
                for (const BifurcationCell* c : cellsOf(r)) {
                    names.emplace_back(directionName(c->direction));
                }
                return names;
            },
            "Per cell \"up\" or \"down\".")
        .def_property_readonly(
            "status",
            [](const BifurcationResult& r) {
                std::vector<std::string> names;
                for (const BifurcationCell* c : cellsOf(r)) {
                    names.emplace_back(cellStatusName(c->status));
                }
                return names;
            },
            "Per cell \"ok\", \"failed\", \"cancelled\" or \"pending\".")
        .def_property_readonly(
            "labels",
            [](const BifurcationResult& r) {
                std::vector<std::string> labels;
                for (const BifurcationCell* c : cellsOf(r)) {
                    labels.push_back(c->status == CellStatus::Ok ? responseLabel(c->response)
                                                                 : std::string());
                }
                return labels;
            },
            "Per cell the response class (\"period-1\", ...; empty when it did not run).")
        .def_readonly("wall_seconds", &BifurcationResult::wallSeconds, "Wall time of the run.")
        .def_readonly("threads", &BifurcationResult::threads, "Threads the directions ran on.")
        .def(
            "count",
            [](const BifurcationResult& r, const std::string& status) {
                for (CellStatus s : {CellStatus::Pending, CellStatus::Ok, CellStatus::Failed,
                                     CellStatus::Cancelled}) {
                    if (status == cellStatusName(s)) return r.count(s);
                }
                raiseProblems({{"status", "must be ok, failed, cancelled or pending"}});
            },
            py::arg("status"), "How many cells have this status.")
        .def("csv", &bifurcationCsv,
             "The CSV of ``bifurcation --csv``: parameter,direction,oscillator,X,V per point.")
        .def(
            "to_dict",
            [](const BifurcationResult& r) { return toPython(bifurcationResultToJson(r)); },
            "The JSON of ``bifurcation --json`` (definition and cells) as a dict.")
        .def("__repr__", [](const BifurcationResult& r) {
            return "<chainlab.BifurcationResult " + r.definition.parameter + ", " +
                   std::to_string(r.upCells.size() + r.downCells.size()) + " cells, " +
                   std::to_string(r.count(CellStatus::Ok)) + " ok>";
        });

    m.def(
        "bifurcation",
        [](py::handle scenario, const std::string& parameter, py::handle values,
           const std::string& direction, py::handle oscillators, long long transientPeriods,
           long long periods, double phase, double tolerance, int threads, py::object progress,
           py::handle preset, py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            BifurcationDefinition d;
            d.parameter = parameter;
            if (values.is_none()) {
                problems.push_back({"values", "give the parameter's values (a sequence)"});
            } else {
                d.values = numbersArgument(values, "values", problems);
            }
            if (!directionsFromName(direction, d.directions)) {
                problems.push_back({"direction", "must be \"up\", \"down\" or \"both\""});
            }
            if (!oscillators.is_none()) {
                if (auto list = oscillatorsArgument(oscillators, problems)) {
                    d.oscillators = std::move(*list);
                }
            }
            d.section.transientPeriods = countArgument(transientPeriods, "transient_periods", 0,
                                                       kMaxPeriodsArgument, problems);
            d.section.periods = countArgument(periods, "periods", 1, kMaxPeriodsArgument, problems);
            d.section.phase = phase;
            d.classification.tolerance = tolerance;
            if (!(tolerance > 0.0)) problems.push_back({"tolerance", "must be positive"});
            if (threads < 0 || threads > 1024) {
                problems.push_back({"threads", "must be 0..1024"});
            }
            d.base = resolveScenario(scenario, preset, set, overrides);
            if (problems.empty()) {
                // By this function's argument names: param → parameter, section.X → X.
                for (Problem p : validateBifurcation(d)) {
                    if (p.field == "param") p.field = "parameter";
                    if (p.field.rfind("section.", 0) == 0) p.field.erase(0, 8);
                    problems.push_back(p);
                }
            }
            if (!problems.empty()) raiseProblems(problems);

            ProgressRelay relay;
            BifurcationOptions options;
            options.threads = threads;
            options.onCell = [&](const BifurcationCell&, const SweepProgress& p) {
                relay.record(p);
            };
            return runInterruptible<BifurcationResult>(
                [&](const std::atomic<bool>& cancel) {
                    BifurcationOptions withCancel = options;
                    withCancel.cancel = &cancel;
                    return runBifurcation(d, withCancel);
                },
                relay.poll(progress));
        },
        py::arg("scenario") = py::none(), py::arg("parameter") = "Omega",
        py::arg("values") = py::none(), py::kw_only(), py::arg("direction") = "both",
        py::arg("oscillators") = py::none(), py::arg("transient_periods") = 200,
        py::arg("periods") = 64, py::arg("phase") = 0.0, py::arg("tolerance") = 1e-4,
        py::arg("threads") = 0, py::arg("progress") = py::none(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(),
        (std::string(kBifurcationDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
