// The text of the chain view (labels, legend captions, block numbers), painted with QPainter on
// a transparent image that ChainRenderer composites over the GL picture. Both hosts use this
// same raster path, so text looks identical on a display and offscreen.
#pragma once

#include <QImage>
#include <QRect>
#include <QSize>

#include <vector>

#include "ChainScene.hpp"

namespace chainlab::ui {

// devicePixels = logical size × dpr; returns Format_RGBA8888_Premultiplied. `inked` receives
// the device-pixel rectangles that hold text (the rest of the image is transparent), so that
// the renderer uploads and composites only those.
QImage paintChainOverlay(const ChainGeometry& geometry, const QSize& devicePixels, double dpr,
                         std::vector<QRect>* inked = nullptr);
// The same into `target`, reallocated only when its size or format differ: a renderer that
// keeps its target touches no fresh memory per frame (page faults on the GUI thread).
void paintChainOverlay(const ChainGeometry& geometry, const QSize& devicePixels, double dpr,
                       QImage& target, std::vector<QRect>* inked = nullptr);

}  // namespace chainlab::ui
