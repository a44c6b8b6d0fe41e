#!/usr/bin/env bash
# Sets up, builds and opens the motex app on the bundled default clip (assets/walk.bvh).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh" "$here/build"
cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$here/build" -j "$(nproc 2>/dev/null || echo 2)" --target motex motex-cli
exec "$here/build/app/motex" "$@"
