#!/usr/bin/env bash
# Every corpus world with Text, Sound, AudioClip or MovieTexture
# (CATALOG.tsv's tags) snapped at 0 and 1 s with its soundtrack (issue
# 12): no crash, no hang; an image, a log line and a WAV file for each
# world `vrml check` reads (those corpus_errors.tsv lists fail to read, as
# there); the corpus holds none of the movie or sound files its worlds
# name, so those are warnings.
# usage: corpus_media.sh VRML CORPUS_DIR
set -u
vrml=$1
corpus=$2
here=$(cd "$(dirname "$0")" && pwd)
errors="$here/corpus_errors.tsv"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$corpus" || exit 1
fails=0 worlds=0 snapped=0
while IFS=$'\t' read -r path tags; do
    worlds=$((worlds + 1))
    rm -rf "$tmp/out" "$tmp/sound.wav"
    timeout 120 "$vrml" snap "$path" --at 0,1 --size 160x120 --out "$tmp/out" --audio "$tmp/sound.wav" \
        >/dev/null 2>"$tmp/err"
    rc=$?
    if awk -F'\t' -v p="$path" '$1 == p { found = 1 } END { exit !found }' "$errors"; then
        [ "$rc" = 1 ] || { echo "FAIL $path: exit $rc (it fails to read: 1)"; fails=$((fails + 1)); }
        continue
    fi
    if [ "$rc" != 0 ] || [ ! -s "$tmp/out/0001.png" ] || [ "$(wc -l <"$tmp/out/snapshots.jsonl")" != 2 ] ||
        [ "$(stat -c %s "$tmp/sound.wav")" != $((44 + 44100 * 4)) ]; then
        echo "FAIL $path: exit $rc:"; head -5 "$tmp/err"; fails=$((fails + 1))
        continue
    fi
    snapped=$((snapped + 1))
done < <(awk -F'\t' 'NR > 1 && $5 ~ /(^|,)(Text|Sound|AudioClip|MovieTexture)(,|$)/ { print $1 "\t" $5 }' CATALOG.tsv)
echo "corpus_media: $worlds worlds, $snapped snapped with their sound, $fails failed"
[ "$worlds" -gt 30 ] && [ "$fails" = 0 ]
