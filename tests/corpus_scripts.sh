#!/usr/bin/env bash
# Issue 9: every corpus world with a Script node that checks clean is
# traced for 5 s (`vrml trace --until 5`): it must exit 0 within the time
# limit, with no sanitizer report and no error but those the world's own
# code causes, listed with the reason in corpus_script_errors.tsv (path,
# then a piece of the error line, then why).
#   corpus_scripts.sh VRML CORPUS_DIR ERRORS_TSV SECONDS
set -u
vrml=$1 corpus=$2 known=$3 limit=$4
pass=0 fail=0
err=$(mktemp)
trap 'rm -f "$err"' EXIT
while IFS= read -r path; do
  "$vrml" check "$corpus/$path" > /dev/null 2>&1 || continue
  timeout -k 1 "$limit" "$vrml" trace "$corpus/$path" --until 5 > /dev/null 2> "$err"
  rc=$?
  bad=$(grep 'error\|Sanitizer\|runtime error' "$err" | while IFS= read -r line; do
    ok=0
    while IFS=$'\t' read -r kpath kpiece _; do
      [ "$kpath" = "$path" ] && [[ "$line" == *"$kpiece"* ]] && ok=1
    done < <(grep -v '^#' "$known")
    [ $ok = 1 ] || echo "$line"
  done)
  if [ $rc != 0 ] || [ -n "$bad" ]; then
    echo "FAIL (exit $rc): $path"; echo "$bad" | head -5; fail=$((fail + 1))
  else
    pass=$((pass + 1))
  fi
done < <(cd "$corpus" && grep -rlE --include='*.wrl' '(^|[^A-Za-z_])Script[[:space:]]*(\{|$)' . | sed 's|^\./||' | sort)
echo "corpus scripts: $pass passed, $fail failed"
(( fail == 0 && pass > 20 ))
