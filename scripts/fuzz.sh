#!/usr/bin/env bash
# Fuzzes every parser with libFuzzer (issue 5): configures a Clang build with
# -DMOTEX_FUZZ=ON in build-fuzz/, builds the targets of tests/fuzz/, runs each for SECONDS
# and prints one line per target: executions, exec/s, coverage and findings.
#
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]     (SECONDS defaults to 60; targets to all)
#
# Seeds: tests/fuzz/corpus/<target>/ (hand-made), the fixtures of tests/data/ and the real
# files of ../shared/mocap (linked, never copied). What libFuzzer adds goes to
# build-fuzz/fuzz-run/<target>/corpus/ and is reused by the next run. A finding (crash,
# sanitizer report, leak, hang above 1 s, more than 2048 MB) leaves its input in
# build-fuzz/fuzz-run/<target>/ (crash-*, leak-*, timeout-*, oom-*), with libFuzzer's log
# beside it, and the script exits 1.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
[ "$#" -gt 0 ] && shift
all_targets=(fuzz_bvh fuzz_asf fuzz_amc fuzz_gltf fuzz_project fuzz_numbers)
targets=("$@")
[ "${#targets[@]}" -eq 0 ] && targets=("${all_targets[@]}")
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac

build="$here/build-fuzz"
mocap="${MOTEX_MOCAP_DIR:-$here/../shared/mocap}"
run_root="$build/fuzz-run"
jobs="${MOTEX_FUZZ_JOBS:-2}"

for t in "${targets[@]}"; do
  case " ${all_targets[*]} " in *" $t "*) ;; *) echo "fuzz.sh: unknown target '$t' (${all_targets[*]})" >&2; exit 2 ;; esac
done

started=$(date +%s)
export CCACHE_BASEDIR="$here"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DMOTEX_FUZZ=ON -DMOTEX_BUILD_APP=OFF -DMOTEX_MOCAP_DIR="$mocap" >/dev/null
make -C "$build" -j"$jobs" "${targets[@]}" >"$build/fuzz-build.log" 2>&1 || { tail -40 "$build/fuzz-build.log"; exit 1; }
built=$(date +%s)

# What each target reads: file patterns under ../shared/mocap, the tests/data folder of
# hand-made fixtures, the dictionary, and the longest input libFuzzer makes.
real_patterns() {
  case "$1" in
    fuzz_bvh) echo "*.bvh" ;;
    fuzz_asf) echo "*.asf" ;;
    fuzz_amc) echo "07_*.amc" ;;  # the target's skeleton is subject 07's
    fuzz_gltf) echo "*.gltf *.glb" ;;
    *) echo "" ;;
  esac
}
fixture_dir() {
  case "$1" in
    fuzz_bvh) echo "$here/tests/data/bvh" ;;
    fuzz_asf) echo "$here/tests/data/asf" ;;
    fuzz_gltf) echo "$here/tests/data/gltf" ;;
    *) echo "" ;;
  esac
}
dictionary() {
  case "$1" in
    fuzz_bvh) echo "$here/tests/fuzz/bvh.dict" ;;
    fuzz_asf) echo "$here/tests/fuzz/asf.dict" ;;
    fuzz_amc) echo "$here/tests/fuzz/amc.dict" ;;
    fuzz_gltf|fuzz_project) echo "$here/tests/fuzz/json.dict" ;;
    *) echo "" ;;
  esac
}
max_len() {
  case "$1" in
    fuzz_gltf) echo 131072 ;;  # the small real samples whole; the two Cesium men are cut (fast to refuse)
    fuzz_bvh|fuzz_amc) echo 65536 ;;
    fuzz_numbers) echo 256 ;;
    *) echo 16384 ;;
  esac
}

# The real files as symbolic links in one folder per target, so libFuzzer reads them in place.
link_real_seeds() {
  local target="$1" dir="$2" pattern f
  rm -rf "$dir"
  mkdir -p "$dir"
  for pattern in $(real_patterns "$target"); do
    while IFS= read -r f; do
      ln -sf "$f" "$dir/$(echo "${f#"$mocap"/}" | tr '/' '_')"
    done < <(find "$mocap" -name "$pattern" -type f 2>/dev/null | sort)
  done
}

# Last "cov: N ft: M" that libFuzzer printed, and the stat:: lines of -print_final_stats.
field() { grep -o "$2: *[0-9]*" "$1" | tail -1 | awk '{print $2}'; }

status=0
rows=()
for target in "${targets[@]}"; do
  work="$run_root/$target"
  mkdir -p "$work/corpus"
  rm -f "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* "$work"/slow-unit-*
  link_real_seeds "$target" "$work/real"
  corpora=("$work/corpus" "$here/tests/fuzz/corpus/${target#fuzz_}" "$work/real")
  fixtures="$(fixture_dir "$target")"
  [ -n "$fixtures" ] && corpora+=("$fixtures")
  options=(-max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -max_len="$(max_len "$target")"
           -print_final_stats=1 -artifact_prefix="$work/")
  dict="$(dictionary "$target")"
  [ -n "$dict" ] && options+=(-dict="$dict")
  log="$work/fuzz.log"
  echo "fuzz.sh: $target for ${seconds}s (log: $log)" >&2
  set +e
  MOTEX_FUZZ_GLTF_DIR="$mocap/gltf/glTF-Blender-IO" UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/$target" "${options[@]}" "${corpora[@]}" >"$log" 2>&1
  code=$?
  set -e
  runs=$(field "$log" "stat::number_of_executed_units")
  rate=$(field "$log" "stat::average_exec_per_sec")
  cov=$(field "$log" "cov")
  ft=$(field "$log" "ft")
  findings=$(find "$work" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  if [ "$code" -ne 0 ] && [ "$findings" -eq 0 ]; then findings=1; fi  # died without an artifact: still a finding
  [ "$findings" -gt 0 ] && status=1
  rows+=("$(printf '%-13s %12s %8s %7s %7s %9s' "$target" "${runs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$findings")")
  if [ "$findings" -gt 0 ]; then
    grep -m1 -E "ERROR: |SUMMARY: |fuzz: contract broken" "$log" >&2 || tail -5 "$log" >&2
    find "$work" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) -exec echo "  input: {}" \; >&2
  fi
done
finished=$(date +%s)

printf '%-13s %12s %8s %7s %7s %9s\n' target executions exec/s cov ft findings
printf '%s\n' "${rows[@]}"
echo "build $((built - started)) s, fuzzing $((finished - built)) s, total $((finished - started)) s"
exit "$status"
