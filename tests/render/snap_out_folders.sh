#!/usr/bin/env bash
# `snap --out a/b/c` makes the folders that are missing (issue 15); a
# path through a file is an error, exit 1, with its reason.
#   snap_out_folders.sh VRML_SNAP WORLD
set -u
snap=$1 world=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
"$snap" "$world" --at 0 --size 32x24 --out "$tmp/a/b/c" > /dev/null 2>&1 || { echo "FAIL: exit $? for a/b/c"; fail=1; }
[ -f "$tmp/a/b/c/0000.png" ] && [ -f "$tmp/a/b/c/snapshots.jsonl" ] || { echo "FAIL: no files in a/b/c"; fail=1; }
touch "$tmp/file"
"$snap" "$world" --at 0 --size 32x24 --out "$tmp/file/x" > /dev/null 2> "$tmp/err"
rc=$?
[ $rc = 1 ] && grep -q "cannot make '$tmp/file/x': Not a directory" "$tmp/err" || { echo "FAIL: exit $rc, $(cat "$tmp/err")"; fail=1; }
[ $fail = 0 ] && echo "snap --out folders: passed"
exit $fail
