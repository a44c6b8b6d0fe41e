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

# One clang-format for all files (one process per file took minutes); each difference is
# reported as "FILE:LINE:COL: error: code should be clang-formatted".
report="$(git ls-files -z '*.cpp' '*.h' | xargs -0 "$clang_format" --dry-run -Werror 2>&1 || true)"
unformatted="$(printf '%s\n' "$report" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*/\1/p' | sort -u)"
if [ -n "$unformatted" ]; then
    printf '%s\n' "$unformatted"
    echo "check_format: $(printf '%s\n' "$unformatted" | wc -l) file(s) differ from .clang-format" >&2
    exit 1
fi
if printf '%s\n' "$report" | grep -q .; then
    printf '%s\n' "$report" >&2
    echo "check_format: clang-format failed" >&2
    exit 1
fi
echo "check_format: every C++ file is formatted"
