/* What grouping and bindable nodes change in the picture (issue 4 item
 * 4), checked at pixels whose colour follows from the spec by hand:
 * unlit shapes are white or their Color (Table 4.5), so a pixel tells
 * which shape is there. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include "test_util.h"

#include "../src/events/bindable.h"
#include "../src/nodes/scene_walk.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/image_io.h"
#include "../src/render/renderer.h"

#include <math.h>
#include <stdlib.h>
#include <unistd.h>

#define W 64
#define H 48

#include "render_fixture.h"

/* Renders text; returns the RGB at (x, y), rows from the top. */
static void pixel(Gpu *g, const char *text, int x, int y, unsigned char rgb[3])
{
    Parsed p;
    parse_scene(g, &p, text);
    memcpy(rgb, draw_scene(g, p.scene) + ((size_t)(H - 1 - y) * W + (size_t)x) * 4, 3);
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

/* An ImageTexture none of whose URLs reads is drawn untextured (the
 * Material's colour) with one warning at its statement, not one a frame;
 * a PROTO instance is named by the instance's statement. */
static void test_unreadable_texture_warns(void **state)
{
    Gpu *g = *state;
    Parsed p;
    parse_scene(g, &p, "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\nNavigationInfo { headlight FALSE }\n"
                    "PROTO Tex [] { ImageTexture { url \"inside-proto.png\" } }\n"
                    "Shape { appearance Appearance { material Material { emissiveColor 0 1 0 }\n"
                    "  texture ImageTexture { url [ \"no-such-file.png\" \"nor-this.jpg\" ] } }\n"
                    "  geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
                    "    coordIndex [ 0 1 2 3 ] } }\n"
                    "Transform { translation 5 0 0 children Shape { appearance Appearance { texture Tex { } }\n"
                    "  geometry Box { } } }\n");
    DiagList *d = &g->diags;
    diag_free(d);
    const unsigned char *px = NULL;
    for (int frame = 0; frame < 2; frame++)
        px = draw_scene(g, p.scene) + ((size_t)(H / 2) * W + W / 2) * 4;
    DiagList warnings = *d; /* taken: the fixture's list starts again */
    diag_init(d);
    diag_print(&warnings, stdout);
    assert_int_equal(warnings.count, 2);
    assert_true(warnings.items[0].line == 6 && strstr(warnings.items[0].message, "2 urls") &&
                strstr(warnings.items[0].message, "no-such-file.png"));
    assert_true(warnings.items[1].line == 9 && strstr(warnings.items[1].message, "inside-proto.png"));
    assert_true(px[0] < 3 && px[1] > 252 && px[2] < 3); /* the emissive green, untextured */
    diag_free(&warnings);
    parsed_free(&p);
}

/* A texture whose image changes is made again in its place, so the
 * others keep theirs: three boxes, the middle one's texture changed in
 * one frame and the right one's in the next (had a changed texture
 * moved to the end, the middle box would show the right one's). */
static void set_texel(const Scene *s, size_t statement, uint32_t rgb)
{
    const Node *t = ((Node **)field_of(top_node(s, statement), "children")->u.mf.data)[0];
    t = field_of(field_of(t, "appearance")->u.node, "texture")->u.node;
    ((Value *)field_of(t, "image"))->u.img.pixels[0] = rgb;
    ((Node *)t)->changes++;
}

static void expect_texels(const unsigned char *px, const uint32_t rgb[3])
{
    for (int k = 0; k < 3; k++) {
        const unsigned char *c = px + ((size_t)(H / 2) * W + (size_t)(W / 2 + (k - 1) * W / 4)) * 4;
        assert_true(c[0] == (rgb[k] >> 16 & 255) && c[1] == (rgb[k] >> 8 & 255) && c[2] == (rgb[k] & 255));
    }
}

static void test_texture_changes(void **state)
{
    Gpu *g = *state;
    Parsed p;
    char text[2048] = "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\n";
    uint32_t rgb[3] = { 0xff0000, 0x00ff00, 0x0000ff };
    for (int k = 0; k < 3; k++) {
        char shape[300];
        snprintf(shape, sizeof shape,
                 "Transform { translation %g 0 0 children Shape { appearance Appearance {\n"
                 "  texture PixelTexture { image 1 1 3 0x%06x } } geometry Box { size 0.5 0.5 0.5 } } }\n",
                 (k - 1) * 0.6, (unsigned)rgb[k]);
        strcat(text, shape);
    }
    parse_scene(g, &p, text);
    expect_texels(draw_scene(g, p.scene), rgb);
    rgb[1] = 0xffff00;
    set_texel(p.scene, 2, rgb[1]);
    expect_texels(draw_scene(g, p.scene), rgb);
    rgb[2] = 0x00ffff;
    set_texel(p.scene, 3, rgb[2]);
    expect_texels(draw_scene(g, p.scene), rgb);
    parsed_free(&p);
}

/* A solid shape under a mirroring transform is drawn with glFrontFace
 * GL_CW; the next frame's Background must not be culled by it. */
static void test_background_after_mirrored_shape(void **state)
{
    const char *text = "#VRML V2.0 utf8\nViewpoint { position 0 0 5 }\nBackground { skyColor [ 1 0 0 ] }\n"
                       "Transform { scale -1 1 1 children Shape { appearance Appearance { material Material { } } "
                       "geometry Box { } } }\n";
    expect_pixel(*state, text, 1, 1, 255, 0, 0);
    expect_pixel(*state, text, 1, 1, 255, 0, 0);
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

/* 4.6.10 / 6.53: the bound Viewpoint's position follows a route: a
 * PositionInterpolator from (0 0 10) to (0 0 2) over a 4 s cycle puts the
 * eye at (0 0 8) at t = 1 and at (0 0 6) at t = 2. */
static void test_viewpoint_animated_by_route(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, "#VRML V2.0 utf8\nDEF V Viewpoint { position 0 0 10 }\n"
                    "DEF T TimeSensor { cycleInterval 4 loop TRUE }\n"
                    "DEF P PositionInterpolator { key [ 0 1 ] keyValue [ 0 0 10, 0 0 2 ] }\n"
                    "ROUTE T.fraction_changed TO P.set_fraction\nROUTE P.value_changed TO V.set_position\n");
    assert_non_null(p.scene);
    SimClock clock;
    sim_clock_init(&clock, 0);
    World *w = world_new(p.scene, &clock.base);
    assert_non_null(w);
    static const double want[3] = { 10, 8, 6 };
    for (int k = 0; k < 3; k++) {
        sim_clock_set(&clock, k);
        world_tick(w);
        Bound b = { world_bound(w, BIND_VIEWPOINT), NULL, NULL, NULL, NULL, NULL, false };
        assert_ptr_equal(b.viewpoint, top_node(p.scene, 0));
        Frame f;
        assert_true(frame_collect(p.scene, &b, &f));
        assert_true(fabs(f.eye[2] - want[k]) < 1e-6);
        frame_free(&f);
    }
    world_free(w);
    parsed_free(&p);
}

/* A texture with alpha blends like a transparent Material, so it is
 * drawn after the opaque shapes whatever the file order: the RGBA pixel
 * (255, 0, 0, 128) over green gives (128, 127, 0). */
static void test_alpha_texture_sorted(void **state)
{
    expect_pixel(*state,
                 "#VRML V2.0 utf8\nViewpoint { position 0 0 5 }\n"
                 "Transform { translation 0 0 2 children Shape { appearance Appearance {"
                 " texture PixelTexture { image 1 1 4 0xFF000080 } } geometry Box {} } }\n"
                 "Shape { geometry IndexedFaceSet { coord Coordinate { point [ -3 -3 0, 3 -3 0, 3 3 0, -3 3 0 ] }"
                 " coordIndex [ 0 1 2 3 ] colorPerVertex FALSE color Color { color [ 0 1 0 ] } } }\n",
                 W / 2, H / 2, 128, 127, 0);
}

/* 6.26: the distance is measured in the LOD's own coordinates: under
 * scale 10 a viewer 10 away is 1 away, within range 5: level 0. */
static void test_lod_in_local_coordinates(void **state)
{
    expect_pixel(*state,
                 "#VRML V2.0 utf8\nViewpoint { position 0 0 10 }\n"
                 "Transform { scale 10 10 10 children LOD { range [ 5 ] level [ " QUAD("1 0 0") " " QUAD("0 1 0") " ] } }\n",
                 W / 2, H / 2, 255, 0, 0);
}

/* A group added inside itself (4.4.2.1 leaves it undefined): the picture
 * is still drawn, in bounded time, each shape once. */
static void test_cycle_in_graph(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, "#VRML V2.0 utf8\nDEF A Group { children [ DEF B Group {} DEF C Group {} Shape { geometry Box {} } ] }\n");
    assert_non_null(p.scene);
    SimClock clock;
    sim_clock_init(&clock, 0);
    World *w = world_new(p.scene, &clock.base);
    Node *a = world_find(w, "A"), *b = world_find(w, "B"), *c = world_find(w, "C");
    Value v;
    value_init(&v, VT_MFNode);
    v.u.mf.count = 1;
    v.u.mf.data = &a;
    world_send(w, b, node_type_field(b->type, "addChildren"), &v, 0);
    world_send(w, c, node_type_field(c->type, "addChildren"), &v, 0);
    world_tick(w);
    Frame f;
    assert_true(frame_collect(p.scene, NULL, &f));
    assert_int_equal(f.count, 1);
    frame_free(&f);
    world_free(w);
    parsed_free(&p);
}

/* 6.22 ImageTexture from a file beside the world (a relative URL); the
 * image's top row is the top of the texture (t = 1). Unlit, an RGB
 * texture gives the pixel colour as is (Table 4.5). The 8x8 image has
 * four single-coloured quarters, so each quarter's centre is exact even
 * with filtering. */
static void test_image_texture(void **state)
{
    Gpu *g = *state;
    char dir[] = "/tmp/vrml-tex-XXXXXX";
    assert_non_null(mkdtemp(dir));
    unsigned char img[8 * 8 * 3];
    static const unsigned char quarter[4][3] = { { 255, 0, 0 }, { 0, 255, 0 }, { 0, 0, 255 }, { 255, 255, 255 } };
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            memcpy(img + (y * 8 + x) * 3, quarter[(y >= 4) * 2 + (x >= 4)], 3); /* red top left */
    char png[300], world[300], err[256];
    snprintf(png, sizeof png, "%s/quarters.png", dir);
    snprintf(world, sizeof world, "%s/world.wrl", dir);
    assert_true(image_write_png_rgb8(png, img, 8, 8, err, sizeof err));
    FILE *f = fopen(world, "w");
    assert_non_null(f);
    fputs("#VRML V2.0 utf8\nViewpoint { position 0 0 2.5 }\n"
          "Shape { appearance Appearance { texture ImageTexture { url [ \"missing.png\" \"quarters.png\" ] } }"
          " geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }"
          " coordIndex [ 0 1 2 3 ] } }\n", f);
    fclose(f);
    Parsed p;
    parsed_file(&p, world);
    assert_non_null(p.scene);
    renderer_reset(g->r);
    const unsigned char *image = draw_scene(g, p.scene);
    /* the quad spans 2 / (2 * 2.5 tan(fov/2)) of the height: quarter
     * centres at +-0.5 in x and y */
    double th = tan(0.785398 / 2), tw = th * W / H;
    for (int q = 0; q < 4; q++) {
        double x = (q & 1) ? 0.5 : -0.5, y = (q & 2) ? -0.5 : 0.5;
        int px = (int)((x / (2.5 * tw) + 1) / 2 * W), py = (int)((1 - y / (2.5 * th)) / 2 * H);
        const unsigned char *c = image + ((size_t)(H - 1 - py) * W + (size_t)px) * 4;
        if (memcmp(c, quarter[q], 3) != 0)
            fprintf(stderr, "quarter %d at %d,%d: %u %u %u\n", q, px, py, c[0], c[1], c[2]);
        assert_memory_equal(c, quarter[q], 3);
    }
    parsed_free(&p);
    unlink(png);
    unlink(world);
    rmdir(dir);
}

/* Image files are read through OpenImageIO, opened at the first one
 * (image_library.h): when it cannot be opened, each ImageTexture is
 * warned of with the reason and drawn untextured; nothing else fails. */
static void test_image_reader_missing_warns(void **state)
{
    Gpu *g = *state;
    ImageLibrary saved = g->h.library;
    image_library_init(&g->h.library, "libvrml_no_such_reader.so");
    Parsed p;
    parse_scene(g, &p, "#VRML V2.0 utf8\nViewpoint { position 0 0 3 }\nNavigationInfo { headlight FALSE }\n"
                    "Shape { appearance Appearance { material Material { emissiveColor 0 1 0 }\n"
                    "  texture ImageTexture { url \"any.png\" } }\n"
                    "  geometry IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
                    "    coordIndex [ 0 1 2 3 ] } }\n");
    DiagList *d = &g->diags;
    diag_free(d);
    const unsigned char *px = draw_scene(g, p.scene) + ((size_t)(H / 2) * W + W / 2) * 4;
    DiagList warnings = *d;
    diag_init(d);
    diag_print(&warnings, stdout);
    assert_int_equal(warnings.count, 1);
    assert_int_equal(warnings.items[0].line, 5);
    assert_non_null(strstr(warnings.items[0].message, "cannot load the image reader libvrml_no_such_reader.so"));
    assert_true(px[0] < 3 && px[1] > 252 && px[2] < 3); /* the emissive green, untextured */
    diag_free(&warnings);
    parsed_free(&p);
    image_library_free(&g->h.library);
    g->h.library = saved;
}

/* A new scene drawn with the renderer that drew a freed one: its nodes
 * may sit at the freed nodes' addresses, with the same ids and change
 * counts, but the caches are keyed by node_key (the scene's serial too),
 * so nothing of the old scene is drawn: the frame is a fresh renderer's.
 * The two worlds are alike but for a Box's size and a texel (red, then
 * blue), so the second's nodes are likely made where the first's were. */
static void test_new_scene_at_old_addresses(void **state)
{
    Gpu *g = *state;
    static const char *const worlds[2] = {
        "#VRML V2.0 utf8\nViewpoint { position 0 0 4 }\n"
        "Shape { appearance Appearance { texture PixelTexture { image 1 1 3 0xFF0000 } }"
        " geometry Box { size 0.5 0.5 0.5 } }\n",
        "#VRML V2.0 utf8\nViewpoint { position 0 0 4 }\n"
        "Shape { appearance Appearance { texture PixelTexture { image 1 1 3 0x0000FF } }"
        " geometry Box { size 2 2 2 } }\n",
    };
    static unsigned char fresh[2][W * H * 4];
    for (int k = 0; k < 2; k++) {
        renderer_reset(g->r); /* as a fresh renderer has nothing */
        Parsed p;
        parse_scene(g, &p, worlds[k]);
        memcpy(fresh[k], draw_scene(g, p.scene), sizeof fresh[k]);
        parsed_free(&p);
    }
    /* the second box is blue and reaches past where the first ended */
    const unsigned char *c = fresh[1] + ((size_t)(H / 2) * W + W / 2 + W / 5) * 4;
    assert_true(c[2] > 100 && c[0] < 10);
    assert_memory_not_equal(fresh[0], fresh[1], sizeof fresh[0]);
    for (int k = 0; k < 8; k++) {
        Parsed p;
        parse_scene(g, &p, worlds[k % 2]);
        assert_memory_equal(draw_scene(g, p.scene), fresh[k % 2], sizeof fresh[0]);
        parsed_free(&p);
    }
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
        cmocka_unit_test(test_viewpoint_animated_by_route),
        cmocka_unit_test(test_alpha_texture_sorted),
        cmocka_unit_test(test_lod_in_local_coordinates),
        cmocka_unit_test(test_cycle_in_graph),
        cmocka_unit_test(test_image_texture),
        cmocka_unit_test(test_background_after_mirrored_shape),
        cmocka_unit_test(test_unreadable_texture_warns),
        cmocka_unit_test(test_texture_changes),
        cmocka_unit_test(test_new_scene_at_old_addresses),
        cmocka_unit_test(test_image_reader_missing_warns),
    };
    return run_both_ways(tests);
}
