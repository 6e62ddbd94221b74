#include "OffscreenGlHost.hpp"

#include <thread>

#include "BackgroundPriority.hpp"
#include "EglHost.hpp"
#ifdef CHAINLAB_HAVE_OSMESA
#include "OSMesaHost.hpp"
#endif

namespace chainlab::ui {

QString offscreenApiName(OffscreenApi api) {
    return api == OffscreenApi::Egl ? QStringLiteral("EGL") : QStringLiteral("OSMesa");
}

std::vector<OffscreenApi> builtOffscreenApis() {
#ifdef CHAINLAB_HAVE_OSMESA
    return {OffscreenApi::Egl, OffscreenApi::OSMesa};
#else
    return {OffscreenApi::Egl};
#endif
}

std::unique_ptr<OffscreenGlHost> makeOffscreenHost(OffscreenApi api) {
    switch (api) {
        case OffscreenApi::Egl:
            return std::make_unique<EglHost>();
        case OffscreenApi::OSMesa:
#ifdef CHAINLAB_HAVE_OSMESA
            return std::make_unique<OSMesaHost>();
#else
            return nullptr;
#endif
    }
    return nullptr;
}

OffscreenApi preferredOffscreenApi() {
    static const OffscreenApi preferred = [] {
        // Probed on a thread at the renderer's priority: a software GL starts its rasteriser
        // threads when the first display opens, and they keep the priority of the thread that
        // opened it (the GUI thread's, else, which they then take the core from).
        OffscreenApi found = OffscreenApi::Egl;
        std::thread probe([&found] {
            lowerThreadPriority(BackgroundWork::Render);
            for (const OffscreenApi api : builtOffscreenApis()) {
                if (makeOffscreenHost(api)->ensure()) {
                    found = api;
                    return;
                }
            }
        });
        probe.join();
        return found;
    }();
    return preferred;
}

}  // namespace chainlab::ui
