// The OSMesa host of ChainRenderer: an OpenGL 3.3 core context of Mesa's software rasteriser
// (llvmpipe) with no window, drawing into a QImage. Used on the offscreen platform (where
// QOpenGLWidget crashes), on machines without GL, for exports and for the golden-image tests;
// llvmpipe output is bit-identical from run to run. Entry points come from
// OSMesaGetProcAddress only (a process that also has libGL/libOpenGL loaded would otherwise
// resolve gl* to a dispatcher with no context and silently draw nothing).
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <memory>

#include "ChainScene.hpp"

namespace chainlab::ui {

class OSMesaHost {
  public:
    OSMesaHost();
    ~OSMesaHost();
    OSMesaHost(const OSMesaHost&) = delete;
    OSMesaHost& operator=(const OSMesaHost&) = delete;

    // Creates the context and the renderer on first use; false (see error()) when it cannot.
    bool ensure();
    QString error() const;
    QString glVersion() const;
    QString glRenderer() const;

    // The geometry drawn at devicePixels = logical size × dpr; null image on failure.
    QImage render(const ChainGeometry& geometry, const QSize& devicePixels, double dpr = 1.0);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace chainlab::ui
