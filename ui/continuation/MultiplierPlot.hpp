// The spectrum of one point of a branch, where its stability is read: Floquet multipliers of
// the periodic orbit against the unit circle (stable inside), or the slow flow's Jacobian
// eigenvalues against the imaginary axis (stable left of it).
#pragma once

#include "plots/Figure.hpp"

#include <complex>
#include <vector>

namespace chainlab::ui {

class MultiplierPlot : public Figure {
    Q_OBJECT
  public:
    enum class Kind { Multipliers, Eigenvalues };
    explicit MultiplierPlot(QWidget* parent = nullptr);

    void setSpectrum(Kind kind, const std::vector<std::complex<double>>& values,
                     const QString& caption);
    void clearSpectrum(const QString& caption);
    const std::vector<std::complex<double>>& values() const { return values_; }
    Kind kind() const { return kind_; }

  private:
    Kind kind_ = Kind::Multipliers;
    std::vector<std::complex<double>> values_;
    QCPTextElement* caption_ = nullptr;
    void redraw();
};

}  // namespace chainlab::ui
