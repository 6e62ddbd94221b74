#include "Exporter.hpp"

#include <QDir>
#include <algorithm>
#include <cmath>

#include "FigureExportDialog.hpp"
#include "PngFile.hpp"
#include "chainview/ChainView.hpp"
#include "plots/PlotBase.hpp"

namespace chainlab::ui {

QString chainViewSizeProblem(const FigureSize& size) {
    const auto side = [](const char* field, int pixels) {
        return pixels >= 1 && pixels <= kMaxChainViewPixels
                   ? QString()
                   : QStringLiteral("%1: %2 px, must be 1 to %3 px")
                         .arg(QLatin1String(field))
                         .arg(pixels)
                         .arg(kMaxChainViewPixels);
    };
    if (QString problem = side("width", size.width); !problem.isEmpty()) return problem;
    if (QString problem = side("height", size.height); !problem.isEmpty()) return problem;
    // The export dialog's resolutions.
    if (!(size.dpi >= FigureExportDialog::kMinDpi && size.dpi <= FigureExportDialog::kMaxDpi))
        return QStringLiteral("resolution: %1 dpi, must be %2 to %3 dpi")
            .arg(size.dpi)
            .arg(FigureExportDialog::kMinDpi)
            .arg(FigureExportDialog::kMaxDpi);
    return QString();
}

bool exportChainViewPng(ChainView& view, const QString& path, const FigureSize& size,
                        QString* error) {
    if (const QString problem = chainViewSizeProblem(size); !problem.isEmpty()) {
        if (error) *error = problem;
        return false;
    }
    const QImage image = view.renderImage(QSize(size.width, size.height), size.dpi);
    if (image.isNull()) {
        if (error)
            *error = QStringLiteral("the chain view could not be drawn at %1 × %2 px")
                         .arg(size.width)
                         .arg(size.height);
        return false;
    }
    return writePngAtomically(image, path, error);
}

bool exportFigures(const QString& directory, const std::vector<PlotBase*>& plots,
                   ChainView* chainView, QStringList* written, QString* error,
                   const FigureSize& size) {
    QDir dir(directory);
    if (!dir.exists() && !QDir().mkpath(directory)) {
        if (error) *error = QStringLiteral("cannot create %1").arg(directory);
        return false;
    }
    for (PlotBase* plot : plots) {
        const QString base = plot->title().toLower().replace(' ', '-').replace(QChar(0x2013), '-');
        for (const char* suffix : {"png", "pdf", "svg"}) {
            const QString path = dir.filePath(base + '.' + QLatin1String(suffix));
            if (!plot->exportTo(path, size, error)) return false;
            if (written) *written << path;
        }
    }
    if (chainView) {
        // The chosen width and resolution in the chain's own 10 : 3 shape (a plot's height
        // would leave most of the picture empty).
        FigureSize chain = size;
        chain.width = std::min(size.width, kMaxChainViewPixels);
        chain.height = std::max(1, static_cast<int>(std::lround(chain.width * 0.3)));
        const QString path = dir.filePath(QStringLiteral("chain-view.png"));
        if (!exportChainViewPng(*chainView, path, chain, error)) return false;
        if (written) *written << path;
    }
    return true;
}

}  // namespace chainlab::ui
