#!/bin/sh
# First frames (issue 15): whole-process wall time of `vrml-snap WORLD
# --at 0` for every corpus world, one at a time; prints the median, the
# worst and the ten slowest. Usage: bench/first_frames.sh [VRML_SNAP]
# (default build-bench/vrml-snap) [CORPUS] (default ../shared/corpus).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
snap=${1:-$root/build-bench/vrml-snap}
corpus=${2:-$root/../shared/corpus}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
find "$corpus" -type f \( -name '*.wrl' -o -name '*.wrl.gz' -o -name '*.wrz' \) | sort > "$out/worlds"
while read -r w; do
    start=$(date +%s.%N)
    "$snap" "$w" --at 0 --out "$out/shot" > /dev/null 2>&1 || true
    end=$(date +%s.%N)
    echo "$(echo "$end - $start" | bc) $w"
done < "$out/worlds" > "$out/times"
n=$(wc -l < "$out/times")
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "$n worlds, vrml-snap WORLD --at 0 (whole process, wall time)"
sort -n "$out/times" | awk -v n="$n" '{ t[NR] = $1 } END {
    m = n % 2 ? t[(n + 1) / 2] : (t[n / 2] + t[n / 2 + 1]) / 2
    printf "median %.3f s, worst %.3f s, over 1 s: %d\n", m, t[n], c } $1 > 1 { c++ }'
echo "slowest:"
sort -rn "$out/times" | head -10 | sed "s|$corpus/||" | awk '{ printf "  %.3f s  %s\n", $1, $2 }'
