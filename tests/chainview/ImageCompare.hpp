// Image comparison with a tolerance for the golden-image tests: a pixel differs when one of its
// channels differs by more than `channelTolerance`; images match when at most
// `maxDifferingFraction` of the pixels differ. The diff image shows the reference faded, with
// differing pixels in red.
#pragma once

#include <QColor>
#include <QImage>
#include <QString>
#include <algorithm>
#include <cstdlib>

namespace chainlab::ui::golden {

// The tolerance of every golden comparison (OSMesa vs references, QOpenGLWidget vs OSMesa).
constexpr int kChannelTolerance = 24;
constexpr double kMaxDifferingFraction = 0.002;

struct ImageDifference {
    bool sameSize = false;
    long differing = 0;
    int maxChannelDifference = 0;
    double fraction = 1.0;
    QImage diff;
    bool matches() const { return sameSize && fraction <= kMaxDifferingFraction; }
    QString describe() const {
        if (!sameSize) return QStringLiteral("sizes differ");
        return QStringLiteral(
                   "%1 pixels (%2 %) differ by more than %3, largest channel "
                   "difference %4")
            .arg(differing)
            .arg(100.0 * fraction, 0, 'f', 3)
            .arg(kChannelTolerance)
            .arg(maxChannelDifference);
    }
};

inline ImageDifference compareImages(const QImage& actualIn, const QImage& expectedIn) {
    ImageDifference d;
    const QImage actual = actualIn.convertToFormat(QImage::Format_RGB32);
    const QImage expected = expectedIn.convertToFormat(QImage::Format_RGB32);
    d.sameSize = !actual.isNull() && actual.size() == expected.size();
    if (!d.sameSize) return d;
    d.diff = QImage(actual.size(), QImage::Format_RGB32);
    for (int y = 0; y < actual.height(); ++y) {
        const auto* a = reinterpret_cast<const QRgb*>(actual.constScanLine(y));
        const auto* e = reinterpret_cast<const QRgb*>(expected.constScanLine(y));
        auto* out = reinterpret_cast<QRgb*>(d.diff.scanLine(y));
        for (int x = 0; x < actual.width(); ++x) {
            const int diff =
                std::max({std::abs(qRed(a[x]) - qRed(e[x])), std::abs(qGreen(a[x]) - qGreen(e[x])),
                          std::abs(qBlue(a[x]) - qBlue(e[x]))});
            d.maxChannelDifference = std::max(d.maxChannelDifference, diff);
            if (diff > kChannelTolerance) {
                ++d.differing;
                out[x] = qRgb(230, 0, 0);
            } else {
                const int g = 200 + qGray(e[x]) / 5;  // the reference, faded
                out[x] = diff > 0 ? qRgb(255, 170, 0) : qRgb(g, g, g);
            }
        }
    }
    d.fraction =
        static_cast<double>(d.differing) / (static_cast<double>(actual.width()) * actual.height());
    return d;
}

}  // namespace chainlab::ui::golden
