#!/usr/bin/env bash
# Runs `vrml check` on every world in the corpus catalogue.
#   corpus_check.sh VRML CORPUS_DIR ERRORS_TSV SECONDS
# Each world must finish within SECONDS (a hang or a slow parse fails), exit
# 0 or 1 (anything else is a crash), and exit 1 exactly for the worlds in
# ERRORS_TSV, with the first error on the line listed there. Prints the
# clean / warning / error counts.
set -u
vrml=$1 corpus=$2 errors=$3 limit=$4
declare -A want_line
while IFS=$'\t' read -r path line _; do
  [[ $path == \#* || -z $path ]] && continue
  want_line[$path]=$line
done < "$errors"

clean=0 warned=0 failed=0 bad=0 slowest=0 slowest_file=
out=$(mktemp)
while IFS=$'\t' read -r path _; do
  [[ $path == path ]] && continue
  start=$(date +%s%N)
  timeout -k 1 "$limit" "$vrml" check "$corpus/$path" > /dev/null 2> "$out"
  rc=$?
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  if (( ms > slowest )); then slowest=$ms slowest_file=$path; fi
  if (( rc > 1 )); then
    echo "FAIL (exit $rc: crash or over ${limit}s): $path"; head -5 "$out"; bad=$((bad + 1)); continue
  fi
  if grep -q 'AddressSanitizer\|runtime error:\|LeakSanitizer' "$out"; then
    echo "FAIL (sanitizer): $path"; head -20 "$out"; bad=$((bad + 1)); continue
  fi
  expected=${want_line[$path]:-}
  if (( rc == 1 )); then
    failed=$((failed + 1))
    got=$(grep -m1 ': error: ' "$out" | sed -E 's/^.*:([0-9]+):[0-9]+: error: .*$/\1/')
    if [[ -z $expected ]]; then
      echo "FAIL (unexpected error): $(grep -m1 ': error: ' "$out")"; bad=$((bad + 1))
    elif [[ $got != "$expected" ]]; then
      echo "FAIL (error on line $got, expected $expected): $path"; bad=$((bad + 1))
    fi
  else
    if [[ -n $expected ]]; then
      echo "FAIL (accepted, expected an error on line $expected): $path"; bad=$((bad + 1))
    elif [[ -s $out ]]; then warned=$((warned + 1)); else clean=$((clean + 1)); fi
  fi
done < "$corpus/CATALOG.tsv"
rm -f "$out"
echo "corpus: $clean clean, $warned with warnings, $failed with errors; slowest ${slowest} ms ($slowest_file)"
total=$((clean + warned + failed))
echo "$((total - bad)) passed, $bad failed"
(( bad == 0 && total > 400 ))
