#include "ChainScene.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "Palette.hpp"

namespace chainlab::ui {

namespace {

constexpr double kMargin = 14.0;
constexpr double kLineHeight = 18.0;
constexpr double kTextSize = 13.0;
constexpr int kLegendCells = 48;
// The header's type: the sizes above at textScale 1, all scaled together (presentation mode).
struct Type {
    double scale = 1.0;
    double px(double size) const { return size * scale; }
    double text() const { return px(kTextSize); }
    double line() const { return px(kLineHeight); }
};
// Share of a spring's rest length that is never taken by the motion of its two ends.
constexpr double kMinGapShare = 0.3;
// Blocks lower than this are hard to see from a classroom's back row.
constexpr double kMinBlockHeight = 25.0;

const QColor kInk(40, 40, 40);        // ground, outlines of the exciter and legend
const QColor kSpringInk(70, 70, 70);  // coils and dashpots
const QColor kHatchInk(110, 110, 110);
const QColor kStuckInk(0, 0, 0);  // black is no oscillator's colour (Palette.cpp)
const QColor kUnknownPhase(205, 205, 205);

void setColour(float* out, const QColor& c) {
    out[0] = static_cast<float>(c.redF());
    out[1] = static_cast<float>(c.greenF());
    out[2] = static_cast<float>(c.blueF());
    out[3] = static_cast<float>(c.alphaF());
}

RectInstance rect(double x, double y, double w, double h, const QColor& fill, const QColor& line,
                  double lineWidth, double radius) {
    RectInstance r{};
    r.x = static_cast<float>(x);
    r.y = static_cast<float>(y);
    r.w = static_cast<float>(w);
    r.h = static_cast<float>(h);
    setColour(r.fill, fill);
    setColour(r.line, line);
    r.lineWidth = static_cast<float>(lineWidth);
    r.radius = static_cast<float>(radius);
    return r;
}

SegmentInstance segment(double x1, double y1, double x2, double y2, const QColor& colour,
                        double width) {
    SegmentInstance s{};
    s.x1 = static_cast<float>(x1);
    s.y1 = static_cast<float>(y1);
    s.x2 = static_cast<float>(x2);
    s.y2 = static_cast<float>(y2);
    setColour(s.colour, colour);
    s.width = static_cast<float>(width);
    return s;
}

bool usable(double a) {
    return std::isfinite(a) && a > 0.0;
}

double referenceAmplitude(std::size_t k, const std::vector<double>& amplitude, double X) {
    if (k < amplitude.size() && usable(amplitude[k])) return amplitude[k];
    return std::abs(X);
}

double largestAmplitude(const std::vector<double>& amplitude) {
    double largest = 0.0;
    for (double a : amplitude)
        if (usable(a)) largest = std::max(largest, a);
    return largest;
}

// 1, 2, 5 × 10^k at or above x.
int niceStep(double x) {
    if (x <= 1.0) return 1;
    const double p = std::pow(10.0, std::floor(std::log10(x)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= x) return static_cast<int>(m * p);
    return static_cast<int>(10.0 * p);
}

QColor textOn(const QColor& fill) {
    const double luminance = 0.2126 * fill.redF() + 0.7152 * fill.greenF() + 0.0722 * fill.blueF();
    return luminance > 0.5 ? QColor(20, 20, 20) : QColor(250, 250, 250);
}

// The scale mode in words; `drawn` is the drawing scale of the common modes ("X = 1 ↦ 81 px").
QString scaleText(const SceneStyle& style, const QString& drawn, bool brief) {
    const QString scale = drawn.isEmpty() ? QString() : QStringLiteral(", ") + drawn;
    switch (style.scale) {
        case DisplacementScale::Auto:
            return brief ? QStringLiteral("scale: auto, per-mass normalised")
                         : QStringLiteral(
                               "displacement scale: auto — per-mass normalised (each Xᵢ ÷ its "
                               "own amplitude)");
        case DisplacementScale::True:
            return brief ? QStringLiteral("scale: true%1").arg(scale)
                         : QStringLiteral(
                               "displacement scale: true — one factor for X₀ and "
                               "every mass%1")
                               .arg(scale);
        case DisplacementScale::Fixed:
            return brief ? QStringLiteral("scale: fixed ×%1%2, clipped")
                               .arg(style.fixedFactor, 0, 'g', 4)
                               .arg(scale)
                         : QStringLiteral(
                               "displacement scale: fixed ×%1 (true scale × %1%2, "
                               "clipped)")
                               .arg(style.fixedFactor, 0, 'g', 4)
                               .arg(scale);
    }
    return {};
}

QString legendTitleText(bool phaseKnown) {
    return phaseKnown ? QStringLiteral("phase of Xᵢ relative to X₀")
                      : QStringLiteral("phase of Xᵢ relative to X₀: unknown");
}

// The phase strip's three tick labels, under a strip of `width` from x.
std::array<TextLabel, 3> legendTicks(double x, double width, double y, const Type& type) {
    const QColor ink(30, 30, 30);
    const double size = type.px(kTextSize - 1);
    return {{
        {QPointF(x, y), QStringLiteral("0 = in phase"), Qt::AlignLeft | Qt::AlignTop, size, ink,
         false},
        {QPointF(x + 0.5 * width, y), QStringLiteral("π = anti-phase"),
         Qt::AlignHCenter | Qt::AlignTop, size, ink, true},
        {QPointF(x + width, y), QStringLiteral("2π"), Qt::AlignRight | Qt::AlignTop, size, ink,
         false},
    }};
}

// The strip width its tick labels need, none running into the middle one.
double legendTicksWidth(const std::array<TextLabel, 3>& ticks) {
    return 2.0 * (std::max(estimatedTextWidth(ticks[0]), estimatedTextWidth(ticks[2])) +
                  0.5 * estimatedTextWidth(ticks[1]) + 6.0);
}

// A third of the view up to 300 px, wider (up to 45 % of the view) where its tick labels need it.
double legendWidth(double W, const Type& type) {
    const double needed = legendTicksWidth(legendTicks(0.0, 0.0, 0.0, type));
    return std::min(std::max(std::min(300.0, 0.3 * W), needed), std::max(0.45 * W, 0.0));
}

void addDashpot(ChainGeometry& g, double xl, double xr, double restLength, double y, double hc,
                double width) {
    // The cylinder hangs on the left block, the piston rod on the right one, so the piston
    // slides in the cylinder as the link stretches and compresses.
    const double a = 0.15 * restLength, c = 0.45 * restLength, rod = 0.625 * restLength;
    const double xc = xl + a;
    const double xp = std::clamp(xr - rod, xc + 1.5, xc + c - 1.5);
    g.lines.push_back(segment(xl, y, xc, y, kSpringInk, width));
    g.lines.push_back(segment(xc, y - hc, xc, y + hc, kSpringInk, width));
    g.lines.push_back(segment(xc, y - hc, xc + c, y - hc, kSpringInk, width));
    g.lines.push_back(segment(xc, y + hc, xc + c, y + hc, kSpringInk, width));
    g.lines.push_back(segment(xp, y - 0.7 * hc, xp, y + 0.7 * hc, kSpringInk, width * 1.4));
    g.lines.push_back(segment(xp, y, xr, y, kSpringInk, width));
}

void addLegend(ChainGeometry& g, double W, bool phaseKnown, const Type& type) {
    const double width = legendWidth(W, type);
    const double x = W - kMargin - width, titleY = kMargin, stripY = kMargin + type.line();
    const double stripH = 14.0;
    g.labels.push_back({QPointF(x + width, titleY), legendTitleText(phaseKnown),
                        Qt::AlignRight | Qt::AlignTop, type.text(), QColor(30, 30, 30), false});
    const double cell = width / kLegendCells;
    for (int k = 0; k < kLegendCells; ++k) {
        const double phase = 2.0 * M_PI * (k + 0.5) / kLegendCells;
        // Cells overlap by a pixel so that no white shows through their anti-aliased seams.
        const double cw = k + 1 < kLegendCells ? cell + 1.0 : cell;
        g.rects.push_back(rect(x + k * cell, stripY, cw, stripH, phaseColour(phase),
                               phaseColour(phase), 0.0, 0.0));
    }
    g.rects.push_back(rect(x, stripY, width, stripH, QColor(0, 0, 0, 0), kInk, 1.0, 0.0));
    const double tickY = stripY + stripH;
    for (double f : {0.0, 0.5, 1.0})
        g.marks.push_back(segment(x + f * width, tickY, x + f * width, tickY + 4.0, kInk, 1.0));
    const double textY = tickY + 5.0;
    // In smaller type where even the widest strip is too narrow for them.
    std::array<TextLabel, 3> ticks = legendTicks(x, width, textY, type);
    const double needed = legendTicksWidth(ticks);
    if (needed > width) {
        for (TextLabel& t : ticks) t.pixelSize = std::max(7.0, t.pixelSize * width / needed);
    }
    g.labels.insert(g.labels.end(), ticks.begin(), ticks.end());
    g.legendRect = QRectF(x, titleY, width, textY + type.line() - titleY);
}

}  // namespace

double estimatedTextWidth(const TextLabel& label) {
    // DejaVu Sans (the overlay's font): about 0.55 em a character, 0.62 bold; rounded up.
    return static_cast<double>(label.text.size()) * label.pixelSize * (label.bold ? 0.66 : 0.6);
}

const char* displacementScaleName(DisplacementScale scale) {
    switch (scale) {
        case DisplacementScale::Auto:
            return "auto";
        case DisplacementScale::Fixed:
            return "fixed";
        case DisplacementScale::True:
            return "true";
    }
    return "auto";
}

double drawnDisplacement(double X, std::size_t k, const std::vector<double>& amplitude,
                         const SceneStyle& style, double unit, double limit) {
    if (!std::isfinite(X) || X == 0.0) return 0.0;
    double reference = 0.0;
    double factor = 1.0;
    switch (style.scale) {
        case DisplacementScale::Auto:
            reference = referenceAmplitude(k, amplitude, X);
            break;
        case DisplacementScale::True:
            reference = largestAmplitude(amplitude);
            break;
        case DisplacementScale::Fixed:
            reference = largestAmplitude(amplitude);
            factor = style.fixedFactor;
            break;
    }
    if (!usable(reference)) reference = std::abs(X);
    return std::clamp(factor * unit * X / reference, -limit, limit);
}

double instantaneousPhase(double X, double V, double tau, double Omega, double exciterPhase) {
    const double theta = std::atan2(-V / Omega, X);
    double phase = std::fmod(theta - (Omega * tau + exciterPhase), 2.0 * M_PI);
    if (phase < 0.0) phase += 2.0 * M_PI;
    return phase;
}

ChainGeometry buildChainGeometry(const ChainFrame& frame, const std::vector<double>& amplitude,
                                 const SceneStyle& style, const QSizeF& size) {
    ChainGeometry g;
    g.size = size;
    const double W = size.width(), H = size.height();
    const std::size_t n = frame.X.size();
    const bool friction = frame.frictionEnabled;
    g.roughGround = friction;
    const bool phaseKnown = frame.phase.size() == n && n > 0;

    // Horizontal: the drive box, the exciter's slot (never narrower than ~12 % of the chain, so
    // that the exciter stays visible for n = 1000), then n equal slots for the masses.
    const double boxW = 26.0, chainLeft = kMargin + boxW + 14.0, chainRight = W - kMargin;
    const double chainWidth = std::max(chainRight - chainLeft, 10.0);
    const double uniform = chainWidth / static_cast<double>(n + 1);
    const double se = n > 0 ? std::max(uniform, std::min(140.0, 0.12 * chainWidth)) : chainWidth;
    const double s = n > 0 ? (chainWidth - se) / static_cast<double>(n) : chainWidth;
    g.spacing = s;
    // Blocks take a bit over a third of their slot, so that the springs between them have room
    // to be seen; at a few pixels per slot (a thousand masses) a pixel, or nine tenths of the
    // slot, so that the chain reads as a band of colour.
    const double w = std::clamp(0.36 * s, std::min(1.0, 0.9 * s), 110.0);
    const double we = std::clamp(0.3 * se, std::min(1.0, 0.9 * se), 26.0);
    const bool numbersInside = w >= 16.0 && n <= 40;

    // Vertical layout: chain band between the header and the ground line; the oscillator
    // numbers go under the ground only when they do not fit in the blocks.
    const double groundY = std::round(H - (numbersInside || n == 0 ? 16.0 : 40.0));
    g.groundY = groundY;
    // On a short view the blocks give way: the exciter's label and arrow (about 32 px over the
    // exciter) stay under the captions, the blocks under the phase legend.
    const double wheelRoom = 12.0;  // the largest wheels
    const auto blockHeight = [&](const Type& t) {
        const double band = std::max(groundY - (kMargin + 3.0 * t.line() + 10.0), 10.0);
        const double captionsBottom = kMargin + (friction ? 3.0 : 2.0) * t.line();
        const double legendBottom = kMargin + 3.0 * t.line() + 15.0;
        return std::max(6.0,
                        std::min({0.62 * band, 110.0, groundY - wheelRoom - captionsBottom - 34.0,
                                  groundY - wheelRoom - legendBottom - 4.0}));
    };
    // The header's type as large as asked while the blocks keep kMinBlockHeight (or, on a view
    // too short even at the normal type, their height at it); smaller where it would not.
    Type type{std::clamp(style.textScale, 0.5, 3.0)};
    const double blocksWanted = std::min(kMinBlockHeight, blockHeight(Type{}));
    while (type.scale > 1.0 && blockHeight(type) < blocksWanted)
        type.scale = std::max(1.0, type.scale - 0.05);
    const double h = blockHeight(type);
    // A drawn displacement stops at ±limit: two neighbours moving towards each other as far as
    // they can still leave kMinGapShare of the rest length between them, so no two blocks touch
    // and every spring keeps a visible length, in anti-phase and in every scale mode.
    const double limit = 0.5 * (1.0 - kMinGapShare) * (s - w);
    const double limit0 = 0.5 * (1.0 - kMinGapShare) * (se - we);
    g.displacementLimit = limit;
    // Auto normalises each block in its own slot; True and Fixed need one factor in pixels.
    const bool common = style.scale != DisplacementScale::Auto;
    const double unit = common && n > 0 ? 0.8 * std::min(limit, limit0) : 0.8 * limit;
    const double unit0 = common && n > 0 ? unit : 0.8 * limit0;
    // Header: scale mode, τ and friction on the left; the phase legend on the right. Each
    // caption in its long form where it fits left of the legend, else in its short form, else
    // in smaller type, so that no caption runs into the legend.
    const double legendLeft = W - kMargin - legendWidth(W, type);
    const TextLabel legendTitle{QPointF(), legendTitleText(phaseKnown), 0, type.text(), QColor(),
                                false};
    // The first line shares its row with the legend's title, the others with its strip.
    const double titleLeft = std::min(legendLeft, W - kMargin - estimatedTextWidth(legendTitle));
    auto caption = [&](double y, const QString& full, const QString& brief, bool bold,
                       const QColor& colour) {
        const double room =
            std::max((y <= kMargin ? titleLeft : legendLeft) - kMargin - 12.0, 40.0);
        TextLabel label{QPointF(kMargin, y), full,   Qt::AlignLeft | Qt::AlignTop,
                        type.text(),         colour, bold};
        if (estimatedTextWidth(label) > room) label.text = brief;
        const double width = estimatedTextWidth(label);
        if (width > room) label.pixelSize = std::max(7.0, type.text() * room / width);
        g.labels.push_back(label);
    };
    // The drawing scale of the common modes: one unit of X in pixels, and the clip.
    QString drawn;
    const double largest = largestAmplitude(amplitude);
    if (common && usable(largest))
        drawn = QStringLiteral("X = 1 ↦ %1 px")
                    .arg((style.scale == DisplacementScale::Fixed ? style.fixedFactor : 1.0) *
                             unit / largest,
                         0, 'g', 3);
    caption(kMargin, scaleText(style, drawn, false), scaleText(style, drawn, true),
            style.scale == DisplacementScale::Auto, QColor(20, 20, 20));
    const QString tau =
        style.showTau ? QStringLiteral("τ = %1").arg(frame.tau, 0, 'f', 2) : QString();
    const QString state = friction ? QStringLiteral("dry friction on (μ = %1, η = %2)")
                                         .arg(style.mu, 0, 'g', 4)
                                         .arg(style.eta, 0, 'g', 4)
                                   : QStringLiteral("dry friction off");
    const QString gap = tau.isEmpty() ? QString() : QStringLiteral("     ");
    caption(kMargin + type.line(),
            tau + gap + state + (friction ? QStringLiteral(": rough ground") : QString()),
            tau + (tau.isEmpty() ? QString() : QStringLiteral("   ")) + state, false,
            QColor(40, 40, 40));
    addLegend(g, W, phaseKnown, type);

    auto rest = [&](std::size_t k) {
        return k == 0 ? chainLeft + 0.5 * se : chainLeft + se + s * (static_cast<double>(k) - 0.5);
    };
    const double rw = std::clamp(0.07 * h, 2.0, 6.0);
    const bool wheels = w >= 14.0;
    const double massBottom = (!friction && wheels) ? groundY - 2.0 * rw : groundY;
    const double exciterBottom = groundY - 2.0 * rw;  // the exciter always rolls: it is driven
    const double centreY = massBottom - 0.5 * h;
    const double lineW = s > 40.0 ? 1.6 : 1.0;

    // Ground: a plain line (smooth, friction off) or a hatched rough surface (friction on).
    g.lines.push_back(segment(kMargin, groundY, W - kMargin, groundY, kInk, 2.0));
    if (friction)
        for (double x = kMargin + 9.0; x <= W - kMargin; x += 9.0)
            g.lines.push_back(segment(x, groundY + 1.0, x - 8.0, groundY + 9.0, kHatchInk, 1.2));

    // Block centres after displacement.
    std::vector<double> centre(n + 1);
    centre[0] = rest(0) + drawnDisplacement(frame.x0, 0, amplitude, style, unit0, limit0);
    for (std::size_t i = 1; i <= n; ++i)
        centre[i] = rest(i) + drawnDisplacement(frame.X[i - 1], i, amplitude, style, unit, limit);

    // Drive: a fixed box at the left with a rod to the exciter and a double arrow over it.
    const double exciterTop = exciterBottom - h;
    g.exciterRect = QRectF(centre[0] - 0.5 * we, exciterTop, we, h);
    const double driveY = exciterTop + 0.5 * h;
    g.lines.push_back(
        segment(kMargin + 0.5 * boxW, driveY, g.exciterRect.left(), driveY, kInk, 2.5));
    g.rects.push_back(
        rect(kMargin, driveY - 0.35 * h, boxW, 0.7 * h, QColor(235, 235, 235), kInk, 1.5, 2.0));
    const double arrowY = exciterTop - 10.0, c0 = rest(0), half = 16.0;
    g.marks.push_back(segment(c0 - half, arrowY, c0 + half, arrowY, kInk, 1.4));
    for (double sign : {-1.0, 1.0}) {
        const double tip = c0 + sign * half;
        g.marks.push_back(segment(tip, arrowY, tip - sign * 5.0, arrowY - 4.0, kInk, 1.4));
        g.marks.push_back(segment(tip, arrowY, tip - sign * 5.0, arrowY + 4.0, kInk, 1.4));
    }
    g.labels.push_back({QPointF(c0, arrowY - 6.0), QStringLiteral("X₀ = a₀ cos Ωτ"),
                        Qt::AlignHCenter | Qt::AlignBottom, type.px(kTextSize - 1),
                        QColor(30, 30, 30), false});

    // Springs (coils) and dashpots between neighbours, sized by the rest length so that a coil
    // keeps its turns and visibly stretches and compresses.
    const double restLength = s - w;
    const double exciterRest = rest(1) - rest(0) - 0.5 * (w + we);
    auto leftEdge = [&](std::size_t k) { return centre[k] - 0.5 * (k == 0 ? we : w); };
    auto rightEdge = [&](std::size_t k) { return centre[k] + 0.5 * (k == 0 ? we : w); };
    for (std::size_t i = 1; i <= n; ++i) {
        const double length0 = i == 1 ? exciterRest : restLength;
        if (length0 < 1.5) continue;
        const double xl = rightEdge(i - 1), xr = leftEdge(i);
        const bool dashpot = w >= 14.0 && length0 >= 24.0;
        const double coilY = dashpot ? centreY - 0.22 * h : centreY;
        CoilInstance coil{};
        coil.xFrom = static_cast<float>(xl);
        coil.xTo = static_cast<float>(xr);
        coil.y = static_cast<float>(coilY);
        coil.halfHeight = static_cast<float>(std::min(0.14 * h, 0.2 * length0 + 1.0));
        setColour(coil.colour, kSpringInk);
        coil.turns = static_cast<float>(
            length0 < 6.0 ? 0 : std::clamp(static_cast<int>(length0 / 10.0), 1, kMaxCoilTurns));
        coil.width = static_cast<float>(lineW);
        g.coils.push_back(coil);
        if (dashpot)
            addDashpot(g, xl, xr, length0, centreY + 0.22 * h, std::min(0.1 * h, 8.0), lineW);
    }

    // The exciter block, then the masses coloured by phase and outlined in their own colour.
    const double wheelDiameter = 2.0 * rw;
    auto addWheels = [&](double x, double bw) {
        auto wheel = [&](double cx) {
            g.rects.push_back(rect(cx - rw, groundY - wheelDiameter, wheelDiameter, wheelDiameter,
                                   QColor(255, 255, 255), kInk, 1.4, rw));
        };
        if (bw < 5.0 * rw) {
            wheel(x + 0.5 * bw);
        } else {
            wheel(x + 0.27 * bw);
            wheel(x + 0.73 * bw);
        }
    };
    addWheels(g.exciterRect.left(), we);
    g.rects.push_back(rect(g.exciterRect.left(), exciterTop, we, h, exciterColour(),
                           QColor(25, 25, 25), 1.5, std::min(3.0, 0.2 * we)));

    g.massRects.reserve(n);
    g.massFill.reserve(n);
    g.stuck.assign(n, false);
    std::size_t stuckCount = 0;
    for (std::size_t i = 1; i <= n; ++i) {
        const double x = centre[i] - 0.5 * w, y = massBottom - h;
        const double phase = phaseKnown ? frame.phase[i - 1] : 0.0;
        const QColor fill = phaseKnown && std::isfinite(phase) ? phaseColour(phase) : kUnknownPhase;
        g.massRects.emplace_back(x, y, w, h);
        g.massFill.push_back(fill);
        if (!friction && wheels) addWheels(x, w);
        const double outline = w >= 10.0 ? (w >= 30.0 ? 3.0 : 2.0) : 0.0;
        g.rects.push_back(
            rect(x, y, w, h, fill, oscillatorColour(i, n), outline, std::min(4.0, 0.1 * w)));
        if (numbersInside)
            g.labels.push_back({QPointF(centre[i], y + 0.5 * h), QString::number(i),
                                Qt::AlignCenter, std::min(14.0, 0.4 * w), textOn(fill), true});

        const double V = i - 1 < frame.V.size() ? frame.V[i - 1] : 0.0;
        if (friction && std::abs(V) < style.stuckThreshold) {
            // Stuck: a black brake bar under the block and chocks at its sides.
            g.stuck[i - 1] = true;
            ++stuckCount;
            g.rects.push_back(rect(x, groundY - 5.0, w, 5.0, kStuckInk, kStuckInk, 0.0, 0.0));
            if (w >= 14.0)
                for (double cx : {x - 6.0, x + w})
                    g.rects.push_back(
                        rect(cx, groundY - 9.0, 6.0, 9.0, kStuckInk, kStuckInk, 0.0, 1.0));
        }
    }

    if (friction) {
        const double y = kMargin + 2.0 * type.line();
        g.rects.push_back(rect(kMargin, y + 4.0, 18.0, 7.0, kStuckInk, kStuckInk, 0.0, 0.0));
        TextLabel stuckLabel{QPointF(kMargin + 24.0, y),
                             QStringLiteral("stuck (|dXᵢ/dτ| < %1): %2 of %3")
                                 .arg(style.stuckThreshold, 0, 'g', 3)
                                 .arg(stuckCount)
                                 .arg(n),
                             Qt::AlignLeft | Qt::AlignTop,
                             type.text(),
                             QColor(40, 40, 40),
                             false};
        const double room = std::max(W - kMargin - legendWidth(W, type) - kMargin - 36.0, 40.0);
        const double width = estimatedTextWidth(stuckLabel);
        if (width > room) stuckLabel.pixelSize = std::max(7.0, type.text() * room / width);
        g.labels.push_back(stuckLabel);
    }

    // Oscillator numbers under the ground when they do not fit in the blocks.
    if (!numbersInside && n > 0) {
        const int step = niceStep(static_cast<double>(n) / 8.0);
        const double y = groundY + 12.0;
        auto label = [&](std::size_t i) {
            const double x = rest(i);
            g.marks.push_back(segment(x, groundY + 10.0, x, groundY + 13.0, kInk, 1.0));
            g.labels.push_back({QPointF(x, y + 2.0), QString::number(i),
                                Qt::AlignHCenter | Qt::AlignTop, type.px(kTextSize - 2), kInk,
                                false});
        };
        label(1);
        for (std::size_t i = static_cast<std::size_t>(step); i <= n; i += step)
            if (i > 1) label(i);
    }
    return g;
}

}  // namespace chainlab::ui
