/* What the renderer says once, and the memory its caches keep: a mesh
 * that cannot be built is warned of once however often its node changes;
 * lights past the shaders' limit once for each world; renderer_reset
 * warns again, as a new renderer; decoded texture pixels go once the GPU
 * has them and come back when it needs them again; an image larger than
 * the GPU takes is halved until it fits. */
#include "test_util.h"

#include "../src/core/alloc.h"
#include "../src/nodes/scene_walk.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/renderer.h"
#include "../src/render/shaders.h"
#include "../src/render/textures.h"

#include <stdlib.h>

#define W 32
#define H 32

#include "render_fixture.h"

static size_t count_warnings(const DiagList *d, const char *fragment)
{
    size_t n = 0;
    for (size_t k = 0; k < d->count; k++)
        n += d->items[k].severity == DIAG_WARNING && strstr(d->items[k].message, fragment) != NULL;
    return n;
}

/* Text into a growing buffer. */
typedef struct {
    char *s;
    size_t len, cap;
} Text;

static void add(Text *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    assert_true(n >= 0 && GROW(t->s, t->cap, t->len + (size_t)n + 1, 256));
    va_start(ap, fmt);
    vsnprintf(t->s + t->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    t->len += (size_t)n;
}

/* 4100 x 4100 spine points by cross-section points: more vertices than
 * MESH_MAX_VERTICES (2^24), so the mesh is refused. */
static void test_failed_mesh_warned_once(void **state)
{
    Gpu *g = *state;
    Text t = { 0 };
    add(&t, "#VRML V2.0 utf8\nViewpoint { position 0 0 5 }\nShape { geometry DEF Ex Extrusion { spine [");
    for (int k = 0; k < 4100; k++)
        add(&t, " 0 %d 0", k);
    add(&t, " ] crossSection [");
    for (int k = 0; k < 4100; k++)
        add(&t, " %d 0", k);
    add(&t, " ] } }\n");
    Parsed p;
    parse_scene(g, &p, t.s);
    free(t.s);
    Node *ex = top_node(p.scene, 1)->values[F_Shape_geometry].u.node;
    diag_free(&g->diags);
    for (int frame = 0; frame < 5; frame++) {
        /* the node changes every frame: the mesh is tried again, and
         * refused again, but told once */
        Value v;
        assert_true(value_copy(&v, &ex->values[F_Extrusion_scale]));
        node_take_value(ex, F_Extrusion_scale, &v);
        draw_scene(g, p.scene);
    }
    assert_int_equal(count_warnings(&g->diags, "Extrusion: its mesh would have more than"), 1);
    renderer_reset(g->r);
    draw_scene(g, p.scene);
    assert_int_equal(count_warnings(&g->diags, "Extrusion: its mesh would have more than"), 2);
    diag_free(&g->diags);
    parsed_free(&p);
}

/* SHADER_MAX_LIGHTS + 3 PointLights (and no headlight) on one box, in two worlds one after
 * the other: each world is told. */
static void test_lights_past_limit_each_world(void **state)
{
    Gpu *g = *state;
    Text t = { 0 };
    add(&t, "#VRML V2.0 utf8\nViewpoint { position 0 0 5 }\nNavigationInfo { headlight FALSE }\n");
    for (int k = 0; k < SHADER_MAX_LIGHTS + 3; k++)
        add(&t, "PointLight { location 0 0 %d intensity 0.01 }\n", k + 1);
    add(&t, "Shape { appearance Appearance { material Material {} } geometry Box {} }\n");
    diag_free(&g->diags);
    for (int world = 0; world < 2; world++) {
        Parsed p;
        parse_scene(g, &p, t.s);
        draw_scene(g, p.scene);
        draw_scene(g, p.scene);
        parsed_free(&p);
        assert_int_equal(count_warnings(&g->diags, "3 lights more than"), (size_t)world + 1);
    }
    free(t.s);
    diag_free(&g->diags);
}

static const TextureEntry *entry_of(const Gpu *g, const Node *texture)
{
    for (size_t k = 0; k < g->h.images.count; k++)
        if (g->h.images.items[k].key == node_key(texture))
            return &g->h.images.items[k];
    return NULL;
}

/* A red PixelTexture on an unlit quad filling the view, behind a Switch
 * that shows it or not. */
static const char *switched_texture =
    "#VRML V2.0 utf8\nViewpoint { position 0 0 1 }\n"
    "DEF S Switch { whichChoice 0 choice Shape {\n"
    "  appearance Appearance { texture PixelTexture { image 1 1 3 0xFF0000 } }\n"
    "  geometry IndexedFaceSet { coord Coordinate { point [ -2 -2 0, 2 -2 0, 2 2 0, -2 2 0 ] }\n"
    "    coordIndex [ 0 1 2 3 ] texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } } } }\n";

static void expect_centre(const unsigned char *px, int r, int gr, int b)
{
    const unsigned char *c = px + ((size_t)(H / 2) * W + W / 2) * 4;
    if (abs(c[0] - r) > 1 || abs(c[1] - gr) > 1 || abs(c[2] - b) > 1)
        fprintf(stderr, "centre %u %u %u, want %d %d %d\n", c[0], c[1], c[2], r, gr, b);
    assert_true(abs(c[0] - r) <= 1 && abs(c[1] - gr) <= 1 && abs(c[2] - b) <= 1);
}

static void test_pixels_freed_once_uploaded(void **state)
{
    Gpu *g = *state;
    Parsed p;
    parse_scene(g, &p, switched_texture);
    Node *sw = top_node(p.scene, 1);
    Node *shape = ((Node **)sw->values[F_Switch_choice].u.mf.data)[0];
    const Node *tex = shape->values[F_Shape_appearance].u.node->values[F_Appearance_texture].u.node;
    expect_centre(draw_scene(g, p.scene), 255, 0, 0);
    const TextureEntry *e = entry_of(g, tex);
    assert_non_null(e);
    assert_true(e->ok);
    assert_null(e->image.rgba); /* the GPU has them */
    /* hidden long enough for the GPU texture to go, then shown again:
     * the pixels are made again before that frame */
    sw->values[F_Switch_whichChoice].u.i = -1;
    for (int frame = 0; frame < TEXTURES_IDLE_FRAMES + 2; frame++)
        draw_scene(g, p.scene);
    sw->values[F_Switch_whichChoice].u.i = 0;
    expect_centre(draw_scene(g, p.scene), 255, 0, 0);
    /* and after a reset, which drops every GPU texture */
    renderer_reset(g->r);
    expect_centre(draw_scene(g, p.scene), 255, 0, 0);
    parsed_free(&p);
}

/* A 4 x 2 PixelTexture of red and blue columns where the GPU takes 2
 * texels a side: halved to 2 x 1, each texel the mean of a red and a
 * blue one. */
static void test_image_halved_to_fit(void **state)
{
    Gpu *g = *state;
    Parsed p;
    parse_scene(g, &p,
                "#VRML V2.0 utf8\nViewpoint { position 0 0 1 }\n"
                "Shape { appearance Appearance { texture PixelTexture { image 4 2 3\n"
                "  0xFF0000 0x0000FF 0xFF0000 0x0000FF 0xFF0000 0x0000FF 0xFF0000 0x0000FF } }\n"
                "  geometry IndexedFaceSet { coord Coordinate { point [ -2 -2 0, 2 -2 0, 2 2 0, -2 2 0 ] }\n"
                "    coordIndex [ 0 1 2 3 ] texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } } }\n");
    int max = g->h.images.max_size;
    g->h.images.max_size = 2;
    expect_centre(draw_scene(g, p.scene), 128, 0, 128);
    g->h.images.max_size = max;
    parsed_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_failed_mesh_warned_once),
        cmocka_unit_test(test_lights_past_limit_each_world),
        cmocka_unit_test(test_pixels_freed_once_uploaded),
        cmocka_unit_test(test_image_halved_to_fit),
    };
    return run_both_ways(tests);
}
