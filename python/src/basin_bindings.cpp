// chainlab.basins and chainlab.multistability: the attractors reached from a grid of initial
// states (basins.hpp) and the number of attractors over a grid of two parameters
// (multistability.hpp), as `chainlab-cli basins` / `multistability`: the same axis specs,
// settings and validation; the runs in parallel without the GIL, an optional progress
// callback, Ctrl+C cancelling.
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/batch/basins.hpp"
#include "chainlab/batch/multistability.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "progress_relay.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

// Per-cell values, row by row, as a (rows, columns) array.
template <class T, class Cell, class Of>
py::array_t<T> grid(const std::vector<Cell>& cells, std::size_t rows, std::size_t columns, Of of) {
    py::array_t<T> array(std::vector<py::ssize_t>{static_cast<py::ssize_t>(rows),
                                                  static_cast<py::ssize_t>(columns)});
    T* out = array.mutable_data();
    for (std::size_t c = 0; c < rows * columns && c < cells.size(); ++c) out[c] = of(cells[c], c);
    return array;
}

struct AttractorArguments {
    long long periods, checkEvery, points, maxCycle;
    double settleTolerance, matchTolerance, divergenceBound, extrapolationTolerance;
    int threads;
};

AttractorSettings attractorSettings(const AttractorArguments& a, std::vector<Problem>& problems) {
    AttractorSettings s;
    // The core's validation names the ranges; here only what fits an int.
    s.maxPeriods = countArgument(a.periods, "periods", -1, 1LL << 30, problems);
    s.checkEvery = countArgument(a.checkEvery, "check_every", -1, 1LL << 30, problems);
    s.points = countArgument(a.points, "points", -1, 1LL << 30, problems);
    s.maxCycle = countArgument(a.maxCycle, "max_cycle", -1, 1LL << 30, problems);
    s.settleTolerance = a.settleTolerance;
    s.matchTolerance = a.matchTolerance;
    s.divergenceBound = a.divergenceBound;
    s.extrapolationTolerance = a.extrapolationTolerance;
    if (a.threads < 0 || a.threads > 1024) problems.push_back({"threads", "must be 0..1024"});
    return s;
}

// The x and y axes of a map, both required; false when either is missing or bad.
bool axesArguments(py::handle x, py::handle y, SweepAxis& xAxis, SweepAxis& yAxis,
                   std::vector<Problem>& problems) {
    bool ok = true;
    for (const auto& [name, given, into] :
         {std::tuple{"x", x, &xAxis}, std::tuple{"y", y, &yAxis}}) {
        std::optional<SweepAxis> axis;
        if (given.is_none()) {
            problems.push_back({name, "needs \"NAME:FROM:TO:STEP\" or \"NAME=V1,V2\""});
        } else {
            axis = axisArgument(given, name, problems);
        }
        if (axis) {
            *into = *axis;
        } else {
            ok = false;
        }
    }
    return ok;
}

// The core's field names as this function's arguments (max_periods is `periods`).
Problem asBasinArgument(Problem p) {
    if (p.field == "max_periods") p.field = "periods";
    return p;
}

py::dict attractorToPython(const Attractor& a, std::size_t n) {
    py::dict d = toPython(attractorToJson(a, n)).cast<py::dict>();
    d["amplitude"] = adoptVector(std::vector(a.amplitude));
    d["harmonic_amplitude"] = adoptVector(std::vector(a.harmonicAmplitude));
    return d;
}

const char* const kAttractorArgumentsDoc = R"doc(
Each run stops once identified: its stroboscopic points are classified every ``check_every``
periods over the last ``points``; period-p (p <= ``max_cycle``) within ``settle_tolerance`` is
settled, ``extrapolation_tolerance`` settles a slow approach to a fixed point early; after
``periods`` periods it is "not settled", past ``divergence_bound`` "diverged". Two runs reach
the same attractor when their cycles agree within ``match_tolerance``. ``threads`` (0: all
cores) gives the same map for any count; ``progress(done, total, failed, elapsed_s,
remaining_s)`` is called as runs end. Bad arguments raise :class:`ScenarioError` naming them.
The GIL is released; Ctrl+C cancels (KeyboardInterrupt).
)doc";

const char* const kBasinsDoc = R"doc(
Basins of attraction, as ``chainlab-cli basins``: a grid over two initial-state coordinates
``x`` and ``y`` (X0, V0 of every oscillator or X0.<i>, V0.<i>; "NAME:FROM:TO:STEP",
"NAME=V1,V2" or (NAME, values)), each cell one run from that initial state identified by the
attractor it settles on. Returns a :class:`BasinResult`: ``ids`` (ny, nx) the attractor id per
cell (>= 0 periodic, -1 not settled, -2 diverged, -3 cancelled), ``attractors`` dicts (id,
label "A1", ..., kind, period, ``amplitude`` per oscillator, harmonic_amplitude, cells,
fraction, section), ``csv()`` and ``to_dict()`` the CLI's --csv and --json.
)doc";

const char* const kMultistabilityDoc = R"doc(
Multistability, as ``chainlab-cli multistability``: a grid over two parameters ``x`` and ``y``
(a0, Omega, alpha, beta, gamma, mu, eta), in every cell ``starts`` runs from the same seeded
initial states (X_i0 uniform in [-box_x, box_x], V_i0 in [-box_v, box_v]) and the number of
distinct periodic attractors they reach. Returns a :class:`MultistabilityResult`:
``attractors`` (ny, nx) counts, ``not_settled``, ``diverged`` (ny, nx) starts, ``cells`` dicts
(found attractors with label and period, start_ids), ``csv()``, ``to_dict()``.
)doc";

}  // namespace

void bindBasins(py::module_& m) {
    py::class_<BasinMap>(m, "BasinResult", "The cells and attractors of :func:`basins`.")
        .def_property_readonly(
            "x", [](const BasinMap& r) { return r.definition.x.parameter; }, "The x coordinate.")
        .def_property_readonly(
            "y", [](const BasinMap& r) { return r.definition.y.parameter; }, "The y coordinate.")
        .def_property_readonly(
            "x_values",
            [](const BasinMap& r) { return adoptVector(std::vector(r.definition.x.values)); },
            "The x values (columns).")
        .def_property_readonly(
            "y_values",
            [](const BasinMap& r) { return adoptVector(std::vector(r.definition.y.values)); },
            "The y values (rows).")
        .def_property_readonly(
            "ids",
            [](const BasinMap& r) {
                return grid<int>(r.cells, r.definition.rows(), r.definition.columns(),
                                 [](int id, std::size_t) { return id; });
            },
            "The attractor id per cell, (ny, nx): >= 0 periodic, -1 not settled, -2 diverged, "
            "-3 cancelled.")
        .def_property_readonly(
            "settled_at",
            [](const BasinMap& r) {
                return grid<std::int64_t>(r.settledAt, r.definition.rows(), r.definition.columns(),
                                          [](std::int64_t k, std::size_t) { return k; });
            },
            "The period each cell was identified at, (ny, nx).")
        .def_property_readonly(
            "boundary",
            [](const BasinMap& r) {
                return grid<bool>(r.cells, r.definition.rows(), r.definition.columns(),
                                  [&r](int, std::size_t c) { return r.onBoundary(c); });
            },
            "Cells with a 4-neighbour of another id, (ny, nx).")
        .def_property_readonly(
            "attractors",
            [](const BasinMap& r) {
                py::list list;
                for (const Attractor& a : r.attractors) {
                    list.append(attractorToPython(a, r.definition.base.size()));
                }
                return list;
            },
            "The attractors as dicts: periodic ones by id, then not settled, diverged.")
        .def_property_readonly("cancelled", &BasinMap::cancelledCells, "Cells not run.")
        .def_readonly("wall_seconds", &BasinMap::wallSeconds, "Wall time of the run.")
        .def_readonly("threads", &BasinMap::threads, "Threads the cells ran on.")
        .def("csv", &basinCsv, "The CSV of ``basins --csv``, one row per cell.")
        .def(
            "to_dict", [](const BasinMap& r) { return toPython(basinMapToJson(r)); },
            "The JSON of ``basins --json`` as a dict.")
        .def("__repr__", [](const BasinMap& r) {
            return "<chainlab.BasinResult " + std::to_string(r.cells.size()) + " cells, " +
                   std::to_string(r.attractors.size()) + " classes>";
        });

    py::class_<MultistabilityMap>(m, "MultistabilityResult", "The cells of :func:`multistability`.")
        .def_property_readonly(
            "x", [](const MultistabilityMap& r) { return r.definition.x.parameter; },
            "The x parameter.")
        .def_property_readonly(
            "y", [](const MultistabilityMap& r) { return r.definition.y.parameter; },
            "The y parameter.")
        .def_property_readonly(
            "x_values",
            [](const MultistabilityMap& r) {
                return adoptVector(std::vector(r.definition.x.values));
            },
            "The x values (columns).")
        .def_property_readonly(
            "y_values",
            [](const MultistabilityMap& r) {
                return adoptVector(std::vector(r.definition.y.values));
            },
            "The y values (rows).")
        .def_property_readonly(
            "attractors",
            [](const MultistabilityMap& r) {
                return grid<std::int64_t>(r.cells, r.definition.rows(), r.definition.columns(),
                                          [](const MultistabilityCell& c, std::size_t) {
                                              return static_cast<std::int64_t>(c.attractors);
                                          });
            },
            "Distinct periodic attractors per cell, (ny, nx).")
        .def_property_readonly(
            "not_settled",
            [](const MultistabilityMap& r) {
                return grid<std::int64_t>(r.cells, r.definition.rows(), r.definition.columns(),
                                          [](const MultistabilityCell& c, std::size_t) {
                                              return static_cast<std::int64_t>(c.notSettled);
                                          });
            },
            "Starts that did not settle, per cell (ny, nx).")
        .def_property_readonly(
            "diverged",
            [](const MultistabilityMap& r) {
                return grid<std::int64_t>(r.cells, r.definition.rows(), r.definition.columns(),
                                          [](const MultistabilityCell& c, std::size_t) {
                                              return static_cast<std::int64_t>(c.diverged);
                                          });
            },
            "Starts that diverged, per cell (ny, nx).")
        .def_property_readonly(
            "status",
            [](const MultistabilityMap& r) {
                std::vector<std::string> names;
                for (const MultistabilityCell& c : r.cells) {
                    names.emplace_back(cellStatusName(c.status));
                }
                return names;
            },
            "Per cell (row by row) \"ok\", \"failed\", \"cancelled\" or \"pending\".")
        .def_property_readonly(
            "cells",
            [](const MultistabilityMap& r) { return toPython(multistabilityToJson(r)["cells"]); },
            "The cells of ``multistability --json`` (row by row) as dicts.")
        .def_property_readonly("max_attractors", &MultistabilityMap::maxAttractors,
                               "The largest count of any cell.")
        .def_readonly("wall_seconds", &MultistabilityMap::wallSeconds, "Wall time of the run.")
        .def_readonly("threads", &MultistabilityMap::threads, "Threads the runs ran on.")
        .def("csv", &multistabilityCsv, "The CSV of ``multistability --csv``, one row per cell.")
        .def(
            "to_dict", [](const MultistabilityMap& r) { return toPython(multistabilityToJson(r)); },
            "The JSON of ``multistability --json`` as a dict.")
        .def("__repr__", [](const MultistabilityMap& r) {
            return "<chainlab.MultistabilityResult " + std::to_string(r.cells.size()) +
                   " cells, up to " + std::to_string(r.maxAttractors()) + " attractors>";
        });

    const AttractorSettings defaults{};
    m.def(
        "basins",
        [](py::handle scenario, py::handle x, py::handle y, long long periods, long long checkEvery,
           long long points, long long maxCycle, double settleTolerance, double matchTolerance,
           double divergenceBound, double extrapolationTolerance, int threads, py::object progress,
           py::handle preset, py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            BasinMapDefinition d;
            d.settings = attractorSettings(
                {periods, checkEvery, points, maxCycle, settleTolerance, matchTolerance,
                 divergenceBound, extrapolationTolerance, threads},
                problems);
            const bool axesOk = axesArguments(x, y, d.x, d.y, problems);
            d.base = resolveScenario(scenario, preset, set, overrides);
            if (axesOk) {
                for (const Problem& p : validateBasinMap(d)) problems.push_back(asBasinArgument(p));
            }
            if (!problems.empty()) raiseProblems(problems);
            ProgressRelay relay;
            return runInterruptible<BasinMap>(
                [&](const std::atomic<bool>& cancel) {
                    BasinOptions options;
                    options.threads = threads;
                    options.cancel = &cancel;
                    options.onCell = [&](std::size_t, const BatchProgress& p) { relay.record(p); };
                    return runBasinMap(d, options);
                },
                relay.poll(progress));
        },
        py::arg("scenario") = py::none(), py::arg("x") = py::none(), py::arg("y") = py::none(),
        py::kw_only(), py::arg("periods") = defaults.maxPeriods,
        py::arg("check_every") = defaults.checkEvery, py::arg("points") = defaults.points,
        py::arg("max_cycle") = defaults.maxCycle,
        py::arg("settle_tolerance") = defaults.settleTolerance,
        py::arg("match_tolerance") = defaults.matchTolerance,
        py::arg("divergence_bound") = defaults.divergenceBound,
        py::arg("extrapolation_tolerance") = defaults.extrapolationTolerance,
        py::arg("threads") = 0, py::arg("progress") = py::none(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(),
        (std::string(kBasinsDoc) + kAttractorArgumentsDoc + kScenarioArgumentsDoc).c_str());

    const MultistabilityDefinition multistabilityDefaults{};
    m.def(
        "multistability",
        [](py::handle scenario, py::handle x, py::handle y, long long starts,
           unsigned long long seed, double boxX, double boxV, long long periods,
           long long checkEvery, long long points, long long maxCycle, double settleTolerance,
           double matchTolerance, double divergenceBound, double extrapolationTolerance,
           int threads, py::object progress, py::handle preset, py::handle set,
           const py::kwargs& overrides) {
            std::vector<Problem> problems;
            MultistabilityDefinition d;
            d.settings = attractorSettings(
                {periods, checkEvery, points, maxCycle, settleTolerance, matchTolerance,
                 divergenceBound, extrapolationTolerance, threads},
                problems);
            d.starts = countArgument(starts, "starts", -1, 1LL << 30, problems);
            d.seed = seed;
            d.boxX = boxX;
            d.boxV = boxV;
            const bool axesOk = axesArguments(x, y, d.x, d.y, problems);
            d.base = resolveScenario(scenario, preset, set, overrides);
            if (axesOk) {
                for (const Problem& p : validateMultistability(d)) {
                    problems.push_back(asBasinArgument(p));
                }
            }
            if (!problems.empty()) raiseProblems(problems);
            ProgressRelay relay;
            return runInterruptible<MultistabilityMap>(
                [&](const std::atomic<bool>& cancel) {
                    MultistabilityOptions options;
                    options.threads = threads;
                    options.cancel = &cancel;
                    options.onRun = [&](const BatchProgress& p) { relay.record(p); };
                    return runMultistability(d, options);
                },
                relay.poll(progress));
        },
        py::arg("scenario") = py::none(), py::arg("x") = py::none(), py::arg("y") = py::none(),
        py::kw_only(), py::arg("starts") = multistabilityDefaults.starts,
        py::arg("seed") = multistabilityDefaults.seed,
        py::arg("box_x") = multistabilityDefaults.boxX,
        py::arg("box_v") = multistabilityDefaults.boxV, py::arg("periods") = defaults.maxPeriods,
        py::arg("check_every") = defaults.checkEvery, py::arg("points") = defaults.points,
        py::arg("max_cycle") = defaults.maxCycle,
        py::arg("settle_tolerance") = defaults.settleTolerance,
        py::arg("match_tolerance") = defaults.matchTolerance,
        py::arg("divergence_bound") = defaults.divergenceBound,
        py::arg("extrapolation_tolerance") = defaults.extrapolationTolerance,
        py::arg("threads") = 0, py::arg("progress") = py::none(), py::arg("preset") = py::none(),
        py::arg("set") = py::none(),
        (std::string(kMultistabilityDoc) + kAttractorArgumentsDoc + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
