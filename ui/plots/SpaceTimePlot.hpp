// Space–time view of the live run: X_i(τ) as a heat map, τ across, the oscillator i up, a
// colour bar beside it (ui/spacetime's SpaceTimeLayer, as the CLI's figure). The chunks are
// folded into a SpaceTimeAccumulator: at most kColumns τ columns × kBins oscillator bins are kept
// (each cell the sample of largest |X_i|), so a chain of 1e5 oscillators costs at most one pass
// over each chunk and a redraw of a few hundred thousand cells, only when a column was completed
// and the tab is shown. The chunks wait and are folded together at a refresh: a fast run
// delivers far more samples than the window keeps, and those of the columns it drops again are
// not read. While the tab is off screen nothing is folded: the chunks that wait are let go when
// the store lets go of them, and the tab catches up from the store when it is shown (see
// catchUp()).
#pragma once

#include <QSpinBox>
#include <cstdint>
#include <memory>
#include <vector>

#include "PlotBase.hpp"
#include "chainlab/analyse/spacetime.hpp"

namespace chainlab::ui {

class SimulationController;
class SpaceTimeLayer;

class SpaceTimePlot : public PlotBase {
    Q_OBJECT
  public:
    static constexpr std::size_t kColumns = 600;  // about the plot's width in pixels
    static constexpr std::size_t kBins = 400;     // about its height

    explicit SpaceTimePlot(QWidget* parent = nullptr);
    ~SpaceTimePlot() override;
    void follow(const SimulationController& controller);
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    QWidget* controls();

    int periodsShown() const { return periods_->value(); }
    void setPeriodsShown(int periods) { periods_->setValue(periods); }
    // The grid with every chunk the store took folded in (caught up as when shown).
    const SpaceTimeAccumulator* grid() {
        if (store_) catchUp(*store_);
        return grid_.get();
    }
    // The grid as folded so far, not caught up (for tests: what an off-screen tab spent).
    const SpaceTimeAccumulator* foldedGrid() const { return grid_.get(); }
    quint64 draws() const { return draws_; }
    const SpaceTimeLayer& layer() const { return *layer_; }

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    // The accumulator for the store's run (n, step, S) and the periods shown; a new one is filled
    // from what the store holds at full resolution, its columns aligned to the run's samples.
    void takeGrid(const TraceStore& store, int samplesPerPeriod);
    void makeGrid(const TraceStore& store);
    void foldPending();
    // Folds in every chunk the store holds at full resolution.
    void foldHeld(const TraceStore& store);
    // Folds in what was let go unfolded and what waits. When the store still holds every sample
    // let go, they are folded from it: the grid continuous folding would have. Otherwise it is
    // made anew from the store: the same columns as far as the store holds them whole, no older
    // ones (a window longer than the store's full-resolution tier shows only that tier).
    void catchUp(const TraceStore& store);
    void drawGrid();

    QSpinBox* periods_;
    QWidget* controls_ = nullptr;
    std::unique_ptr<SpaceTimeLayer> layer_;
    std::unique_ptr<SpaceTimeAccumulator> grid_;
    std::vector<TraceChunkPtr> pending_;  // for grid_, not folded in yet
    std::size_t pendingSamples_ = 0, pendingBytes_ = 0;
    bool behind_ = false;           // chunks were let go unfolded
    std::uint64_t behindFrom_ = 0;  // then the run's index of the first of them
    const TraceStore* store_ = nullptr;
    std::size_t n_ = 0;
    double h_ = 0.0;
    int S_ = 0, gridPeriods_ = 0;
    std::size_t drawnColumns_ = ~std::size_t(0);
    quint64 draws_ = 0;
    bool hasData_ = false;
};

}  // namespace chainlab::ui
