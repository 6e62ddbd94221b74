// The averaged (slow-flow) solution of Eqs. 18–19 for the chosen oscillators: amplitudes
// a_i(τ), relative phases θ_i = φ_i − φ_{i-1} (wrapped to (−π, π]), and the averaging error
// e_i(τ) = X_i(full) − a_i cos(Ωτ + φ_i) (Eq. 21), shown as it is (SPEC §5). After a live edit
// the slow flow of the starting parameters stops describing the run; it is cut there. The
// averaged equations have no friction term: with dry friction on, the plot says so instead of
// drawing curves of another model.
#pragma once

#include "PlotBase.hpp"
#include "SlowFlowCurves.hpp"

namespace chainlab::ui {

class SlowFlowPlot : public PlotBase {
    Q_OBJECT
  public:
    explicit SlowFlowPlot(QWidget* parent = nullptr);
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    // Friction on: no curves, a notice that the averaged model has no friction term.
    void setFrictionEnabled(bool on);
    bool frictionEnabled() const { return friction_; }
    // The slow flow of this run failed (why, for the reader): a notice instead of the curves
    // until the next run.
    void setSlowFlowProblem(const QString& problem);
    // The notice shown in place of the curves; empty while curves are shown.
    QString notice() const;

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    void thinDots();
    void updateNotice();

    QCPAxisRect* amplitudeRect_;
    QCPAxisRect* phaseRect_;
    QCPAxisRect* errorRect_;
    bool hasData_ = false;
    bool friction_ = false;
    QString problem_;
    QCPItemText* notice_;
    SlowFlowCurves curves_;
    // θ_i as refreshed, before thinning to the pixels of the axis rect (graphs m..2m-1).
    std::vector<QVector<double>> thetaT_, thetaV_;
    DotGrid thinnedFor_;
    bool thetaThinned_ = false;
};

}  // namespace chainlab::ui
