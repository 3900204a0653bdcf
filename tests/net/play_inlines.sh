#!/usr/bin/env bash
# The player loads Inlines while it runs (issue 11): the world's window
# is there at once, its title saying "loading Inlines" while a part is on
# the way (one the test server answers only after 30 s: --net-timeout 6
# ends it), and frames go on meanwhile; then the title says no more. Esc
# while a part is on the way quits at once.
#   play_inlines.sh VRML_PLAY
# Exits 77 (skipped) without xdotool.
set -u
command -v xdotool >/dev/null || { echo "play_inlines: no xdotool: skipped"; exit 77; }
if [ -z "${PLAY_TEST_XVFB:-}" ]; then
  PLAY_TEST_XVFB=1 exec xvfb-run -a -s "-screen 0 1024x768x24" "$0" "$@"
fi
play=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../render/play_env.sh"
tmp=$(mktemp -d)
spid= ppid_=
trap '[ -n "$ppid_" ] && kill $ppid_ 2>/dev/null; [ -n "$spid" ] && kill $spid 2>/dev/null; rm -rf "$tmp"' EXIT
mkdir -p "$tmp/site"
cp -r "$here/site/parts" "$tmp/site/"
cat >"$tmp/site/slow.wrl" <<'W'
#VRML V2.0 utf8
Viewpoint { position 0 0 10 }
Inline { url "parts/cone.wrl" }
Inline { url "/slow/part.wrl" }
W
export XDG_CACHE_HOME="$tmp/cache"
python3 "$here/serve.py" "$tmp/site" "$tmp/port" "$tmp/log" &
spid=$!
for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$tmp/port")"
fail=0
start=$(date +%s.%N)
"${play_env[@]}" "$play" "$url/slow.wrl" --size 320x240 --net-timeout 6 2>"$tmp/play.err" &
ppid_=$!
wid=$(timeout 20 xdotool search --sync --onlyvisible --name "vrml play" | head -1)
if [ -z "$wid" ]; then
  echo "FAIL: no player window"; cat "$tmp/play.err"; exit 1
fi
# the first frame's title (a sanitizer build takes a while to draw it)
for _ in $(seq 50); do
  title=$(xdotool getwindowname "$wid")
  case "$title" in *"loading Inlines"*) break ;; *) sleep 0.1 ;; esac
done
seen=$(awk "BEGIN { print $(date +%s.%N) - $start }")
case "$title" in
  *"loading Inlines"*) echo "ok   the world shows while a part loads (after ${seen} s): $title" ;;
  *) echo "FAIL: no 'loading Inlines' in the title while the slow part loads: $title"; fail=1 ;;
esac
awk "BEGIN { exit !($seen < 5.5) }" && echo "ok   the world came before the slow part's timeout" ||
  { echo "FAIL: the world took ${seen} s (the part's timeout is 6 s)"; fail=1; }
for _ in $(seq 150); do
  title=$(xdotool getwindowname "$wid")
  case "$title" in *"loading"*) sleep 0.1 ;; *) break ;; esac
done
case "$title" in
  *"loading"*) echo "FAIL: still loading after 15 s more: $title"; fail=1 ;;
  *) echo "ok   loading ends: $title" ;;
esac
xdotool key --window "$wid" Escape 2>/dev/null
wait "$ppid_"
ppid_=
grep -q "Inline: '/slow/part.wrl': timed out after 6 s" "$tmp/play.err" && echo "ok   the slow part's warning" ||
  { echo "FAIL: no timeout warning:"; cat "$tmp/play.err"; fail=1; }

# quitting while a part is on the way does not wait for it
"${play_env[@]}" "$play" "$url/slow.wrl" --size 320x240 --net-timeout 25 2>"$tmp/play2.err" &
ppid_=$!
wid=$(timeout 30 xdotool search --sync --onlyvisible --name "loading Inlines" | head -1)
if [ -z "$wid" ]; then
  echo "FAIL: no loading player window"; cat "$tmp/play2.err"; exit 1
fi
start=$(date +%s.%N)
xdotool key --window "$wid" Escape 2>/dev/null
wait "$ppid_"
ppid_=
took=$(awk "BEGIN { print $(date +%s.%N) - $start }")
awk "BEGIN { exit !($took < 5) }" && echo "ok   Esc while loading quits at once (${took} s)" ||
  { echo "FAIL: Esc while loading took ${took} s"; fail=1; }
exit $fail
