#include "Palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace chainlab::ui {

namespace {

struct Rgb {
    double r, g, b;
};

QColor interpolate(const Rgb* stops, std::size_t count, double t) {
    t = std::clamp(t, 0.0, 1.0) * static_cast<double>(count - 1);
    const auto k = std::min(static_cast<std::size_t>(t), count - 2);
    const double f = t - static_cast<double>(k);
    const Rgb& a = stops[k];
    const Rgb& b = stops[k + 1];
    return QColor::fromRgbF(static_cast<float>(a.r + f * (b.r - a.r)),
                            static_cast<float>(a.g + f * (b.g - a.g)),
                            static_cast<float>(a.b + f * (b.b - a.b)));
}

// viridis sampled at 9 points (matplotlib's table).
constexpr std::array<Rgb, 9> kViridis{{{0.267, 0.005, 0.329},
                                       {0.283, 0.141, 0.458},
                                       {0.254, 0.265, 0.530},
                                       {0.207, 0.372, 0.553},
                                       {0.164, 0.471, 0.558},
                                       {0.128, 0.567, 0.551},
                                       {0.135, 0.659, 0.518},
                                       {0.478, 0.821, 0.318},
                                       {0.993, 0.906, 0.144}}};

// A twilight-like cyclic map: 0 ≡ 1 pale, 0.5 dark; blue on the way down, red on the way up.
constexpr std::array<Rgb, 9> kTwilight{{{0.886, 0.851, 0.888},
                                        {0.553, 0.651, 0.780},
                                        {0.369, 0.412, 0.702},
                                        {0.337, 0.180, 0.510},
                                        {0.184, 0.078, 0.212},
                                        {0.478, 0.125, 0.259},
                                        {0.702, 0.341, 0.294},
                                        {0.812, 0.620, 0.549},
                                        {0.886, 0.851, 0.888}}};

// Okabe–Ito, without black (taken by nothing) and with yellow last (weak on white).
constexpr std::array<Rgb, 8> kOkabeIto{{{0.000, 0.447, 0.698},
                                        {0.835, 0.369, 0.000},
                                        {0.000, 0.620, 0.451},
                                        {0.800, 0.475, 0.655},
                                        {0.337, 0.706, 0.914},
                                        {0.902, 0.624, 0.000},
                                        {0.600, 0.600, 0.600},
                                        {0.941, 0.894, 0.259}}};

}  // namespace

QColor exciterColour() { return QColor(64, 64, 64); }

QColor oscillatorColour(std::size_t i, std::size_t n) {
    if (i == 0) return exciterColour();
    if (n <= kOkabeIto.size()) {
        const Rgb& c = kOkabeIto[(i - 1) % kOkabeIto.size()];
        return QColor::fromRgbF(static_cast<float>(c.r), static_cast<float>(c.g),
                                static_cast<float>(c.b));
    }
    // Stop short of viridis' pale yellow end, which vanishes on a white plot.
    const double t = n > 1 ? 0.9 * static_cast<double>(i - 1) / static_cast<double>(n - 1) : 0.0;
    return viridis(t);
}

QColor phaseColour(double phase) {
    double t = phase / (2.0 * M_PI);
    t -= std::floor(t);
    return interpolate(kTwilight.data(), kTwilight.size(), t);
}

QColor viridis(double t) { return interpolate(kViridis.data(), kViridis.size(), t); }

}  // namespace chainlab::ui
