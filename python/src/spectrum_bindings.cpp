// chainlab.spectrum: the one-sided amplitude spectrum of X_1..X_n over whole forcing periods of
// the steady state (spectrum.hpp), as `chainlab-cli spectrum`.
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis_arguments.hpp"
#include "arrays.hpp"
#include "bindings.hpp"
#include "chainlab/analyse/spectrum.hpp"
#include "interruptible.hpp"
#include "scenario_source.hpp"

namespace py = pybind11;

namespace chainlab::python {

namespace {

struct SpectrumResult {
    Scenario scenario;
    int transientPeriods = 0;
    AmplitudeSpectrum spectrum;
};

std::size_t oscillatorIndex(const SpectrumResult& r, long i) {
    if (i < 1 || static_cast<std::size_t>(i) > r.spectrum.oscillators()) {
        raiseProblems(
            {{"i", "must be an oscillator 1.." + std::to_string(r.spectrum.oscillators())}});
    }
    return static_cast<std::size_t>(i - 1);
}

const char* const kSpectrumDoc = R"doc(
The amplitude spectrum of the displacements, as ``chainlab-cli spectrum``: the scenario is
integrated for ``transient_periods`` + ``periods`` forcing periods on its grid
(run.samples_per_period S per period; run.tau_end is not used) and the last ``periods`` P are
transformed without a window. The bins omega_k = k Omega / P fall on the harmonics (bin h P is
h Omega), and a component a cos(omega_k tau + phi) gives amplitude a exactly.

Returns a :class:`SpectrumResult`: ``omega`` (bins,) and ``amplitude`` (n, bins), row i-1 the
spectrum of X_i; ``harmonic(i, h)`` the amplitude of X_i at h Omega; ``peaks(i)`` its local
maxima. Bad settings raise :class:`ScenarioError` naming the argument; a solver failure
:class:`SolverError`. The GIL is released; Ctrl+C stops the run.
)doc";

}  // namespace

void bindSpectrum(py::module_& m) {
    py::class_<SpectrumResult>(m, "SpectrumResult", "The amplitude spectrum of :func:`spectrum`.")
        .def_readonly("scenario", &SpectrumResult::scenario, "The scenario that ran.")
        .def_property_readonly(
            "omega",
            [](const SpectrumResult& r) { return adoptVector(std::vector(r.spectrum.omega)); },
            "Bin frequencies k Omega / P, k = 0..N/2 (1/tau), (bins,).")
        .def_property_readonly(
            "amplitude",
            [](const SpectrumResult& r) { return matrixFromRows(r.spectrum.amplitude); },
            "One-sided amplitudes, (n, bins): row i-1 for X_i.")
        .def_property_readonly(
            "Omega", [](const SpectrumResult& r) { return r.spectrum.Omega; },
            "The forcing frequency.")
        .def_property_readonly(
            "periods", [](const SpectrumResult& r) { return r.spectrum.periods; },
            "P, the periods transformed.")
        .def_readonly("transient_periods", &SpectrumResult::transientPeriods,
                      "The periods integrated and discarded first.")
        .def_property_readonly(
            "samples_per_period",
            [](const SpectrumResult& r) { return r.spectrum.samplesPerPeriod; },
            "S, the samples per period.")
        .def_property_readonly(
            "bin_width",
            [](const SpectrumResult& r) { return r.spectrum.Omega / r.spectrum.periods; },
            "Omega / P.")
        .def(
            "harmonic",
            [](const SpectrumResult& r, long i, int h) {
                if (h < 0) raiseProblems({{"h", "must not be negative"}});
                return r.spectrum.harmonic(oscillatorIndex(r, i), h);
            },
            py::arg("i"), py::arg("h"),
            "Amplitude of X_i at h Omega (0 above the Nyquist frequency).")
        .def(
            "peaks",
            [](const SpectrumResult& r, long i, double floor, long maxPeaks) {
                if (!(floor > 0.0 && floor < 1.0)) {
                    raiseProblems({{"floor", "must be between 0 and 1 (exclusive)"}});
                }
                if (maxPeaks < 1) raiseProblems({{"max_peaks", "must be at least 1"}});
                py::list peaks;
                for (const SpectralPeak& p : spectralPeaks(r.spectrum, oscillatorIndex(r, i), floor,
                                                           static_cast<std::size_t>(maxPeaks))) {
                    py::dict d;
                    d["omega"] = p.omega;
                    d["amplitude"] = p.amplitude;
                    d["harmonic"] = p.harmonic;
                    d["is_harmonic"] = p.isHarmonic;
                    peaks.append(d);
                }
                return peaks;
            },
            py::arg("i"), py::arg("floor") = 1e-4, py::arg("max_peaks") = 20,
            "Local maxima of X_i's spectrum at or above floor times its largest (DC excluded), "
            "largest first: dicts of omega, amplitude, harmonic (omega / Omega), is_harmonic.")
        .def("__repr__", [](const SpectrumResult& r) {
            return "<chainlab.SpectrumResult " + std::to_string(r.spectrum.oscillators()) +
                   " oscillators, " + std::to_string(r.spectrum.bins()) + " bins>";
        });

    m.def(
        "spectrum",
        [](py::handle scenario, long long transientPeriods, long long periods, py::handle preset,
           py::handle set, const py::kwargs& overrides) {
            std::vector<Problem> problems;
            SpectrumSettings settings;
            settings.transientPeriods = countArgument(transientPeriods, "transient_periods", 0,
                                                      kMaxPeriodsArgument, problems);
            settings.periods = countArgument(periods, "periods", 1, kMaxPeriodsArgument, problems);
            if (!problems.empty()) raiseProblems(problems);
            SpectrumResult result;
            result.scenario = resolveScenario(scenario, preset, set, overrides);
            result.transientPeriods = settings.transientPeriods;
            problems = validateSpectrum(result.scenario, settings);
            if (!problems.empty()) raiseProblems(problems);
            SpectrumRun run = runInterruptible<SpectrumRun>([&](const std::atomic<bool>& cancel) {
                return runSpectrum(result.scenario, settings, &cancel);
            });
            if (!run.finished) raiseSolverError("solver failed: " + run.message, py::none());
            result.spectrum = std::move(run.spectrum);
            return result;
        },
        py::arg("scenario") = py::none(), py::kw_only(), py::arg("transient_periods") = 0,
        py::arg("periods") = 20, py::arg("preset") = py::none(), py::arg("set") = py::none(),
        (std::string(kSpectrumDoc) + kScenarioArgumentsDoc).c_str());
}

}  // namespace chainlab::python
