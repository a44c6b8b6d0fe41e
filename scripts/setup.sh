#!/usr/bin/env bash
# Installs every Debian package motex needs to build, test and run, and the glTF validator
# into the build tree. Idempotent and quiet: when nothing is missing it runs neither apt-get
# nor npm and prints nothing.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${1:-$here/build}"

packages=(
  build-essential cmake pkg-config git
  libglfw3-dev libglm-dev libimgui-dev libeigen3-dev libtinygltf-dev
  catch2 nlohmann-json3-dev libstb-dev libcli11-dev libfmt-dev
  libfast-float-dev libbenchmark-dev
  libgl-dev libgl1-mesa-dri xvfb xauth
  assimp-testmodels ccache fonts-dejavu-core
  clang-14 libclang-rt-14-dev clang-format
  parallel
  bc time  # scripts/memory.sh: its arithmetic and /usr/bin/time -v
)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The glTF validator (below) runs on Node.js and is installed with npm, which is needed only
# while the validator is missing. Node.js may come from another repository that bundles npm;
# only ask Debian when absent.
validator_dir="$build_dir/gltf-validator"
validator_present() { [ -f "$validator_dir/node_modules/gltf-validator/package.json" ]; }
command -v node >/dev/null 2>&1 || missing+=(nodejs)
validator_present || command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The Khronos glTF-Validator (npm package gltf-validator) lives in the build tree so the
# tests can run it on every exported file without touching the system.
if ! validator_present; then
  echo "setup: installing the glTF validator into $validator_dir"
  mkdir -p "$validator_dir"
  (cd "$validator_dir" && npm init -y >/dev/null && npm install --no-audit --no-fund --silent gltf-validator@2.0.0-dev.3.10)
fi
