#include "Exporter.hpp"

#include <QBuffer>
#include <QDir>
#include <QFile>

#include "PlotBase.hpp"
#include "chainlab/files/atomic_file.hpp"
#include "chainview/ChainView.hpp"

namespace chainlab::ui {

bool writePngAtomically(const QImage& image, const QString& path, QString* error) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (image.isNull() || !image.save(&buffer, "PNG")) {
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

bool exportFigures(const QString& directory, const std::vector<PlotBase*>& plots,
                   ChainView* chainView, QStringList* written, QString* error) {
    QDir dir(directory);
    if (!dir.exists() && !QDir().mkpath(directory)) {
        if (error) *error = QStringLiteral("cannot create %1").arg(directory);
        return false;
    }
    for (PlotBase* plot : plots) {
        const QString base = plot->title().toLower().replace(' ', '-').replace(QChar(0x2013), '-');
        for (const char* suffix : {"png", "pdf", "svg"}) {
            const QString path = dir.filePath(base + '.' + QLatin1String(suffix));
            if (!plot->exportTo(path, error)) return false;
            if (written) *written << path;
        }
    }
    if (chainView) {
        const QString path = dir.filePath(QStringLiteral("chain-view.png"));
        if (!writePngAtomically(chainView->renderImage(QSize(1200, 360)), path, error))
            return false;
        if (written) *written << path;
    }
    return true;
}

}  // namespace chainlab::ui
