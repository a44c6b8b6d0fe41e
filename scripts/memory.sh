#!/usr/bin/env bash
# Memory under load (issue 5): peak memory of motex-cli batch over 200 synthesized clips, and
# of load / analyze / synthesize on a 1-hour (and a 15-minute) 120 fps walk.
#   bash scripts/memory.sh [BUILD_DIR] [SCRATCH_DIR]
# BUILD_DIR (default build) must hold app/cli/motex-cli and tests/bench/bench_memory.
# Everything is written under SCRATCH_DIR (default BUILD_DIR/memory-scratch), never the repo.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$here/build}" && pwd)"
scratch="${2:-$build/memory-scratch}"
cli="$build/app/cli/motex-cli"
bench="$build/tests/bench/bench_memory"
mocap="$here/../shared/mocap"
mkdir -p "$scratch"

# Peak RSS (MB), CPU time (user + system: wall time means little on a shared machine) and
# wall time of one command, its output kept in a log.
measure() {
    local label="$1"; shift
    /usr/bin/time -f "%M %U %S %e" -o "$scratch/time.txt" "$@" >"$scratch/$label.log" 2>&1 || {
        echo "$label: failed (see $scratch/$label.log)"; return 0; }
    read -r kb user system wall <"$scratch/time.txt"
    printf '%-24s peak %8.1f MB  cpu %7.1f s  wall %7.1f s\n' "$label" "$(echo "$kb / 1024" | bc -l)" \
        "$(echo "$user + $system" | bc -l)" "$wall"
}

echo "== batch: 200 synthesized clips (the real walks, repeated through links) =="
clips="$scratch/batch-clips"
rm -rf "$clips" "$scratch/batch-out"
mkdir -p "$clips"
walks=(cmu-bvh/motion-viewer/07_01.bvh cmu-bvh/motion-viewer/07_03.bvh cmu-bvh/motion-viewer/07_05.bvh
       cmu-bvh/pybvh/cmu_12_01_walk.bvh bvh-dialects/bandai-namco/dataset-1_walk_normal_001.bvh
       bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh cmu-bvh/motion-viewer/09_06.bvh
       cmu-bvh/motion-viewer/02_03.bvh)
for i in $(seq 0 199); do
    ln -s "$mocap/${walks[$((i % ${#walks[@]}))]}" "$clips/$(printf '%03d' "$i")_$(basename "${walks[$((i % ${#walks[@]}))]}")"
done
measure batch-200 "$cli" batch "$clips" --method patch --seconds 10 --out-dir "$scratch/batch-out" \
    --report-csv "$scratch/batch.csv"
# Columns: ... rss_mb (11), peak_rss_mb (12).
awk -F, 'NR > 1 { n++; rss[n] = $11; peak[n] = $12 }
    END {
        for (i = 1; i <= 10; i++) { first += rss[i]; last += rss[n - 10 + i] }
        printf "VmRSS after clips 1-10: mean %.1f MB; after clips %d-%d: mean %.1f MB; VmHWM after clip 10 %.1f MB, after clip %d %.1f MB\n",
               first / 10, n - 9, n, last / 10, peak[10], n, peak[n]
    }' "$scratch/batch.csv"
echo "failed clips: $(awk -F, 'NR > 1 && $2 != "ok"' "$scratch/batch.csv" | wc -l)"

for minutes in 15 60; do
    long="$scratch/walk-${minutes}min.bvh"
    echo "== a ${minutes}-minute 120 fps walk =="
    [ -f "$long" ] || "$bench" long-walk "$long" --minutes "$minutes"
    echo "file: $(du -m "$long" | cut -f1) MB"
    measure "info-${minutes}min" "$cli" info "$long"
    measure "analyze-${minutes}min" "$cli" analyze "$long"
    measure "synth-patch-${minutes}min" "$cli" synth "$long" --method patch --seconds 60 -o "$scratch/patch-${minutes}.bvh"
    measure "synth-tile-${minutes}min" "$cli" synth "$long" --method tile --seconds 60 -o "$scratch/tile-${minutes}.bvh"
    measure "synth-pixel-${minutes}min" "$cli" synth "$long" --method pixel --frames 240 -o "$scratch/pixel-${minutes}.bvh"
done
