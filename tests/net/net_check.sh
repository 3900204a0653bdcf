#!/usr/bin/env bash
# Worlds over http (issue 11), from a server this test starts (serve.py):
# Inlines, relative textures, EXTERNPROTO '#name', redirects (a chain, a
# loop, one to file:), a 404 then a working URL, a slow answer against
# --net-timeout, an endless one against --max-fetch, a world that names
# local files, which must not be read; the same images over http as from
# disk; the cache: a hit, a revalidation, --offline, --no-cache.
# usage: net_check.sh VRML VRML_SNAP
set -u
vrml=$1
snap=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
cp -r "$here/site" "$tmp/site"
# a 2x2 texture (red, green / blue, white) and a gzip'd world, made here
python3 - "$tmp/site" <<'PY'
import gzip, struct, sys, zlib
site = sys.argv[1]
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
rows = b"\0" + bytes([255, 0, 0, 0, 255, 0]) + b"\0" + bytes([0, 0, 255, 255, 255, 255])
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 2, 0, 0, 0)) \
    + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")
open(site + "/tex.png", "wb").write(png)
open(site + "/zipped.wrl.gz", "wb").write(gzip.compress(open(site + "/world.wrl", "rb").read()))
PY
export XDG_CACHE_HOME="$tmp/cache"
python3 "$here/serve.py" "$tmp/site" "$tmp/port" "$tmp/log" &
pid=$!
for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
if [ ! -s "$tmp/port" ]; then echo "FAIL: the test server did not start"; exit 1; fi
url="http://127.0.0.1:$(cat "$tmp/port")"
fails=0
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fails=$((fails + 1)); }
# run NAME EXPECTED_STATUS CMD...: stderr to $tmp/err, stdout to $tmp/out
run() {
    local name=$1 want=$2
    shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    if [ "$got" != "$want" ]; then
        bad "$name: exit status $got, wanted $want"; sed 's/^/     /' "$tmp/err" | head -20; return 1
    fi
    return 0
}
# has NAME TEXT: stderr holds TEXT
has() { if grep -qF -- "$2" "$tmp/err"; then ok "$1"; else bad "$1: no '$2' in:"; sed 's/^/     /' "$tmp/err" | head -20; fi; }
lacks() { if grep -qF -- "$2" "$tmp/err"; then bad "$1: '$2' in stderr"; else ok "$1"; fi; }
count() { grep -c -- "$1" "$tmp/log" || true; }

# --- the world and its parts, over http and from disk
if run "world over http" 0 "$vrml" check "$url/world.wrl"; then
    has "404 then the second URL: the first is named" "Inline: 'parts/missing.wrl': HTTP 404"
    lacks "every other part loads" "parts/cone.wrl"
fi
[ "$(count "GET /protos.wrl ")" -ge 1 ] && ok "EXTERNPROTO fetched" || bad "EXTERNPROTO not fetched"
[ "$(count "GET /tex.png ")" -ge 1 ] && ok "relative texture fetched ahead" || bad "texture not fetched"
run "trace over http" 0 "$vrml" trace "$url/world.wrl" --until 0.1 &&
    if grep -q "^0.100000 Part/Clock.fraction_changed Part/Turn.set_fraction 0.025$" "$tmp/out"; then
        ok "an Inline's DEF names are labelled INLINE/NAME"
    else bad "no Part/Clock event in the trace:"; head -5 "$tmp/out"; fi
if run "snap over http" 0 "$snap" "$url/world.wrl" --at 0,1 --out "$tmp/http" &&
   run "snap from disk" 0 "$snap" "$tmp/site/world.wrl" --at 0,1 --out "$tmp/disk"; then
    if cmp -s "$tmp/http/0000.png" "$tmp/disk/0000.png" && cmp -s "$tmp/http/0001.png" "$tmp/disk/0001.png"; then
        ok "the same images over http as from disk"
    else bad "images over http differ from those from disk"; fi
    if cmp -s "$tmp/http/0000.png" "$tmp/http/0001.png"; then bad "the inlined animation does not move"; else ok "the inlined box turns"; fi
fi
run "snap without the parts" 0 "$snap" "$tmp/site/parts/cone.wrl" --at 0 --out "$tmp/cone"
cmp -s "$tmp/cone/0000.png" "$tmp/disk/0000.png" && bad "the world's image is the cone's alone" || ok "the parts are drawn"
run "gzip body over http" 0 "$vrml" check "$url/gzip/world.wrl" && ok "Content-Encoding gzip"
run "gzip file over http" 0 "$vrml" check "$url/zipped.wrl.gz" && ok "a .wrl.gz over http"
run "redirect chain" 0 "$vrml" check "$url/redirect/4/world.wrl" && lacks "relative URLs after a redirect" "HTTP 404: parts/box"

run "Script code over http" 0 "$vrml" trace "$url/script.wrl" --until 0 &&
    if grep -q "^0.000000 S.ready Lerp.set_fraction 0.25$" "$tmp/out"; then ok "a .js file over http runs"
    else bad "no S.ready event:"; cat "$tmp/out"; fi
has "the first .js URL's 404 is named" "missing.js': HTTP 404"
printf '1 pointer 130 100\n1.5 press\n2 release\n' >"$tmp/click.txt"
run "Anchor over http" 0 "$vrml" trace "$url/anchor.wrl" --size 200x200 --timeline "$tmp/click.txt" &&
    if grep -q "^2.000000 Far.isBound FARON.set_on TRUE$" "$tmp/out"; then ok "an Anchor to 'world#Far' over http binds Far"
    else bad "Far not bound after the Anchor:"; cat "$tmp/out" "$tmp/err"; fi

# --- what must fail, and how
run "6 redirects" 1 "$vrml" check "$url/redirect/6/world.wrl" && has "6 redirects: said" "more than 5 redirects"
run "main world 404" 1 "$vrml" check "$url/nothere.wrl" && has "main world 404: URL:1:1: error" "$url/nothere.wrl:1:1: error: HTTP 404"
run "connection refused" 1 "$vrml" check "http://127.0.0.1:1/world.wrl" && has "connection refused: said" "connection refused"
run "endless main world" 1 "$vrml" check "$url/endless" --max-fetch 100000 && has "--max-fetch" "larger than 100000 bytes (--max-fetch)"
start=$(date +%s)
if run "bad parts" 0 "$vrml" check "$url/bad.wrl" --net-timeout 1 --max-fetch 1000000; then
    has "HTML is not VRML97" "Inline: '/notvrml': not read: not a VRML97 file"
    has "unknown protocol" "Inline: 'ftp://example.org/part.wrl': unknown protocol 'ftp:'"
    has "a missing part" "Inline: 'parts/nothere.wrl': HTTP 404"
    has "--net-timeout" "Inline: '/slow/part.wrl': timed out after 1 s (--net-timeout)"
    has "redirect loop" "Inline: '/loop': more than 5 redirects"
    has "redirect to file:" "Inline: '/to-file': redirected to a protocol other than http or https"
    has "endless part" "Inline: '/endless': larger than 1000000 bytes (--max-fetch)"
    has "a file that inlines itself" "Inline: 'self.wrl': not read: the Inline is inside that file"
    has "warnings at the statement: URL:LINE:COL" "$url/bad.wrl:3:1: warning: Inline: '/notvrml'"
fi
[ $(( $(date +%s) - start )) -lt 20 ] && ok "the slow answer did not hold the run" || bad "bad.wrl took 20 s or more"
if run "sandbox" 0 "$vrml" check "$url/sandbox.wrl"; then
    has "file: refused" "Inline: 'file:///etc/hostname': '/etc/hostname' is refused: a world from the network may not read local files"
    has "file: in a list refused, the next tried" "Inline: 'file:/etc/passwd': '/etc/passwd' is refused"
    has "a local path is the server's" "Inline: '/etc/hostname': HTTP 404"
    lacks "the cone after the refused URL loads" "parts/cone.wrl"
fi
[ "$(count "GET /etc/hostname ")" -ge 1 ] && ok "an absolute path asked of the server" || bad "/etc/hostname not asked of the server"

# --- the cache
: >"$tmp/log"
run "fresh: first" 0 "$vrml" check "$url/fresh/protos.wrl"
run "fresh: again" 0 "$vrml" check "$url/fresh/protos.wrl"
[ "$(count "GET /fresh/protos.wrl ")" = 1 ] && ok "a fresh entry is not fetched again" || bad "max-age entry fetched $(count "GET /fresh/protos.wrl ") times"
run "no-cache: first" 0 "$vrml" check "$url/check/protos.wrl"
run "no-cache: again" 0 "$vrml" check "$url/check/protos.wrl"
grep -q "GET /check/protos.wrl 304" "$tmp/log" && ok "revalidated: 304" || bad "no 304 on revalidation"
: >"$tmp/log"
run "--offline from the cache" 0 "$vrml" check "$url/fresh/protos.wrl" --offline
run "--offline, revalidation entry" 0 "$vrml" check "$url/check/protos.wrl" --offline
[ -s "$tmp/log" ] && bad "--offline asked the server" || ok "--offline asks nothing"
run "--offline, not cached" 1 "$vrml" check "$url/cone.wrl" --offline && has "--offline miss" "not in the cache (--offline)"
files=$(find "$tmp/cache" -type f | wc -l)
run "--no-cache" 0 "$vrml" check "$url/fresh/parts/cone.wrl" --no-cache
run "--no-cache again" 0 "$vrml" check "$url/fresh/parts/cone.wrl" --no-cache
[ "$(count "GET /fresh/parts/cone.wrl ")" = 2 ] && ok "--no-cache fetches each time" || bad "--no-cache: $(count "GET /fresh/parts/cone.wrl ") fetches"
[ "$(find "$tmp/cache" -type f | wc -l)" = "$files" ] && ok "--no-cache writes nothing to the cache" || bad "--no-cache wrote to the cache"
find "$tmp/cache" -name 'tmp-*' | grep -q . && bad "temporary files left in the cache" || ok "no temporary files left"

echo "net check: $fails failed"
[ "$fails" = 0 ]
