#include "FigureFile.hpp"

#include <qcustomplot.h>
#include <QBuffer>
#include <QFile>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "chainlab/files/atomic_file.hpp"
#include "files/PngFile.hpp"

namespace chainlab::ui {

namespace {

constexpr double kLayoutDpi = 96.0;  // the plot's layout unit: a screen pixel

bool endsWith(std::string text, const std::string& suffix) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The layout size in screen pixels: the figure's inches at 96 per inch (rounded up, so that
// the layout covers every pixel of the PNG).
QSize layoutSize(const FigureSize& size) {
    const double scale = size.dpi / kLayoutDpi;
    return QSize(std::max(1, static_cast<int>(std::ceil(size.width / scale - 1e-9))),
                 std::max(1, static_cast<int>(std::ceil(size.height / scale - 1e-9))));
}

QByteArray renderPng(QCustomPlot& plot, const FigureSize& size) {
    QImage image(size.width, size.height, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    const double scale = size.dpi / kLayoutDpi;
    const QSize layout = layoutSize(size);
    {
        QCPPainter painter(&image);
        painter.setMode(QCPPainter::pmNoCaching);
        if (scale > 1.0) painter.setMode(QCPPainter::pmNonCosmetic);  // lines scale with it
        painter.scale(scale, scale);
        plot.toPainter(&painter, layout.width(), layout.height());
    }
    const int dotsPerMeter = static_cast<int>(std::lround(size.dpi / 0.0254));
    image.setDotsPerMeterX(dotsPerMeter);
    image.setDotsPerMeterY(dotsPerMeter);
    return encodePng(image);
}

QByteArray renderSvg(QCustomPlot& plot, const FigureSize& size, const QString& title) {
    const QSize layout = layoutSize(size);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setResolution(static_cast<int>(kLayoutDpi));  // the size attributes in mm from this
    svg.setSize(layout);
    svg.setViewBox(QRect(QPoint(0, 0), layout));
    svg.setTitle(title.isEmpty() ? QStringLiteral("ChainLab figure") : title);
    QCPPainter painter;
    if (!painter.begin(&svg)) return QByteArray();
    plot.toPainter(&painter, layout.width(), layout.height());
    if (!painter.end()) return QByteArray();
    return bytes;
}

bool renderPdf(QCustomPlot& plot, const FigureSize& size, const QString& file,
               const QString& title) {
    const QSize layout = layoutSize(size);
    QPdfWriter pdf(file);
    // 96 device units per inch: fonts in points come out at their size on the page.
    pdf.setResolution(static_cast<int>(kLayoutDpi));
    pdf.setTitle(title.isEmpty() ? QStringLiteral("ChainLab figure") : title);
    pdf.setCreator(QStringLiteral("ChainLab"));
    const QSizeF points(layout.width() * 72.0 / kLayoutDpi, layout.height() * 72.0 / kLayoutDpi);
    if (!pdf.setPageLayout(
            QPageLayout(QPageSize(points, QPageSize::Point, QString(), QPageSize::ExactMatch),
                        QPageLayout::Portrait, QMarginsF(0, 0, 0, 0))))
        return false;
    QCPPainter painter;
    if (!painter.begin(&pdf)) return false;
    painter.setMode(QCPPainter::pmVectorized);
    painter.setMode(QCPPainter::pmNoCaching);
    plot.toPainter(&painter, layout.width(), layout.height());
    return painter.end();
}

}  // namespace

FigureFormat figureFormatOf(const std::string& path) {
    if (endsWith(path, ".pdf")) return FigureFormat::Pdf;
    if (endsWith(path, ".svg")) return FigureFormat::Svg;
    return FigureFormat::Png;
}

bool savePlotFigure(QCustomPlot& plot, const FigureSize& size, const std::string& path,
                    std::string* error, const QString& title) {
    if (size.width < 1 || size.height < 1 || !(size.dpi > 0.0) || !std::isfinite(size.dpi)) {
        if (error) *error = "the figure needs a positive width, height and resolution";
        return false;
    }
    const FigureFormat format = path == "-" ? FigureFormat::Png : figureFormatOf(path);
    if (format == FigureFormat::Pdf) {
        // QPdfWriter writes to a path: beside the target, then renamed over it (atomic on
        // POSIX), so that a failed save leaves no half-written figure and keeps the old one.
        const QString target = QString::fromStdString(path);
        const QString temporary = target + QStringLiteral(".part.pdf");
        if (!renderPdf(plot, size, temporary, title)) {
            QFile::remove(temporary);
            if (error) *error = "cannot write " + path;
            return false;
        }
        if (std::rename(QFile::encodeName(temporary).constData(), path.c_str()) != 0) {
            QFile::remove(temporary);
            if (error) *error = "cannot rename to " + path;
            return false;
        }
        return true;
    }
    const QByteArray bytes =
        format == FigureFormat::Svg ? renderSvg(plot, size, title) : renderPng(plot, size);
    if (bytes.isEmpty()) {
        if (error) *error = "the figure could not be rendered";
        return false;
    }
    if (path == "-") {
        if (std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout) !=
                static_cast<std::size_t>(bytes.size()) ||
            std::fflush(stdout) != 0) {
            if (error) *error = "cannot write the figure to standard output";
            return false;
        }
        return true;
    }
    return writeFileAtomically(path, bytes.toStdString(), error);
}

bool savePlotFigure(QCustomPlot& plot, int width, int height, const std::string& path,
                    std::string* error) {
    return savePlotFigure(plot, FigureSize{width, height, kLayoutDpi}, path, error);
}

}  // namespace chainlab::ui
