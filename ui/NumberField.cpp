#include "NumberField.hpp"

#include <QHBoxLayout>
#include <QSignalBlocker>
#include <algorithm>
#include <cmath>
#include <limits>

namespace chainlab::ui {

NumberField::NumberField(double lower, double upper, QWidget* parent) : QDoubleSpinBox(parent) {
    setDecimals(15);
    setRange(lower, upper);
    setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    setKeyboardTracking(false);
    setAccelerated(true);
    connect(this, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (settingExact_) return;
        exact_ = v;
        emit edited(v);
    });
}

void NumberField::setExact(double value) {
    exact_ = value;
    settingExact_ = true;
    {
        const QSignalBlocker block(this);
        setValue(std::isfinite(value) ? value : 0.0);
    }
    settingExact_ = false;
    emit exactSet();
}

void NumberField::setProblem(const QString& message) {
    if (baseToolTip_.isNull()) baseToolTip_ = toolTip().isNull() ? QString("") : toolTip();
    if (message.isEmpty()) {
        setStyleSheet(QString());
        setToolTip(baseToolTip_);
    } else {
        setStyleSheet(QStringLiteral("QDoubleSpinBox { border: 2px solid #d62728; }"));
        setToolTip(baseToolTip_ + QStringLiteral("\n\n⚠ ") + message);
    }
}

QString NumberField::textFromValue(double value) const {
    return QString::number(value, 'g', 6);
}

double NumberField::valueFromText(const QString& text) const {
    bool ok = false;
    const double v = locale().toDouble(text.trimmed(), &ok);
    if (ok) return v;
    return QString(text).trimmed().replace(QLatin1Char(','), QLatin1Char('.')).toDouble();
}

QValidator::State NumberField::validate(QString& text, int& /*pos*/) const {
    const QString t = text.trimmed();
    if (t.isEmpty() || t == QLatin1String("-") || t == QLatin1String("+") ||
        t.endsWith(QLatin1Char('e'), Qt::CaseInsensitive) || t.endsWith(QLatin1Char('.')) ||
        t.endsWith(QLatin1String("e-"), Qt::CaseInsensitive))
        return QValidator::Intermediate;
    bool ok = false;
    const double v = locale().toDouble(t, &ok);
    if (!ok) QString(t).toDouble(&ok);
    if (!ok) return QValidator::Invalid;
    return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

SliderField::SliderField(double lower, double upper, double sliderLower, double sliderUpper,
                         QWidget* parent)
    : QWidget(parent), sliderLower_(sliderLower), sliderUpper_(sliderUpper) {
    field_ = new NumberField(lower, upper);
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setRange(0, 1000);
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(field_, 2);
    row->addWidget(slider_, 3);
    connect(slider_, &QSlider::valueChanged, this, [this](int position) {
        if (slider_->signalsBlocked()) return;
        const double v = sliderLower_ + (sliderUpper_ - sliderLower_) * position / 1000.0;
        // Round the slider's value to 4 significant digits: it is a coarse control.
        const double rounded = QString::number(v, 'g', 4).toDouble();
        field_->setValue(rounded);
    });
    connect(field_, &QDoubleSpinBox::valueChanged, this, &SliderField::syncSlider);
    connect(field_, &NumberField::exactSet, this, &SliderField::syncSlider);
}

void SliderField::syncSlider() {
    const QSignalBlocker block(slider_);
    const double t = (field_->value() - sliderLower_) / (sliderUpper_ - sliderLower_);
    slider_->setValue(static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * 1000.0)));
}

}  // namespace chainlab::ui
