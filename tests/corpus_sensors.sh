#!/usr/bin/env bash
# Issue 10: every corpus world with a pointing-device or environment
# sensor, an Anchor or a Collision group that checks clean is traced with
# a timeline of pointer moves over a grid of the image, a press, a drag
# and a release at each point, navigation keys and viewer jumps: it must
# exit 0 within the time limit with no sanitizer report and no error.
#   corpus_sensors.sh VRML CORPUS_DIR SECONDS
set -u
vrml=$1 corpus=$2 limit=$3
pass=0 fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the timeline: a 6 x 5 grid, each point pressed, dragged and released
t=0
{
  for y in 40 140 240 340 440; do
    for x in 30 140 250 360 470 600; do
      printf '%s pointer %s %s\n%s press\n' "$t.1" "$x" "$y" "$t.2"
      printf '%s pointer %s %s\n%s release\n' "$t.3" "$((x + 25))" "$((y + 15))" "$t.4"
      t=$((t + 1))
    done
  done
  printf '%s pointer -5 700\n%s press\n%s release\n' "$t.1" "$t.2" "$t.3"
  for k in Up Up Left Down Right PageDown PageUp Home H W A S D; do
    t=$((t + 1)); printf '%s key %s\n' "$t" "$k"
  done
  t=$((t + 1)); printf '%s view 0 1.6 3 0 1 0 0.5\n%s.5 move 0 1.6 -30\n' "$t" "$t"
} > "$tmp/input.txt"
until=$((t + 1))
while IFS= read -r path; do
  "$vrml" check "$corpus/$path" > /dev/null 2>&1 || continue
  timeout -k 1 "$limit" "$vrml" trace "$corpus/$path" --until "$until" --step 0.5 \
    --timeline "$tmp/input.txt" > /dev/null 2> "$tmp/err"
  rc=$?
  bad=$(grep 'error\|Sanitizer\|runtime error' "$tmp/err")
  if [ $rc != 0 ] || [ -n "$bad" ]; then
    echo "FAIL (exit $rc): $path"; echo "$bad" | head -5; fail=$((fail + 1))
  else
    pass=$((pass + 1))
  fi
done < <(cd "$corpus" && grep -rlE --include='*.wrl' \
  '(^|[^A-Za-z_])(TouchSensor|PlaneSensor|SphereSensor|CylinderSensor|ProximitySensor|VisibilitySensor|Anchor|Collision)[[:space:]]*(\{|$)' . |
  sed 's|^\./||' | sort)
echo "corpus sensors: $pass passed, $fail failed"
(( fail == 0 && pass > 20 ))
