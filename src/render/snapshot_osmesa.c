/* snapshot_take: snapshots from the OSMesa context, whose pixels are in
 * memory we own (context.h). Apart from snapshot.c so that a program with
 * another context (the player) links the snapshot code without OSMesa
 * (DESIGN 7: OSMesa and libGL in one process give black frames). */
#include "snapshot.h"

#include "context.h"

static const unsigned char *osmesa_pixels(void *ctx, int width, int height)
{
    (void)width;
    (void)height;
    return offscreen_pixels(ctx);
}

bool snapshot_take(Headless *h, OffscreenContext *ctx, const SnapshotSink *sink, int index,
                   double t, World *w, const Scene *s, int width, int height, int ss,
                   unsigned char *rgb, DiagList *diags)
{
    return snapshot_draw(h, osmesa_pixels, ctx, sink, index, t, w, s, width, height, ss, rgb, diags);
}
