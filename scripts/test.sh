#!/usr/bin/env bash
# Sets up (Debian packages, the glTF validator), builds motex and runs the whole test suite.
#   scripts/test.sh             the normal build in build/
#   scripts/test.sh --sanitize  also the ASan+UBSan (+LeakSanitizer) build in build-asan/, same tests
#   scripts/test.sh --ci        both, then every fuzz target for 60 s (scripts/fuzz.sh): what CI runs
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"
mode="${1:-}"
case "$mode" in ''|--sanitize|--ci) ;; *) echo "test.sh: unknown option '$mode' (--sanitize, --ci)" >&2; exit 2 ;; esac

started=$(date +%s)
phase() { echo "== $1 ($(( $(date +%s) - started )) s so far) =="; }

# Without a display, one virtual X server (Xvfb) for the whole run: the app tests open their
# windows on it. Otherwise each app run starts its own with xvfb-run, whose clean-up of its
# temporary folder now and then fails under parallel tests and turns a pass into exit code 5.
start_virtual_display() {
    [ -z "${DISPLAY:-}" ] && command -v Xvfb >/dev/null 2>&1 || return 0
    local number_file
    number_file="$(mktemp)"
    Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$number_file" 2>/dev/null &
    local xvfb_pid=$!
    trap "kill $xvfb_pid 2>/dev/null; rm -f '$number_file'" EXIT
    for _ in $(seq 100); do  # Xvfb writes the display's number once it accepts clients
        grep -q '^[0-9]' "$number_file" && break
        sleep 0.1
    done
    grep -q '^[0-9]' "$number_file" || { echo "test.sh: Xvfb did not start; the app tests use xvfb-run" >&2; return 0; }
    export DISPLAY=":$(head -n1 "$number_file")"
    echo "test.sh: the app tests run on the virtual display $DISPLAY"
}

build_and_test() {
    local dir="$1"; shift
    cmake -S "$here" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
    cmake --build "$dir" -j "$jobs"
    (cd "$dir" && ctest --output-on-failure -j "$jobs")
}

# Setup once for the whole run (it installs Xvfb, so it comes before the display); the
# sanitizer phase needs nothing more than the packages and the validator of the first.
bash "$here/scripts/setup.sh" "$here/build"
start_virtual_display

phase "formatting"
bash "$here/scripts/check_format.sh"

phase "normal build and tests"
build_and_test "$here/build"
if [ -n "$mode" ]; then
    phase "ASan + UBSan + LeakSanitizer build and tests"
    # One validator for both trees (setup.sh would fetch a second copy from npm).
    mkdir -p "$here/build-asan"
    [ -e "$here/build-asan/gltf-validator" ] || ln -s "$here/build/gltf-validator" "$here/build-asan/gltf-validator"
    # No benchmarks: they time code, and instrumented code times nothing useful.
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        build_and_test "$here/build-asan" -DMOTEX_SANITIZE=ON -DMOTEX_BUILD_BENCH=OFF
fi
if [ "$mode" = "--ci" ]; then
    phase "fuzzing, 60 s per target"
    bash "$here/scripts/fuzz.sh" 60
fi
phase "done"
