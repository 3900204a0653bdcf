#!/usr/bin/env bash
# The same snap gives the same bytes (PNGs and jsonl): twice, and with
# llvmpipe on 1 and on 4 threads (issue 4, test c).
#   snap_determinism.sh VRML_SNAP WORLD
set -u
snap=$1 world=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for run in a:1 b:1 c:4; do
  LP_NUM_THREADS=${run#*:} "$snap" "$world" --every 0.5 --until 2 --size 320x240 --out "$tmp/${run%%:*}" \
    || { echo "FAIL: snap exited $?"; exit 1; }
done
fail=0 files=0
for f in "$tmp"/a/*; do
  name=$(basename "$f")
  files=$((files + 1))
  for other in b c; do
    cmp -s "$f" "$tmp/$other/$name" || { echo "FAIL: $name differs in run $other"; fail=$((fail + 1)); }
  done
done
echo "determinism: $((files * 2 - fail)) passed, $fail failed"
(( fail == 0 && files >= 6 ))
