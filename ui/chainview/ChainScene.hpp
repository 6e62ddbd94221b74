// ChainScene: one instant of the chain (X_i, dX_i/dτ, X_0, phase, friction) turned into flat
// instance data for ChainRenderer — blocks, coil springs, dashpot and ground segments, the
// exciter and its drive, the phase legend and the text labels. Pure geometry in logical pixels
// (origin top left, y down); no GL, so it is unit-tested on its own.
#pragma once

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <cstddef>
#include <vector>

#include "ChainFrame.hpp"

namespace chainlab::ui {

// How displacements are drawn. They span three orders of magnitude along a long chain (X_8..X_10
// are ~1e-3 of X_0 in the paper's Fig. 12), so one factor for all cannot show every mass moving.
enum class DisplacementScale {
    Auto,   // per-mass normalised: X_i ÷ its own amplitude (shape of motion, not size)
    Fixed,  // the true-scale factor magnified by a fixed factor, clipped at the neighbours
    True,   // one factor for every mass and the exciter: relative sizes are real
};
const char* displacementScaleName(DisplacementScale scale);

// Instance records, uploaded as they are (floats, tightly packed).
struct RectInstance {
    float x, y, w, h;  // logical pixels
    float fill[4];     // RGBA 0..1
    float line[4];     // outline RGBA
    float lineWidth;   // outline width (0: none)
    float radius;      // corner radius (w/2 = h/2 = radius draws a circle)
};
struct SegmentInstance {
    float x1, y1, x2, y2;
    float colour[4];
    float width;
};
// A coil spring from xFrom to xTo at height y: a straight lead at both ends and `turns` zig-zag
// turns between; the vertex shader builds and stretches the polyline.
struct CoilInstance {
    float xFrom, xTo, y, halfHeight;
    float colour[4];
    float turns, width;
};
struct TextLabel {
    QPointF anchor;
    QString text;
    int alignment = 0;  // Qt::Alignment flags relative to the anchor
    double pixelSize = 13.0;
    QColor colour = QColor(30, 30, 30);
    bool bold = false;
};

// An upper estimate of a label's width in pixels in the overlay's font (DejaVu Sans), for a
// layout without font metrics: the header's captions are fitted left of the phase legend.
double estimatedTextWidth(const TextLabel& label);

struct SceneStyle {
    DisplacementScale scale = DisplacementScale::Auto;
    double fixedFactor = 10.0;
    double stuckThreshold = 1e-3;  // |dX_i/dτ| below this is drawn as stuck (friction on)
    double mu = 0.05, eta = 1e5;   // shown next to the rough ground
    bool showTau = true;
    double textScale = 1.0;  // the header's type and line height (presentation mode: larger)
};

// Largest number of turns a coil can have (the renderer draws this many segments per coil).
constexpr int kMaxCoilTurns = 8;

struct ChainGeometry {
    QSizeF size;
    std::vector<SegmentInstance> lines;  // ground, hatching, dashpots, drive rod: drawn first
    std::vector<CoilInstance> coils;
    std::vector<RectInstance> rects;     // exciter, masses, wheels, stuck marks, legend
    std::vector<SegmentInstance> marks;  // drawn over the blocks: legend ticks, drive arrow
    std::vector<TextLabel> labels;

    // What was drawn where (for tests, the main window and hit-testing).
    QRectF exciterRect;
    std::vector<QRectF> massRects;
    std::vector<QColor> massFill;
    std::vector<bool> stuck;
    double groundY = 0.0;
    double spacing = 0.0;  // equilibrium distance between neighbouring blocks
    // Largest drawn displacement of a mass in pixels: neighbours keep a gap of at least
    // (1 − 2·limit/(spacing − block width)) of their spring's rest length.
    double displacementLimit = 0.0;
    bool roughGround = false;
    QRectF legendRect;
};

// amplitude: reference amplitude for X_0..X_n (n+1 entries; index 0 is the exciter), used by
// the Auto (per mass) and True/Fixed (largest of all) scales; entries ≤ 0 fall back to |X_i|.
ChainGeometry buildChainGeometry(const ChainFrame& frame, const std::vector<double>& amplitude,
                                 const SceneStyle& style, const QSizeF& size);

// Drawn displacement in pixels of oscillator k (0 = exciter): `unit` pixels for a reference
// amplitude (its own in Auto, the largest in True, the largest ÷ factor in Fixed), clipped at
// ±limit so that neighbours do not overlap. The rule of the scale modes, exposed for tests.
double drawnDisplacement(double X, std::size_t k, const std::vector<double>& amplitude,
                         const SceneStyle& style, double unit, double limit);

// Phase of X_i relative to the exciter from the instantaneous state, for X_i ≈ a_i cos(Ωτ+φ_i)
// and X_0 = a0 cos(Ωτ + ψ): φ_i = atan2(−V_i/Ω, X_i) − (Ωτ + ψ), wrapped to [0, 2π).
double instantaneousPhase(double X, double V, double tau, double Omega, double exciterPhase);

}  // namespace chainlab::ui
