#!/usr/bin/env bash
# Every corpus world with an Inline (CATALOG.tsv's tags) reads its parts
# (issue 11; the corpus names them by relative URL): `vrml check` warns
# of no Inline but those corpus_inline_warnings.tsv lists, each with its
# reason (tests/net/net_check.sh checks that what is read is drawn).
# usage: corpus_inlines.sh VRML CORPUS_DIR
set -u
vrml=$1
corpus=$2
here=$(cd "$(dirname "$0")" && pwd)
expected="$here/corpus_inline_warnings.tsv"
cd "$corpus" || exit 1
fails=0 worlds=0
while IFS=$'\t' read -r path tags; do
    worlds=$((worlds + 1))
    got=$(timeout 60 "$vrml" check "$path" 2>&1 >/dev/null | grep "warning: Inline:")
    want=$(awk -F'\t' -v p="$path" '$1 == p { print $2 }' "$expected")
    if [ -n "$want" ]; then
        if ! printf '%s\n' "$got" | grep -qF -- "$want"; then
            echo "FAIL $path: no '$want' among: $got"; fails=$((fails + 1))
        fi
        got=$(printf '%s\n' "$got" | grep -vF -- "$want")
    fi
    if [ -n "$got" ]; then
        echo "FAIL $path: $got"; fails=$((fails + 1))
    fi
done < <(awk -F'\t' 'NR > 1 && $5 ~ /(^|,)Inline(,|$)/ { print $1 "\t" $5 }' CATALOG.tsv)
echo "corpus inlines: $worlds worlds, $fails failed"
[ "$worlds" -gt 50 ] && [ "$fails" = 0 ]
