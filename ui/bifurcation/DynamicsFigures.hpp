// The figures of the nonlinear-dynamics analyses as PNG files, drawn offscreen: the
// stroboscopic section (Xᵢ against Xᵢ′ at τ = τₛ + kT), the bifurcation diagram (the GUI's
// BifurcationPlot) and the amplitude spectrum (log amplitude against ω, the harmonics kΩ
// marked). No Qt in this header: chainlab-cli reaches these through its figure plugin.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "SweepFigures.hpp"  // FigureOptions, ensureGuiApplication
#include "chainlab/analyse/section.hpp"
#include "chainlab/analyse/spectrum.hpp"
#include "chainlab/batch/bifurcation.hpp"

namespace chainlab::ui {

// "Stroboscopic section, Ω = 1.2, a0 = 0.1, n = 3: period-1", and the scenario's title (when it
// has one) on a second line.
std::string sectionFigureTitle(const Scenario& scenario, const StroboscopicSection& section,
                               const ResponseClassification& response);
// "Amplitude spectrum, Ω = 1.2, a0 = 0.1, n = 3", and the scenario's title on a second line.
std::string spectrumFigureTitle(const Scenario& scenario, const AmplitudeSpectrum& spectrum);

// The points (X_i, V_i) of each of `oscillators` (1-based; kLastOscillator = n; empty: all) as
// dots in the oscillator's colour. The title is options.title, else sectionFigureTitle.
bool writeSectionPng(const Scenario& scenario, const StroboscopicSection& section,
                     const ResponseClassification& response,
                     const std::vector<std::size_t>& oscillators, const FigureOptions& options,
                     const std::string& path, std::string* error = nullptr);

// The diagram as the GUI draws it (every oscillator of the definition, both directions).
bool writeBifurcationPng(const BifurcationResult& result, const FigureOptions& options,
                         const std::string& path, std::string* error = nullptr);

// Amplitude of each of `oscillators` against ω on a logarithmic axis up to (harmonics + ½)Ω,
// with kΩ, k = 1..harmonics, marked by dotted lines. Zero amplitudes leave gaps.
bool writeSpectrumPng(const Scenario& scenario, const AmplitudeSpectrum& spectrum,
                      const std::vector<std::size_t>& oscillators, int harmonics,
                      const FigureOptions& options, const std::string& path,
                      std::string* error = nullptr);

}  // namespace chainlab::ui
