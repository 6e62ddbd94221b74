// The friction law beside μ and η (UI.md, the paper's Fig. 15): the smoothed law of Eq. 43,
// −(2μ/π)·arctan(η·X'), against the Coulomb law −μ·sgn(X') over a velocity range, so a user
// sees what η does.
#pragma once

#include "Figure.hpp"

namespace chainlab::ui {

class FrictionLawPlot : public Figure {
    Q_OBJECT
  public:
    explicit FrictionLawPlot(QWidget* parent = nullptr);
    // velocityRange: half-width of the X' axis (the run's current range, or a default).
    void setLaw(double mu, double eta, double velocityRange);
    QSize sizeHint() const override { return QSize(240, 130); }
};

}  // namespace chainlab::ui
