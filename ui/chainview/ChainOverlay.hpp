// The text of the chain view (labels, legend captions, block numbers), painted with QPainter on
// a transparent image that ChainRenderer composites over the GL picture. Both hosts use this
// same raster path, so text looks identical on a display and offscreen.
#pragma once

#include <QImage>
#include <QSize>

#include "ChainScene.hpp"

namespace chainlab::ui {

// devicePixels = logical size × dpr; returns Format_RGBA8888_Premultiplied.
QImage paintChainOverlay(const ChainGeometry& geometry, const QSize& devicePixels, double dpr);

}  // namespace chainlab::ui
