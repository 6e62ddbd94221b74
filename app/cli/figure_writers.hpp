// The figure writers of the CLI (sweep, map, curve, section, bifurcation and spectrum PNGs
// through the GUI's plot classes), in
// a plugin loaded when a figure is first asked for: a run that writes no figure loads no Qt
// (its ~50 libraries took most of a short run's process time).
#pragma once

#include <string>
#include <vector>

#include "BasinFigures.hpp"      // Qt-free, as SweepFigures.hpp
#include "DynamicsFigures.hpp"   // Qt-free, as SweepFigures.hpp
#include "LongChainFigures.hpp"  // Qt-free
#include "SweepFigures.hpp"      // Qt-free: the figure types
#include "chainlab/batch/sweep.hpp"

namespace chainlab::cli {

struct FigureWriters {
    bool (*writeSweepPng)(const SweepResult& result, const ui::FigureOptions& options,
                          const std::string& path, std::string* error);
    bool (*writeMapPng)(const SweepResult& result, const ui::FigureOptions& options,
                        const std::string& path, std::string* error);
    bool (*writeCurvesPng)(const std::vector<ui::Curve>& curves, const std::string& xLabel,
                           const std::string& yLabel, const ui::FigureOptions& options,
                           const std::string& path, std::string* error);
    bool (*sweepQuantityFromName)(const std::string& name, ui::SweepQuantity& quantity);
    std::string (*sweepFigureTitle)(const SweepDefinition& definition);
    bool (*writeSectionPng)(const Scenario& scenario, const StroboscopicSection& section,
                            const ResponseClassification& response,
                            const std::vector<std::size_t>& oscillators,
                            const ui::FigureOptions& options, const std::string& path,
                            std::string* error);
    bool (*writeBifurcationPng)(const BifurcationResult& result, const ui::FigureOptions& options,
                                const std::string& path, std::string* error);
    bool (*writeSpectrumPng)(const Scenario& scenario, const AmplitudeSpectrum& spectrum,
                             const std::vector<std::size_t>& oscillators, int harmonics,
                             const ui::FigureOptions& options, const std::string& path,
                             std::string* error);
    bool (*writeBasinPng)(const BasinMap& map, const ui::FigureOptions& options,
                          const std::string& path, std::string* error);
    bool (*writeMultistabilityPng)(const MultistabilityMap& map, const ui::FigureOptions& options,
                                   const std::string& path, std::string* error);
    bool (*writeSpaceTimePng)(const Scenario& scenario, const SpaceTimeAccumulator& grid,
                              const ui::FigureOptions& options, const std::string& path,
                              std::string* error);
    bool (*writeTransmissionPng)(const Scenario& scenario, const Transmission& transmission,
                                 const ui::FigureOptions& options, const std::string& path,
                                 std::string* error);
};

// The entry point the plugin exports (extern "C", no arguments, returns FigureWriters*).
constexpr const char* kFigureWritersSymbol = "chainlab_figure_writers";

// The writers, loading the plugin on the first call: next to the executable (build tree), then
// the installed copy relative to it. nullptr with the reason when it cannot be loaded.
const FigureWriters* figureWriters(std::string* error);

}  // namespace chainlab::cli
