// chainlab.steady_states: the fixed points of the averaged slow flow with their eigenvalues and
// stability (steady_states.hpp), as `chainlab-cli steady --json`.
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/files/scenario_json.hpp"
#include "chainlab/nonlinear/steady_states.hpp"
#include "interruptible.hpp"
#include "json_bridge.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

void steadyStateArrays(const SteadyState& state, py::dict& d) {
    d["a"] = adoptVector(std::vector(state.a));
    d["phi"] = adoptVector(std::vector(state.phi));
    d["eigenvalues"] = complexArray(state.eigenvalues);
}

const char* const kSteadyStatesDoc = R"doc(
The steady states of the averaged slow flow (Eqs. 18-19), as ``chainlab-cli steady --json``:
its fixed points X_i ~ a_i cos(Omega tau + phi_i), found by deflated Newton from the linear
response, the initial state, rest and ``random_starts`` seeded random starts (``seed``).

Returns a dict with the keys of the CLI's JSON (schema, kind, model, starts, newton_iterations,
cancelled, scenario, states); each state a dict with ``a`` and ``phi`` (NumPy arrays, n),
``eigenvalues`` (complex NumPy array, 2n, by real part descending), ``stable``, ``stability``
("stable", "saddle", "unstable"), unstable_count, residual, newton_iterations and start. With
friction on there is no slow flow: ScenarioError naming friction.enabled. The GIL is released;
Ctrl+C cancels (KeyboardInterrupt).
)doc";

}  // namespace

void bindSteadyStates(py::module_& m) {
    m.def(
        "steady_states",
        [](py::handle scenario, long long randomStarts, long long seed, py::handle preset,
           py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            SteadyStateOptions search;
            steadySearchArguments(randomStarts, seed, search, problems);
            const Scenario s = resolveScenario(scenario, preset, set, overrides);
            for (const Problem& p : slowFlowSteadyStateProblems(s)) problems.push_back(p);
            if (!problems.empty()) raiseProblems(problems);
            const SteadyStatesResult result =
                runInterruptible<SteadyStatesResult>([&](const std::atomic<bool>& cancel) {
                    SteadyStateOptions withCancel = search;
                    withCancel.cancel = &cancel;
                    return findSteadyStates(s, withCancel);
                });
            if (!result.problems.empty()) raiseProblems(result.problems);
            nlohmann::json j = steadyStatesToJson(result);
            j["scenario"] = scenarioToJson(s);
            py::dict d = toPython(j).cast<py::dict>();
            py::list states = d["states"].cast<py::list>();
            for (std::size_t k = 0; k < result.states.size(); ++k) {
                py::dict state = states[k].cast<py::dict>();
                steadyStateArrays(result.states[k], state);
            }
            return d;
        },
        py::arg("scenario") = py::none(), py::kw_only(),
        py::arg("random_starts") = SteadyStateOptions{}.randomStarts,
        py::arg("seed") = SteadyStateOptions{}.seed, py::arg("preset") = py::none(),
        py::arg("set") = py::none(),
        (std::string(kSteadyStatesDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
