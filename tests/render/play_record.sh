#!/usr/bin/env bash
# The player driven as a user drives it (xdotool under Xvfb): a click on
# a TouchSensor, a drag of a PlaneSensor, a navigation drag, keys, F12,
# a resize, Esc. --record writes it all as a timeline; replayed, play and
# snap give the same bytes, and trace shows the sensors' events.
#   play_record.sh VRML_PLAY VRML_SNAP VRML
# Exits 77 (skipped) without xdotool.
set -u
command -v xdotool >/dev/null || { echo "play_record: no xdotool: skipped"; exit 77; }
if [ -z "${PLAY_TEST_XVFB:-}" ]; then
  PLAY_TEST_XVFB=1 exec xvfb-run -a -s "-screen 0 1024x768x24" "$0" "$@"
fi
play=$1 snap=$2 vrml=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/play_env.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fail=0
# at 320x240 the box is at pixel (102, 120), the sphere at (218, 120)
cp "$here/play_sensors.wrl" sensors.wrl

"${play_env[@]}" "$play" sensors.wrl --size 320x240 --record session.txt 2>play.err &
pid=$!
wid=$(timeout 20 xdotool search --sync --onlyvisible --name "vrml play" | head -1)
if [ -z "$wid" ]; then
  echo "FAIL: no player window"; cat play.err; kill "$pid"; exit 1
fi
pause() { sleep 0.25; }
pause
xdotool mousemove --window "$wid" 102 120; pause
xdotool mousedown 1; pause; xdotool mouseup 1; pause            # the box: touchTime
xdotool mousemove --window "$wid" 218 120; pause
xdotool mousedown 1; pause
xdotool mousemove --window "$wid" 248 100; pause
xdotool mouseup 1; pause                                           # the sphere dragged
xdotool mousemove --window "$wid" 160 30; pause
xdotool mousedown 1; pause
xdotool mousemove --window "$wid" 200 40; pause
xdotool mouseup 1; pause                                           # nothing there: EXAMINE turns
xdotool key Left; pause
xdotool keydown w; sleep 0.35; xdotool keyup w; pause
xdotool key F12; pause
xdotool windowsize "$wid" 400 300; pause
xdotool key F12; pause
xdotool key Escape
wait "$pid"
rc=$?
[ $rc = 0 ] || { echo "FAIL: play exited $rc after Esc"; cat play.err; fail=$((fail + 1)); }

for kind in pointer press release view key snap; do
  grep -Eq "^[0-9.e+-]+ $kind( |$)" session.txt || { echo "FAIL: no '$kind' line recorded"; fail=$((fail + 1)); }
done
[ "$(grep -c ' key W$' session.txt)" -ge 3 ] || { echo "FAIL: a held W sent fewer than 3 key lines"; fail=$((fail + 1)); }
grep -q '^# the window is 400x300' session.txt || { echo "FAIL: the resize is not noted"; fail=$((fail + 1)); }
# F12: vrml-shot-0000.png at 320x240, vrml-shot-0001.png at 400x300 (the PNG header's size)
size() { od -An -tu1 -j16 -N8 "$1" | awk '{ print $3 * 256 + $4 "x" $7 * 256 + $8 }'; }
[ -f vrml-shot-0000.png ] && [ "$(size vrml-shot-0000.png)" = 320x240 ] \
  || { echo "FAIL: no 320x240 vrml-shot-0000.png"; fail=$((fail + 1)); }
[ -f vrml-shot-0001.png ] && [ "$(size vrml-shot-0001.png)" = 400x300 ] \
  || { echo "FAIL: no 400x300 vrml-shot-0001.png after the resize"; fail=$((fail + 1)); }

# the replay: play and snap agree byte for byte
"$snap" sensors.wrl --size 320x240 --timeline session.txt --out snap 2>snap.err \
  || { echo "FAIL: snap cannot replay the recording"; cat snap.err; fail=$((fail + 1)); }
"${play_env[@]}" "$play" sensors.wrl --size 320x240 --timeline session.txt --out play 2>replay.err \
  || { echo "FAIL: play cannot replay the recording"; cat replay.err; fail=$((fail + 1)); }
n=0
for f in snap/*; do
  n=$((n + 1))
  cmp -s "$f" "play/$(basename "$f")" || { echo "FAIL: replay: $(basename "$f") differs"; fail=$((fail + 1)); }
done
(( n >= 4 )) || { echo "FAIL: the replay wrote $n files"; fail=$((fail + 1)); }
# the first F12 (320x240, the fade long over) is the replay's first
# snapshot: the window's pixels are the headless ones (DESIGN 7)
cmp -s vrml-shot-0000.png snap/0000.png || { echo "FAIL: F12's image differs from the replay's"; fail=$((fail + 1)); }
# and the sensors saw the click and the drag
"$vrml" trace sensors.wrl --size 320x240 --timeline session.txt >trace.txt 2>trace.err \
  || { echo "FAIL: trace cannot replay the recording"; cat trace.err; fail=$((fail + 1)); }
grep -q ' Touch.touchTime Clock.set_startTime ' trace.txt || { echo "FAIL: no touchTime in the replay"; fail=$((fail + 1)); }
grep -q ' Drag.translation_changed Mover.set_translation ' trace.txt || { echo "FAIL: no drag in the replay"; fail=$((fail + 1)); }

# Q quits as Esc does
"${play_env[@]}" "$play" sensors.wrl --size 200x150 2>q.err &
pid=$!
wid=$(timeout 20 xdotool search --sync --onlyvisible --name "vrml play" | head -1)
sleep 0.3
xdotool mousemove --window "$wid" 50 50 key q
wait "$pid"
rc=$?
[ $rc = 0 ] || { echo "FAIL: play exited $rc after Q"; cat q.err; fail=$((fail + 1)); }

echo "play_record: $fail failed"
(( fail == 0 ))
