// Frame time of the chain view's windowless hosts at 1280×360: scene geometry, then
// the full render (GL draw, text overlay, read-back into a QImage). Not a test: run it by hand,
//   build/<preset>/tests/chainview/chainview_bench [frames] [egl|osmesa]
#include <QElapsedTimer>
#include <QGuiApplication>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "ChainOverlay.hpp"
#include "ChainScene.hpp"
#include "GoldenStates.hpp"
#include "OffscreenGlHost.hpp"

using namespace chainlab::ui;

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
    const OffscreenApi api =
        argc > 2 && std::string(argv[2]) == "osmesa" ? OffscreenApi::OSMesa : OffscreenApi::Egl;
    const auto made = makeOffscreenHost(api);
    if (!made) {
        std::fprintf(stderr, "%s host not in this build\n", qPrintable(offscreenApiName(api)));
        return 1;
    }
    OffscreenGlHost& host = *made;
    if (!host.ensure()) {
        std::fprintf(stderr, "%s: %s\n", qPrintable(offscreenApiName(api)),
                     qPrintable(host.error()));
        return 1;
    }
    std::printf("%s host (%s): %s | %s\n", qPrintable(offscreenApiName(api)),
                qPrintable(host.contextInfo()), qPrintable(host.glVersion()),
                qPrintable(host.glRenderer()));
    const QSize size(1280, 360);
    for (int n : {10, 1000}) {
        std::vector<double> a, phi;
        for (int i = 1; i <= n; ++i) {
            a.push_back(0.4 * std::exp(-3.0 * i / n) + 1e-3);
            phi.push_back(0.3 * i);
        }
        auto frameAt = [&](int k) { return golden::harmonicFrame(0.05 * k, 0.5, 2.074, a, phi); };
        for (int k = 0; k < 5; ++k) host.render(buildChainGeometry(frameAt(k), a, {}, size), size);
        double sceneMs = 0.0, overlayMs = 0.0, totalMs = 0.0, cpuMs = 0.0;
        QElapsedTimer clock;
        for (int k = 0; k < frames; ++k) {
            const ChainFrame f = frameAt(k);
            std::vector<double> amplitude{0.5};
            amplitude.insert(amplitude.end(), a.begin(), a.end());
            clock.start();
            const std::clock_t cpu0 = std::clock();
            const ChainGeometry g = buildChainGeometry(f, amplitude, SceneStyle{}, QSizeF(size));
            const double t1 = static_cast<double>(clock.nsecsElapsed()) / 1e6;
            const QImage image = host.render(g, size);
            totalMs += static_cast<double>(clock.nsecsElapsed()) / 1e6;
            cpuMs += 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
            sceneMs += t1;
            clock.start();
            const QImage overlay = paintChainOverlay(g, size, 1.0);
            overlayMs += static_cast<double>(clock.nsecsElapsed()) / 1e6;
            if (image.isNull()) return 1;
        }
        // CPU time counts llvmpipe's threads too; it is the number to trust on a busy machine.
        std::printf(
            "n = %4d: %.2f ms/frame wall (%.0f fps), %.2f ms CPU — scene %.3f ms, text "
            "overlay %.2f ms, the rest GL draw + read-back (%d frames)\n",
            n, totalMs / frames, 1000.0 * frames / totalMs, cpuMs / frames, sceneMs / frames,
            overlayMs / frames, frames);
    }
    return 0;
}
