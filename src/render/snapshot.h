/* One snapshot: the frame's pixels as DIR/NNNN.png and one line of the
 * snapshot log (snapshot_log.h). */
#ifndef VRML_SNAPSHOT_H
#define VRML_SNAPSHOT_H

#include "../events/world.h"
#include "headless.h"
#include "../nodes/scene_walk.h"
#include "snapshot_log.h"

#include <stdio.h>

typedef struct {
    const char *dir;
    SnapshotLog *log; /* NULL: images only */
} SnapshotSink;

/* rgb: width*height*3 bytes, rows top to bottom. False with an error in
 * diags when a file cannot be written. */
bool snapshot_write(const SnapshotSink *sink, int index, double t, const unsigned char *rgb,
                    int width, int height, World *w, const Scene *s, const Frame *f,
                    bool headlight, DiagList *diags);

/* The pixels of the frame just drawn (renderer_draw leaves it in the
 * context's framebuffer 0, glFinish done), width x height RGBA, rows
 * bottom to top, valid until the next call: OSMesa's are in memory
 * already (snapshot_take), any other context's are read back
 * (snapshot_read_framebuffer). NULL when they cannot be had. */
typedef const unsigned char *(*SnapshotPixels)(void *user, int width, int height);

/* Draws the scene as it is now (width*ss x height*ss; ss 2 is --aa, a
 * fixed 2x2 box filter) through h into the current GL context, takes its
 * pixels from pixels(user, ...) into rgb (width*height*3 bytes, rows top
 * to bottom) and writes snapshot `index` to the sink (NULL: the pixels
 * only, for the library's views). The bound nodes are
 * the World's (4.6.10). Warnings and errors to diags. This file links no
 * context: the OSMesa programs and the player share it. */
bool snapshot_draw(Headless *h, SnapshotPixels pixels, void *user, const SnapshotSink *sink, int index,
                   double t, World *w, const Scene *s, int width, int height, int ss,
                   unsigned char *rgb, DiagList *diags);

/* A SnapshotPixels for any GL context: glReadPixels of framebuffer 0 into
 * buf (a SnapshotBuffer, grown as needed; the caller frees rgba). */
typedef struct {
    unsigned char *rgba;
    size_t size;
} SnapshotBuffer;
const unsigned char *snapshot_read_framebuffer(void *buf, int width, int height);

typedef struct OffscreenContext OffscreenContext;

/* snapshot_draw into the OSMesa context ctx (width*ss x height*ss), its
 * pixels straight from its memory (snapshot_osmesa.c, in vrml_headless). */
bool snapshot_take(Headless *h, OffscreenContext *ctx, const SnapshotSink *sink, int index,
                   double t, World *w, const Scene *s, int width, int height, int ss,
                   unsigned char *rgb, DiagList *diags);

#endif
