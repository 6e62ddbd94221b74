#include "ChainRenderer.hpp"

#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "ChainOverlay.hpp"
#include "GlFunctions.hpp"

namespace chainlab::ui {

namespace {

constexpr const char* kCommon = R"(#version 330 core
uniform vec2 uViewport;  // device pixels
uniform float uScale;    // device pixels per logical pixel
vec4 toClip(vec2 p) {
    return vec4(p.x / uViewport.x * 2.0 - 1.0, 1.0 - p.y / uViewport.y * 2.0, 0.0, 1.0);
}
)";

// Blocks: rounded rectangles with an outline, coverage from the signed distance.
constexpr const char* kRectVertex = R"(
layout(location = 0) in vec4 aRect;
layout(location = 1) in vec4 aFill;
layout(location = 2) in vec4 aLine;
layout(location = 3) in vec2 aStyle;
out vec2 vLocal;
flat out vec2 vHalf;
flat out vec4 vFill;
flat out vec4 vLine;
flat out vec2 vStyle;
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    vHalf = 0.5 * aRect.zw * uScale;
    vec2 centre = (aRect.xy + 0.5 * aRect.zw) * uScale;
    vLocal = (corner * 2.0 - 1.0) * (vHalf + 1.0);
    vFill = aFill;
    vLine = aStyle.x > 0.0 ? aLine : aFill;
    vStyle = aStyle * uScale;
    gl_Position = toClip(centre + vLocal);
}
)";
constexpr const char* kRectFragment = R"(
in vec2 vLocal;
flat in vec2 vHalf;
flat in vec4 vFill;
flat in vec4 vLine;
flat in vec2 vStyle;
out vec4 fragColour;
void main() {
    float r = min(vStyle.y, min(vHalf.x, vHalf.y));
    vec2 q = abs(vLocal) - vHalf + r;
    float d = length(max(q, 0.0)) + min(max(q.x, q.y), 0.0) - r;
    float cover = clamp(0.5 - d, 0.0, 1.0);
    float inner = clamp(0.5 - (d + vStyle.x), 0.0, 1.0);
    vec4 c = mix(vLine, vFill, inner);
    if (cover * c.a <= 0.0) discard;
    fragColour = vec4(c.rgb, c.a * cover);
}
)";

// A segment as a capsule (round caps make polylines join cleanly); thin lines keep a 1 px core
// and carry their width as alpha.
constexpr const char* kSegmentCommon = R"(
out vec2 vLocal;
flat out float vLength;
flat out float vHalfWidth;
flat out vec4 vColour;
void emitSegment(vec2 a, vec2 b, float width, vec4 colour, vec2 corner) {
    float hw = 0.5 * width;
    float alpha = 1.0;
    if (hw < 0.5) { alpha = 2.0 * hw; hw = 0.5; }
    vec2 d = b - a;
    float len = length(d);
    vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
    vec2 nrm = vec2(-dir.y, dir.x);
    float ext = hw + 1.0;
    float along = corner.x * len + (corner.x * 2.0 - 1.0) * ext;
    float across = (corner.y * 2.0 - 1.0) * ext;
    vLocal = vec2(along, across);
    vLength = len;
    vHalfWidth = hw;
    vColour = vec4(colour.rgb, colour.a * alpha);
    gl_Position = toClip(a + dir * along + nrm * across);
}
)";
constexpr const char* kSegmentVertex = R"(
layout(location = 0) in vec4 aSegment;
layout(location = 1) in vec4 aColour;
layout(location = 2) in float aWidth;
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    emitSegment(aSegment.xy * uScale, aSegment.zw * uScale, aWidth * uScale, aColour, corner);
}
)";
// A coil: the unit zig-zag (lead, 2·turns zig-zag points, lead) stretched between xFrom and xTo.
// Six vertices per segment; segments past this coil's count collapse to nothing.
constexpr const char* kCoilVertex = R"(
layout(location = 0) in vec4 aCoil;   // xFrom, xTo, y, halfHeight
layout(location = 1) in vec4 aColour;
layout(location = 2) in vec2 aParam;  // turns, width
vec2 coilPoint(int k, int zig) {
    float len = aCoil.y - aCoil.x;
    float lead = 0.12 * len;
    float body = len - 2.0 * lead;
    if (k <= 0) return vec2(aCoil.x, aCoil.z);
    if (k == 1) return vec2(aCoil.x + lead, aCoil.z);
    if (k >= zig + 3) return vec2(aCoil.y, aCoil.z);
    if (k == zig + 2) return vec2(aCoil.y - lead, aCoil.z);
    int j = k - 1;
    float side = (j % 2 == 1) ? -1.0 : 1.0;
    return vec2(aCoil.x + lead + (float(j) - 0.5) / float(zig) * body, aCoil.z + side * aCoil.w);
}
void main() {
    int zig = 2 * int(aParam.x + 0.5);
    int seg = gl_VertexID / 6;
    int v = gl_VertexID % 6;
    vec2 corner = vec2((v == 1 || v == 4 || v == 5) ? 1.0 : 0.0,
                       (v == 2 || v == 3 || v == 5) ? 1.0 : 0.0);
    if (seg >= zig + 3) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
        vLocal = vec2(0.0); vLength = 0.0; vHalfWidth = 0.0; vColour = vec4(0.0);
        return;
    }
    vec2 a = coilPoint(seg, zig) * uScale, b = coilPoint(seg + 1, zig) * uScale;
    emitSegment(a, b, aParam.y * uScale, aColour, corner);
}
)";
constexpr const char* kSegmentFragment = R"(
in vec2 vLocal;
flat in float vLength;
flat in float vHalfWidth;
flat in vec4 vColour;
out vec4 fragColour;
void main() {
    float t = clamp(vLocal.x, 0.0, vLength);
    float dist = length(vec2(vLocal.x - t, vLocal.y)) - vHalfWidth;
    float cover = clamp(0.5 - dist, 0.0, 1.0);
    if (cover * vColour.a <= 0.0) discard;
    fragColour = vec4(vColour.rgb, vColour.a * cover);
}
)";
// The text overlay, premultiplied, one texel per device pixel (texelFetch: no filtering),
// composited only over the rectangles that hold text.
constexpr const char* kOverlayVertex = R"(
layout(location = 0) in vec4 aArea;  // device pixels: x, y, w, h
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    gl_Position = toClip(aArea.xy + corner * aArea.zw);
}
)";
constexpr const char* kOverlayFragment = R"(
uniform sampler2D uOverlay;
out vec4 fragColour;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    p.y = int(uViewport.y) - 1 - p.y;
    fragColour = texelFetch(uOverlay, p, 0);
}
)";

// Text rectangles merged until none overlap: each overlay pixel is composited once.
std::vector<QRect> mergeOverlapping(std::vector<QRect> rects) {
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < rects.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < rects.size() && !merged; ++j)
                if (rects[i].intersects(rects[j])) {
                    rects[i] |= rects[j];
                    rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
                    merged = true;
                }
    }
    return rects;
}

struct Program {
    GLuint id = 0;
    GLint viewport = -1, scale = -1;
};

struct Batch {
    GLuint vao = 0, vbo = 0;
};

}  // namespace

struct ChainRenderer::Gl {
    GlFunctions f;
    Program rects, segments, coils, overlay;
    GLint overlaySampler = -1;
    Batch rectBatch, lineBatch, coilBatch, markBatch, overlayBatch;
    GLuint overlayTexture = 0;
    QSize overlaySize;
    GLuint fbo = 0, colourBuffer = 0;
    QSize fboSize;
    std::vector<unsigned char> pixels;  // read-back buffer, kept between frames
    // Kept between frames too (fresh pages fault on every frame otherwise); a caller still
    // holding last frame's image makes QImage detach, so a returned image never changes.
    QImage overlayImage, frameImage;

    GLuint compile(GLenum type, const std::string& source, QString* error) {
        const GLuint shader = f.glCreateShader(type);
        const char* text = source.c_str();
        f.glShaderSource(shader, 1, &text, nullptr);
        f.glCompileShader(shader);
        GLint ok = GL_FALSE;
        f.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (ok != GL_TRUE) {
            std::array<char, 4096> log{};
            f.glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
            if (error) *error = QStringLiteral("shader: %1").arg(QString::fromUtf8(log.data()));
            f.glDeleteShader(shader);
            return 0;
        }
        return shader;
    }

    bool link(Program& program, const std::string& vertex, const std::string& fragment,
              QString* error) {
        const GLuint vs = compile(GL_VERTEX_SHADER, kCommon + vertex, error);
        const GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, kCommon + fragment, error) : 0;
        if (!vs || !fs) return false;
        program.id = f.glCreateProgram();
        f.glAttachShader(program.id, vs);
        f.glAttachShader(program.id, fs);
        f.glLinkProgram(program.id);
        f.glDeleteShader(vs);
        f.glDeleteShader(fs);
        GLint ok = GL_FALSE;
        f.glGetProgramiv(program.id, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE) {
            std::array<char, 4096> log{};
            f.glGetProgramInfoLog(program.id, static_cast<GLsizei>(log.size()), nullptr,
                                  log.data());
            if (error) *error = QStringLiteral("link: %1").arg(QString::fromUtf8(log.data()));
            return false;
        }
        program.viewport = f.glGetUniformLocation(program.id, "uViewport");
        program.scale = f.glGetUniformLocation(program.id, "uScale");
        return true;
    }

    // Per-instance float attributes of the given widths, tightly packed.
    Batch makeBatch(const std::vector<int>& widths) {
        Batch batch;
        f.glGenVertexArrays(1, &batch.vao);
        f.glGenBuffers(1, &batch.vbo);
        f.glBindVertexArray(batch.vao);
        f.glBindBuffer(GL_ARRAY_BUFFER, batch.vbo);
        int stride = 0;
        for (int w : widths) stride += w;
        std::size_t offset = 0;
        for (std::size_t k = 0; k < widths.size(); ++k) {
            const auto location = static_cast<GLuint>(k);
            f.glEnableVertexAttribArray(location);
            f.glVertexAttribPointer(location, widths[k], GL_FLOAT, GL_FALSE,
                                    stride * static_cast<GLsizei>(sizeof(float)),
                                    reinterpret_cast<const void*>(offset * sizeof(float)));
            f.glVertexAttribDivisor(location, 1);
            offset += static_cast<std::size_t>(widths[k]);
        }
        f.glBindVertexArray(0);
        return batch;
    }

    void deleteBatch(Batch& batch) {
        if (batch.vbo) f.glDeleteBuffers(1, &batch.vbo);
        if (batch.vao) f.glDeleteVertexArrays(1, &batch.vao);
        batch = Batch{};
    }

    template <class Instance>
    void draw(const Batch& batch, const Program& program, const std::vector<Instance>& instances,
              GLenum mode, GLsizei vertices) {
        if (instances.empty()) return;
        f.glUseProgram(program.id);
        f.glBindVertexArray(batch.vao);
        f.glBindBuffer(GL_ARRAY_BUFFER, batch.vbo);
        // Orphan and refill: the data change every frame.
        f.glBufferData(GL_ARRAY_BUFFER,
                       static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)),
                       instances.data(), GL_STREAM_DRAW);
        f.glDrawArraysInstanced(mode, 0, vertices, static_cast<GLsizei>(instances.size()));
    }

    void setViewport(const Program& program, const QSize& size, double dpr) {
        f.glUseProgram(program.id);
        f.glUniform2f(program.viewport, static_cast<float>(size.width()),
                      static_cast<float>(size.height()));
        if (program.scale >= 0) f.glUniform1f(program.scale, static_cast<float>(dpr));
    }
};

ChainRenderer::ChainRenderer() = default;
ChainRenderer::~ChainRenderer() = default;

bool ChainRenderer::isInitialized() const {
    return gl_ != nullptr;
}

bool ChainRenderer::initialize(const GlLoader& loader, QString* error) {
    if (gl_) return true;
    auto gl = std::make_unique<Gl>();
    std::string missing;
    if (!gl->f.load(loader, &missing)) {
        if (error) *error = QStringLiteral("missing GL entry points: %1").arg(missing.c_str());
        return false;
    }
    const std::string segmentVertex = std::string(kSegmentCommon) + kSegmentVertex;
    const std::string coilVertex = std::string(kSegmentCommon) + kCoilVertex;
    if (!gl->link(gl->rects, kRectVertex, kRectFragment, error) ||
        !gl->link(gl->segments, segmentVertex, kSegmentFragment, error) ||
        !gl->link(gl->coils, coilVertex, kSegmentFragment, error) ||
        !gl->link(gl->overlay, kOverlayVertex, kOverlayFragment, error))
        return false;
    gl->overlaySampler = gl->f.glGetUniformLocation(gl->overlay.id, "uOverlay");
    gl->rectBatch = gl->makeBatch({4, 4, 4, 2});
    gl->lineBatch = gl->makeBatch({4, 4, 1});
    gl->markBatch = gl->makeBatch({4, 4, 1});
    gl->coilBatch = gl->makeBatch({4, 4, 2});
    gl->overlayBatch = gl->makeBatch({4});
    gl->f.glGenTextures(1, &gl->overlayTexture);
    gl->f.glBindTexture(GL_TEXTURE_2D, gl->overlayTexture);
    gl->f.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl->f.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl->f.glBindTexture(GL_TEXTURE_2D, 0);
    gl_ = std::move(gl);
    return true;
}

void ChainRenderer::release() {
    if (!gl_) return;
    auto& f = gl_->f;
    for (Batch* b :
         {&gl_->rectBatch, &gl_->lineBatch, &gl_->markBatch, &gl_->coilBatch, &gl_->overlayBatch})
        gl_->deleteBatch(*b);
    for (Program* p : {&gl_->rects, &gl_->segments, &gl_->coils, &gl_->overlay})
        if (p->id) f.glDeleteProgram(p->id);
    if (gl_->overlayTexture) f.glDeleteTextures(1, &gl_->overlayTexture);
    if (gl_->fbo) f.glDeleteFramebuffers(1, &gl_->fbo);
    if (gl_->colourBuffer) f.glDeleteRenderbuffers(1, &gl_->colourBuffer);
    gl_.reset();
}

void ChainRenderer::render(const ChainGeometry& geometry, unsigned fbo, const QSize& devicePixels,
                           double dpr) {
    if (!gl_ || devicePixels.isEmpty()) return;
    Gl& gl = *gl_;
    auto& f = gl.f;
    f.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    f.glViewport(0, 0, devicePixels.width(), devicePixels.height());
    f.glDisable(GL_DEPTH_TEST);
    f.glDisable(GL_SCISSOR_TEST);
    f.glDisable(GL_CULL_FACE);
    f.glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    f.glClear(GL_COLOR_BUFFER_BIT);
    f.glEnable(GL_BLEND);
    f.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    for (const Program* p : {&gl.rects, &gl.segments, &gl.coils, &gl.overlay})
        gl.setViewport(*p, devicePixels, dpr);
    constexpr GLsizei coilVertices = 6 * (2 * kMaxCoilTurns + 3);
    gl.draw(gl.lineBatch, gl.segments, geometry.lines, GL_TRIANGLE_STRIP, 4);
    gl.draw(gl.coilBatch, gl.coils, geometry.coils, GL_TRIANGLES, coilVertices);
    gl.draw(gl.rectBatch, gl.rects, geometry.rects, GL_TRIANGLE_STRIP, 4);
    gl.draw(gl.markBatch, gl.segments, geometry.marks, GL_TRIANGLE_STRIP, 4);

    if (!geometry.labels.empty()) {
        std::vector<QRect> inked;
        paintChainOverlay(geometry, devicePixels, dpr, gl.overlayImage, &inked);
        const QImage& overlay = gl.overlayImage;
        f.glActiveTexture(GL_TEXTURE0);
        f.glBindTexture(GL_TEXTURE_2D, gl.overlayTexture);
        if (gl.overlaySize != devicePixels) {
            f.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, devicePixels.width(), devicePixels.height(),
                           0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
            gl.overlaySize = devicePixels;
        }
        // Upload and composite only the text rectangles; the rest of the overlay is empty.
        f.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        f.glPixelStorei(GL_UNPACK_ROW_LENGTH, overlay.width());
        struct Area {
            float x, y, w, h;
        };
        std::vector<Area> areas;
        areas.reserve(inked.size());
        for (const QRect& r : mergeOverlapping(std::move(inked))) {
            f.glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x());
            f.glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y());
            f.glTexSubImage2D(GL_TEXTURE_2D, 0, r.x(), r.y(), r.width(), r.height(), GL_RGBA,
                              GL_UNSIGNED_BYTE, overlay.constBits());
            areas.push_back({static_cast<float>(r.x()), static_cast<float>(r.y()),
                             static_cast<float>(r.width()), static_cast<float>(r.height())});
        }
        for (GLenum p : {GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS})
            f.glPixelStorei(p, 0);
        f.glUseProgram(gl.overlay.id);
        f.glUniform1i(gl.overlaySampler, 0);
        f.glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.draw(gl.overlayBatch, gl.overlay, areas, GL_TRIANGLE_STRIP, 4);
        f.glBindTexture(GL_TEXTURE_2D, 0);
    }
    // Leave the state as a host (Qt) expects it.
    f.glBindVertexArray(0);
    f.glUseProgram(0);
    f.glBindBuffer(GL_ARRAY_BUFFER, 0);
    f.glDisable(GL_BLEND);
}

QImage ChainRenderer::renderToImage(const ChainGeometry& geometry, const QSize& devicePixels,
                                    double dpr) {
    if (!gl_ || devicePixels.isEmpty()) return {};
    Gl& gl = *gl_;
    auto& f = gl.f;
    if (gl.fboSize != devicePixels) {
        if (!gl.fbo) f.glGenFramebuffers(1, &gl.fbo);
        if (!gl.colourBuffer) f.glGenRenderbuffers(1, &gl.colourBuffer);
        f.glBindRenderbuffer(GL_RENDERBUFFER, gl.colourBuffer);
        f.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, devicePixels.width(),
                                devicePixels.height());
        f.glBindFramebuffer(GL_FRAMEBUFFER, gl.fbo);
        f.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                    gl.colourBuffer);
        if (f.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) return {};
        gl.fboSize = devicePixels;
    }
    render(geometry, gl.fbo, devicePixels, dpr);
    const int w = devicePixels.width(), h = devicePixels.height();
    const std::size_t rowBytes = static_cast<std::size_t>(w) * 4;
    gl.pixels.resize(rowBytes * static_cast<std::size_t>(h));
    f.glBindFramebuffer(GL_FRAMEBUFFER, gl.fbo);
    f.glPixelStorei(GL_PACK_ALIGNMENT, 4);
    // BGRA as 8_8_8_8_REV packs each pixel as the 32-bit 0xAARRGGBB of QImage::Format_RGB32 on
    // any byte order: no conversion pass.
    f.glReadPixels(0, 0, w, h, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, gl.pixels.data());
    f.glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // GL rows start at the bottom; QImage rows at the top.
    QImage& image = gl.frameImage;
    if (image.size() != devicePixels) image = QImage(w, h, QImage::Format_RGB32);
    for (int y = 0; y < h; ++y)
        std::memcpy(image.scanLine(y),
                    gl.pixels.data() + static_cast<std::size_t>(h - 1 - y) * rowBytes, rowBytes);
    return image;
}

QString ChainRenderer::glVersion() const {
    if (!gl_) return {};
    return QString::fromLatin1(reinterpret_cast<const char*>(gl_->f.glGetString(GL_VERSION)));
}

QString ChainRenderer::glRenderer() const {
    if (!gl_) return {};
    return QString::fromLatin1(reinterpret_cast<const char*>(gl_->f.glGetString(GL_RENDERER)));
}

}  // namespace chainlab::ui
