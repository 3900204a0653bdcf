#!/usr/bin/env bash
# Every demo world must check with no diagnostic at all and print stably.
#   worlds_check.sh VRML WORLDS_DIR
set -u
vrml=$1 dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
for w in "$dir"/*.wrl; do
  if ! "$vrml" check "$w" 2> "$tmp/err" || [ -s "$tmp/err" ]; then
    echo "FAIL $w:"; cat "$tmp/err"; fail=$((fail + 1)); continue
  fi
  # the printed copy sits beside nothing: demo worlds must not need files
  "$vrml" print "$w" > "$tmp/a.wrl" && "$vrml" print "$tmp/a.wrl" > "$tmp/b.wrl"
  if cmp -s "$tmp/a.wrl" "$tmp/b.wrl"; then pass=$((pass + 1)); else echo "FAIL $w: print is not stable"; fail=$((fail + 1)); fi
done
echo "worlds: $pass passed, $fail failed"
(( fail == 0 && pass > 0 ))
