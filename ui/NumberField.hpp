// Number entry of the parameter panel. A spin box that keeps the exact double it was given (so
// a loaded scenario round-trips bit for bit unless the user edits), shows up to 6 significant
// digits, accepts scientific notation (1e-8), steps adaptively (fine near zero) and can carry a
// slider over a useful range. Its range is wider than the valid one on purpose: validity is
// core::validate()'s to judge, and the panel marks the field with the reason.
#pragma once

#include <QDoubleSpinBox>
#include <QSlider>
#include <QWidget>

namespace chainlab::ui {

class NumberField : public QDoubleSpinBox {
    Q_OBJECT
  public:
    explicit NumberField(double lower, double upper, QWidget* parent = nullptr);
    double exact() const { return exact_; }
    void setExact(double value);  // no signal
    // Red outline and the reason as tooltip; an empty message clears it.
    void setProblem(const QString& message);

    QString textFromValue(double value) const override;
    double valueFromText(const QString& text) const override;
    QValidator::State validate(QString& text, int& pos) const override;

  signals:
    void edited(double value);  // by the user (typing, stepping, slider)
    void exactSet();            // after setExact()

  private:
    double exact_ = 0.0;
    bool settingExact_ = false;
    QString baseToolTip_;
};

// A NumberField with a horizontal slider over [sliderLower, sliderUpper] underneath.
class SliderField : public QWidget {
    Q_OBJECT
  public:
    SliderField(double lower, double upper, double sliderLower, double sliderUpper,
                QWidget* parent = nullptr);
    NumberField* field() const { return field_; }
    QSlider* slider() const { return slider_; }

  private:
    void syncSlider();
    NumberField* field_;
    QSlider* slider_;
    double sliderLower_, sliderUpper_;
};

}  // namespace chainlab::ui
