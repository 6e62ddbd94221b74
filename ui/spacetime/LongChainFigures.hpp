// The long-chain figures as PNG files, drawn offscreen: the space–time heat map X_i(τ) (the
// GUI's Space–time layer) and the transmission along the chain, amplitude against i on a
// logarithmic axis with the fitted e-folding line. No Qt in this header: chainlab-cli reaches
// these through its figure plugin.
#pragma once

#include <string>

#include "SweepFigures.hpp"  // FigureOptions, ensureGuiApplication
#include "chainlab/analyse/spacetime.hpp"
#include "chainlab/analyse/transmission.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

// "Space–time Xᵢ(τ), Ω = 2.1, a0 = 0.5, n = 100000 (bins of 167 oscillators)", and the
// scenario's title on a second line.
std::string spaceTimeFigureTitle(const Scenario& scenario, const SpaceTimeAccumulator& grid);
// "Transmission along the chain, Ω = …: penetration depth ℓ = 1.59 oscillators".
std::string transmissionFigureTitle(const Scenario& scenario, const Transmission& transmission);

bool writeSpaceTimePng(const Scenario& scenario, const SpaceTimeAccumulator& grid,
                       const FigureOptions& options, const std::string& path,
                       std::string* error = nullptr);
bool writeTransmissionPng(const Scenario& scenario, const Transmission& transmission,
                          const FigureOptions& options, const std::string& path,
                          std::string* error = nullptr);

}  // namespace chainlab::ui
