// The parts of the chainlab module, each defined in its own file.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

namespace chainlab::python {

void bindScenario(pybind11::module_& module);      // Scenario, scenario(), presets()
void bindRuns(pybind11::module_& module);          // simulate(), slowflow()
void bindLinear(pybind11::module_& module);        // modes(), response()
void bindSweeps(pybind11::module_& module);        // sweep(), map(), SweepResult
void bindSection(pybind11::module_& module);       // section(), SectionResult
void bindLyapunov(pybind11::module_& module);      // lyapunov(), LyapunovResult
void bindSpectrum(pybind11::module_& module);      // spectrum(), SpectrumResult
void bindBifurcation(pybind11::module_& module);   // bifurcation(), BifurcationResult
void bindSteadyStates(pybind11::module_& module);  // steady_states()
void bindContinuation(pybind11::module_& module);  // continuation()
void bindFloquet(pybind11::module_& module);       // floquet()
void bindBasins(pybind11::module_& module);        // basins(), multistability() and results
void bindSpaceTime(pybind11::module_& module);     // spacetime()

// Raises chainlab.SolverError (registered by bindRuns) with `result`, the data computed up to
// the failure, attached as its .result.
[[noreturn]] void raiseSolverError(const std::string& message, pybind11::object result);

}  // namespace chainlab::python
