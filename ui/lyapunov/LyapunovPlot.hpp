// The running estimates of the Lyapunov exponents against the periods accumulated: one line per
// exponent (largest first, the oscillator colours in turn), the λ = 0 line that separates
// contraction from chaos, wheel zoom and drag pan, double-click back to the automatic view, and
// the plots' presentation mode (larger fonts, thicker lines).
#pragma once

#include <qcustomplot.h>

#include "chainlab/analyse/lyapunov.hpp"

namespace chainlab::ui {

class LyapunovPlot : public QCustomPlot {
    Q_OBJECT
  public:
    explicit LyapunovPlot(QWidget* parent = nullptr);

    void setResult(const LyapunovResult& result);  // copies the curves
    void clear();
    void resetView();
    void setPresentation(bool on);
    bool presentation() const { return presentation_; }
    int curveCount() const { return graphCount(); }

  protected:
    void mouseDoubleClickEvent(QMouseEvent* event) override;

  private:
    QCPItemStraightLine* zero_ = nullptr;
    bool presentation_ = false;
    void applyStyle();  // fonts and line widths for the mode
};

// "λ₁", "λ₁₂": the exponent's symbol with its index k (from 1) as subscript digits.
QString exponentSymbol(std::size_t k);

}  // namespace chainlab::ui
