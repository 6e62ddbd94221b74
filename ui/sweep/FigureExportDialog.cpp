#include "FigureExportDialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace chainlab::ui {

namespace {

const QString kWidthKey = QStringLiteral("figureExport/widthPx");
const QString kHeightKey = QStringLiteral("figureExport/heightPx");
const QString kDpiKey = QStringLiteral("figureExport/dpi");
const QString kUnitKey = QStringLiteral("figureExport/unit");

constexpr int kMaxPixels = 20000;  // per side: a 1.6 GB image at most

double unitsPerInch(FigureUnit unit) {
    switch (unit) {
        case FigureUnit::Centimetres:
            return 2.54;
        case FigureUnit::Inches:
            return 1.0;
        case FigureUnit::Pixels:
            break;
    }
    return 0.0;
}

int toPixels(double length, double pixelsPerUnit) {
    return std::clamp(static_cast<int>(std::lround(length * pixelsPerUnit)), 1, kMaxPixels);
}

}  // namespace

FigureExportDialog::FigureExportDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Figure size"));
    auto* form = new QFormLayout;
    width_ = new QDoubleSpinBox;
    height_ = new QDoubleSpinBox;
    for (QDoubleSpinBox* box : {width_, height_}) {
        box->setRange(0.01, kMaxPixels);
        box->setKeyboardTracking(false);
    }
    width_->setObjectName(QStringLiteral("figureWidth"));
    height_->setObjectName(QStringLiteral("figureHeight"));
    unit_ = new QComboBox;
    unit_->setObjectName(QStringLiteral("figureUnit"));
    unit_->addItem(tr("px"));
    unit_->addItem(tr("cm"));
    unit_->addItem(tr("inch"));
    auto* size = new QWidget;
    auto* row = new QHBoxLayout(size);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(width_);
    row->addWidget(new QLabel(QStringLiteral("×")));
    row->addWidget(height_);
    row->addWidget(unit_);
    form->addRow(tr("Size"), size);
    dpi_ = new QSpinBox;
    dpi_->setObjectName(QStringLiteral("figureDpi"));
    dpi_->setRange(kMinDpi, kMaxDpi);
    dpi_->setSuffix(tr(" dpi"));
    dpi_->setToolTip(
        tr("Resolution: the PNG carries it, and the physical size of the PDF and SVG is "
           "the pixels divided by it; text and lines keep their point sizes"));
    form->addRow(tr("Resolution"), dpi_);
    summary_ = new QLabel;
    summary_->setObjectName(QStringLiteral("figureSummary"));
    form->addRow(summary_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);

    const FigureSize start = remembered();
    const int unit = QSettings().value(kUnitKey, 0).toInt();
    dpi_->setValue(static_cast<int>(std::lround(start.dpi)));
    width_->setValue(start.width);
    height_->setValue(start.height);
    setUnit(unit == 1   ? FigureUnit::Centimetres
            : unit == 2 ? FigureUnit::Inches
                        : FigureUnit::Pixels);
    connect(unit_, &QComboBox::currentIndexChanged, this,
            [this](int index) { setUnit(static_cast<FigureUnit>(std::clamp(index, 0, 2))); });
    // In physical units a new resolution changes the pixels; in pixels, the physical size.
    for (QDoubleSpinBox* box : {width_, height_})
        connect(box, &QDoubleSpinBox::valueChanged, this, &FigureExportDialog::updateSummary);
    connect(dpi_, &QSpinBox::valueChanged, this, &FigureExportDialog::updateSummary);
    updateSummary();
}

double FigureExportDialog::pixelsPerUnit() const {
    return shownUnit_ == FigureUnit::Pixels ? 1.0 : dpi_->value() / unitsPerInch(shownUnit_);
}

FigureSize FigureExportDialog::figureSize() const {
    const double perUnit = pixelsPerUnit();
    return FigureSize{toPixels(width_->value(), perUnit), toPixels(height_->value(), perUnit),
                      static_cast<double>(dpi_->value())};
}

void FigureExportDialog::setFigureSize(const FigureSize& size) {
    dpi_->setValue(static_cast<int>(std::lround(size.dpi)));
    const double perUnit = pixelsPerUnit();
    width_->setValue(size.width / perUnit);
    height_->setValue(size.height / perUnit);
    updateSummary();
}

FigureUnit FigureExportDialog::unit() const {
    return shownUnit_;
}

void FigureExportDialog::setUnit(FigureUnit unit) {
    const FigureSize size = figureSize();
    shownUnit_ = unit;
    const int decimals = unit == FigureUnit::Pixels ? 0 : 2;
    for (QDoubleSpinBox* box : {width_, height_}) {
        box->setDecimals(decimals);
        box->setSingleStep(unit == FigureUnit::Pixels ? 10.0 : 0.1);
    }
    {
        const QSignalBlocker block(unit_);
        unit_->setCurrentIndex(static_cast<int>(unit));
    }
    setFigureSize(size);
}

void FigureExportDialog::setShownSize(double width, double height) {
    width_->setValue(width);
    height_->setValue(height);
    updateSummary();
}

QString FigureExportDialog::summary() const {
    return summary_->text();
}

void FigureExportDialog::updateSummary() {
    const FigureSize size = figureSize();
    const double cm = 2.54 / size.dpi;
    summary_->setText(tr("%1 × %2 px at %3 dpi = %4 × %5 cm")
                          .arg(size.width)
                          .arg(size.height)
                          .arg(size.dpi, 0, 'g', 4)
                          .arg(size.width * cm, 0, 'g', 4)
                          .arg(size.height * cm, 0, 'g', 4));
}

void FigureExportDialog::accept() {
    const FigureSize size = figureSize();
    QSettings settings;
    settings.setValue(kWidthKey, size.width);
    settings.setValue(kHeightKey, size.height);
    settings.setValue(kDpiKey, size.dpi);
    settings.setValue(kUnitKey, static_cast<int>(shownUnit_));
    QDialog::accept();
}

FigureSize FigureExportDialog::remembered() {
    const QSettings settings;
    FigureSize size;
    size.width = std::clamp(settings.value(kWidthKey, size.width).toInt(), 1, kMaxPixels);
    size.height = std::clamp(settings.value(kHeightKey, size.height).toInt(), 1, kMaxPixels);
    size.dpi =
        std::clamp(settings.value(kDpiKey, size.dpi).toDouble(), double{kMinDpi}, double{kMaxDpi});
    return size;
}

std::optional<FigureSize> FigureExportDialog::ask(QWidget* parent, const QString& title) {
    FigureExportDialog dialog(parent);
    if (!title.isEmpty()) dialog.setWindowTitle(title);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return dialog.figureSize();
}

}  // namespace chainlab::ui
