// "Export all figures": every plot as PNG, PDF and SVG and the chain view as PNG, into one
// folder, each file written atomically; the chain view's PNG of a chosen size and resolution.
#pragma once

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
// The largest side of a chain view's picture: what the GL renderers can draw in one go.
constexpr int kMaxChainViewPixels = 16384;
// What is wrong with `size` for a chain view's picture, naming the field ("width: …"); empty
// when it can be drawn.
QString chainViewSizeProblem(const FigureSize& size);
// The chain view's current picture as a PNG of `size`: exactly its pixels, carrying its
// resolution, laid out as the plots' figures are (ChainView::renderImage); atomically.
bool exportChainViewPng(ChainView& view, const QString& path, const FigureSize& size,
                        QString* error);

}  // namespace chainlab::ui
