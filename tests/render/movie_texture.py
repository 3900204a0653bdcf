#!/usr/bin/env python3
"""MovieTexture (6.28, 4.6.9) on a movie made here: an MPEG-1 file from
ffmpeg, 4 s at 25 frames a second, red for its first second, then green,
blue and white. Snapshots sample the frame shown at given times (a Box
face filling a 64x48 view, unlit: the texture's own colour), forwards,
backwards, looping, at speed 2, frozen by stopTime, at speed 0, and
before the first start; the trace gives duration_changed and isActive;
a file that is not a movie is a warning and draws untextured; two runs
give the same bytes.

usage: movie_texture.py VRML VRML_SNAP

With startTime S and speed v, the frame at time t shows movie time
(t - S) * |v| modulo 4 (from the end when v < 0), so the colour is that
of second floor(movie time) of the movie."""
import os, subprocess, sys, tempfile

from pngfiles import read_png

vrml, snap = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp()
movie = os.path.join(tmp, "colours.mpg")
sources = []
for colour in ("red", "lime", "blue", "white"):
    sources += ["-f", "lavfi", "-i", "color=%s:s=64x48:r=25:d=1" % colour]
subprocess.run(["ffmpeg", "-v", "error", "-y"] + sources +
               ["-filter_complex", "[0][1][2][3]concat=n=4:v=1[v]", "-map", "[v]", "-c:v", "mpeg1video",
                "-q:v", "2", "-f", "mpeg", movie], check=True)
RGB = {"red": (255, 0, 0), "green": (0, 255, 0), "blue": (0, 0, 255), "white": (255, 255, 255),
       "grey": (204, 204, 204)}
fails = 0

def world(name, fields, texture=None):
    path = os.path.join(tmp, name + ".wrl")
    with open(path, "w") as f:
        f.write('#VRML V2.0 utf8\nViewpoint { position 0 0 2 }\nShape { appearance Appearance {'
                ' texture DEF M MovieTexture { url "%s" %s } } geometry Box { size 2 2 0.1 } }\n'
                % (texture or "colours.mpg", fields))
    return path

def colours(name, fields, times, texture=None):
    out = os.path.join(tmp, "out-" + name)
    r = subprocess.run([snap, world(name, fields, texture), "--at", ",".join(str(t) for t in times), "--size", "64x48",
                        "--out", out], capture_output=True, text=True)
    if r.returncode != 0 or "warning:" in r.stderr or "error:" in r.stderr:
        raise SystemExit("FAIL %s: exit %d: %s" % (name, r.returncode, r.stderr))
    return [read_png(os.path.join(out, "%04d.png" % k))(32, 24) for k in range(len(times))], out

def check(name, fields, expected):
    global fails
    times = [t for t, _ in expected]
    got, _ = colours(name, fields, times)
    for (t, want), px in zip(expected, got):
        ok = all(abs(a - b) <= 8 for a, b in zip(px, RGB[want]))
        print("%s  %s at %g: %s (wanted %s)" % ("ok  " if ok else "FAIL", name, t, px, want))
        fails += 0 if ok else 1

# forwards once from 1: red before (frame 0 while inactive), then each
# second's colour, and the last frame kept once it ends at 5
check("forwards", "startTime 1", [(0, "red"), (1.5, "red"), (2.5, "green"), (3.5, "blue"), (4.5, "white"),
                                  (5.5, "white"), (9, "white")])
# backwards once from 1: the last frame before it starts, then from the end
check("backwards", "startTime 1 speed -1", [(0, "white"), (1.5, "white"), (2.5, "blue"), (3.5, "green"),
                                            (4.5, "red"), (6, "red")])
# looping at speed 2 from 0: a cycle of 2 s
check("speed 2 looping", "startTime 0 speed 2 loop TRUE", [(0.25, "red"), (0.75, "green"), (1.25, "blue"),
                                                           (1.75, "white"), (2.25, "red"), (3.75, "white")])
# looping, stopped at 2.2: the frame of 2.2 stays
check("stopTime", "startTime 0 loop TRUE stopTime 2.2", [(1.5, "green"), (2.5, "blue"), (6, "blue")])
# speed 0: frame 0 while it runs
check("speed 0", "startTime 0 speed 0 loop TRUE", [(0.5, "red"), (2.5, "red")])

# the events: duration_changed at load, isActive at the start and the end
path = world("events", "startTime 1")
with open(path, "a") as f:
    f.write('DEF S Script { eventIn SFTime d eventIn SFBool a url "javascript: function d(v) {} function a(v) {}" }\n'
            "ROUTE M.duration_changed TO S.d\nROUTE M.isActive TO S.a\n")
r = subprocess.run([vrml, "trace", path, "--until", "6", "--step", "0.5"], capture_output=True, text=True)
want = ["0.000000 M.duration_changed S.d 4.000000", "1.000000 M.isActive S.a TRUE", "5.000000 M.isActive S.a FALSE"]
lines = [l for l in r.stdout.splitlines() if l.strip()]
if r.returncode != 0 or lines != want:
    print("FAIL events: exit %d, got %s, wanted %s: %s" % (r.returncode, lines, want, r.stderr)); fails += 1
else:
    print("ok   events: %s" % "; ".join(lines))

# not a movie: a warning at the node, drawn untextured (the Box white,
# lit by nothing: unlit white 1 1 1 without a material), -1 duration
with open(os.path.join(tmp, "notamovie.mpg"), "w") as f:
    f.write("this is not a movie\n")
out = os.path.join(tmp, "out-bad")
r = subprocess.run([snap, world("bad", "", "notamovie.mpg"), "--at", "0", "--size", "64x48", "--out", out],
                   capture_output=True, text=True)
warned = "MovieTexture: none of its 1 url could be read as a movie" in r.stderr and "bad.wrl:3:" in r.stderr
px = read_png(os.path.join(out, "0000.png"))(32, 24) if r.returncode == 0 else None
if r.returncode != 0 or not warned or px != (255, 255, 255):
    print("FAIL not a movie: exit %d, pixel %s: %s" % (r.returncode, px, r.stderr)); fails += 1
else:
    print("ok   not a movie: warned, drawn untextured")

# raw MPEG-1 video (6.28's "MPEG1-Video"), with B-frames: it has no
# timestamps of its own, so the frames go by the decoder's order; the
# frame at 0.98 s is the last red one (25 a second), at 1.02 s the first
# green one
raw = os.path.join(tmp, "raw.m1v")
subprocess.run(["ffmpeg", "-v", "error", "-y"] + sources +
               ["-filter_complex", "[0][1][2][3]concat=n=4:v=1[v]", "-map", "[v]", "-c:v", "mpeg1video",
                "-q:v", "2", "-bf", "2", "-f", "mpeg1video", raw], check=True)
got, _ = colours("raw", "startTime 0.001", [0.981, 1.021, 2.981, 3.021], "raw.m1v")
for (t, want), px in zip([(0.981, "red"), (1.021, "green"), (2.981, "blue"), (3.021, "white")], got):
    ok = all(abs(a - b) <= 8 for a, b in zip(px, RGB[want]))
    print("%s  raw m1v with B-frames at %g: %s (wanted %s)" % ("ok  " if ok else "FAIL", t, px, want))
    fails += 0 if ok else 1

# a playlist posing as a movie (HLS, without its end: FFmpeg would wait
# for more) is not a movie: warned of at once, never a hang, and it opens
# nothing else
with open(os.path.join(tmp, "list.mpg"), "w") as f:
    f.write("#EXTM3U\n#EXT-X-TARGETDURATION:1\n#EXTINF:1,\ncolours.mpg\n")
out = os.path.join(tmp, "out-list")
try:
    r = subprocess.run([snap, world("list", "", "list.mpg"), "--at", "0", "--size", "64x48", "--out", out],
                       capture_output=True, text=True, timeout=60)
    ok = r.returncode == 0 and "none of its 1 url could be read as a movie" in r.stderr
except subprocess.TimeoutExpired:
    ok, r = False, None
print("%s  a playlist is not a movie: %s" % ("ok  " if ok else "FAIL", r.stderr.strip() if r else "timed out"))
fails += 0 if ok else 1

# a movie in a data: URL, its sound heard: the picture is the same with
# and without --audio (the sound's demuxer reads on its own)
import base64
av = os.path.join(tmp, "av.mpg")
subprocess.run(["ffmpeg", "-v", "error", "-y"] + sources +
               ["-f", "lavfi", "-i", "sine=frequency=441:duration=4", "-filter_complex",
                "[0][1][2][3]concat=n=4:v=1[v]", "-map", "[v]", "-map", "4:a", "-c:v", "mpeg1video", "-q:v", "2",
                "-c:a", "mp2", "-f", "mpeg", av], check=True)
url = "data:video/mpeg;base64," + base64.b64encode(open(av, "rb").read()).decode()
path = os.path.join(tmp, "data.wrl")
with open(path, "w") as f:
    f.write('#VRML V2.0 utf8\nViewpoint { position 0 0 2 }\nShape { appearance Appearance { texture DEF M '
            'MovieTexture { url "%s" startTime 0.5 } } geometry Box { size 2 2 0.1 } }\nSound { source USE M }\n' % url)
images = []
for extra in ([], ["--audio", os.path.join(tmp, "data.wav")]):
    out = os.path.join(tmp, "out-data%d" % len(images))
    subprocess.run([snap, path, "--at", "0,1.7,2.7", "--size", "64x48", "--out", out] + extra, check=True,
                   capture_output=True)
    images.append([open(os.path.join(out, "%04d.png" % k), "rb").read() for k in range(3)])
px = read_png(os.path.join(tmp, "out-data0", "0001.png"))(32, 24)
ok = images[0] == images[1] and all(abs(a - b) <= 8 for a, b in zip(px, RGB["green"]))
print("%s  a data: movie: the same pictures with its sound heard (%s at 1.7 s)" % ("ok  " if ok else "FAIL", px))
fails += 0 if ok else 1

# the same bytes on every run
_, a = colours("again-a", "startTime 0 loop TRUE speed -1.5", [0.3, 1.7, 3.1])
_, b = colours("again-b", "startTime 0 loop TRUE speed -1.5", [0.3, 1.7, 3.1])
same = all(open(os.path.join(a, "%04d.png" % k), "rb").read() == open(os.path.join(b, "%04d.png" % k), "rb").read()
           for k in range(3))
print("%s  two runs give the same images" % ("ok  " if same else "FAIL"))
fails += 0 if same else 1
print("movie_texture: %d failed" % fails)
sys.exit(1 if fails else 0)
