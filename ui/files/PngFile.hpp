// A QImage as PNG bytes, and as a PNG file written atomically: shared by the figures, the chain
// view and the screenshots, which sit in different libraries.
#pragma once

#include <QByteArray>
#include <QImage>
#include <QString>

namespace chainlab::ui {

// The PNG encoding of `image` (with its resolution); empty when it cannot be encoded.
QByteArray encodePng(const QImage& image);

// Encodes the image as PNG and writes it atomically; false and the reason in `error` when not.
bool writePngAtomically(const QImage& image, const QString& path, QString* error);

}  // namespace chainlab::ui
