#!/usr/bin/env bash
# Timeline errors are reported as FILE:LINE: error: ..., exit 1, before
# anything runs (no trace line is printed).
#   timeline_errors.sh VRML DIR
set -u
vrml=$1 dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
world=$dir/scalar_light.wrl
pass=0 fail=0
check() { # timeline-text line message-fragment
  printf '%b' "$1" > "$tmp/t.txt"
  "$vrml" trace "$world" --until 1 --timeline "$tmp/t.txt" > "$tmp/out" 2> "$tmp/err"
  rc=$?
  if [ $rc = 1 ] && [ ! -s "$tmp/out" ] && grep -q "^$tmp/t.txt:$2: error: .*$3" "$tmp/err"; then
    pass=$((pass + 1))
  else
    echo "FAIL: timeline '$1': exit $rc, stderr: $(cat "$tmp/err"), stdout: $(head -c 200 "$tmp/out")"
    fail=$((fail + 1))
  fi
}
check '0 set Nobody.intensity 1\n' 1 "unknown node 'Nobody'"
check '# a comment\n0.5 set Lamp.intensity 1\n0.7 set Lamp.brightness 1\n' 3 "has no eventIn 'brightness'"
check '0 set Lamp.intensity TRUE\n' 1 "expected SFFloat value"
check '0 set Lamp.on 1\n' 1 "expected SFBool value"
check '1 set Lamp.intensity 1\n0.5 set Lamp.intensity 0\n' 2 "goes backwards"
check '1 set Clock.isActive TRUE\n' 1 "has no eventIn 'isActive'"
check 'soon set Lamp.intensity 1\n' 1 "expected a time"
check 'nan set Lamp.intensity 1\n' 1 "expected a time"
check 'inf set Lamp.intensity 1\n' 1 "expected a time"
check '1 jump Lamp.intensity 1\n' 1 "expected 'set', 'snap', 'pointer'"
# input lines (issue 10)
check '0 pointer 10\n' 1 "expected 'pointer X Y' with 2 numbers"
check '0 pointer 10 20 30\n' 1 "expected 'pointer X Y', found more"
check '0 pointer ten 20\n' 1 "expected 'pointer X Y'"
check '0 pointer 10 nan\n' 1 "expected 'pointer X Y'"
check '0 press now\n' 1 "expected 'press', found more"
check '0 release 1\n' 1 "expected 'release', found more"
check '0 view 0 0 10 0 1 0\n' 1 "expected 'view X Y Z AX AY AZ ANGLE' with 7 numbers"
check '0 view 0 0 10 0 0 0 1\n' 1 "rotation axis must not be 0 0 0"
check '0 move 1 2\n' 1 "expected 'move X Y Z' with 3 numbers"
check '0 move 1e300 0 0\n' 1 "is out of range"
check '0 view 0 0 10 0 1e-200 0 1\n' 1 "rotation axis must not be 0 0 0"
check '0 key\n' 1 "unknown key ''"
check '0 key Space\n' 1 "unknown key 'Space'"
check '0 key up\n' 1 "unknown key 'up'"
check '0 pointer 1 1\n0.5 pointer 2 2\n0.2 press\n' 3 "goes backwards"
echo "timeline errors: $pass passed, $fail failed"
(( fail == 0 ))
