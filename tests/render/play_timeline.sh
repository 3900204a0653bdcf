#!/usr/bin/env bash
# vrml play --timeline writes what vrml snap --timeline writes, byte for
# byte (the PNGs and snapshots.jsonl), and exits 0 once the timeline's
# last line is played (issue 10: play under Xvfb, its snapshots compared
# with snap's). Two worlds: the animated demo with navigation input
# (key, view, move), and a small world whose TouchSensor and PlaneSensor
# the pointer clicks and drags.
#   play_timeline.sh VRML_PLAY VRML_SNAP WORLDS_DIR
set -u
if [ -z "${PLAY_TEST_XVFB:-}" ]; then
  PLAY_TEST_XVFB=1 exec xvfb-run -a -s "-screen 0 1024x768x24" "$0" "$@"
fi
play=$1 snap=$2 worlds=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/play_env.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { # NAME WORLD TIMELINE SIZE
  local name=$1 world=$2 timeline=$3 size=$4
  "$snap" "$world" --size "$size" --timeline "$timeline" --out "$tmp/$name-snap" 2>"$tmp/$name-snap.err" \
    || { echo "FAIL: $name: snap exited $?"; cat "$tmp/$name-snap.err"; fail=$((fail + 1)); return; }
  "${play_env[@]}" "$play" "$world" --size "$size" --timeline "$timeline" --out "$tmp/$name-play" 2>"$tmp/$name-play.err"
  local rc=$?
  [ $rc = 0 ] || { echo "FAIL: $name: play exited $rc"; cat "$tmp/$name-play.err"; fail=$((fail + 1)); return; }
  local files=0
  for f in "$tmp/$name-snap"/*; do
    files=$((files + 1))
    cmp -s "$f" "$tmp/$name-play/$(basename "$f")" \
      || { echo "FAIL: $name: $(basename "$f") differs between play and snap"; fail=$((fail + 1)); }
  done
  [ "$(ls "$tmp/$name-play" | wc -l)" = "$files" ] || { echo "FAIL: $name: play wrote other files"; fail=$((fail + 1)); }
  echo "$name: $files files compared"
}

cat >"$tmp/demo.txt" <<'TL'
0 snap
0.45 snap
1 key Left
1 key W
1.05 snap
1.5 view 0 2 8 0 1 0 0.2
1.5 snap
2.3 move 0 2 6
2.35 snap
TL
check demo "$worlds/animated_lights.wrl" "$tmp/demo.txt" 320x240

# at 320x240 the box is at pixel (102, 120), the sphere at (218, 120)
cp "$here/play_sensors.wrl" "$tmp/sensors.wrl"
cat >"$tmp/sensors.txt" <<'TL'
0 snap
0.2 pointer 102 120
0.3 press
0.4 release
0.9 snap
1 pointer 218 120
1.1 press
1.2 pointer 248 100
1.3 snap
1.4 release
2 key Left
2.5 snap
TL
check sensors "$tmp/sensors.wrl" "$tmp/sensors.txt" 320x240
# the click and the drag did something: the fade ran, the sphere moved
grep -q '"t":0.9,.*"Paint.diffuseColor":\[1,0,1\]' "$tmp/sensors-play/snapshots.jsonl" \
  || { echo "FAIL: the click did not start the fade"; fail=$((fail + 1)); }
grep -q '"t":1.3,.*"Mover.translation":\[0.9' "$tmp/sensors-play/snapshots.jsonl" \
  || { echo "FAIL: the drag did not move the sphere"; fail=$((fail + 1)); }

# a timeline without snapshots needs no --out, and ends the run
printf '0.3 pointer 10 10\n0.5 key H\n' >"$tmp/plain.txt"
"${play_env[@]}" "$play" "$worlds/animated_lights.wrl" --timeline "$tmp/plain.txt" --step 0.25 \
  || { echo "FAIL: a timeline without snapshots: play exited $?"; fail=$((fail + 1)); }

echo "play_timeline: $fail failed"
(( fail == 0 ))
