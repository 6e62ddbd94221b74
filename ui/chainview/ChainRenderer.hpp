// ChainRenderer: draws a ChainGeometry with OpenGL 3.3 core — one instanced draw call per kind
// of primitive (lines, coils, blocks, marks) plus one full-screen pass that composites the text
// overlay — through a GlFunctions table filled by the host's loader. Edges are anti-aliased in
// the fragment shaders (signed distances), so no multisampling is needed and the picture is the
// same in every host. All calls need the host's context current.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <memory>

#include "ChainScene.hpp"
#include "GlLoader.hpp"

namespace chainlab::ui {

class ChainRenderer {
  public:
    ChainRenderer();
    ~ChainRenderer();  // call release() first, with the context current
    ChainRenderer(const ChainRenderer&) = delete;
    ChainRenderer& operator=(const ChainRenderer&) = delete;

    // Loads the entry points and builds shaders and buffers; false and a reason otherwise.
    bool initialize(const GlLoader& loader, QString* error = nullptr);
    bool isInitialized() const;
    void release();

    // Draws into framebuffer `fbo` (0: the default one) of devicePixels = logical × dpr.
    void render(const ChainGeometry& geometry, unsigned fbo, const QSize& devicePixels, double dpr);
    // Draws into an internal framebuffer and reads it back (rows top first), RGB32.
    QImage renderToImage(const ChainGeometry& geometry, const QSize& devicePixels, double dpr);

    QString glVersion() const;   // GL_VERSION
    QString glRenderer() const;  // GL_RENDERER

  private:
    struct Gl;
    std::unique_ptr<Gl> gl_;
};

}  // namespace chainlab::ui
