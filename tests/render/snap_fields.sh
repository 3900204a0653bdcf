#!/usr/bin/env bash
# The snapshot log's fields (issue 15): `--fields changed` lists only the
# exposedFields whose text differs from the previous snapshot's (all of
# them at the first), and names beside `changed` narrow it. The values are
# the spec's defaults (6.50 Transform, 6.27 Material, 6.12 Coordinate) and
# what the timeline sets; setting a field to the value it has is no change.
#   snap_fields.sh VRML_SNAP
set -u
snap=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/w.wrl" <<'WRL'
#VRML V2.0 utf8
DEF T Transform { children Shape { appearance Appearance { material DEF M Material { } } geometry Box { } } }
Shape { geometry PointSet { coord DEF C Coordinate { point [ 0 0 0 ] } } }
WRL
cat > "$tmp/t.timeline" <<'TL'
1 set T.set_translation 1 2 3
1 set M.set_diffuseColor 0.5 0.25 1
2 set T.set_translation 1 2 3
2 set C.set_point [0 0 0, 1 -0 0.5]
3 snap
3 snap
TL
fail=0
fields_of() { sed 's/.*"fields":\({.*}\)}$/\1/' "$1/snapshots.jsonl"; }
check() { # name, expected lines, snap options...
    local name=$1 want=$2
    shift 2
    rm -rf "$tmp/out"
    if ! "$snap" "$tmp/w.wrl" --at 0,1,2 --timeline "$tmp/t.timeline" --size 32x24 --out "$tmp/out" "$@" \
        > /dev/null 2> "$tmp/err"; then
        echo "FAIL: $name: exit $?: $(cat "$tmp/err")"
        fail=1
        return
    fi
    if [ "$(fields_of "$tmp/out")" != "$want" ]; then
        echo "FAIL: $name: fields were"
        fields_of "$tmp/out"
        echo "expected"
        echo "$want"
        fail=1
    fi
}
all='{"T.center":[0,0,0],"T.children":["Shape#1"],"T.rotation":[0,0,1,0],"T.scale":[1,1,1],"T.scaleOrientation":[0,0,1,0],"T.translation":[0,0,0],"M.ambientIntensity":0.2,"M.diffuseColor":[0.8,0.8,0.8],"M.emissiveColor":[0,0,0],"M.shininess":0.2,"M.specularColor":[0,0,0],"M.transparency":0,"C.point":[[0,0,0]]}'
check "changed" "$all
{\"T.translation\":[1,2,3],\"M.diffuseColor\":[0.5,0.25,1]}
{\"C.point\":[[0,0,0],[1,-0,0.5]]}
{}
{}" --fields changed
check "changed, narrowed" '{"T.translation":[0,0,0],"C.point":[[0,0,0]]}
{"T.translation":[1,2,3]}
{"C.point":[[0,0,0],[1,-0,0.5]]}
{}
{}' --fields C.point,changed,T.translation
check "listed" '{"T.translation":[0,0,0]}
{"T.translation":[1,2,3]}
{"T.translation":[1,2,3]}
{"T.translation":[1,2,3]}
{"T.translation":[1,2,3]}' --fields T.translation
all1=${all/'"T.translation":[0,0,0]'/'"T.translation":[1,2,3]'}
all1=${all1/'"M.diffuseColor":[0.8,0.8,0.8]'/'"M.diffuseColor":[0.5,0.25,1]'}
all2=${all1/'"C.point":[[0,0,0]]'/'"C.point":[[0,0,0],[1,-0,0.5]]'}
check "default" "$all
$all1
$all2
$all2
$all2"
[ $fail = 0 ] && echo "snap --fields: passed"
exit $fail
