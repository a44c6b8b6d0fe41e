#!/usr/bin/env bash
# Fails when a layer includes a layer above it (STYLE.md rule 1, DESIGN.md's layers):
#   core            nothing of render/ or app/
#   core/analysis   nothing of core/synth/ (synthesis builds on analysis, not the other way)
#   render          nothing of app/
#   app/model       nothing of ImGui, GLFW, OpenGL or render/ (it is tested without a window)
#   app/cli         nothing of ImGui, GLFW, OpenGL, render/ or the GUI app
# Each offending include is reported as file:line: include, so the message says what to move.
#   tests/check_layering.sh [source dir]   (ctest runs it as test_layering)
set -uo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
cd "$root" || { echo "check_layering: no source folder '$root'" >&2; exit 2; }

include='^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]'
gui='(imgui|GLFW/|GL/|GLES|glad/|OpenGL/|render/)'
violations=0

# check LAYER DESCRIPTION PATTERN: every include in LAYER matching PATTERN (an extended regular
# expression matched right after '#include <' or '#include "') is reported.
check() {
    local layer="$1" what="$2" pattern="$3"
    if [ ! -d "$layer" ]; then
        echo "check_layering: the layer folder '$layer' is missing (was it moved? update this script)" >&2
        violations=$((violations + 1))
        return
    fi
    local hits
    hits="$(grep -rnE --include='*.h' --include='*.cpp' "${include}${pattern}" "$layer")"
    [ -z "$hits" ] && return
    while IFS= read -r hit; do
        local file="${hit%%:*}" rest="${hit#*:}"
        local line="${rest%%:*}" text="${rest#*:}"
        text="$(echo "$text" | sed -E 's/^[[:space:]]+//')"
        echo "$file:$line: $what: $text"
        violations=$((violations + 1))
    done <<<"$hits"
}

check core "core includes render or app" '(render|app)/'
check core/analysis "core/analysis includes core/synth" 'core/synth/'
check render "render includes app" 'app/'
check app/model "app/model includes the GUI (ImGui, GLFW, OpenGL) or render" "$gui"
check app/cli "app/cli includes the GUI (ImGui, GLFW, OpenGL) or render" "$gui"
# app/cli may include its own headers as "app/cli/..." but nothing else of app/.
check app/cli "app/cli includes the GUI app" 'app/(model/|[A-Za-z0-9_]+\.h)'
if [ "$violations" -gt 0 ]; then
    echo "check_layering: $violations include(s) point up a layer" >&2
    exit 1
fi
echo "check_layering: every layer includes only what lies below it"
