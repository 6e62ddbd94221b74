// The linear chain's natural frequencies Ω_1..Ω_n (SPEC §4) as thin vertical lines, the
// excitation Ω_ex and the predictions Ω^(1) → 0 and Ω^(2) (Eqs. 29, 35) marked, under the
// linear damped response amplitudes |Z_i(Ω)| of the chosen oscillators (Fig. 5, any n).
// The response curve is computed off the GUI thread (a dense complex solve per frequency).
#pragma once

#include <QThreadPool>

#include "PlotBase.hpp"
#include "chainlab/model/modes.hpp"

namespace chainlab::ui {

class ModesPlot : public PlotBase {
    Q_OBJECT
  public:
    explicit ModesPlot(QWidget* parent = nullptr);
    ~ModesPlot() override;
    void clearRun() override;
    bool hasData() const override { return hasData_; }
    bool waitForIdle(int msecs) { return pool_.waitForDone(msecs); }

  protected:
    bool updateFrom(const Refresh& refresh) override;

  private:
    struct Computed {
        Chain chain;
        double a0 = 0.0;
        // Ω_k of the modes k drawn (all of a short chain, every few of a long one), ascending.
        std::vector<double> frequencies;
        std::vector<std::size_t> oscillators;  // those of response's curves (1-based)
        ResponseCurve response;
    };
    void computed(std::shared_ptr<const Computed> result);
    // Draws the latest computed curves for these oscillators; false when they are drawn already.
    bool redraw(const PlotContext& context, const std::vector<std::size_t>& chosen);

    QThreadPool pool_;
    bool busy_ = false;
    Chain requestedChain_;
    double requestedA0 = -1.0;
    std::vector<std::size_t> requestedOscillators_;
    std::shared_ptr<const Computed> current_;
    std::vector<std::size_t> drawnChosen_;
    double drawnOmega_ = -1.0, drawnPrediction_ = -1.0;
    const Computed* drawn_ = nullptr;
    std::vector<QCPAbstractItem*> items_;
    bool hasData_ = false;
    PlotContext lastContext_;
};

}  // namespace chainlab::ui
