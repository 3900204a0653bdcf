/* One snapshot: the frame's pixels as DIR/NNNN.png and one JSON line of
 * state (issue 4): index, time, image name, SHA-256 of the RGB bytes,
 * the lights in effect, and every exposedField of every DEF-named node
 * (or the ones asked for) in file order. Floats print %.6g, SFTime %.6f. */
#ifndef VRML_SNAPSHOT_H
#define VRML_SNAPSHOT_H

#include "../events/world.h"
#include "headless.h"
#include "../nodes/scene_walk.h"

#include <stdio.h>

typedef struct {
    const char *dir;
    FILE *jsonl;
    const char *const *fields; /* "Label.field" names, NULL-terminated; NULL: all */
} SnapshotSink;

/* rgb: width*height*3 bytes, rows top to bottom. False with an error in
 * diags when a file cannot be written. */
bool snapshot_write(const SnapshotSink *sink, int index, double t, const unsigned char *rgb,
                    int width, int height, World *w, const Scene *s, const Frame *f,
                    bool headlight, DiagList *diags);

typedef struct OffscreenContext OffscreenContext;

/* Draws the scene as it is now into the offscreen context (width*ss x
 * height*ss; ss 2 is --aa, a fixed 2x2 box filter), reads it back into
 * rgb (width*height*3 bytes, rows top to bottom) and writes snapshot
 * `index` to the sink. The bound nodes are the World's (4.6.10).
 * Warnings and errors to diags. */
bool snapshot_take(Headless *h, OffscreenContext *ctx, const SnapshotSink *sink, int index,
                   double t, World *w, const Scene *s, int width, int height, int ss,
                   unsigned char *rgb, DiagList *diags);

#endif
