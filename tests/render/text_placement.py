#!/usr/bin/env python3
"""Text placement (6.47, 6.20.3) measured on rendered images against
values computed by hand.

usage: text_placement.py VRML_SNAP

The camera is the default Viewpoint's (at 0 0 10 looking down -Z, a
vertical field of view of 0.785398 rad) at 640x480, so the Z = 0 plane
shows 10 tan(0.392699) = 4.14214 units above and below the centre: one
unit is 240 / 4.14214 = 57.941 pixels, and world X is pixel column
320 + 57.941 X (row 240 - 57.941 Y). White unlit text on black: a pixel
is ink when its red is over 128. Where ink should start or stop at a
given X, the first and last ink columns are within 1.5 pixels of it.

Measured: a line with length set spans that width; MIDDLE centres it,
BEGIN starts it at the origin, END ends it there; two lines' tops are
size * spacing apart; topToBottom FALSE puts the second line above the
first; maxExtent compresses the longest line to it."""
import os, subprocess, sys, tempfile

from pngfiles import read_png

snap = sys.argv[1]
W, H = 640, 480
UNIT = 240 / 4.14214
tmp = tempfile.mkdtemp()
fails = 0

def render(name, text):
    path = os.path.join(tmp, name + ".wrl")
    with open(path, "w") as f:
        f.write("#VRML V2.0 utf8\nShape { appearance Appearance { material Material {"
                " diffuseColor 0 0 0 emissiveColor 1 1 1 } }\n  geometry Text { %s } }\n" % text)
    out = os.path.join(tmp, name)
    r = subprocess.run([snap, path, "--at", "0", "--size", "%dx%d" % (W, H), "--out", out],
                       capture_output=True, text=True)
    if r.returncode != 0 or "warning:" in r.stderr or "error:" in r.stderr:
        raise SystemExit("FAIL %s: exit %d: %s" % (name, r.returncode, r.stderr))
    pixel = read_png(os.path.join(out, "0000.png"))
    return [[pixel(x, y)[0] > 128 for x in range(W)] for y in range(H)]

def bands(ink):
    """The runs of rows with ink, top to bottom: (first row, last row,
    first column, last column)."""
    out, y = [], 0
    while y < H:
        if any(ink[y]):
            top = y
            while y < H and any(ink[y]):
                y += 1
            cols = [x for r in range(top, y) for x in range(W) if ink[r][x]]
            out.append((top, y - 1, min(cols), max(cols)))
        y += 1
    return out

def column(x):
    return 320 + UNIT * x

def check(name, got, want, tolerance=1.5):
    global fails
    if abs(got - want) > tolerance:
        print("FAIL %s: %.1f, wanted %.1f" % (name, got, want)); fails += 1
    else:
        print("ok   %s: %.1f (wanted %.1f)" % (name, got, want))

# length 6, MIDDLE: ink from X = -3 to 3; a pixel is ink when its centre
# (column + 0.5) is inside
b = bands(render("length", 'string "HELLO" length 6 fontStyle FontStyle { justify "MIDDLE" }'))
check("length 6: first ink column", b[0][2] + 0.5, column(-3))
check("length 6: last ink column", b[0][3] + 0.5, column(3))
b = bands(render("begin", 'string "HELLO" length 2'))
check("BEGIN: the ink starts at X = 0", b[0][2] + 0.5, column(0))
check("BEGIN, length 2: it ends at X = 2", b[0][3] + 0.5, column(2))
b = bands(render("end", 'string "HELLO" length 2 fontStyle FontStyle { justify "END" }'))
check("END: the ink ends at X = 0", b[0][3] + 0.5, column(0))
b = bands(render("middle", 'string "Wide Words" fontStyle FontStyle { justify "MIDDLE" }'))
check("MIDDLE without length: centred", (b[0][2] + b[0][3] + 1) / 2, 320, 1.0)
# two lines of H (flat tops), size 1.2, spacing 1.5: tops 1.8 units apart
b = bands(render("spacing", 'string ["HHH" "HHH"] fontStyle FontStyle { size 1.2 spacing 1.5 }'))
if len(b) != 2:
    print("FAIL spacing: %d bands of ink, wanted 2" % len(b)); fails += 1
else:
    check("two lines: their tops size * spacing apart", b[1][0] - b[0][0], 1.8 * UNIT)
# a wide first line and a narrow second: topToBottom FALSE puts the
# narrow one on top, its baseline 1 unit above the first's
for ttb, wide_first in (("TRUE", True), ("FALSE", False)):
    b = bands(render("order" + ttb, 'string ["HHHHHH" "HH"] length [5 1] fontStyle FontStyle { topToBottom %s }' % ttb))
    widths = [round((x1 - x0 + 1) / UNIT) for _, _, x0, x1 in b]
    want = [5, 1] if wide_first else [1, 5]
    if widths != want:
        print("FAIL topToBottom %s: widths top to bottom %s, wanted %s" % (ttb, widths, want)); fails += 1
    else:
        print("ok   topToBottom %s: widths top to bottom %s" % (ttb, widths))
    if len(b) == 2:
        check("topToBottom %s: the tops 1 unit apart" % ttb, b[1][0] - b[0][0], UNIT)
# maxExtent 4: the longest line compressed to 4 units, the other by as
# much (its length 2 of the longest's 8: 1 unit)
b = bands(render("maxextent", 'string ["HHHH" "HH"] length [8 2] maxExtent 4'))
check("maxExtent 4: the longest line's width", b[0][3] - b[0][2] + 1, 4 * UNIT)
check("maxExtent 4: the other line's width", b[1][3] - b[1][2] + 1, 1 * UNIT)
print("text_placement: %d failed" % fails)
sys.exit(1 if fails else 0)
