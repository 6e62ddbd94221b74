// "Export all figures": every plot as PNG, PDF and SVG and the chain view as PNG, into one
// folder, each file written atomically; also the PNG encoding used by the screenshot.
#pragma once

#include <QImage>
#include <QString>
#include <QStringList>
#include <vector>

#include "plots/FigureFile.hpp"

namespace chainlab::ui {

class PlotBase;
class ChainView;

// Each plot at `size` (FigureFile: the PNG's pixels and resolution, the PDF's and SVG's
// physical size).
bool exportFigures(const QString& directory, const std::vector<PlotBase*>& plots,
                   ChainView* chainView, QStringList* written, QString* error,
                   const FigureSize& size = FigureSize{});
// Encodes the image as PNG and writes it atomically.
bool writePngAtomically(const QImage& image, const QString& path, QString* error);

}  // namespace chainlab::ui
