#!/usr/bin/env bash
# The main job on the demo world: install, build, check it, print the
# start of its trace, and render it to a folder of PNGs plus the state
# log (vrml snap, headless), then say where one of the images is.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
world=worlds/animated_lights.wrl
echo "== vrml check $world"
./build/vrml check "$world" && echo "valid"
echo "== vrml trace $world --until 0.2 --step 0.1"
./build/vrml trace "$world" --until 0.2 --step 0.1
echo "== vrml trace worlds/script_orbit.wrl --until 0.1 (a world a Script animates)"
./build/vrml trace worlds/script_orbit.wrl --until 0.1 --step 0.1
echo "== vrml snap $world --every 0.5 --until 4 --out shots/"
./build/vrml snap "$world" --every 0.5 --until 4 --out shots
ls shots
echo "== one of them: shots/0002.png (t = 1 s); its log line:"
sed -n 3p shots/snapshots.jsonl | cut -c1-300
