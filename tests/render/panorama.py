#!/usr/bin/env python3
"""Background panorama faces (6.5), seen from six viewpoints: each face of
the cube shows its own image, the right way round (the side faces with +Y
up, the top with +Z up, the bottom with -Z up, each as if displayed
normally in 2D), and an image's transparent texels show the sky.

usage: panorama.py VRML_SNAP

Each face's image is 2x2 texels: red 40 * face + 20 names the face, green
the quadrant (0 top left, 1 top right, 2 bottom left, 3 bottom right:
30 + 60 * quadrant), blue 200. With a 90 degree view at 200x200, the
pixel (50, 50) looks at the face's top left texel's centre, (150, 150)
at its bottom right one. The front face's top left texel is transparent:
the sky (0 0 1) shows there."""
import os, subprocess, sys, tempfile

from pngfiles import png, read_png

snap = sys.argv[1]
FACES = ["back", "bottom", "front", "left", "right", "top"]

tmp = tempfile.mkdtemp()
for k, name in enumerate(FACES):
    texel = lambda q: (40 * k + 20, 30 + 60 * q, 200, 0 if (name == "front" and q == 0) else 255)
    png(os.path.join(tmp, name + ".png"), [[texel(0), texel(1)], [texel(2), texel(3)]], True)
views = {"front": "0 1 0 0", "back": "0 1 0 3.14159265", "left": "0 1 0 1.57079633",
         "right": "0 1 0 -1.57079633", "top": "1 0 0 1.57079633", "bottom": "1 0 0 -1.57079633"}
with open(os.path.join(tmp, "world.wrl"), "w") as f:
    f.write("#VRML V2.0 utf8\n")
    f.write("Background { skyColor 0 0 1 %s }\n" % " ".join('%sUrl "%s.png"' % (n, n) for n in FACES))
    for name, rot in views.items():
        f.write("DEF %s Viewpoint { fieldOfView 1.57079633 orientation %s }\n" % (name.upper(), rot))
fails = 0
for name in views:
    out = os.path.join(tmp, "out-" + name)
    r = subprocess.run([snap, os.path.join(tmp, "world.wrl"), "--at", "0", "--size", "200x200",
                        "--viewpoint", name.upper(), "--out", out], capture_output=True, text=True)
    # (a sanitizer build's LeakSanitizer lists the suppressions it used)
    if r.returncode != 0 or "warning:" in r.stderr or "error:" in r.stderr:
        print("FAIL %s: exit %d: %s" % (name, r.returncode, r.stderr)); fails += 1; continue
    pixel = read_png(os.path.join(out, "0000.png"))
    k = FACES.index(name)
    for q, (x, y) in enumerate([(50, 50), (150, 50), (50, 150), (150, 150)]):
        want = (0, 0, 255) if (name == "front" and q == 0) else (40 * k + 20, 30 + 60 * q, 200)
        got = pixel(x, y)
        if any(abs(g - w) > 2 for g, w in zip(got, want)):
            print("FAIL %s, quadrant %d at (%d, %d): %s, wanted %s" % (name, q, x, y, got, want)); fails += 1
        else:
            print("ok   %s, quadrant %d: %s" % (name, q, got))
# A face is made again only when its URLs change: other fields changing
# (skyColor sent in three times) neither read its image again nor repeat
# the warning of one that cannot be read; a face whose URLs are cleared
# shows the sky at once.
with open(os.path.join(tmp, "changing.wrl"), "w") as f:
    f.write('#VRML V2.0 utf8\nDEF BG Background { skyColor 0 0 1 frontUrl "front.png" backUrl "missing.png" }\n'
            'Viewpoint { fieldOfView 1.57079633 }\n')
with open(os.path.join(tmp, "changing.txt"), "w") as f:
    f.write("0.1 set BG.set_skyColor [ 0 0 1 ]\n0.2 set BG.set_skyColor [ 0 0 1 ]\n"
            "0.3 set BG.set_skyColor [ 0 0 1 ]\n0.4 set BG.set_frontUrl [ ]\n")
out = os.path.join(tmp, "out-changing")
r = subprocess.run([snap, os.path.join(tmp, "changing.wrl"), "--at", "0,0.15,0.25,0.35,0.45", "--size", "200x200",
                    "--timeline", os.path.join(tmp, "changing.txt"), "--out", out], capture_output=True, text=True)
warned = r.stderr.count("none of its backUrl could be read")
if r.returncode != 0 or warned != 1:
    print("FAIL changing: exit %d, %d warnings for backUrl (wanted 1): %s" % (r.returncode, warned, r.stderr)); fails += 1
else:
    print("ok   the missing face is warned of once")
    before, after = read_png(os.path.join(out, "0003.png"))(150, 150), read_png(os.path.join(out, "0004.png"))(150, 150)
    if abs(before[0] - 100) > 2 or after != (0, 0, 255):
        print("FAIL changing: the front face at 0.35 %s (wanted red 100), at 0.45 %s (wanted the sky)" % (before, after))
        fails += 1
    else:
        print("ok   a face whose URLs are cleared shows the sky")
print("panorama: %d failed" % fails)
sys.exit(1 if fails else 0)
