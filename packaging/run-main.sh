#!/usr/bin/env bash
# The README's main job: the GUI on a display, otherwise the CLI reproducing the paper's
# anti-phase example (Fig. 6b) and printing its summary.
set -euo pipefail
build=${CHAINLAB_BUILD_DIR:-$(dirname "$0")/../build/release}
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -x "$build/app/gui/chainlab" ]]; then
  exec "$build/app/gui/chainlab" --preset demo-antiphase
fi
exec "$build/app/chainlab-cli" simulate --preset fig6b
