#!/bin/sh
# The player's frame time (bench_play) under Xvfb, on the animated demo
# world and on the 10,000-shape world of gen_worlds: builds Release into
# build-bench, writes the generated worlds to a temporary folder (never
# into the repository). Usage: bench/play.sh [FRAMES]   (default 100)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
frames=${1:-100}
out=${BENCH_DIR:-/tmp/vrml-bench}

cmake -S "$root" -B "$root/build-bench" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build-bench" -j2 --target gen_worlds bench_play >/dev/null

mkdir -p "$out"
[ -f "$out/transforms.wrl" ] || "$root/build-bench/bench/gen_worlds" "$out/big_ifs.wrl" "$out/transforms.wrl"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
xvfb-run -a -s "-screen 0 1024x768x24" "$root/build-bench/bench/bench_play" --frames "$frames" \
    "$root/worlds/animated_lights.wrl" "$out/transforms.wrl"
