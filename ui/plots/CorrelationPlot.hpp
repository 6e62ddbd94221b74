// Cross-correlation r_i0(Δτ) against Δτ/T (Eq. 39, SPEC §7: mean product, X_0 delayed) of the
// chosen oscillators over the steady window (the last K periods), with each maximum marked
// and Δτ_max/T, r_max printed; redrawn whenever the live analysis delivers.
#pragma once

#include "PlotBase.hpp"

namespace chainlab::ui {

class CorrelationPlot : public PlotBase {
    Q_OBJECT
  public:
    explicit CorrelationPlot(QWidget* parent = nullptr);
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    QString summaryText() const { return summary_->text(); }

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    QCPItemText* summary_;
    const AnalysisResult* drawn_ = nullptr;
    bool hasData_ = false;
};

}  // namespace chainlab::ui
