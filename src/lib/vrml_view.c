/* The public API's views (include/vrml/vrml.h): an OSMesa context and the
 * renderer `vrml snap` draws with, its frames taken as snap takes them
 * (snapshot_take, no files written). */
#include "vrml_internal.h"

#include "../core/alloc.h"
#include "../render/context.h"
#include "../render/headless.h"
#include "../render/snapshot.h"

#include <stdlib.h>
#include <string.h>

struct vrml_view {
    OffscreenContext *ctx;
    Headless h;
    int width, height;
};

static char *first_error(const DiagList *d)
{
    for (size_t k = 0; k < d->count; k++)
        if (d->items[k].severity == DIAG_ERROR) {
            size_t n = strlen(d->items[k].file) + strlen(d->items[k].message) + 32;
            char *s = malloc(n);
            if (s)
                snprintf(s, n, "%s: error: %s", d->items[k].file, d->items[k].message);
            return s;
        }
    return str_dup("(view): error: out of memory");
}

vrml_view *vrml_view_new(int width, int height, char **error)
{
    if (error)
        *error = NULL;
    if (width < 1 || height < 1 || width > 8192 || height > 8192) {
        if (error)
            *error = str_dup("(view): error: a view is 1 to 8192 pixels a side");
        return NULL;
    }
    vrml_view *v = calloc(1, sizeof *v);
    DiagList d;
    diag_init(&d);
    if (v) {
        v->width = width;
        v->height = height;
        v->ctx = offscreen_new(width, height, &d);
    }
    if (!v || !v->ctx || !headless_init(&v->h, NULL, &d)) {
        if (error)
            *error = first_error(&d);
        if (v)
            offscreen_free(v->ctx);
        free(v);
        diag_free(&d);
        return NULL;
    }
    diag_free(&d);
    return v;
}

int vrml_view_render(vrml_view *v, vrml_world *w, unsigned char *rgb)
{
    /* a world not yet run has bound nothing: no frame snap would give */
    if (!v || !w || !rgb || w->last < 0 || !offscreen_make_current(v->ctx))
        return -1;
    /* as snap: the world's loader finds its textures */
    v->h.images.loader = &w->loader.loader;
    bool ok = snapshot_take(&v->h, v->ctx, NULL, 0, w->last, w->w, w->scene, v->width, v->height, 1, rgb,
                            &w->warnings);
    return ok ? 0 : -1;
}

void vrml_view_free(vrml_view *v)
{
    if (!v)
        return;
    if (offscreen_make_current(v->ctx))
        headless_free(&v->h);
    offscreen_free(v->ctx);
    free(v);
}
