/* The cmocka group fixture of the render tests: one OSMesa context of
 * W x H (macros the test defines first) and one renderer for all tests.
 * run_both_ways runs the group with forward and with deferred lighting
 * (renderer.h): each test must hold for both. */
#ifndef VRML_RENDER_FIXTURE_H
#define VRML_RENDER_FIXTURE_H

#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"
#include "leak_check.h"

#include <stdio.h>

typedef struct {
    OffscreenContext *ctx;
    Headless h;
    Renderer *r;             /* h's */
    DiagList diags;          /* what the draws reported */
    RenderLighting lighting; /* the group's */
} Gpu;

static int setup(void **state)
{
    static Gpu gpu;
    diag_init(&gpu.diags);
    gpu.ctx = offscreen_new(W, H, &gpu.diags);
    if (!gpu.ctx || !headless_init(&gpu.h, NULL, &gpu.diags)) {
        diag_print(&gpu.diags, stderr);
        return -1;
    }
    gpu.r = gpu.h.renderer;
    *state = &gpu;
    return 0;
}

static int teardown(void **state)
{
    Gpu *g = *state;
    headless_free(&g->h);
    offscreen_free(g->ctx);
    diag_free(&g->diags);
    return 0;
}

/* Parses a world for a test (test_util.h). The renderer needs no reset:
 * its caches are keyed by node_key. */
static void parse_scene(Gpu *g, Parsed *p, const char *text)
{
    (void)g;
    parsed_text(p, text);
    if (!p->scene)
        diag_print(&p->diags, stderr);
    assert_non_null(p->scene);
}

/* Draws the scene's frame (its first bindables, no World) and waits for
 * it: the RGBA pixels, rows bottom to top. Warnings stay in g->diags. */
static const unsigned char *draw_scene(Gpu *g, const Scene *scene)
{
    Frame f;
    assert_true(frame_collect(scene, NULL, &f));
    size_t errors = g->diags.errors;
    bool ok = headless_draw(&g->h, &f, W, H, &g->diags);
    if (!ok || g->diags.errors > errors)
        diag_print(&g->diags, stderr);
    assert_true(ok);
    glFinish();
    frame_free(&f);
    return offscreen_pixels(g->ctx);
}

static int setup_lighting(void **state, RenderLighting how)
{
    if (setup(state))
        return -1;
    ((Gpu *)*state)->lighting = how;
    renderer_set_lighting(((Gpu *)*state)->r, how);
    return 0;
}

static int setup_forward(void **state) { return setup_lighting(state, RENDER_LIGHTING_FORWARD); }
static int setup_deferred(void **state) { return setup_lighting(state, RENDER_LIGHTING_DEFERRED); }

/* (and the leak check before exit: leak_check.h) */
#define run_both_ways(tests)                                                                          \
    leak_check_now(                                                                                   \
        _cmocka_run_group_tests("forward lighting", tests, sizeof(tests) / sizeof((tests)[0]), setup_forward, \
                                teardown) +                                                           \
        _cmocka_run_group_tests("deferred lighting", tests, sizeof(tests) / sizeof((tests)[0]), setup_deferred, \
                                teardown))

#endif
