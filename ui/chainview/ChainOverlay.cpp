#include "ChainOverlay.hpp"

#include <QFont>
#include <QPainter>

namespace chainlab::ui {

namespace {

// A box far larger than any label, placed so that `anchor` sits at the aligned point.
QRectF boxAround(const QPointF& anchor, int alignment) {
    constexpr double big = 4000.0, tall = 400.0;
    double x = anchor.x(), y = anchor.y();
    if (alignment & Qt::AlignRight)
        x -= big;
    else if (alignment & Qt::AlignHCenter)
        x -= 0.5 * big;
    if (alignment & Qt::AlignBottom)
        y -= tall;
    else if (alignment & Qt::AlignVCenter)
        y -= 0.5 * tall;
    return QRectF(x, y, big, tall);
}

}  // namespace

QImage paintChainOverlay(const ChainGeometry& geometry, const QSize& devicePixels, double dpr,
                         std::vector<QRect>* inked) {
    QImage image;
    paintChainOverlay(geometry, devicePixels, dpr, image, inked);
    return image;
}

void paintChainOverlay(const ChainGeometry& geometry, const QSize& devicePixels, double dpr,
                       QImage& image, std::vector<QRect>* inked) {
    if (image.size() != devicePixels || image.format() != QImage::Format_RGBA8888_Premultiplied)
        image = QImage(devicePixels, QImage::Format_RGBA8888_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    painter.scale(dpr, dpr);
    QFont font(QStringLiteral("DejaVu Sans"));
    // No hinting and no sub-pixel text: the platform (xcb, offscreen) must not change glyphs.
    font.setHintingPreference(QFont::PreferNoHinting);
    font.setStyleStrategy(
        QFont::StyleStrategy(QFont::NoSubpixelAntialias | QFont::PreferAntialias));
    for (const TextLabel& label : geometry.labels) {
        font.setPixelSize(std::max(1, static_cast<int>(label.pixelSize + 0.5)));
        font.setBold(label.bold);
        painter.setFont(font);
        painter.setPen(label.colour);
        QRectF drawn;
        painter.drawText(boxAround(label.anchor, label.alignment), label.alignment, label.text,
                         &drawn);
        if (inked) {
            // Anti-aliased glyphs may reach a pixel beyond the text box.
            const QRectF device(drawn.topLeft() * dpr, drawn.size() * dpr);
            const QRect r = device.toAlignedRect().adjusted(-2, -2, 2, 2) & image.rect();
            if (!r.isEmpty()) inked->push_back(r);
        }
    }
}

}  // namespace chainlab::ui
