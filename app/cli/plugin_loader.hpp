// The CLI's optional parts (figures through Qt, MPI) live in plugins loaded on first use, so a
// run that needs neither loads neither library set.
#pragma once

#include <string>

namespace chainlab::cli {

// The entry point `symbol` of the first loadable plugin among: the file named by the
// environment variable `overrideVariable` (tests), `fileName` next to the executable (the build
// tree), and `installedRelative` relative to the executable's directory (the installed
// layout). nullptr and the reason in `error` when none loads. The plugin stays loaded.
// `what` names the plugin in the error ("figure plugin").
void* loadPluginEntry(const char* what, const char* overrideVariable, const char* fileName,
                      const char* installedRelative, const char* symbol, std::string& error);

}  // namespace chainlab::cli
