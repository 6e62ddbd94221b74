// What every plot needs to redraw, gathered once per refresh by the main window.
#pragma once

#include <QString>
#include <cstddef>
#include <vector>

#include "LiveAnalysis.hpp"
#include "TraceStore.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab::ui {

struct LiveMarker {
    double tau;
    QString what;
};

struct PlotContext {
    const TraceStore* store = nullptr;
    const Scenario* scenario = nullptr;  // as edited (the panel's)
    Excitation excitation;               // as the worker runs it now
    Excitation startExcitation;          // as the run started (that of the slow flow)
    std::vector<std::size_t> chosen;     // oscillators 1..n to plot
    std::vector<LiveMarker> markers;     // live edits on the τ axis
    AnalysisResultPtr analysis;          // latest steady-state analysis, may be null
    std::size_t n() const { return store ? store->n() : 0; }
};

}  // namespace chainlab::ui
