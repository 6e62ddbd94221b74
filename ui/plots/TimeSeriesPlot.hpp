// Time series X_0(τ) and the chosen X_i(τ) with the slow-flow envelopes ±a_i (Eq. 11, dashed
// in the oscillator's colour), over a sliding window of the last K periods or the whole
// history; optionally |X_i| and a_i on a logarithmic axis.
#pragma once

#include <QCheckBox>
#include <QSpinBox>

#include "PlotBase.hpp"

namespace chainlab::ui {

class TimeSeriesPlot : public PlotBase {
    Q_OBJECT
  public:
    explicit TimeSeriesPlot(QWidget* parent = nullptr);
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    QWidget* controls();  // window length, whole history, log scale

    int windowPeriods() const { return periods_->value(); }
    void setWindowPeriods(int periods) { periods_->setValue(periods); }
    bool wholeHistory() const { return whole_->isChecked(); }
    void setWholeHistory(bool on) { whole_->setChecked(on); }
    bool logScale() const { return log_->isChecked(); }
    void setLogScale(bool on) { log_->setChecked(on); }

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    void settingsChanged();
    QSpinBox* periods_;
    QCheckBox* whole_;
    QCheckBox* log_;
    QWidget* controls_ = nullptr;
    bool hasData_ = false;
};

}  // namespace chainlab::ui
