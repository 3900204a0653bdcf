/* What grouping and bindable nodes change in the picture (issue 4 item
 * 4), checked at pixels whose colour follows from the spec by hand:
 * unlit shapes are white or their Color (Table 2-5), so a pixel tells
 * which shape is there. */
#include "test_util.h"

#include "../src/render/collect.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/renderer.h"

#include <math.h>
#include <stdlib.h>

#define W 64
#define H 48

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

/* Renders text; returns the RGB at (x, y), rows from the top. */
static void pixel(Gpu *g, const char *text, int x, int y, unsigned char rgb[3])
{
    Parsed p;
    parsed_text(&p, text);
    if (!p.scene)
        diag_print(&p.diags, stderr);
    assert_non_null(p.scene);
    Frame f;
    char err[256];
    assert_true(frame_collect(p.scene, NULL, &f));
    assert_true(renderer_draw(g->r, &f, W, H, err, sizeof err));
    glFinish();
    const unsigned char *px = offscreen_pixels(g->ctx) + ((size_t)(H - 1 - y) * W + (size_t)x) * 4;
    memcpy(rgb, px, 3);
    frame_free(&f);
    parsed_free(&p);
}

static void expect_pixel(Gpu *g, const char *text, int x, int y, int r, int gr, int b)
{
    unsigned char c[3];
    pixel(g, text, x, y, c);
    if (abs(c[0] - r) > 2 || abs(c[1] - gr) > 2 || abs(c[2] - b) > 2)
        fprintf(stderr, "pixel %d,%d: %u %u %u, want %d %d %d\n", x, y, c[0], c[1], c[2], r, gr, b);
    assert_true(abs(c[0] - r) <= 2 && abs(c[1] - gr) <= 2 && abs(c[2] - b) <= 2);
}

/* A unit quad coloured rgb, facing +Z, as an unlit IndexedFaceSet. */
#define QUAD(rgb) "Shape { geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }" \
                  " coordIndex [ 0 1 2 3 ] colorPerVertex FALSE color Color { color [ " rgb " ] } } }"

static void test_switch(void **state)
{
    const char *fmt = "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n"
                      "Switch { whichChoice %d choice [ " QUAD("1 0 0") " " QUAD("0 1 0") " ] }\n";
    char text[1024];
    snprintf(text, sizeof text, fmt, 1);
    expect_pixel(*state, text, W / 2, H / 2, 0, 255, 0);
    snprintf(text, sizeof text, fmt, -1); /* nothing chosen: black */
    expect_pixel(*state, text, W / 2, H / 2, 0, 0, 0);
    snprintf(text, sizeof text, fmt, 5); /* out of range: nothing */
    expect_pixel(*state, text, W / 2, H / 2, 0, 0, 0);
}

/* 6.26: level k while the viewer's distance to center is below range[k]. */
static void test_lod_by_distance(void **state)
{
    const char *fmt = "#VRML V2.0 utf8\nViewpoint { position 0 0 %g }\n"
                      "LOD { range [ 5 ] level [ " QUAD("1 0 0") " " QUAD("0 0 1") " ] }\n";
    char text[1024];
    snprintf(text, sizeof text, fmt, 3.0);
    expect_pixel(*state, text, W / 2, H / 2, 255, 0, 0);
    snprintf(text, sizeof text, fmt, 6.0);
    expect_pixel(*state, text, W / 2, H / 2, 0, 0, 255);
}

/* 6.6: a Billboard turns its children about its axis to face the viewer:
 * a quad in the YZ plane (edge-on from +Z, so invisible) is turned to
 * face a viewer on +Z and covers the centre. */
static void test_billboard_faces_viewer(void **state)
{
    const char *fmt = "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n%s"
                      "Shape { geometry IndexedFaceSet { solid FALSE coord Coordinate {"
                      " point [ 0 -1 -1, 0 -1 1, 0 1 1, 0 1 -1 ] } coordIndex [ 0 1 2 3 ]"
                      " colorPerVertex FALSE color Color { color [ 1 1 0 ] } } }%s\n";
    char text[1024];
    snprintf(text, sizeof text, fmt, "Transform { rotation 0 1 0 1.5707963 children ", " }");
    expect_pixel(*state, text, W / 2, H / 2, 255, 255, 0); /* turned by hand: seen */
    snprintf(text, sizeof text, fmt, "Billboard { axisOfRotation 0 1 0 children ", " }");
    /* the quad's normal is +X; its local +Z is what turns to the viewer,
     * so it stays edge-on: the centre is black */
    expect_pixel(*state, text, W / 2, H / 2 - 10, 0, 0, 0);
    snprintf(text, sizeof text, fmt, "Billboard { axisOfRotation 0 1 0 children Transform { rotation 0 1 0 1.5707963 children ",
             " } }");
    expect_pixel(*state, text, W / 2, H / 2, 255, 255, 0);
}

/* 6.5: with skyColor [ c0 c1 ] skyAngle [ a ], the colour at angle t from
 * the zenith is c0 + (c1 - c0) t / a up to a, then c1. The centre of the
 * view looks at the horizon (pi/2 from the zenith): with a = pi it is
 * halfway. No groundAngle: no ground. */
static void test_background_sky(void **state)
{
    expect_pixel(*state,
                 "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n"
                 "Background { skyColor [ 0 0 1, 1 1 0 ] skyAngle [ 3.14159265 ] }\n",
                 W / 2, H / 2, 128, 128, 128);
    /* ground: green at the nadir to red at 1.6 rad from it. The last row's
     * centre is atan(0.979 tan(fov/2)) = 0.3854 rad below the horizon,
     * 1.1854 rad from the nadir: t = 0.7409, (0.741, 0.259, 0) */
    expect_pixel(*state,
                 "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n"
                 "Background { skyColor [ 0 0 1 ] groundColor [ 0 1 0, 1 0 0 ] groundAngle [ 1.6 ] }\n",
                 W / 2, H - 1, 189, 66, 0);
    /* the top row sees the sky: blue */
    expect_pixel(*state,
                 "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n"
                 "Background { skyColor [ 0 0 1 ] groundColor [ 0 1 0, 1 0 0 ] groundAngle [ 1.6 ] }\n",
                 W / 2, 0, 0, 0, 255);
}

/* No Background: black; and the headlight lights a Material with no
 * lights in the file (intensity 1 straight on: the diffuse colour). */
static void test_headlight_and_black(void **state)
{
    expect_pixel(*state, "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n", W / 2, H / 2, 0, 0, 0);
    expect_pixel(*state,
                 "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n"
                 "Shape { appearance Appearance { material Material { diffuseColor 0.2 0.4 0.6 ambientIntensity 0 } }"
                 " geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }"
                 " coordIndex [ 0 1 2 3 ] } }\n",
                 W / 2, H / 2, 51, 102, 153);
}

/* Transparency 0.5 over an opaque red quad behind: blended (4.14: alpha
 * is 1 - transparency), drawn after the opaque one whatever the order. */
static void test_transparency_blends(void **state)
{
    expect_pixel(*state,
                 "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\nNavigationInfo { headlight FALSE }\n"
                 "Transform { translation 0 0 0.5 children Shape { appearance Appearance { material Material {"
                 " emissiveColor 0 0 1 diffuseColor 0 0 0 ambientIntensity 0 transparency 0.5 } }"
                 " geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }"
                 " coordIndex [ 0 1 2 3 ] } } }\n" QUAD("1 0 0") "\n",
                 W / 2, H / 2, 128, 0, 128);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_switch),
        cmocka_unit_test(test_lod_by_distance),
        cmocka_unit_test(test_billboard_faces_viewer),
        cmocka_unit_test(test_background_sky),
        cmocka_unit_test(test_headlight_and_black),
        cmocka_unit_test(test_transparency_blends),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
