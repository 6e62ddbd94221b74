#include "Figure.hpp"

#include <QFile>
#include <QFileInfo>

#include "FigureFile.hpp"

namespace chainlab::ui {

namespace {

QFont scaled(QFont font, double factor) {
    if (font.pointSizeF() > 0.0) font.setPointSizeF(font.pointSizeF() * factor);
    return font;
}

}  // namespace

Figure::Figure(const QString& name, QWidget* parent) : QCustomPlot(parent), name_(name) {}

void Figure::setPresentation(bool on) {
    if (on == presentation_) return;
    presentation_ = on;
    applyPresentation(on);
    replot();
}

void Figure::applyPresentation(bool on) {
    const double factor = on ? kPresentationScale : 1.0 / kPresentationScale;
    for (QCPAxisRect* rect : axisRects()) {
        for (QCPAxis* axis : rect->axes()) {
            axis->setTickLabelFont(scaled(axis->tickLabelFont(), factor));
            axis->setLabelFont(scaled(axis->labelFont(), factor));
            QPen pen = axis->basePen();
            pen.setWidthF(pen.widthF() * (on ? 2.0 : 0.5));
            axis->setBasePen(pen);
        }
    }
    if (legend) legend->setFont(scaled(legend->font(), factor));
    for (int k = 0; k < plotLayout()->elementCount(); ++k)
        if (auto* text = qobject_cast<QCPTextElement*>(plotLayout()->elementAt(k)))
            text->setFont(scaled(text->font(), factor));
}

void Figure::applyHouseFonts() {
    QFont f = font();
    f.setPointSizeF(presentation_ ? 15.0 : 9.5);
    QFont label = f;
    label.setPointSizeF(presentation_ ? 17.0 : 10.5);
    for (QCPAxisRect* rect : axisRects()) {
        for (QCPAxis* axis : rect->axes()) {
            axis->setTickLabelFont(f);
            axis->setLabelFont(label);
            QPen pen = axis->basePen();
            pen.setWidthF(lineScale());
            axis->setBasePen(pen);
        }
    }
    if (legend) legend->setFont(f);
}

bool Figure::exportTo(const QString& path, QString* error, int width, int height) {
    return exportTo(path, FigureSize{width, height, 96.0}, error);
}

bool Figure::exportTo(const QString& path, const FigureSize& size, QString* error) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") &&
        suffix != QLatin1String("pdf")) {
        if (error)
            *error =
                QStringLiteral("unknown export format \"%1\" (use .png, .pdf or .svg)").arg(suffix);
        return false;
    }
    std::string message;
    beginExport();
    const bool saved =
        savePlotFigure(*this, size, QFile::encodeName(path).toStdString(), &message, name_);
    endExport();
    if (saved) return true;
    if (error) *error = QString::fromStdString(message);
    return false;
}

}  // namespace chainlab::ui
