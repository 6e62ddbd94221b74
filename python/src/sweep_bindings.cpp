// chainlab.sweep and chainlab.map: a scenario run over one parameter or a grid of two
// (sweep.hpp; the paper's Figs. 9-11, 13, 14, 16, 18), as `chainlab-cli sweep` / `map`: the
// same axis specs, Ω rule, oscillator list and validation; cells in parallel (OpenMP) without
// the GIL, an optional progress callback, Ctrl+C cancelling the running cells.
#include <string>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/files/sweep_files.hpp"
#include "chainlab/files/trace_csv.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "progress_relay.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

void addAxis(py::handle given, const std::string& field, SweepDefinition& definition,
             std::vector<Problem>& problems) {
    if (auto axis = axisArgument(given, field, problems)) definition.axes.push_back(*axis);
}

struct SweepArguments {
    py::handle omegaFrom, oscillators;
    int threads = 0;
    py::object progress;
};

// The shared part of sweep() and map(): Ω rule, oscillators, threads, validation, the run.
SweepResult runDefinition(SweepDefinition& definition, const SweepArguments& args,
                          std::vector<Problem>& problems) {
    if (!args.omegaFrom.is_none()) {
        if (!py::isinstance<py::str>(args.omegaFrom) ||
            !omegaRuleFromName(args.omegaFrom.cast<std::string>(), definition.omegaRule)) {
            problems.push_back({"omega_from", "must be \"prediction\" (Eq. 35/29) or \"fixed\""});
        }
    }
    if (!args.oscillators.is_none()) {
        if (auto list = oscillatorsArgument(args.oscillators, problems)) {
            definition.oscillators = std::move(*list);
        }
    }
    if (args.threads < 0 || args.threads > 1024) problems.push_back({"threads", "must be 0..1024"});
    if (problems.empty()) {
        for (const Problem& p : validateSweep(definition)) problems.push_back(p);
    }
    if (!problems.empty()) raiseProblems(problems);

    ProgressRelay relay;
    SweepOptions options;
    options.threads = args.threads;
    options.onCell = [&](std::size_t, const SweepCell&, const SweepProgress& p) {
        relay.record(p);
    };
    return runInterruptible<SweepResult>(
        [&](const std::atomic<bool>& cancel) {
            SweepOptions withCancel = options;
            withCancel.cancel = &cancel;
            return runSweep(definition, withCancel);
        },
        relay.poll(args.progress));
}

// Cells × oscillators of one quantity, shaped (nx, k) for a sweep and (ny, nx, k) for a map.
py::array_t<double> quantity(const SweepResult& r, double CellOscillator::*member) {
    const std::size_t k = r.definition.oscillators.size();
    std::vector<double> data;
    data.reserve(r.cells.size() * k);
    for (const SweepCell& cell : r.cells) {
        for (std::size_t j = 0; j < k; ++j) {
            data.push_back(j < cell.oscillators.size() && cell.status == CellStatus::Ok
                               ? cell.oscillators[j].*member
                               : kNotComputed);
        }
    }
    std::vector<py::ssize_t> shape;
    for (auto axis = r.definition.axes.rbegin(); axis != r.definition.axes.rend(); ++axis) {
        shape.push_back(static_cast<py::ssize_t>(axis->values.size()));
    }
    shape.push_back(static_cast<py::ssize_t>(k));
    return adoptVector(std::move(data), shape);
}

std::vector<py::ssize_t> gridShape(const SweepResult& r) {
    std::vector<py::ssize_t> shape;
    for (auto axis = r.definition.axes.rbegin(); axis != r.definition.axes.rend(); ++axis) {
        shape.push_back(static_cast<py::ssize_t>(axis->values.size()));
    }
    return shape;
}

const char* const kSweepDoc = R"doc(
Runs the scenario for every value of one parameter, as ``chainlab-cli sweep``: each cell is a
full run reduced over its steady-state window. ``param`` is one of a0, Omega, alpha, beta,
gamma, mu, eta, n, X0, X0.<i>; the values are ``values`` (a sequence) or ``start``, ``stop``
(inclusive) and ``step``. ``omega_from="prediction"`` sets each cell's Omega to the anti-phase
prediction (Eq. 35 / mean of Eq. 29); ``oscillators`` chooses whose measures are kept ("1,2,3",
[1, 2, "last"], default "last"); ``threads`` (0: OpenMP's default) runs cells in parallel with
the same numbers for any count. ``progress(done, total, failed, elapsed_s, remaining_s)`` is
called on the calling thread as cells finish.

A failed cell is recorded with its reason and the others go on. Returns a
:class:`SweepResult`. The GIL is released; Ctrl+C cancels the run (KeyboardInterrupt).
)doc";

const char* const kMapDoc = R"doc(
Runs the scenario on a grid of two parameters, as ``chainlab-cli map`` (e.g. Fig. 13a:
``x="alpha:0.1:3:0.05", y="Omega:0.1:3:0.02"``). ``x`` and ``y`` are "NAME:FROM:TO:STEP",
"NAME=V1,V2,..." or (NAME, values). The other arguments are those of :func:`sweep`; arrays of
the :class:`SweepResult` are shaped (ny, nx, oscillators).
)doc";

}  // namespace

void bindSweeps(py::module_& m) {
    py::class_<SweepResult>(m, "SweepResult", R"doc(
The cells of :func:`sweep` or :func:`map`. Quantity arrays (``dtau_max``, ``r_max``,
``dtau_max_neighbour``, ``r_max_neighbour``, ``amplitude``, ``harmonic_amplitude``, ``range``)
are shaped (nx, k) for a sweep and (ny, nx, k) for a map, k the chosen oscillators; NaN where a
cell did not compute. ``csv()`` and ``to_dict()`` are the CLI's --csv and --json outputs.)doc")
        .def_property_readonly(
            "parameters",
            [](const SweepResult& r) {
                std::vector<std::string> names;
                for (const SweepAxis& a : r.definition.axes) names.push_back(a.parameter);
                return names;
            },
            "The swept parameter names, x first.")
        .def_property_readonly(
            "axes",
            [](const SweepResult& r) {
                py::list axes;
                for (const SweepAxis& a : r.definition.axes) {
                    axes.append(adoptVector(std::vector<double>(a.values)));
                }
                return axes;
            },
            "The values of each axis (x first), as arrays.")
        .def_property_readonly(
            "oscillators",
            [](const SweepResult& r) {
                std::vector<std::string> labels;
                for (std::size_t i : r.definition.oscillators) labels.push_back(oscillatorLabel(i));
                return labels;
            },
            "Labels of the chosen oscillators (\"3\", \"last\").")
        .def_property_readonly(
            "Omega",
            [](const SweepResult& r) {
                std::vector<double> values;
                for (const SweepCell& c : r.cells) values.push_back(c.Omega);
                return adoptVector(std::move(values), gridShape(r));
            },
            "The Omega each cell ran at (differs per cell with omega_from=\"prediction\").")
        .def_property_readonly(
            "status",
            [](const SweepResult& r) {
                std::vector<std::string> values;
                for (const SweepCell& c : r.cells) values.push_back(cellStatusName(c.status));
                return values;
            },
            "Per cell in cell order (x fastest): \"ok\", \"failed\", \"cancelled\", \"pending\".")
        .def_property_readonly(
            "messages",
            [](const SweepResult& r) {
                std::vector<std::string> values;
                for (const SweepCell& c : r.cells) values.push_back(c.message);
                return values;
            },
            "Per cell: why it failed (empty when ok).")
        .def_property_readonly(
            "regime",
            [](const SweepResult& r) {
                py::list cells;
                for (const SweepCell& c : r.cells) {
                    py::list row;
                    for (const CellOscillator& o : c.oscillators) {
                        row.append(c.status == CellStatus::Ok && o.i != 0 ? regimeName(o.regime)
                                                                          : "");
                    }
                    cells.append(row);
                }
                return cells;
            },
            "Per cell (cell order) a list of the oscillators' regimes vs X_0.")
        .def_property_readonly(
            "dtau_max", [](const SweepResult& r) { return quantity(r, &CellOscillator::dtauMax); },
            "Delta tau_max / T against X_0 (Eqs. 39-40).")
        .def_property_readonly(
            "r_max", [](const SweepResult& r) { return quantity(r, &CellOscillator::rMax); },
            "r_max against X_0 (mean product).")
        .def_property_readonly(
            "dtau_max_neighbour",
            [](const SweepResult& r) { return quantity(r, &CellOscillator::dtauMaxNeighbour); },
            "Delta tau_max / T against X_{i-1}.")
        .def_property_readonly(
            "r_max_neighbour",
            [](const SweepResult& r) { return quantity(r, &CellOscillator::rMaxNeighbour); },
            "r_max against X_{i-1}.")
        .def_property_readonly(
            "amplitude",
            [](const SweepResult& r) { return quantity(r, &CellOscillator::amplitude); },
            "Half peak-to-peak amplitude over the window.")
        .def_property_readonly(
            "harmonic_amplitude",
            [](const SweepResult& r) { return quantity(r, &CellOscillator::harmonicAmplitude); },
            "First-harmonic amplitude at Omega over the window.")
        .def_property_readonly(
            "range", [](const SweepResult& r) { return quantity(r, &CellOscillator::range); },
            "Displacement range Delta X_i = max - min over the window (Eq. 44).")
        .def_readonly("wall_seconds", &SweepResult::wallSeconds, "Wall time of the run.")
        .def_readonly("threads", &SweepResult::threads, "Threads the cells ran on.")
        .def(
            "count",
            [](const SweepResult& r, const std::string& status) {
                for (CellStatus s : {CellStatus::Pending, CellStatus::Ok, CellStatus::Failed,
                                     CellStatus::Cancelled}) {
                    if (status == cellStatusName(s)) return r.count(s);
                }
                raiseProblems({{"status", "must be ok, failed, cancelled or pending"}});
            },
            py::arg("status"), "How many cells have this status.")
        .def("csv", &sweepCsv, "The CSV of ``chainlab-cli sweep/map --csv``, one row per cell.")
        .def(
            "to_dict", [](const SweepResult& r) { return toPython(sweepResultToJson(r)); },
            "The JSON of ``--json`` (definition and cells) as a dict.")
        .def(
            "save",
            [](const SweepResult& r, const std::string& path) {
                std::string error;
                if (!saveSweepResultFile(path, r, &error)) raiseProblems({{"path", error}});
            },
            py::arg("path"),
            "Writes the ``--json`` file atomically (readable by ``chainlab-cli sweep --load``).")
        .def("__repr__", [](const SweepResult& r) {
            return "<chainlab.SweepResult " + std::to_string(r.cells.size()) + " cells, " +
                   std::to_string(r.count(CellStatus::Ok)) + " ok>";
        });

    m.def(
        "sweep",
        [](const std::string& param, py::handle values, py::handle start, py::handle stop,
           py::handle step, py::handle omegaFrom, py::handle oscillators, int threads,
           py::object progress, py::handle scenario, py::handle preset, py::handle set,
           const py::kwargs& overrides) {
            SweepDefinition definition;
            definition.base = resolveScenario(scenario, preset, set, overrides);
            std::vector<Problem> problems;
            if (!values.is_none()) {
                addAxis(py::make_tuple(param, values), "values", definition, problems);
            } else {
                std::string spec = param;
                const std::pair<const char*, py::handle> bounds[] = {
                    {"start", start}, {"stop", stop}, {"step", step}};
                for (const auto& [name, value] : bounds) {
                    if (value.is_none() ||
                        !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value))) {
                        problems.push_back({name, "is needed as a number (or give values)"});
                    } else {
                        spec += ":" + formatDouble(value.cast<double>());
                    }
                }
                if (problems.empty()) addAxis(py::str(spec), "param", definition, problems);
            }
            return runDefinition(definition, {omegaFrom, oscillators, threads, progress}, problems);
        },
        py::arg("param"), py::arg("values") = py::none(), py::kw_only(),
        py::arg("start") = py::none(), py::arg("stop") = py::none(), py::arg("step") = py::none(),
        py::arg("omega_from") = py::none(), py::arg("oscillators") = py::none(),
        py::arg("threads") = 0, py::arg("progress") = py::none(), py::arg("scenario") = py::none(),
        py::arg("preset") = py::none(), py::arg("set") = py::none(),
        (std::string(kSweepDoc) + kScenarioArgumentsDoc).c_str());

    m.def(
        "map",
        [](py::handle x, py::handle y, py::handle omegaFrom, py::handle oscillators, int threads,
           py::object progress, py::handle scenario, py::handle preset, py::handle set,
           const py::kwargs& overrides) {
            SweepDefinition definition;
            definition.base = resolveScenario(scenario, preset, set, overrides);
            std::vector<Problem> problems;
            addAxis(x, "x", definition, problems);
            addAxis(y, "y", definition, problems);
            return runDefinition(definition, {omegaFrom, oscillators, threads, progress}, problems);
        },
        py::arg("x"), py::arg("y"), py::kw_only(), py::arg("omega_from") = py::none(),
        py::arg("oscillators") = py::none(), py::arg("threads") = 0,
        py::arg("progress") = py::none(), py::arg("scenario") = py::none(),
        py::arg("preset") = py::none(), py::arg("set") = py::none(),
        (std::string(kMapDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
