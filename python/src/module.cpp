// The Python module `chainlab`: scenarios, runs, linear analysis, sweeps and maps, sections,
// Lyapunov exponents, spectra, bifurcation diagrams, steady states, Floquet multipliers,
// continuation, basins, multistability and space-time pictures on the core library that
// chainlab-cli and the GUI use, with the same validation and the same numbers.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "scenario_source.hpp"

PYBIND11_MODULE(chainlab, m) {
    m.doc() = R"doc(
ChainLab: a periodically driven chain of coupled Duffing oscillators (Fritzkowski et al.,
J. Zhejiang Univ. Sci. A 18, 2017), scripted from Python on the core of chainlab-cli.

    import chainlab
    r = chainlab.simulate(preset="fig6b")                 # the anti-phase example, Fig. 6b
    r.X, r.tau, r.summary["oscillators"][2]["dtau_max"]
    chainlab.simulate(preset="fig6b", **{"excitation.Omega": 0.4})
    chainlab.sweep("a0", start=0.05, stop=2, step=0.05, omega_from="prediction",
                   preset="fig6b", oscillators=[1, 2, 3]).dtau_max
    chainlab.modes(**{"chain.n": 10})["frequencies"]

Scenarios: :func:`scenario`, :class:`Scenario`, :func:`presets`. Runs: :func:`simulate`,
:func:`slowflow`. Linear chain: :func:`modes`, :func:`response`. Many runs: :func:`sweep`,
:func:`map`. Nonlinear dynamics: :func:`section`, :func:`lyapunov`, :func:`spectrum`,
:func:`bifurcation`. Steady states and their branches: :func:`steady_states`,
:func:`floquet`, :func:`continuation`. Attractors: :func:`basins`, :func:`multistability`.
Long chains: :func:`spacetime`. Bad input raises :class:`ScenarioError` (a ValueError) naming each field;
a solver failure :class:`SolverError`; Ctrl+C stops a computation with KeyboardInterrupt.)doc";
    m.attr("__version__") = CHAINLAB_VERSION;
    chainlab::python::registerScenarioError(m);
    chainlab::python::bindScenario(m);
    chainlab::python::bindRuns(m);
    chainlab::python::bindLinear(m);
    chainlab::python::bindSweeps(m);
    chainlab::python::bindSection(m);
    chainlab::python::bindLyapunov(m);
    chainlab::python::bindSpectrum(m);
    chainlab::python::bindBifurcation(m);
    chainlab::python::bindSteadyStates(m);
    chainlab::python::bindContinuation(m);
    chainlab::python::bindFloquet(m);
    chainlab::python::bindBasins(m);
    chainlab::python::bindSpaceTime(m);
}
