// The status bar's response class of the latest live analysis (response.hpp, from the steady
// window's stroboscopic points): "period-1", "period-3", "quasi-periodic", "not settled", with
// the mismatch and the tolerance it was held to in the tooltip.
#pragma once

#include <QLabel>
#include <optional>

#include "live/LiveAnalysis.hpp"

namespace chainlab::ui {

class ResponseStatus : public QLabel {
    Q_OBJECT
  public:
    explicit ResponseStatus(QWidget* parent = nullptr);
    // Shows the class of `result` (none: a dash); a response that is not periodic is told
    // chaotic, quasi-periodic or not settled by the largest Lyapunov exponent of the same
    // scenario when one is known.
    void showAnalysis(const AnalysisResult* result,
                      std::optional<double> largestExponent = std::nullopt);

  private:
    const AnalysisResult* shown_ = nullptr;
    std::optional<double> shownExponent_;
    bool shownOnce_ = false;
};

}  // namespace chainlab::ui
