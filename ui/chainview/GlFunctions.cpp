#include "GlFunctions.hpp"

namespace chainlab::ui {

bool GlFunctions::load(const GlLoader& loader, std::string* missing) {
    bool ok = true;
    // reinterpret_cast between function pointer types is how every GL loader works.
#define CHAINLAB_GL_LOAD(fn, type)                                  \
    fn = reinterpret_cast<type>(loader(#fn));                       \
    if (fn == nullptr) {                                            \
        ok = false;                                                 \
        if (missing != nullptr) *missing += std::string(#fn) + " "; \
    }
    CHAINLAB_GL_FUNCTIONS(CHAINLAB_GL_LOAD)
#undef CHAINLAB_GL_LOAD
    return ok;
}

}  // namespace chainlab::ui
