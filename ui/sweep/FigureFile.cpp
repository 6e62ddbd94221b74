#include "FigureFile.hpp"

#include <qcustomplot.h>
#include <QDir>
#include <QFile>
#include <QSvgGenerator>
#include <QTemporaryFile>
#include <algorithm>
#include <cctype>
#include <cstdio>

namespace chainlab::ui {

namespace {

bool endsWith(std::string text, const std::string& suffix) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool renderTo(QCustomPlot& plot, FigureFormat format, int width, int height, const QString& file) {
    switch (format) {
        case FigureFormat::Pdf:
            return plot.savePdf(file, width, height);
        case FigureFormat::Svg: {
            QSvgGenerator svg;
            svg.setFileName(file);
            svg.setSize(QSize(width, height));
            svg.setViewBox(QRect(0, 0, width, height));
            svg.setTitle(QStringLiteral("ChainLab figure"));
            QCPPainter painter;
            if (!painter.begin(&svg)) return false;
            plot.toPainter(&painter, width, height);
            return painter.end();
        }
        case FigureFormat::Png:
            break;
    }
    return plot.savePng(file, width, height);
}

bool copyToStandardOutput(const QString& file) {
    QFile in(file);
    if (!in.open(QIODevice::ReadOnly)) return false;
    const QByteArray bytes = in.readAll();
    return std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stdout) ==
               static_cast<std::size_t>(bytes.size()) &&
           std::fflush(stdout) == 0;
}

}  // namespace

FigureFormat figureFormatOf(const std::string& path) {
    if (endsWith(path, ".pdf")) return FigureFormat::Pdf;
    if (endsWith(path, ".svg")) return FigureFormat::Svg;
    return FigureFormat::Png;
}

bool savePlotFigure(QCustomPlot& plot, int width, int height, const std::string& path,
                    std::string* error) {
    if (path == "-") {
        QTemporaryFile temporary(QDir::tempPath() + QStringLiteral("/chainlab-figure-XXXXXX.png"));
        if (!temporary.open() ||
            !renderTo(plot, FigureFormat::Png, width, height, temporary.fileName()) ||
            !copyToStandardOutput(temporary.fileName())) {
            if (error) *error = "cannot write the figure to standard output";
            return false;
        }
        return true;
    }
    const FigureFormat format = figureFormatOf(path);
    // Written beside the target and renamed over it (atomic on POSIX): a failed save leaves
    // no half-written figure and keeps the old one. The suffix keeps the format's extension,
    // which Qt's writers go by.
    const QString target = QString::fromStdString(path);
    const QString temporary = target + QStringLiteral(".part") +
                              (format == FigureFormat::Pdf   ? QStringLiteral(".pdf")
                               : format == FigureFormat::Svg ? QStringLiteral(".svg")
                                                             : QStringLiteral(".png"));
    if (!renderTo(plot, format, width, height, temporary)) {
        QFile::remove(temporary);
        if (error) *error = "cannot write " + path;
        return false;
    }
    if (std::rename(temporary.toLocal8Bit().constData(), path.c_str()) != 0) {
        QFile::remove(temporary);
        if (error) *error = "cannot rename to " + path;
        return false;
    }
    return true;
}

}  // namespace chainlab::ui
