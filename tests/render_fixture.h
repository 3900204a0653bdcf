/* The cmocka group fixture of the render tests: one OSMesa context of
 * W x H (macros the test defines first) and one renderer for all tests. */
#ifndef VRML_RENDER_FIXTURE_H
#define VRML_RENDER_FIXTURE_H

#include "../src/render/context.h"
#include "../src/render/renderer.h"

#include <stdio.h>

typedef struct {
    OffscreenContext *ctx;
    Renderer *r;
} Gpu;

static int setup(void **state)
{
    static Gpu gpu;
    char err[512];
    gpu.ctx = offscreen_new(W, H, err, sizeof err);
    gpu.r = gpu.ctx ? renderer_new(err, sizeof err) : NULL;
    if (!gpu.r) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    *state = &gpu;
    return 0;
}

static int teardown(void **state)
{
    Gpu *g = *state;
    renderer_free(g->r);
    offscreen_free(g->ctx);
    return 0;
}

#endif
