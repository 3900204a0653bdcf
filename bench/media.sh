#!/bin/sh
# Media benchmarks (issue 12): builds Release into build-bench, makes a
# 10 s 320x240 MPEG-1 movie with ffmpeg in a temporary folder, and runs
# bench_media on it and bench_text. Usage: bench/media.sh [RUNS] (default 5)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cmake -S "$root" -B "$root/build-bench" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build-bench" -j2 --target bench_media bench_text vrml_movie_ffmpeg vrml_sound_sndfile >/dev/null
ffmpeg -v error -y -f lavfi -i testsrc=size=320x240:rate=25:duration=10 -c:v mpeg1video -q:v 4 -f mpeg "$out/movie.mpg"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
"$root/build-bench/bench/bench_media" "$out/movie.mpg" 60 "$runs"
"$root/build-bench/bench/bench_text" $((runs * 2 - 1))
