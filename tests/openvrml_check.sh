#!/usr/bin/env bash
# OpenVRML's VRML97 parser tests: every AT_CHECK of parse-vrml97 in its
# testsuite.at. A good file must pass `vrml check` (exit 0); a bad file
# must fail (exit 1) with its first error on the line OpenVRML expects.
#   openvrml_check.sh VRML OPENVRML_TESTS_DIR
#
# One deliberate difference: bad/exposedfield-in-script.wrl, where OpenVRML
# reports line 2 (the end of the token before the offending one, "Script {")
# and we report line 3, where the exposedField keyword stands.
set -u
vrml=$1 dir=$2
suite=$dir/_expected/tests__testsuite.at
declare -A override=( [bad/exposedfield-in-script.wrl]=3 )
pass=0 fail=0
out=$(mktemp)
# the vrml97 grammar section: parse-vrml97 lines, with the stderr line after
files=$(grep -o 'parse-vrml97 \$abs_top_srcdir/tests/vrml97/[a-z]*/[^] ]*' "$suite" | sed 's|.*tests/vrml97/||' | sort -u)
for rel in $files; do
  "$vrml" check "$dir/tests/vrml97/$rel" > /dev/null 2> "$out"
  rc=$?
  case $rel in
    good/*)
      if (( rc == 0 )); then pass=$((pass + 1)); else echo "FAIL $rel: exit $rc"; cat "$out"; fail=$((fail + 1)); fi ;;
    bad/*)
      want=${override[$rel]:-$(grep -o "tests/vrml97/$rel:[0-9]*:[0-9]*: error" "$suite" | head -1 | cut -d: -f2)}
      got=$(grep -m1 ': error: ' "$out" | sed -E 's/^.*:([0-9]+):[0-9]+: error: .*$/\1/')
      if (( rc == 1 )) && [[ $got == "$want" ]]; then pass=$((pass + 1))
      else echo "FAIL $rel: exit $rc, error line '$got', expected line $want"; cat "$out"; fail=$((fail + 1)); fi ;;
  esac
done
rm -f "$out"
echo "openvrml: $pass passed, $fail failed"
(( fail == 0 && pass >= 25 ))
