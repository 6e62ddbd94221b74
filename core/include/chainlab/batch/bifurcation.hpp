// Bifurcation diagrams of the forced chain over one scenario parameter: for each value the
// stroboscopic section (section.hpp) of the full equations of motion after a transient, reduced
// to the points (X_i, V_i) of chosen oscillators and the response class.
//
// Sweeping up (values in increasing order) or down, each cell starts from the end state of the
// previous cell (a whole number of periods, so the exciter is in step): the response follows
// its branch until the branch ends, so the jumps of a Duffing resonance curve and the hysteresis
// loop between them appear at different values for the two directions. The two directions run
// in parallel (one thread each, OpenMP); a cell that fails is recorded with its reason and the
// next one starts from the last good state. Cancel stops at the next step.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/analyse/section.hpp"
#include "chainlab/batch/sweep.hpp"
#include "chainlab/model/model.hpp"

namespace chainlab {

enum class SweepDirection { Up, Down };
enum class BifurcationDirections { Up, Down, Both };
const char* directionName(SweepDirection direction);           // "up", "down"
const char* directionsName(BifurcationDirections directions);  // "up", "down", "both"
bool directionsFromName(const std::string& name, BifurcationDirections& directions);

struct BifurcationDefinition {
    Scenario base;
    std::string parameter = "Omega";  // a name accepted by parseSweepParameter
    std::vector<double> values;       // any order: up runs them sorted increasing, down decreasing
    BifurcationDirections directions = BifurcationDirections::Both;
    std::vector<std::size_t> oscillators{kLastOscillator};  // 1-based; kLastOscillator = n
    SectionSettings section;
    ClassificationSettings classification;
};

// Problems of the definition as a whole (unknown parameter, no values, n swept, oscillator
// beyond n, bad section settings), by field name.
std::vector<Problem> validateBifurcation(const BifurcationDefinition& definition);

struct BifurcationCell {
    double value = kNotComputed;
    SweepDirection direction = SweepDirection::Up;
    CellStatus status = CellStatus::Pending;
    std::string message;     // why it failed
    bool continued = false;  // started from the previous cell's end state
    // Per chosen oscillator j, the section's X and V: X[j][k], V[j][k].
    std::vector<std::vector<double>> X, V;
    // The state [X_1..X_n, V_1..V_n] at the end of the cell, a whole number of periods: the next
    // cell's start, and where a run of this cell's scenario continues in step. Empty unless ok.
    std::vector<double> endState;
    ResponseClassification response;
};

struct BifurcationResult {
    BifurcationDefinition definition;
    std::vector<double> up, down;  // the values in the order each direction ran them
    std::vector<BifurcationCell> upCells, downCells;  // parallel to up, down
    double wallSeconds = 0.0;
    int threads = 1;

    std::size_t count(CellStatus status) const;
};

struct BifurcationOptions {
    int threads = 0;  // 0: one per direction (at most OpenMP's default)
    const std::atomic<bool>* cancel = nullptr;
    // Called once per finished cell from a worker thread, serialised (never two calls at once).
    std::function<void(const BifurcationCell& cell, const SweepProgress& progress)> onCell;
};

BifurcationResult runBifurcation(const BifurcationDefinition& definition,
                                 const BifurcationOptions& options = {});

// CSV, one row per section point of each chosen oscillator of each cell that ran:
// parameter,direction,oscillator,X,V.
std::string bifurcationCsv(const BifurcationResult& result);

// {"kind": "chainlab-bifurcation", "definition": {...}, "cells": [...]} with the base scenario
// in scenario format, each cell with its status, class, points and end state.
nlohmann::json bifurcationResultToJson(const BifurcationResult& result);
// The result back (a saved session, an exported file): problems by field when the document is
// not a bifurcation result or its definition is invalid.
Parsed<BifurcationResult> bifurcationResultFromJson(const nlohmann::json& json);

}  // namespace chainlab
