#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted as .clang-format says, without changing any:
# prints the files clang-format would change and exits 1 if there are any.
#   scripts/check_format.sh   (run `clang-format -i FILE` on a file it lists to fix it)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
clang_format="${CLANG_FORMAT:-$(command -v clang-format || command -v clang-format-14 || true)}"
if [ -z "$clang_format" ]; then
    echo "check_format: clang-format not found (Debian package clang-format; or set CLANG_FORMAT)" >&2
    exit 2
fi

unformatted=()
while IFS= read -r -d '' file; do
    "$clang_format" --dry-run -Werror "$file" >/dev/null 2>&1 || unformatted+=("$file")
done < <(git ls-files -z '*.cpp' '*.h')

if [ "${#unformatted[@]}" -gt 0 ]; then
    printf '%s\n' "${unformatted[@]}"
    echo "check_format: ${#unformatted[@]} file(s) differ from .clang-format" >&2
    exit 1
fi
echo "check_format: every C++ file is formatted"
