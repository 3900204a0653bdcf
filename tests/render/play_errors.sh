#!/usr/bin/env bash
# The player's refusals: no display (exit 1, "cannot open a window"), each
# bad flag (exit 2, a message naming it), a bad world or timeline (exit
# 1); `vrml play` runs vrml-play; vrml-play links no OSMesa (DESIGN 7:
# OSMesa and libGL in one process give black frames).
#   play_errors.sh VRML VRML_PLAY WORLD
set -u
vrml=$1 play=$2 world=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() { # STATUS PATTERN COMMAND...: the status, and PATTERN in stderr
  local want=$1 pattern=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" != "$want" ] || ! grep -q -- "$pattern" "$tmp/err"; then
    echo "FAIL: $* -> $rc (want $want and '$pattern'):"
    cat "$tmp/err"
    fail=$((fail + 1))
  fi
}
if ldd "$play" | grep -qi osmesa; then
  echo "FAIL: vrml-play links OSMesa"
  fail=$((fail + 1))
fi
ldd "$play" | grep -q 'libglfw' || { echo "FAIL: vrml-play does not link GLFW"; fail=$((fail + 1)); }
ldd "$vrml" | grep -Eqi 'libglfw|libGL|OSMesa|OpenImageIO' && { echo "FAIL: vrml links GL or images"; fail=$((fail + 1)); }

expect 1 'vrml play: cannot open a window: ' env -u DISPLAY -u WAYLAND_DISPLAY "$play" "$world"
expect 1 'vrml play: cannot open a window: ' env -u WAYLAND_DISPLAY DISPLAY=:9876 "$play" "$world"
expect 2 'usage: vrml play WORLD' "$vrml" play
expect 2 "unknown option '--aa'" "$play" "$world" --aa
expect 2 'one world only' "$play" "$world" "$world"
expect 2 "--size wants WxH (1-8192), found '640'" "$play" "$world" --size 640
expect 2 "--size wants WxH (1-8192), found '0x480'" "$play" "$world" --size 0x480
expect 2 "--size wants WxH (1-8192), found '640x480x'" "$play" "$world" --size 640x480x
expect 2 '--size needs a value' "$play" "$world" --size
expect 2 '--record needs a value' "$play" "$world" --record
expect 2 "--step wants seconds > 0, found '0'" "$play" "$world" --timeline x --step 0
expect 2 "--step wants seconds > 0, found 'nan'" "$play" "$world" --timeline x --step nan
expect 2 '--step goes with --timeline' "$play" "$world" --step 0.1
expect 2 '--out goes with --timeline' "$play" "$world" --out "$tmp/o"
expect 2 'with --timeline the input is the timeline' "$play" "$world" --timeline x --record "$tmp/r"
expect 2 "--script-timeout wants seconds > 0, found '0'" "$play" "$world" --script-timeout 0
expect 2 "--script-memory wants megabytes" "$play" "$world" --script-memory 0
printf '#VRML V2.0 utf8\nShape { geometry Box { size 1 } \n' >"$tmp/bad.wrl"
expect 1 'bad.wrl:' env -u DISPLAY "$play" "$tmp/bad.wrl"
expect 1 'no Viewpoint named' env -u DISPLAY "$play" "$world" --viewpoint NoSuchView
printf '0 snap\n0.5 pointer 1\n' >"$tmp/bad.txt"
expect 1 'bad.txt:2: error: ' env -u DISPLAY "$play" "$world" --timeline "$tmp/bad.txt" --out "$tmp/o"
printf '0 snap\n' >"$tmp/snap.txt"
expect 2 "has 'AT snap' lines: give --out DIR" env -u DISPLAY "$play" "$world" --timeline "$tmp/snap.txt"
expect 1 "cannot write '$tmp/no/such/folder/r.txt'" env -u DISPLAY "$play" "$world" --record "$tmp/no/such/folder/r.txt"
echo "play_errors: $fail failed"
(( fail == 0 ))
