#!/usr/bin/env bash
# Golden event traces: for each NAME.wrl here, `vrml trace NAME.wrl ARGS`
# (ARGS from NAME.args, plus --timeline NAME.timeline when there is one)
# must print exactly NAME.expected, the trace worked out by hand from the
# spec, and print it byte for byte the same on a second run. Its stderr
# must be empty, or NAME.stderr where there is one (the warnings for what
# the runtime does not implement yet), file names relative to DIR (DIR/
# is cut wherever it stands).
#   run_golden.sh VRML DIR
set -u
vrml=$1 dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0 fail=0
for w in "$dir"/*.wrl; do
  name=$(basename "$w" .wrl)
  read -r -a args < "$dir/$name.args" || true
  [ -f "$dir/$name.timeline" ] && args+=(--timeline "$dir/$name.timeline")
  "$vrml" trace "$w" "${args[@]}" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  want_err=/dev/null
  [ -f "$dir/$name.stderr" ] && want_err=$dir/$name.stderr
  if [ $rc != 0 ] || ! sed "s|$dir/||g" "$tmp/err" | cmp -s - "$want_err"; then
    echo "FAIL $name: exit status $rc, or stderr is not as expected ($want_err):"; cat "$tmp/err"; fail=$((fail + 1)); continue
  fi
  "$vrml" trace "$w" "${args[@]}" > "$tmp/again" 2>/dev/null
  if ! diff -u "$dir/$name.expected" "$tmp/out" > "$tmp/diff"; then
    echo "FAIL $name: trace differs from the expected one"; cat "$tmp/diff"; fail=$((fail + 1))
  elif ! cmp -s "$tmp/out" "$tmp/again"; then
    echo "FAIL $name: a second run printed other bytes"; fail=$((fail + 1))
  else
    pass=$((pass + 1))
  fi
done
echo "golden traces: $pass passed, $fail failed"
(( fail == 0 && pass > 0 ))
