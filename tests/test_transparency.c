/* Transparent surfaces blend in depth order per pixel (depth peeling,
 * peel.h), whatever order their shapes' box centres give. Every surface
 * is unlit in effect (no lights, no headlight, diffuse 0): its colour is
 * its emissiveColor and its alpha 1 - transparency (4.14, Table 4.6),
 * over a white sky. Blending colour c of alpha a over what is behind, b,
 * gives a c + (1 - a) b; the expected pixels are worked out that way, in
 * the true order, below. */
#include "test_util.h"

#include <math.h>
#include <stdlib.h>

#define W 96
#define H 72
#include "render_fixture.h"

#define HEAD "#VRML V2.0 utf8\nViewpoint { position 0 0 10 }\nNavigationInfo { headlight FALSE }\n" \
             "Background { skyColor 1 1 1 }\n"
/* Appearance of emissive colour RGB and transparency T */
#define LOOK(rgb, t) "appearance Appearance { material Material { diffuseColor 0 0 0 ambientIntensity 0" \
                     " emissiveColor " rgb " transparency " t " } }"

/* a c + (1 - a) b, channel by channel, in [0, 255] */
static void over(const double c[3], double a, double b[3])
{
    for (int k = 0; k < 3; k++)
        b[k] = a * c[k] * 255.0 + (1.0 - a) * b[k];
}

static const double red[3] = { 1, 0, 0 }, green[3] = { 0, 1, 0 }, blue[3] = { 0, 0, 1 };

static const unsigned char *frame(Gpu *g, Parsed *p, const char *text, int layers)
{
    parse_scene(g, p, text);
    renderer_set_peel_layers(g->r, layers);
    return draw_scene(g, p->scene);
}

/* The distance of the pixel at (x, y) (rows from the top) from want. */
static double distance(const unsigned char *px, int x, int y, const double want[3])
{
    const unsigned char *c = px + ((size_t)(H - 1 - y) * W + (size_t)x) * 4;
    double d = 0;
    for (int k = 0; k < 3; k++)
        d = fmax(d, fabs(c[k] - want[k]));
    return d;
}

/* The same, saying so when it is over 1. */
static double off(const unsigned char *px, int x, int y, const double want[3])
{
    double d = distance(px, x, y, want);
    if (d > 1) {
        const unsigned char *c = px + ((size_t)(H - 1 - y) * W + (size_t)x) * 4;
        fprintf(stderr, "pixel %d,%d: %u %u %u, want %.1f %.1f %.1f\n", x, y, c[0], c[1], c[2], want[0], want[1],
                want[2]);
    }
    return d;
}

/* Two quads that cross at x = 0: red in the plane z = 0, blue from
 * z = -1 at x = -2 to z = 1 at x = 2. Both box centres are at the origin,
 * so no order of the shapes is right on both sides: red is in front on
 * the left, blue on the right. */
static const char crossing[] =
    HEAD "Shape { " LOOK("1 0 0", "0.4") " geometry IndexedFaceSet { coord Coordinate {"
    " point [ -2 -1 0, 2 -1 0, 2 1 0, -2 1 0 ] } coordIndex [ 0 1 2 3 ] } }\n"
    "Shape { " LOOK("0 0 1", "0.4") " geometry IndexedFaceSet { coord Coordinate {"
    " point [ -2 -1 -1, 2 -1 1, 2 1 1, -2 1 -1 ] } coordIndex [ 0 1 2 3 ] } }\n";

static void test_crossing_quads(void **state)
{
    Gpu *g = *state;
    double left[3] = { 255, 255, 255 }, right[3] = { 255, 255, 255 };
    over(blue, 0.6, left);
    over(red, 0.6, left);
    over(red, 0.6, right);
    over(blue, 0.6, right);
    int xl = W / 2 - W / 8, xr = W / 2 + W / 8, y = H / 2;
    Parsed p;
    const unsigned char *px = frame(g, &p, crossing, RENDER_PEEL_LAYERS);
    assert_true(off(px, xl, y, left) <= 1 && off(px, xr, y, right) <= 1);
    assert_int_equal(renderer_stats(g->r).peel_layers, 2);
    parsed_free(&p);
    /* sorted by shape, one side is wrong by far */
    px = frame(g, &p, crossing, 0);
    assert_true(fmax(distance(px, xl, y, left), distance(px, xr, y, right)) > 50);
    parsed_free(&p);
    renderer_set_peel_layers(g->r, RENDER_PEEL_LAYERS);
}

/* A green sphere inside a long red box that reaches back (its centre at
 * z = -8, farther than the sphere's at 0): the box's front face, z = 2,
 * is in front of the sphere. Solid shapes: back faces are culled. */
static const char sphere_in_box[] =
    HEAD "Transform { translation 0 0 -8 children Shape { " LOOK("1 0 0", "0.4")
    " geometry Box { size 3 3 20 } } }\n"
    "Shape { " LOOK("0 1 0", "0.4") " geometry Sphere { radius 1 } }\n";

static void test_sphere_in_box(void **state)
{
    Gpu *g = *state;
    double want[3] = { 255, 255, 255 };
    over(green, 0.6, want);
    over(red, 0.6, want);
    Parsed p;
    const unsigned char *px = frame(g, &p, sphere_in_box, RENDER_PEEL_LAYERS);
    assert_true(off(px, W / 2, H / 2, want) <= 1);
    parsed_free(&p);
    px = frame(g, &p, sphere_in_box, 0); /* the sphere painted over the nearer face */
    assert_true(distance(px, W / 2, H / 2, want) > 50);
    parsed_free(&p);
    renderer_set_peel_layers(g->r, RENDER_PEEL_LAYERS);
}

/* Three parallel quads, red at z = 0, green at 1, blue at 2: with one or
 * two layers peeled, what lies behind is blended in shape order, which is
 * right here, so every bound gives the same pixel; peeling stops at the
 * first empty layer. */
static void test_layers_behind_the_last(void **state)
{
    Gpu *g = *state;
    static const char text[] =
        HEAD "Shape { " LOOK("1 0 0", "0.4") " geometry IndexedFaceSet { coord Coordinate {"
        " point [ -2 -2 0, 2 -2 0, 2 2 0, -2 2 0 ] } coordIndex [ 0 1 2 3 ] } }\n"
        "Transform { translation 0 0 1 children Shape { " LOOK("0 1 0", "0.4")
        " geometry IndexedFaceSet { coord Coordinate {"
        " point [ -2 -2 0, 2 -2 0, 2 2 0, -2 2 0 ] } coordIndex [ 0 1 2 3 ] } } }\n"
        "Transform { translation 0 0 2 children Shape { " LOOK("0 0 1", "0.4")
        " geometry IndexedFaceSet { coord Coordinate {"
        " point [ -2 -2 0, 2 -2 0, 2 2 0, -2 2 0 ] } coordIndex [ 0 1 2 3 ] } } }\n";
    double want[3] = { 255, 255, 255 };
    over(red, 0.6, want);
    over(green, 0.6, want);
    over(blue, 0.6, want);
    static const int bounds[] = { 1, 2, 3, RENDER_PEEL_LAYERS };
    static const int peeled[] = { 1, 2, 3, 3 };
    for (int k = 0; k < 4; k++) {
        Parsed p;
        const unsigned char *px = frame(g, &p, text, bounds[k]);
        assert_true(off(px, W / 2, H / 2, want) <= 1);
        assert_int_equal(renderer_stats(g->r).peel_layers, peeled[k]);
        parsed_free(&p);
    }
    renderer_set_peel_layers(g->r, RENDER_PEEL_LAYERS);
}

/* A shape blends only when some alpha is below 1 in 8 bits: a 2- or
 * 4-component texture whose alpha is 255 everywhere, or a transparency
 * under 0.5 / 255, draws it opaque (no layer peeled); one alpha of 254,
 * or a transparency of 0.002, makes it transparent. */
static void test_opaque_alphas(void **state)
{
    Gpu *g = *state;
    static const struct { const char *appearance; int layers; } cases[] = {
        { "appearance Appearance { texture PixelTexture { image 2 1 4 0xFF0000FF 0x00FF00FF } }", 0 },
        { "appearance Appearance { texture PixelTexture { image 2 1 2 0x80FF 0x40FF } }", 0 },
        { "appearance Appearance { material Material { transparency 0.5 }"
          " texture PixelTexture { image 2 1 4 0xFF0000FF 0x00FF00FF } }", 0 },
        { "appearance Appearance { material Material { transparency 0.001 } }", 0 },
        { "appearance Appearance { texture PixelTexture { image 2 1 4 0xFF0000FF 0x00FF00FE } }", 1 },
        { "appearance Appearance { material Material { transparency 0.002 } }", 1 },
        { "appearance Appearance { material Material { transparency 0.5 }"
          " texture PixelTexture { image 2 1 3 0xFF0000 0x00FF00 } }", 1 },
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char text[1024];
        snprintf(text, sizeof text, HEAD "Shape { %s geometry Box {} }\n", cases[k].appearance);
        Parsed p;
        frame(g, &p, text, RENDER_PEEL_LAYERS);
        if (renderer_stats(g->r).peel_layers != cases[k].layers)
            fprintf(stderr, "%s: %d layers\n", cases[k].appearance, renderer_stats(g->r).peel_layers);
        assert_int_equal(renderer_stats(g->r).peel_layers, cases[k].layers);
        parsed_free(&p);
    }
}

/* An opaque quad hides what is behind it in every pass: a transparent
 * quad behind it is not seen, neither in a layer nor, with one layer and
 * a transparent quad in front taking it, behind the last layer. The
 * opaque quad is lit (its emissive colour): deferred lighting gives it a
 * set of lights. */
static void test_opaque_hides_what_is_behind(void **state)
{
    Gpu *g = *state;
    static const char text[] =
        HEAD "Shape { appearance Appearance { material Material { diffuseColor 0 0 0 emissiveColor 1 0 0 } }"
        " geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }"
        " coordIndex [ 0 1 2 3 ] } }\n"
        "Transform { translation 0 0 -1 children Shape { " LOOK("0 0 1", "0.4")
        " geometry IndexedFaceSet { coord Coordinate {"
        " point [ -5 -2 0, 5 -2 0, 5 2 0, -5 2 0 ] } coordIndex [ 0 1 2 3 ] } } }\n"
        "Transform { translation 0 0 1 children Shape { " LOOK("0 1 0", "0.4")
        " geometry IndexedFaceSet { coord Coordinate {"
        " point [ -5 -2 0, 5 -2 0, 5 2 0, -5 2 0 ] } coordIndex [ 0 1 2 3 ] } } }\n";
    double centre[3] = { 255, 0, 0 }, side[3] = { 255, 255, 255 };
    over(green, 0.6, centre);
    over(blue, 0.6, side);
    over(green, 0.6, side);
    static const int bounds[] = { RENDER_PEEL_LAYERS, 1, 0 };
    for (int k = 0; k < 3; k++) {
        Parsed p;
        const unsigned char *px = frame(g, &p, text, bounds[k]);
        assert_true(off(px, W / 2, H / 2, centre) <= 1);
        assert_true(off(px, W / 2 + W / 4, H / 2, side) <= 1);
        parsed_free(&p);
    }
    if (g->lighting == RENDER_LIGHTING_DEFERRED)
        assert_int_equal(renderer_stats(g->r).light_sets, 1);
    renderer_set_peel_layers(g->r, RENDER_PEEL_LAYERS);
}

/* Transparent lines and points peel like surfaces: in front of a
 * transparent quad, in an order shape sorting gets right, the peeled frame
 * is the sorted one, and they show. */
static void test_lines_and_points(void **state)
{
    Gpu *g = *state;
    static const char quad[] =
        HEAD "Shape { " LOOK("0 0 1", "0.4") " geometry IndexedFaceSet { coord Coordinate {"
        " point [ -2 -2 0, 2 -2 0, 2 2 0, -2 2 0 ] } coordIndex [ 0 1 2 3 ] } }\n";
    char text[2048];
    snprintf(text, sizeof text,
             "%sShape { " LOOK("1 0 0", "0.4") " geometry IndexedLineSet { coord Coordinate {"
             " point [ -1.5 -1.3 1, 1.5 1.1 1, -1.5 0.7 1, 1.5 -0.9 1 ] } coordIndex [ 0 1 -1 2 3 ] } }\n"
             "Shape { " LOOK("0 1 0", "0.4") " geometry PointSet { coord Coordinate {"
             " point [ 0.3 0.3 1.5, -0.7 0.2 1.5, 0.5 -0.6 1.5 ] } } }\n",
             quad);
    static unsigned char peeled[W * H * 4], sorted[W * H * 4], alone[W * H * 4];
    Parsed p;
    memcpy(peeled, frame(g, &p, text, RENDER_PEEL_LAYERS), sizeof peeled);
    assert_true(renderer_stats(g->r).peel_layers >= 2);
    parsed_free(&p);
    memcpy(sorted, frame(g, &p, text, 0), sizeof sorted);
    parsed_free(&p);
    memcpy(alone, frame(g, &p, quad, RENDER_PEEL_LAYERS), sizeof alone);
    parsed_free(&p);
    int worst = 0, shown = 0;
    for (size_t k = 0; k < sizeof peeled; k++) {
        if (k % 4 == 3)
            continue; /* the frame is RGB */
        worst = abs(peeled[k] - sorted[k]) > worst ? abs(peeled[k] - sorted[k]) : worst;
        shown += peeled[k] != alone[k];
    }
    assert_true(worst <= 1);
    assert_true(shown > 50);
    renderer_set_peel_layers(g->r, RENDER_PEEL_LAYERS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crossing_quads),
        cmocka_unit_test(test_sphere_in_box),
        cmocka_unit_test(test_layers_behind_the_last),
        cmocka_unit_test(test_opaque_alphas),
        cmocka_unit_test(test_lines_and_points),
        cmocka_unit_test(test_opaque_hides_what_is_behind),
    };
    return run_both_ways(tests);
}
