#!/bin/sh
# Parse benchmark: builds Release into build-bench, writes the generated
# worlds to a temporary folder (never into the repository) and runs
# bench_parse on each. Usage: bench/run.sh [RUNS]   (default 5)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-5}
out=${BENCH_DIR:-/tmp/vrml-bench}

cmake -S "$root" -B "$root/build-bench" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build-bench" -j2 --target gen_worlds bench_parse >/dev/null

mkdir -p "$out"
"$root/build-bench/bench/gen_worlds" "$out/big_ifs.wrl" "$out/transforms.wrl"

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
for w in big_ifs transforms; do
    echo
    "$root/build-bench/bench/bench_parse" "$out/$w.wrl" "$runs"
done
