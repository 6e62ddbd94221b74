#include "Figure.hpp"

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QSvgGenerator>
#include <cstdio>

#include "chainlab/files/atomic_file.hpp"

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
    const QString suffix = QFileInfo(path).suffix().toLower();
    auto fail = [&](const QString& message) {
        if (error) *error = message;
        return false;
    };
    QByteArray bytes;
    if (suffix == QLatin1String("png")) {
        const QImage image = toPixmap(width, height, 1.0).toImage();
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        if (!image.save(&buffer, "PNG")) return fail(QStringLiteral("could not encode PNG"));
    } else if (suffix == QLatin1String("svg")) {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(QSize(width, height));
        generator.setViewBox(QRect(0, 0, width, height));
        generator.setTitle(name_);
        QCPPainter painter(&generator);
        toPainter(&painter, width, height);
        painter.end();
    } else if (suffix == QLatin1String("pdf")) {
        // QCustomPlot writes PDFs to a path only: write beside the target, then rename.
        const QString temporary = path + QStringLiteral(".part");
        if (!savePdf(temporary, width, height))
            return fail(QStringLiteral("could not write %1").arg(temporary));
        if (std::rename(QFile::encodeName(temporary).constData(),
                        QFile::encodeName(path).constData()) != 0) {
            QFile::remove(temporary);
            return fail(QStringLiteral("could not rename %1 to %2").arg(temporary, path));
        }
        return true;
    } else {
        return fail(
            QStringLiteral("unknown export format \"%1\" (use .png, .pdf or .svg)").arg(suffix));
    }
    std::string message;
    if (!writeFileAtomically(path.toStdString(), bytes.toStdString(), &message))
        return fail(QString::fromStdString(message));
    return true;
}

}  // namespace chainlab::ui
