#!/usr/bin/env bash
# The main job on the demo world: install, build, check and print it.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
world=worlds/animated_lights.wrl
echo "== vrml check $world"
./build/vrml check "$world" && echo "valid"
echo "== vrml print $world"
./build/vrml print "$world"
