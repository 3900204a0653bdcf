#!/usr/bin/env bash
# The player's sound (issue 12): a looping tone heard through OpenAL at
# the gain 6.42 gives it, not OpenAL's distance model. OpenAL Soft's
# "wave" backend writes what it plays to a file, so the test hears it:
# a 441 Hz tone of amplitude 0.5 from a Sound 7 units away, between its
# ellipsoids of 2 and 12 (-10 dB: 0.5 * 10^-0.5 = 0.15811), unpanned.
# A world without Sound nodes never opens OpenAL.
#   play_sound.sh VRML_PLAY
# Exits 77 (skipped) without xdotool.
set -u
command -v xdotool >/dev/null || { echo "play_sound: no xdotool: skipped"; exit 77; }
if [ -z "${PLAY_TEST_XVFB:-}" ]; then
  PLAY_TEST_XVFB=1 exec xvfb-run -a -s "-screen 0 1024x768x24" "$0" "$@"
fi
play=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/play_env.sh"
tmp=$(mktemp -d)
ppid_=
trap '[ -n "$ppid_" ] && kill $ppid_ 2>/dev/null; rm -rf "$tmp"' EXIT
python3 - "$tmp/tone.wav" <<'P'
import math, struct, sys, wave
with wave.open(sys.argv[1], "wb") as w:
    w.setnchannels(1); w.setsampwidth(2); w.setframerate(44100)
    w.writeframes(b"".join(struct.pack("<h", round(16384 * math.sin(2 * math.pi * 441 * k / 44100))) for k in range(44100)))
P
cat >"$tmp/tone.wrl" <<'W'
#VRML V2.0 utf8
Viewpoint { position 0 0 7 }
Sound { source AudioClip { url "tone.wav" loop TRUE } minFront 2 minBack 2 maxFront 12 maxBack 12 spatialize FALSE }
Shape { geometry Box {} }
W
printf '#VRML V2.0 utf8\nShape { geometry Box {} }\n' >"$tmp/silent.wrl"
printf '[general]\ndrivers = wave\nfrequency = 44100\nchannels = stereo\nsample-type = int16\n[wave]\nfile = %s\n' \
  "$tmp/heard.wav" >"$tmp/alsoft.conf"
export ALSOFT_CONF="$tmp/alsoft.conf"
fail=0
run() { # WORLD: plays it for 2 s
  "${play_env[@]}" "$play" "$1" --size 160x120 2>"$tmp/play.err" &
  ppid_=$!
  local wid
  wid=$(timeout 20 xdotool search --sync --onlyvisible --name "vrml play" | head -1)
  [ -n "$wid" ] || { echo "FAIL: no player window"; cat "$tmp/play.err"; exit 1; }
  sleep 2
  xdotool key --window "$wid" Escape 2>/dev/null
  wait "$ppid_"
  ppid_=
}
run "$tmp/silent.wrl"
[ ! -e "$tmp/heard.wav" ] && echo "ok   a world without Sound opens no sound device" ||
  { echo "FAIL: OpenAL was opened for a world without Sound"; fail=1; }
run "$tmp/tone.wrl"
python3 - "$tmp/heard.wav" <<'P' || fail=1
import struct, sys
b = open(sys.argv[1], "rb").read()
data = b[b.index(b"data") + 8:]
d = struct.unpack("<%dh" % (len(data) // 2), data[:len(data) // 2 * 2])
seconds = len(d) / 2 / 44100
peak = max(abs(x) for x in d) / 32767 if d else 0
ok = seconds > 0.5 and abs(peak - 0.15811) < 2e-3
print("%s  heard through OpenAL: %.2f s, peak %.5f (wanted 0.15811)" % ("ok  " if ok else "FAIL", seconds, peak))
sys.exit(0 if ok else 1)
P
echo "play_sound: $fail failed"
(( fail == 0 ))
