// Stroboscopic section of the live run: X_i against X_i' = dX_i/dτ once per forcing period, at
// τ = (k + φ)T. The trace is sampled on the grid τ_I = I T/S with dense output, so the points
// are the grid samples I = kS + round(φS): no integration, and no sample of the run is missed
// (every chunk is looked at as it enters the store, whether the plot is on screen or not). The
// last kMaxPoints periods are kept; older dots fade, the latest is marked. A T-periodic response
// is one point, a period-p one p points, a quasi-periodic one a closed curve.
#pragma once

#include <QDoubleSpinBox>
#include <QSpinBox>
#include <deque>

#include "OscillatorBox.hpp"
#include "PlotBase.hpp"

namespace chainlab::ui {

class SimulationController;

class SectionPlot : public PlotBase {
    Q_OBJECT
  public:
    static constexpr std::size_t kMaxPoints = 2000;

    explicit SectionPlot(QWidget* parent = nullptr);
    // Takes every chunk the controller appends to its store.
    void follow(const SimulationController& controller);
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    QWidget* controls();

    std::size_t oscillator() const { return oscillator_->oscillator(); }
    void setOscillator(std::size_t i) { oscillator_->setOscillator(i); }
    // φ in [0, 1), snapped to the grid: a whole number of samples T/S into the period.
    double phase() const { return S_ > 0 ? double(offset_) / double(S_) : phase_->value(); }
    void setPhase(double phase) { phase_->setValue(phase); }
    int skipPeriods() const { return skip_->value(); }
    void setSkipPeriods(int periods) { skip_->setValue(periods); }

    struct Point {
        long long period;  // k
        double tau, X, V;
    };
    // The points drawn: oscillator i, k ≥ the skipped transient, oldest first.
    std::vector<Point> shownPoints() const;
    QString caption() const { return caption_->text(); }
    quint64 draws() const { return draws_; }  // redraws done (none while hidden)

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    // The grid of the store's run (n, step, S); a new grid forgets the points.
    void takeGrid(const TraceStore& store, int samplesPerPeriod);
    void collect(const TraceChunk& chunk);
    // The points of the current phase from what the store holds at full resolution.
    void recollect();
    void onPhaseEdited();
    void drawPoints(std::size_t i);

    OscillatorBox* oscillator_;
    QDoubleSpinBox* phase_;
    QSpinBox* skip_;
    QWidget* controls_ = nullptr;
    std::vector<QCPGraph*> bands_;  // oldest first
    QCPGraph* latest_ = nullptr;
    QCPItemText* caption_ = nullptr;

    const TraceStore* store_ = nullptr;
    std::size_t n_ = 0;
    double h_ = 0.0;
    long long S_ = 0, offset_ = 0;
    long long nextIndex_ = 0;  // the first grid index not looked at yet
    std::deque<long long> periods_;
    std::deque<double> tau_;
    std::deque<double> states_;  // 2n per point: X_1..X_n, V_1..V_n
    quint64 revision_ = 0, drawnRevision_ = ~0ull, draws_ = 0;
    std::size_t drawnOscillator_ = 0;
    int drawnSkip_ = -1;
    bool hasData_ = false;
    bool omegaEdited_ = false;  // Ω changed live: the points still come every T of the start
};

}  // namespace chainlab::ui
