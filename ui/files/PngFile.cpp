#include "PngFile.hpp"

#include <QBuffer>
#include <QFile>

#include "chainlab/files/atomic_file.hpp"

namespace chainlab::ui {

QByteArray encodePng(const QImage& image) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (image.isNull() || !image.save(&buffer, "PNG")) return QByteArray();
    return bytes;
}

bool writePngAtomically(const QImage& image, const QString& path, QString* error) {
    const QByteArray bytes = encodePng(image);
    if (bytes.isEmpty()) {
        if (error) *error = QStringLiteral("could not encode the image as PNG");
        return false;
    }
    std::string message;
    if (!writeFileAtomically(QFile::encodeName(path).toStdString(), bytes.toStdString(),
                             &message)) {
        if (error) *error = QString::fromStdString(message);
        return false;
    }
    return true;
}

}  // namespace chainlab::ui
