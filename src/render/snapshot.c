/* Snapshot files: PNG plus one line of the log (snapshot_log.c). */
#include "snapshot.h"

#include "../nodes/interaction.h"
#include "gl.h"
#include "image_io.h"
#include "camera.h"
#include "renderer.h"
#include "sha256.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

bool snapshot_write(const SnapshotSink *sink, int index, double t, const unsigned char *rgb,
                    int width, int height, World *w, const Scene *s, const Frame *f,
                    bool headlight, DiagList *diags)
{
    char name[32], path[4096], err[1024];
    snprintf(name, sizeof name, "%04d.png", index);
    snprintf(path, sizeof path, "%s/%s", sink->dir, name);
    if (!image_write_png_rgb8(path, rgb, width, height, err, sizeof err)) {
        diag_add(diags, DIAG_ERROR, path, 0, 0, "%s", err);
        return false;
    }
    char digest[65];
    sha256_hex(rgb, (size_t)width * (size_t)height * 3, digest);
    if (sink->log && !snapshot_log_write(sink->log, index, t, name, digest, w, s, f, headlight)) {
        diag_add(diags, DIAG_ERROR, sink->dir, 0, 0, "cannot write snapshots.jsonl%s",
                 sink->log->line.failed ? ": out of memory" : "");
        return false;
    }
    return true;
}

/* RGBA rows bottom to top -> RGB rows top to bottom, averaging ss x ss
 * blocks. */
static void to_rgb(const unsigned char *rgba, int w, int h, int ss, unsigned char *rgb)
{
    if (ss == 1) { /* the common case, a plain copy (the sums below give the same) */
        for (int y = 0; y < h; y++) {
            const unsigned char *src = rgba + (size_t)(h - 1 - y) * (size_t)w * 4;
            unsigned char *dst = rgb + (size_t)y * (size_t)w * 3;
            for (int x = 0; x < w; x++, src += 4, dst += 3) {
                dst[0] = src[0];
                dst[1] = src[1];
                dst[2] = src[2];
            }
        }
        return;
    }
    int W = w * ss;
    unsigned n = (unsigned)(ss * ss);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int c = 0; c < 3; c++) {
                unsigned sum = 0;
                for (int dy = 0; dy < ss; dy++)
                    for (int dx = 0; dx < ss; dx++) {
                        size_t sy = (size_t)((h - 1 - y) * ss + dy), sx = (size_t)(x * ss + dx);
                        sum += rgba[(sy * (size_t)W + sx) * 4 + (size_t)c];
                    }
                rgb[((size_t)y * (size_t)w + (size_t)x) * 3 + (size_t)c] = (unsigned char)((sum + n / 2) / n);
            }
}

bool snapshot_draw(Headless *h, SnapshotPixels pixels, void *user, const SnapshotSink *sink, int index,
                   double t, World *w, const Scene *s, int width, int height, int ss,
                   unsigned char *rgb, DiagList *diags)
{
    Frame f;
    if (!interaction_frame(w, &f)) { /* what the viewer sees (the World's bound nodes) */
        diag_add(diags, DIAG_ERROR, s->url, 0, 0, "out of memory");
        return false;
    }
    bool ok = headless_draw(h, &f, width * ss, height * ss, diags);
    if (ok) {
        glFinish();
        const unsigned char *rgba = pixels(user, width * ss, height * ss);
        if (!rgba) {
            diag_add(diags, DIAG_ERROR, s->url, 0, 0, "out of memory reading the frame's pixels");
            ok = false;
        } else {
            to_rgb(rgba, width, height, ss, rgb);
            ok = !sink ||
                 snapshot_write(sink, index, t, rgb, width, height, w, s, &f, camera_headlight_on(&f), diags);
        }
    }
    frame_free(&f);
    return ok;
}

const unsigned char *snapshot_read_framebuffer(void *user, int width, int height)
{
    SnapshotBuffer *b = user;
    size_t need = (size_t)width * (size_t)height * 4;
    if (need > b->size) {
        unsigned char *p = realloc(b->rgba, need);
        if (!p)
            return NULL;
        b->rgba = p;
        b->size = need;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, b->rgba);
    return b->rgba;
}
