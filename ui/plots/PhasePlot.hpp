// Phase portrait Xᵢ vs dXᵢ/dτ of the chosen oscillators over a fading window of the last few
// periods: the most recent points brightest, older ones fading out, so the attractor and the
// way the trajectory approaches it are both visible.
#pragma once

#include <QSpinBox>

#include "PlotBase.hpp"

namespace chainlab::ui {

class PhasePlot : public PlotBase {
    Q_OBJECT
  public:
    explicit PhasePlot(QWidget* parent = nullptr);
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    QWidget* controls();
    int fadePeriods() const { return periods_->value(); }
    void setFadePeriods(int periods) { periods_->setValue(periods); }

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    QSpinBox* periods_;
    QWidget* controls_ = nullptr;
    std::vector<QCPCurve*> curves_;
    bool hasData_ = false;
};

}  // namespace chainlab::ui
