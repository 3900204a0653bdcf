#define _POSIX_C_SOURCE 200809L /* open_memstream, mkdtemp */
/* An animated world (issue 4, test d): a ColorInterpolator drives
 * Material.diffuseColor and a ScalarInterpolator a SpotLight's intensity.
 * At each time the logged fields and the pixel at the centre follow the
 * values worked out by hand from 4.6.8 and 6.10:
 *   cycle 4 s; colour keys [0 .5 1] red, blue, red; intensity 0.2 -> 1.
 *   t 0: f 0,    red,              I 0.2 -> pixel (51, 0, 0)
 *   t 1: f 0.25, red..blue halfway in HSV the short way (through
 *        magenta, hue 300): (1 0 1),  I 0.4 -> (102, 0, 102)
 *   t 2: f 0.5,  blue,             I 0.6 -> (0, 0, 153)
 *   t 3: f 0.75, blue..red halfway: (1 0 1), I 0.8 -> (204, 0, 204)
 * The spot shines straight down on the quad, ambient 0, no headlight, so
 * the centre is I x diffuse. */
#include "test_util.h"

#include "../src/events/world.h"
#include "../src/nodes/scene_walk.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"
#include "../src/render/snapshot.h"

#include <stdlib.h>
#include <unistd.h>

#define W 64
#define H 48

static const char world[] =
    "#VRML V2.0 utf8\n"
    "Viewpoint { position 0 0 5 }\n"
    "NavigationInfo { headlight FALSE }\n"
    "DEF Spot SpotLight { location 0 0 2 direction 0 0 -1 beamWidth 0.5 cutOffAngle 0.8 }\n"
    "Shape {\n"
    "  appearance Appearance { material DEF Paint Material { diffuseColor 1 0 0 ambientIntensity 0 } }\n"
    "  geometry IndexedFaceSet { coord Coordinate { point [ -40 -40 0, 40 -40 0, 40 40 0, -40 40 0 ] }\n"
    "                            coordIndex [ 0 1 2 3 ] }\n"
    "}\n"
    "DEF Clock TimeSensor { cycleInterval 4 loop TRUE }\n"
    "DEF Hue ColorInterpolator { key [ 0 0.5 1 ] keyValue [ 1 0 0, 0 0 1, 1 0 0 ] }\n"
    "DEF Dim ScalarInterpolator { key [ 0 1 ] keyValue [ 0.2 1 ] }\n"
    "ROUTE Clock.fraction_changed TO Hue.set_fraction\n"
    "ROUTE Clock.fraction_changed TO Dim.set_fraction\n"
    "ROUTE Hue.value_changed TO Paint.set_diffuseColor\n"
    "ROUTE Dim.value_changed TO Spot.set_intensity\n";

static void test_fields_and_pixels_follow_the_interpolators(void **state)
{
    (void)state;
    static const struct { double t; const char *color, *intensity; int r, g, b; } want[] = {
        { 0, "\"Paint.diffuseColor\":[1,0,0]", "\"Spot.intensity\":0.2", 51, 0, 0 },
        { 1, "\"Paint.diffuseColor\":[1,0,1]", "\"Spot.intensity\":0.4", 102, 0, 102 },
        { 2, "\"Paint.diffuseColor\":[0,0,1]", "\"Spot.intensity\":0.6", 0, 0, 153 },
        { 3, "\"Paint.diffuseColor\":[1,0,1]", "\"Spot.intensity\":0.8", 204, 0, 204 },
    };
    DiagList d;
    diag_init(&d);
    OffscreenContext *ctx = offscreen_new(W, H, &d);
    assert_non_null(ctx);
    Headless h;
    assert_true(headless_init(&h, NULL, &d));
    Parsed p;
    parsed_text(&p, world);
    assert_non_null(p.scene);
    SimClock clock;
    sim_clock_init(&clock, 0);
    World *w = world_new(p.scene, &clock.base);
    assert_non_null(w);
    char dir[] = "/tmp/vrml-anim-XXXXXX";
    assert_non_null(mkdtemp(dir));
    unsigned char rgb[W * H * 3];
    for (int k = 0; k < 4; k++) {
        sim_clock_set(&clock, want[k].t);
        world_tick(w);
        Frame f;
        assert_true(frame_collect(p.scene, NULL, &f));
        assert_true(headless_draw(&h, &f, W, H, &d));
        glFinish();
        const unsigned char *px = offscreen_pixels(ctx);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                memcpy(rgb + ((size_t)y * W + (size_t)x) * 3, px + ((size_t)(H - 1 - y) * W + (size_t)x) * 4, 3);
        const unsigned char *c = rgb + ((size_t)(H / 2) * W + W / 2) * 3;
        printf("  t=%g: centre pixel %u %u %u\n", want[k].t, c[0], c[1], c[2]);
        assert_true(abs(c[0] - want[k].r) <= 2 && abs(c[1] - want[k].g) <= 2 && abs(c[2] - want[k].b) <= 2);
        char *log = NULL;
        size_t len = 0;
        FILE *jsonl = open_memstream(&log, &len);
        SnapshotLog slog;
        snapshot_log_init(&slog, jsonl);
        SnapshotSink sink = { dir, &slog };
        assert_true(snapshot_write(&sink, k, want[k].t, rgb, W, H, w, p.scene, &f, false, &d));
        snapshot_log_free(&slog);
        fclose(jsonl);
        if (!strstr(log, want[k].color) || !strstr(log, want[k].intensity))
            fprintf(stderr, "log: %s", log);
        assert_non_null(strstr(log, want[k].color));
        assert_non_null(strstr(log, want[k].intensity));
        free(log);
        frame_free(&f);
        char png[300];
        snprintf(png, sizeof png, "%s/%04d.png", dir, k);
        assert_int_equal(access(png, R_OK), 0);
        unlink(png);
    }
    rmdir(dir);
    world_free(w);
    parsed_free(&p);
    headless_free(&h);
    assert_int_equal(d.count, 0);
    diag_free(&d);
    offscreen_free(ctx);
}

/* Draws the scene's frame; its pixels copied to out. */
static void draw_to(Headless *h, OffscreenContext *ctx, const Scene *s, unsigned char *out, DiagList *d)
{
    Frame f;
    assert_true(frame_collect(s, NULL, &f));
    assert_true(headless_draw(h, &f, W, H, d));
    glFinish();
    memcpy(out, offscreen_pixels(ctx), (size_t)W * H * 4);
    frame_free(&f);
}

/* Issue 15: a batch some of whose shapes moved has those shapes'
 * vertices written again in place, and, culled on the CPU, only their
 * triangles culled again; the frame is the one a batch merged and culled
 * anew gives (a renderer_reset forgets every batch), byte for byte and
 * triangle for triangle, and not the frame before the move. B11 starts
 * out of view and moves in (a stale culled list would leave it out); B2
 * moves out of view. Far behind them all, B12 keeps the far plane, and
 * so the view, the same (the view of a culled list is its key). */
static void batch_moves(RenderCulling culling)
{
    DiagList d;
    diag_init(&d);
    OffscreenContext *ctx = offscreen_new(W, H, &d);
    assert_non_null(ctx);
    Headless h;
    assert_true(headless_init(&h, NULL, &d));
    renderer_set_culling(h.renderer, culling);
    char text[8192];
    size_t n = (size_t)snprintf(text, sizeof text, "#VRML V2.0 utf8\nViewpoint { position 0 0 12 }\n");
    for (int k = 0; k < 13; k++)
        n += (size_t)snprintf(text + n, sizeof text - n,
                              "DEF B%d Transform { translation %d %d %d children Shape {"
                              " appearance Appearance { material Material { diffuseColor 0.%d 0.5 0.5 } }"
                              " geometry Box { size 0.8 0.8 0.8 } } }\n",
                              k, k == 11 ? 30 : k % 4 * 2 - 3, k / 4 * 2 - 2, k == 12 ? -300 : 0, k % 10);
    Parsed p;
    parsed_text(&p, text);
    assert_non_null(p.scene);
    static unsigned char before[W * H * 4], moved[W * H * 4], anew[W * H * 4];
    draw_to(&h, ctx, p.scene, before, &d);
    /* shapes of the batch move, one of them twice */
    static const struct { int which; float x, y, z; } moves[] = {
        { 2, 0.0f, 0.25f, 1.0f }, { 7, 0.5f, 0.25f, 1.0f }, { 7, 1.0f, 0.25f, 1.0f },
        { 11, 3.0f, 2.0f, 0.0f }, { 2, -30.0f, 0.0f, 0.0f },
    };
    for (size_t k = 0; k < sizeof moves / sizeof *moves; k++) {
        Node *t = NULL;
        for (size_t j = 0; j < p.scene->node_count && !t; j++) {
            char name[8];
            snprintf(name, sizeof name, "B%d", moves[k].which);
            Node *c = p.scene->nodes[j];
            if (c && c->name && strcmp(c->name, name) == 0)
                t = c;
        }
        assert_non_null(t);
        Value v = { .type = VT_SFVec3f, .u.v = { moves[k].x, moves[k].y, moves[k].z, 0 } };
        assert_true(node_set_value(t, node_type_field(t->type, "translation"), &v));
        draw_to(&h, ctx, p.scene, moved, &d);
    }
    RenderStats in_place = renderer_stats(h.renderer);
    renderer_reset(h.renderer);
    draw_to(&h, ctx, p.scene, anew, &d);
    RenderStats merged = renderer_stats(h.renderer);
    assert_memory_not_equal(before, moved, sizeof moved);
    assert_memory_equal(moved, anew, sizeof moved);
    assert_int_equal(in_place.triangles_drawn, merged.triangles_drawn);
    assert_int_equal(in_place.triangles_culled, merged.triangles_culled);
    if (culling == RENDER_CULLING_ALL) /* back faces, and B2 out of view */
        assert_true(merged.triangles_culled >= 6 * 12 + 12);
    parsed_free(&p);
    headless_free(&h);
    assert_int_equal(d.count, 0);
    diag_free(&d);
    offscreen_free(ctx);
}

static void test_a_batch_updated_in_place_draws_as_one_merged_anew(void **state)
{
    (void)state;
    batch_moves(RENDER_CULLING_OFF);
}

static void test_a_batch_culled_again_in_part_culls_as_one_culled_anew(void **state)
{
    (void)state;
    batch_moves(RENDER_CULLING_ALL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fields_and_pixels_follow_the_interpolators),
        cmocka_unit_test(test_a_batch_updated_in_place_draws_as_one_merged_anew),
        cmocka_unit_test(test_a_batch_culled_again_in_part_culls_as_one_culled_anew),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
