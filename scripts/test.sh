#!/usr/bin/env bash
# Sets up (Debian packages, the glTF validator), builds motex and runs the whole test suite.
#   scripts/test.sh             the normal build in build/
#   scripts/test.sh --sanitize  also the ASan+UBSan build in build-asan/, same tests
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"

build_and_test() {
    local dir="$1"; shift
    bash "$here/scripts/setup.sh" "$dir"
    cmake -S "$here" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
    cmake --build "$dir" -j "$jobs"
    (cd "$dir" && ctest --output-on-failure -j "$jobs")
}

build_and_test "$here/build"
if [ "${1:-}" = "--sanitize" ]; then
    echo "== ASan + UBSan build =="
    # Mesa's llvmpipe keeps a few bytes past exit; the app's own leaks show in core and test runs.
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        build_and_test "$here/build-asan" -DMOTEX_SANITIZE=ON
fi
