// Space–time view of the live run: X_i(τ) as a heat map, τ across, the oscillator i up, a
// colour bar beside it (ui/spacetime's SpaceTimeLayer, as the CLI's figure). Every chunk is
// folded into a SpaceTimeAccumulator, whether the tab is on screen or not: at most kColumns τ
// columns × kBins oscillator bins are kept (each cell the sample of largest |X_i|), so a chain of
// 1e5 oscillators costs at most one pass over each chunk and a redraw of a few hundred thousand
// cells, only when a column was completed and the tab is shown. The chunks wait and are folded
// together (at a refresh, or before the store drops the oldest of them): a fast run delivers far
// more samples than the window keeps, and those of the columns it drops again are not read.
#pragma once

#include <QSpinBox>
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
    // The grid with every chunk the store took folded in.
    const SpaceTimeAccumulator* grid() {
        foldPending();
        return grid_.get();
    }
    quint64 draws() const { return draws_; }
    const SpaceTimeLayer& layer() const { return *layer_; }

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    // The accumulator for the store's run (n, step, S) and the periods shown; a new one is filled
    // from what the store holds at full resolution.
    void takeGrid(const TraceStore& store, int samplesPerPeriod);
    void foldPending();
    void drawGrid();

    QSpinBox* periods_;
    QWidget* controls_ = nullptr;
    std::unique_ptr<SpaceTimeLayer> layer_;
    std::unique_ptr<SpaceTimeAccumulator> grid_;
    std::vector<TraceChunkPtr> pending_;  // for grid_, not folded in yet
    std::size_t pendingSamples_ = 0, pendingBytes_ = 0;
    const TraceStore* store_ = nullptr;
    std::size_t n_ = 0;
    double h_ = 0.0;
    int S_ = 0, gridPeriods_ = 0;
    std::size_t drawnColumns_ = ~std::size_t(0);
    quint64 draws_ = 0;
    bool hasData_ = false;
};

}  // namespace chainlab::ui
