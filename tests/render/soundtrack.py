#!/usr/bin/env python3
"""AudioClip and Sound (6.4, 6.42): the soundtrack `vrml snap --audio`
writes, on a tone made here (1 s of 441 Hz at amplitude 0.5, mono, 44.1
kHz), measured against values worked out by hand.

usage: soundtrack.py VRML VRML_SNAP

Gains (6.42): 1 inside the minimum ellipsoid, 0 outside the maximum,
10^(-20 (d' / d") / 20) between. The ellipsoids have a focus at the
Sound's location and cross its axis at front and back: a = (front +
back) / 2 from the centre, which sits (front - back) / 2 ahead of the
focus; at right angles to the axis the boundary is b^2 / a from the focus
(b^2 = front * back). Panned (spatialize TRUE) by equal power: left g
cos(th), right g sin(th), th = (p + 1) pi / 4, p the sine of the source's
angle from straight ahead."""
import math, os, struct, subprocess, sys, tempfile, wave

vrml, snap = sys.argv[1], sys.argv[2]
tmp = tempfile.mkdtemp()
RATE = 44100
with wave.open(os.path.join(tmp, "tone.wav"), "wb") as w:
    w.setnchannels(1); w.setsampwidth(2); w.setframerate(RATE)
    w.writeframes(b"".join(struct.pack("<h", round(16384 * math.sin(2 * math.pi * 441 * k / RATE)))
                           for k in range(RATE)))
fails = 0

def soundtrack(name, sound, until=2.0, viewpoint="Viewpoint { position 0 0 0 }", timeline=None):
    path = os.path.join(tmp, name + ".wrl")
    with open(path, "w") as f:
        f.write("#VRML V2.0 utf8\n%s\n%s\n" % (viewpoint, sound))
    wav = os.path.join(tmp, name + ".wav")
    extra = []
    if timeline:
        with open(os.path.join(tmp, name + ".txt"), "w") as f:
            f.write(timeline)
        extra = ["--timeline", os.path.join(tmp, name + ".txt")]
    r = subprocess.run([snap, path, "--at", "0,%g" % until, "--size", "16x16", "--out", os.path.join(tmp, "o-" + name),
                        "--audio", wav] + extra, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit("FAIL %s: exit %d: %s" % (name, r.returncode, r.stderr))
    with wave.open(wav) as w:
        assert w.getnchannels() == 2 and w.getframerate() == RATE and w.getsampwidth() == 2
        n = w.getnframes()
        d = struct.unpack("<%dh" % (2 * n), w.readframes(n))
    return [x / 32767 for x in d[0::2]], [x / 32767 for x in d[1::2]], r.stderr

def check(what, got, want, tol):
    global fails
    ok = abs(got - want) <= tol
    print("%s  %s: %.5f (wanted %.5f)" % ("ok  " if ok else "FAIL", what, got, want))
    fails += 0 if ok else 1

def db(x):
    return 10 ** (x / 20)

def clip(fields, extra=""):
    return 'Sound { source DEF A AudioClip { url "tone.wav" %s } %s }' % (fields, extra)

# the listener at the origin looking down -Z; the Sound moved by a Transform
def at(x, y, z, sound):
    return "Transform { translation %g %g %g children %s }" % (x, y, z, sound)

# 1. attenuation: a sphere of 2 inside one of 12, not spatialized
sphere = "minFront 2 minBack 2 maxFront 12 maxBack 12 spatialize FALSE"
for dist, gain in ((1, 1.0), (7, db(-10)), (9.5, db(-15)), (13, 0.0)):
    left, right, _ = soundtrack("sphere%g" % dist, at(0, 0, -dist, clip("startTime 0.1", sphere)), 1.2)
    check("distance %g: left peak" % dist, max(abs(x) for x in left), 0.5 * gain, 2e-4)
    check("distance %g: right peak" % dist, max(abs(x) for x in right), 0.5 * gain, 2e-4)
# 2. ellipsoids front 4 / back 1 inside front 14 / back 6, axis +Z: on the
# axis ahead (9: halfway from 4 to 14), behind (3.5: halfway from 1 to
# 6), and at right angles (5: halfway from 4*1/2.5 = 1.6 to 14*6/10 = 8.4)
egg = "direction 0 0 1 minFront 4 minBack 1 maxFront 14 maxBack 6 spatialize FALSE"
for name, pos in (("ahead", (0, 0, 9)), ("behind", (0, 0, -3.5)), ("aside", (5, 0, 0))):
    # the Sound moved so that the listener (at the origin) is at pos in
    # the Sound's coordinates
    x, y, z = pos
    left, _, _ = soundtrack("egg-" + name, at(-x, -y, -z, clip("startTime 0.1", egg)), 1.2)
    check("ellipsoid, listener %s: peak" % name, max(abs(v) for v in left), 0.5 * db(-10), 2e-4)
# 3. when it is heard: from startTime 0.5 for the clip's 1 s
left, _, _ = soundtrack("timing", clip("startTime 0.5", sphere), 2.0)
heard = [k for k, v in enumerate(left) if abs(v) > 1e-4]
check("starts at sample 0.5 * 44100", heard[0], 0.5 * RATE, 2)
check("stops 1 s later", heard[-1], 1.5 * RATE, 2)
check("the soundtrack runs to the last snapshot (2 s)", len(left), 2 * RATE, 0)
# looping, stopped at 1.25
left, _, _ = soundtrack("stop", clip("startTime 0.25 loop TRUE stopTime 1.25", sphere), 2.0)
heard = [k for k, v in enumerate(left) if abs(v) > 1e-4]
check("stopTime 1.25: the last sample heard", heard[-1], 1.25 * RATE, 2)
# pitch 2: half as long, twice the frequency (its zero crossings)
left, _, _ = soundtrack("pitch", clip("startTime 0.1 pitch 2", sphere), 1.5)
heard = [k for k, v in enumerate(left) if abs(v) > 1e-4]
check("pitch 2: heard for 0.5 s", heard[-1] - heard[0], 0.5 * RATE, 3)
crossings = sum(1 for k in range(heard[0] + 1, heard[0] + int(0.5 * RATE)) if (left[k - 1] < 0) != (left[k] < 0))
check("pitch 2: 882 Hz (crossings in 0.5 s)", crossings, 882, 3)
# set_loop TRUE while it plays (4.6.9): it plays on past its first cycle
left, _, _ = soundtrack("set-loop", clip("startTime 0.1", sphere), 2.5, timeline="0.5 set A.loop TRUE\n")
heard = [k for k, v in enumerate(left) if abs(v) > 1e-4]
check("set_loop TRUE while playing: still heard at the end (2.5 s)", heard[-1] / RATE, 2.5, 0.01)
# a url given while it runs: a looping clip whose file was missing plays
# the new one at once
left, _, _ = soundtrack("set-url", 'Sound { source DEF A AudioClip { url "missing.wav" loop TRUE } %s }' % sphere,
                        1.5, timeline='0.5 set A.url "tone.wav"\n')
heard = [k for k, v in enumerate(left) if abs(v) > 1e-4]
check("a url given at 0.5 s to a looping clip: heard from then", heard[0] / RATE if heard else -1, 0.5, 0.011)
# a movie whose sound track turns from stereo to mono halfway: no crash,
# the part in the first layout heard
parts = []
for k, layout in enumerate(("stereo", "mono")):
    part = os.path.join(tmp, "part%d.mpg" % k)
    subprocess.run(["ffmpeg", "-v", "error", "-y", "-f", "lavfi", "-i", "color=red:s=64x48:r=25:d=0.5", "-f", "lavfi",
                    "-i", "sine=frequency=441:duration=0.5", "-ac", "2" if layout == "stereo" else "1", "-c:v",
                    "mpeg1video", "-c:a", "mp2", "-f", "mpeg", part], check=True)
    parts.append(open(part, "rb").read())
with open(os.path.join(tmp, "turns.mpg"), "wb") as f:
    f.write(b"".join(parts))
left, _, err = soundtrack("turns", 'Shape { appearance Appearance { texture DEF M MovieTexture { url "turns.mpg" '
                          'startTime 0.1 } } geometry Box {} }\nSound { source USE M %s }' % sphere, 1.2)
# (ffmpeg makes its stereo from the mono sine at -3 dB a channel)
check("a sound track that changes layout: heard", max(abs(v) for v in left), 0.125 / math.sqrt(2), 0.01)
# 4. spatialize TRUE: equal power; a source right of the listener is all
# right, one ahead is centred, one 45 degrees right is cos/sin of 3 pi / 8
for name, pos, p in (("right", (1, 0, 0), 1.0), ("ahead", (0, 0, -1), 0.0), ("45", (0.7071068, 0, -0.7071068), 0.7071068)):
    left, right, _ = soundtrack("pan-" + name, at(pos[0], pos[1], pos[2], clip("startTime 0.1", "minFront 2 minBack 2 maxFront 12 maxBack 12")), 1.2)
    th = (p + 1) * math.pi / 4
    check("pan %s: left" % name, max(abs(v) for v in left), 0.5 * math.cos(th), 2e-4)
    check("pan %s: right" % name, max(abs(v) for v in right), 0.5 * math.sin(th), 2e-4)
# 5. intensity scales the samples
left, _, _ = soundtrack("intensity", clip("startTime 0.1", sphere + " intensity 0.25"), 1.2)
check("intensity 0.25", max(abs(v) for v in left), 0.125, 2e-4)
# 5b. a MovieTexture as the source (6.42): its sound track, an MP2 sine
# of ffmpeg's (amplitude 1/8) in an MPEG-1 system stream, heard from its
# startTime for its second (an MP2 coder's delay and loss aside)
subprocess.run(["ffmpeg", "-v", "error", "-y", "-f", "lavfi", "-i", "color=red:s=64x48:r=25:d=1", "-f", "lavfi",
                "-i", "sine=frequency=441:sample_rate=44100:duration=1", "-c:v", "mpeg1video", "-c:a", "mp2",
                "-b:a", "192k", "-f", "mpeg", os.path.join(tmp, "av.mpg")], check=True)
left, _, _ = soundtrack("movie", 'Shape { appearance Appearance { texture DEF M MovieTexture { url "av.mpg" '
                        'startTime 0.2 } } geometry Box {} }\nSound { source USE M %s }' % sphere, 1.5)
heard = [k for k, v in enumerate(left) if abs(v) > 1e-3]
check("a movie's sound: starts at 0.2 s", heard[0] / RATE, 0.2, 0.05)
check("a movie's sound: lasts its second", (heard[-1] - heard[0]) / RATE, 1.0, 0.05)
check("a movie's sound: its amplitude", max(abs(v) for v in left), 0.125, 0.01)
# 6. a file that is not a sound, and a MIDI file: warned of, silent
with open(os.path.join(tmp, "bad.wav"), "w") as f:
    f.write("not a sound\n")
with open(os.path.join(tmp, "song.mid"), "wb") as f:
    f.write(b"MThd\0\0\0\6\0\1\0\1\0\x60MTrk\0\0\0\4\0\xff\x2f\0")
for name, url, words in (("bad", "bad.wav", "could be read as a sound"), ("midi", "song.mid", "MIDI")):
    left, _, err = soundtrack(name, 'Sound { source AudioClip { url "%s" startTime 0.1 } }' % url, 0.5)
    ok = words in err and "AudioClip: none of its 1 url" in err and max(abs(v) for v in left) == 0
    print("%s  %s: warned, silent: %s" % ("ok  " if ok else "FAIL", name, err.strip()))
    fails += 0 if ok else 1
# 7. the events
path = os.path.join(tmp, "events.wrl")
with open(path, "w") as f:
    f.write('#VRML V2.0 utf8\n%s\nDEF S Script { eventIn SFTime d eventIn SFBool a url "javascript: function d(v) {} '
            'function a(v) {}" }\nROUTE A.duration_changed TO S.d\nROUTE A.isActive TO S.a\n' % clip("startTime 0.5", sphere))
r = subprocess.run([vrml, "trace", path, "--until", "2", "--step", "0.5"], capture_output=True, text=True)
want = ["0.000000 A.duration_changed S.d 1.000000", "0.500000 A.isActive S.a TRUE", "1.500000 A.isActive S.a FALSE"]
lines = [l for l in r.stdout.splitlines() if l.strip()]
print("%s  events: %s" % ("ok  " if lines == want else "FAIL", lines))
fails += 0 if lines == want else 1
# 8. the same bytes on every run
runs = []
for k in range(2):
    wav = os.path.join(tmp, "again%d.wav" % k)
    subprocess.run([snap, os.path.join(tmp, "pan-45.wrl"), "--at", "0,1", "--size", "16x16", "--out",
                    os.path.join(tmp, "o-again%d" % k), "--audio", wav], check=True, capture_output=True)
    runs.append(open(wav, "rb").read())
print("%s  two runs give the same bytes" % ("ok  " if runs[0] == runs[1] else "FAIL"))
fails += 0 if runs[0] == runs[1] else 1
print("soundtrack: %d failed" % fails)
sys.exit(1 if fails else 0)
