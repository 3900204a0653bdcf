#!/usr/bin/env bash
# `vrml trace --until 5` on every corpus world that has ROUTEs and checks
# clean: it must exit 0 within the time limit, with no error.
#   corpus_trace.sh VRML CORPUS_DIR SECONDS
set -u
vrml=$1 corpus=$2 limit=$3
pass=0 fail=0
err=$(mktemp)
# column 9 of the catalogue counts ROUTEs (awk: tabs do not collapse)
while read -r path; do
  "$vrml" check "$corpus/$path" > /dev/null 2>&1 || continue
  timeout -k 1 "$limit" "$vrml" trace "$corpus/$path" --until 5 > /dev/null 2> "$err"
  rc=$?
  if [ $rc != 0 ] || grep -q 'error\|Sanitizer\|runtime error' "$err"; then
    echo "FAIL (exit $rc): $path"; head -5 "$err"; fail=$((fail + 1))
  else
    pass=$((pass + 1))
  fi
done < <(awk -F'\t' 'NR > 1 && $9 > 0 { print $1 }' "$corpus/CATALOG.tsv")
rm -f "$err"
echo "corpus trace: $pass passed, $fail failed"
(( fail == 0 && pass > 50 ))
