// The sweep and map figures as files, drawn with the same plot classes as the GUI (SweepPlot,
// MapPlot) on an offscreen Qt platform. This header has no Qt in it, so that chainlab-cli stays
// Qt-free until a PNG is actually asked for: the first call creates the QApplication, with
// QT_QPA_PLATFORM=offscreen when there is no display.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "chainlab/batch/sweep.hpp"

namespace chainlab::ui {

// What a sweep or map plot shows for each oscillator of a cell. Period is the cell's response
// period p (the same for every oscillator; 0 for a response that is not periodic).
enum class SweepQuantity {
    DtauMax,
    RMax,
    Amplitude,
    Range,
    DtauMaxNeighbour,
    RMaxNeighbour,
    Period
};
// Every quantity, in the order the GUI lists them.
constexpr SweepQuantity kSweepQuantities[] = {SweepQuantity::DtauMax,
                                              SweepQuantity::RMax,
                                              SweepQuantity::Range,
                                              SweepQuantity::Amplitude,
                                              SweepQuantity::DtauMaxNeighbour,
                                              SweepQuantity::RMaxNeighbour,
                                              SweepQuantity::Period};
const char* sweepQuantityName(SweepQuantity quantity);   // "dtau_max", "r_max", ...
std::string sweepQuantityLabel(SweepQuantity quantity);  // "Δτ_max/T (Xᵢ vs X₀)", ...
bool sweepQuantityFromName(const std::string& name, SweepQuantity& quantity);
// NaN when the cell has no value (not ok, oscillator absent).
double cellQuantity(const SweepCell& cell, std::size_t slot, SweepQuantity quantity);

// The plain notation of core's labels typeset as the GUI shows it, in UTF-8: X_3 → X₃, X_i−1 →
// Xᵢ₋₁, X_i^max → Xᵢᵐᵃˣ, Ω^(2) → Ω⁽²⁾. Δτ_max and r_max keep their underscore, as in the GUI.
std::string typesetSymbols(const std::string& plain);
// The axis label of a swept parameter ("a0", "Ω", "Xᵢ₀"); the name itself when it is unknown.
std::string sweepAxisLabel(const std::string& parameter);
// What a sweep or map figure is titled by: what was swept, how Ω was chosen and the chain, e.g.
// "Sweep of a0, Ω at the anti-phase prediction, n = 3" or "Map of α × Ω, n = 3".
std::string sweepFigureTitle(const SweepDefinition& definition);
// A value as the figures' titles show it: six significant digits ("%.6g").
std::string titleNumber(double v);

struct FigureOptions {
    SweepQuantity quantity = SweepQuantity::DtauMax;
    std::vector<std::size_t> shown;  // which of definition.oscillators (indices); empty: all
    std::string title;               // typeset by the plots (typesetSymbols)
    int width = 900, height = 600;
    double dpi = 96.0;              // the PNG's resolution (FigureFile)
    bool logY = false;              // sweeps: logarithmic value axis (ranges that span decades)
    double yMin = 0.0, yMax = 0.0;  // sweeps: fixed value range when yMax > yMin
};

// Creates the QApplication if there is none (offscreen without a display). Returns false with a
// message when Qt cannot start.
bool ensureGuiApplication(std::string* error = nullptr);

bool writeSweepPng(const SweepResult& result, const FigureOptions& options, const std::string& path,
                   std::string* error = nullptr);
// A map of the first slot in options.shown (or of the first oscillator).
bool writeMapPng(const SweepResult& result, const FigureOptions& options, const std::string& path,
                 std::string* error = nullptr);

// Plain curves y(x) (the linear response of Fig. 5): style 0 solid, 1 dashed, 2 dotted;
// kMarks: a disc at each point with the label beside it (events on a branch: LP, H, PD, NS, BP),
// not in the legend.
struct Curve {
    static constexpr int kMarks = 3;
    std::string label;
    std::vector<double> x, y;
    std::size_t oscillator = 1, n = 1;  // colour of oscillator i of n
    int style = 0;
};
bool writeCurvesPng(const std::vector<Curve>& curves, const std::string& xLabel,
                    const std::string& yLabel, const FigureOptions& options,
                    const std::string& path, std::string* error = nullptr);

}  // namespace chainlab::ui
