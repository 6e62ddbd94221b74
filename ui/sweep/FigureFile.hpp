// A plot saved as a figure file, in the format its name asks for: PDF for .pdf, SVG for .svg,
// PNG otherwise, and PNG on standard output for "-". The file appears whole or not at all.
#pragma once

#include <string>

class QCustomPlot;

namespace chainlab::ui {

enum class FigureFormat { Png, Pdf, Svg };

// By the name's extension (case-insensitive): .pdf, .svg, anything else PNG.
FigureFormat figureFormatOf(const std::string& path);

// width × height pixels (PNG) or points of the page (PDF, SVG), atomically; "-" writes the PNG
// to standard output.
bool savePlotFigure(QCustomPlot& plot, int width, int height, const std::string& path,
                    std::string* error);

}  // namespace chainlab::ui
