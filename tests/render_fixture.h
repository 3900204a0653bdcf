/* The cmocka group fixture of the render tests: one OSMesa context of
 * W x H (macros the test defines first) and one renderer for all tests.
 * run_both_ways runs the group with forward and with deferred lighting
 * (renderer.h): each test must hold for both. */
#ifndef VRML_RENDER_FIXTURE_H
#define VRML_RENDER_FIXTURE_H

#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"

#include <stdio.h>

typedef struct {
    OffscreenContext *ctx;
    Renderer *r;
    RenderLighting lighting; /* the group's */
} Gpu;

static int setup(void **state)
{
    static Gpu gpu;
    char err[512];
    gpu.ctx = offscreen_new(W, H, err, sizeof err);
    gpu.r = gpu.ctx ? headless_renderer_new(err, sizeof err) : NULL;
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

/* Parses a world for a test (test_util.h) and makes the renderer forget
 * the last one (renderer_reset: its caches are keyed by node). */
static void parse_scene(Gpu *g, Parsed *p, const char *text)
{
    parsed_text(p, text);
    if (!p->scene)
        diag_print(&p->diags, stderr);
    assert_non_null(p->scene);
    renderer_reset(g->r);
}

/* Draws the scene's frame (its first bindables, no World) and waits for
 * it: the RGBA pixels, rows bottom to top. */
static const unsigned char *draw_scene(Gpu *g, const Scene *scene)
{
    Frame f;
    char err[512];
    assert_true(frame_collect(scene, NULL, &f));
    bool ok = renderer_draw(g->r, &f, W, H, err, sizeof err);
    if (!ok)
        fprintf(stderr, "%s\n", err);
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

#define run_both_ways(tests)                                                                          \
    (_cmocka_run_group_tests("forward lighting", tests, sizeof(tests) / sizeof((tests)[0]), setup_forward, \
                             teardown) +                                                              \
     _cmocka_run_group_tests("deferred lighting", tests, sizeof(tests) / sizeof((tests)[0]), setup_deferred, \
                             teardown))

#endif
