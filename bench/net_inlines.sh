#!/usr/bin/env bash
# A world of 200 Inlines served over http on this machine (tests/net/serve.py):
# `vrml-snap --at 0` whole process, cold (an empty cache) and from the
# cache (max-age: nothing asked of the server; no-cache + ETag: 200
# revalidations answered 304); and, under Xvfb with xdotool, the player:
# the time to its window (the world shown before its Inlines) and until
# every Inline is in (the title stops saying "loading"). Medians of RUNS
# runs.
# usage: net_inlines.sh BUILD_DIR [RUNS]
set -u
build=$1
runs=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
mkdir -p "$tmp/site/parts"
for prefix in fresh check; do
    {
        echo "#VRML V2.0 utf8"
        echo "Viewpoint { position 0 0 60 }"
        for k in $(seq 0 199); do
            echo "Transform { translation $((k % 20 * 2 - 19)) $((k / 20 * 2 - 9)) 0 children Inline { url \"/$prefix/parts/p$k.wrl\" } }"
        done
    } >"$tmp/site/$prefix.wrl"
done
for k in $(seq 0 199); do
    printf '#VRML V2.0 utf8\nShape { appearance Appearance { material Material { diffuseColor %s 0.5 0.5 } } geometry Box {} }\n' \
        "$(awk "BEGIN { print $k / 199 }")" >"$tmp/site/parts/p$k.wrl"
done
python3 "$here/../tests/net/serve.py" "$tmp/site" "$tmp/port" "$tmp/log" &
pid=$!
for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
url="http://127.0.0.1:$(cat "$tmp/port")"
seconds() { local s e; s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N); awk "BEGIN { printf \"%.3f\", $e - $s }"; }
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
for prefix in fresh check; do
    cold=() warm=()
    for r in $(seq "$runs"); do
        rm -rf "$tmp/cache"
        cold+=("$(XDG_CACHE_HOME=$tmp/cache seconds "$build/vrml-snap" "$url/$prefix.wrl" --at 0 --out "$tmp/shots")")
        warm+=("$(XDG_CACHE_HOME=$tmp/cache seconds "$build/vrml-snap" "$url/$prefix.wrl" --at 0 --out "$tmp/shots")")
    done
    echo "$prefix: cold $(printf '%s\n' "${cold[@]}" | median) s, from the cache $(printf '%s\n' "${warm[@]}" | median) s (medians of $runs; runs: ${cold[*]} / ${warm[*]})"
done
: >"$tmp/log"
rm -rf "$tmp/cache"
XDG_CACHE_HOME=$tmp/cache "$build/vrml-snap" "$url/fresh.wrl" --at 0 --out "$tmp/shots" >/dev/null 2>&1
cold_requests=$(grep -c "GET /fresh/parts" "$tmp/log")
: >"$tmp/log"
XDG_CACHE_HOME=$tmp/cache "$build/vrml-snap" "$url/fresh.wrl" --at 0 --out "$tmp/shots" >/dev/null 2>&1
echo "part downloads: $cold_requests cold, $(grep -c "GET /fresh/parts" "$tmp/log") from the cache"

# the player, under Xvfb (skipped without xvfb-run and xdotool)
if command -v xvfb-run >/dev/null && command -v xdotool >/dev/null; then
    cat >"$tmp/player.sh" <<'P'
play=$1 url=$2 cache=$3
s=$(date +%s.%N)
XDG_CACHE_HOME=$cache "$play" "$url" --size 320x240 >/dev/null 2>&1 &
pid=$!
wid=$(timeout 20 xdotool search --sync --onlyvisible --name "vrml play" | head -1)
w=$(date +%s.%N)
while xdotool getwindowname "$wid" 2>/dev/null | grep -q loading; do sleep 0.01; done
e=$(date +%s.%N)
xdotool key --window "$wid" Escape 2>/dev/null
wait $pid
awk "BEGIN { printf \"%.3f %.3f\\n\", $w - $s, $e - $s }"
P
    for mode in cold cached; do
        win=() all=()
        for r in $(seq "$runs"); do
            [ $mode = cold ] && rm -rf "$tmp/cache"
            read -r a b < <(xvfb-run -a -s "-screen 0 1024x768x24" bash "$tmp/player.sh" "$build/vrml-play" "$url/fresh.wrl" "$tmp/cache")
            win+=("$a")
            all+=("$b")
        done
        echo "player, $mode: window $(printf '%s\n' "${win[@]}" | median) s, every Inline in $(printf '%s\n' "${all[@]}" | median) s (medians of $runs)"
    done
fi
