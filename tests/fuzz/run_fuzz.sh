#!/bin/sh
# run_fuzz.sh -- run fuzz_parser for a bounded time, seeded from the corpus.
#
# Usage: run_fuzz.sh FUZZER CORPUS_DIR DICT [SECONDS]
#
#   FUZZER      the fuzz_parser binary
#   CORPUS_DIR  read only: every .wrl/.wrz/.gz/.js file under it is a seed
#               (gzip ones are decompressed, since the target parses bytes
#               as they are in memory and does not inflate them)
#   DICT        the libFuzzer dictionary (tests/fuzz/vrml.dict)
#   SECONDS     fuzzing time, 60 by default
#
# Everything is written into a temporary folder (mktemp -d), which is also
# the fuzzer's working directory and -artifact_prefix, and is removed at
# the end: nothing goes into the source tree or the corpus. On a crash,
# leak, timeout or out-of-memory the exit status is libFuzzer's (non-zero)
# and each artifact is printed (path, hex dump, base64) so a CI log is
# enough to reproduce it; set VRML_FUZZ_ARTIFACTS=DIR to also keep copies.
#
# Exit status: 0 clean; libFuzzer's status on a finding; 2 bad usage;
# 125 (ctest: skipped) when CORPUS_DIR does not exist.
set -u

if [ $# -lt 3 ] || [ $# -gt 4 ]; then
    echo "usage: $0 FUZZER CORPUS_DIR DICT [SECONDS]" >&2
    exit 2
fi
fuzzer=$1
corpus=$2
dict=$3
seconds=${4:-60}

case $fuzzer in /*) ;; *) fuzzer=$(pwd)/$fuzzer ;; esac
case $dict in /*) ;; *) dict=$(pwd)/$dict ;; esac

if [ ! -x "$fuzzer" ]; then
    echo "run_fuzz.sh: $fuzzer is not an executable" >&2
    exit 2
fi
if [ ! -r "$dict" ]; then
    echo "run_fuzz.sh: cannot read the dictionary $dict" >&2
    exit 2
fi
if [ ! -d "$corpus" ]; then
    echo "run_fuzz.sh: no corpus folder $corpus; skipping (ctest: skipped)" >&2
    exit 125
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/vrml-fuzz.XXXXXX") || exit 2
cleanup() { rm -rf "$work"; }
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
mkdir "$work/corpus" "$work/artifacts" || exit 2

# ---- seeds -------------------------------------------------------------
n=0
find "$corpus" -type f \( -iname '*.wrl' -o -iname '*.wrz' -o -iname '*.gz' -o -iname '*.js' \) \
    > "$work/seeds.txt" || exit 2
while IFS= read -r f; do
    n=$((n + 1))
    dst="$work/corpus/seed-$n"
    magic=$(od -An -tx1 -N2 "$f" 2>/dev/null | tr -d ' \n')
    if [ "$magic" = "1f8b" ] && gzip -dc < "$f" > "$dst" 2>/dev/null; then
        :
    else
        cp "$f" "$dst" || exit 2
    fi
done < "$work/seeds.txt"
echo "run_fuzz.sh: $n seeds from $corpus, fuzzing for ${seconds}s in $work"

# ---- fuzz --------------------------------------------------------------
# Inputs that outgrow -max_len are cut to it (the bigger corpus worlds too).
# stdin is /dev/null and the cwd is the temp folder, so nothing the target
# does can wait on the terminal or touch the checkout.
cd "$work" || exit 2
"$fuzzer" \
    -max_total_time="$seconds" \
    -timeout=10 \
    -rss_limit_mb=2048 \
    -max_len=65536 \
    -dict="$dict" \
    -artifact_prefix="$work/artifacts/" \
    -print_final_stats=1 \
    "$work/corpus" < /dev/null
rc=$?

# ---- report ------------------------------------------------------------
found=0
for a in "$work"/artifacts/*; do
    [ -f "$a" ] || continue
    found=1
    size=$(wc -c < "$a" | tr -d ' ')
    echo "=== run_fuzz.sh: artifact $(basename "$a") ($size bytes) ==="
    echo "--- hex dump (first 4096 bytes) ---"
    od -A x -t x1z -v -N 4096 "$a"
    if command -v base64 > /dev/null 2>&1 && [ "$size" -le 65536 ]; then
        echo "--- base64 (decode with: base64 -d > input) ---"
        base64 < "$a"
    fi
    echo "--- replay with: $fuzzer FILE ---"
    if [ -n "${VRML_FUZZ_ARTIFACTS:-}" ]; then
        mkdir -p "$VRML_FUZZ_ARTIFACTS" && cp "$a" "$VRML_FUZZ_ARTIFACTS/" &&
            echo "--- kept as $VRML_FUZZ_ARTIFACTS/$(basename "$a") ---"
    fi
done

if [ "$rc" -ne 0 ]; then
    echo "run_fuzz.sh: FAILED: fuzz_parser exited with status $rc" >&2
    exit "$rc"
fi
if [ "$found" -ne 0 ]; then
    echo "run_fuzz.sh: FAILED: the fuzzer left artifacts" >&2
    exit 1
fi
echo "run_fuzz.sh: no crash, leak or timeout in ${seconds}s"
exit 0
