// A plot saved as a figure file, in the format its name asks for: PDF for .pdf, SVG for .svg,
// PNG otherwise, and PNG on standard output for "-". The file appears whole or not at all.
// A figure has a size in pixels and a resolution: the PNG has exactly those pixels and carries
// the resolution (its pHYs chunk); PDF and SVG get the same physical size, width/dpi ×
// height/dpi inches. The plot is laid out at 96 dots per inch of that size, as on a screen, so
// text and lines keep their point sizes in every format and at every resolution.
#pragma once

#include <QString>
#include <string>

class QCustomPlot;

namespace chainlab::ui {

enum class FigureFormat { Png, Pdf, Svg };

// By the name's extension (case-insensitive): .pdf, .svg, anything else PNG.
FigureFormat figureFormatOf(const std::string& path);

struct FigureSize {
    int width = 1200;  // pixels of the PNG
    int height = 800;
    double dpi = 96.0;  // dots per inch; 96 lays the plot out at its pixel size
};

// Atomically; "-" writes the PNG to standard output.
bool savePlotFigure(QCustomPlot& plot, const FigureSize& size, const std::string& path,
                    std::string* error, const QString& title = QString());
// width × height pixels at 96 dots per inch.
bool savePlotFigure(QCustomPlot& plot, int width, int height, const std::string& path,
                    std::string* error);

}  // namespace chainlab::ui
