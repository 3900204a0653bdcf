/* The eventIns of geometry nodes that set a field (6.17, 6.18, 6.23,
 * 6.24): for each one, the frame drawn after the event must be byte for
 * byte the frame of a file that has the new value written in it, and
 * differ from the frame before the event (so the event is seen). */
#include "test_util.h"

#include "../src/events/world.h"
#include "../src/nodes/scene_walk.h"

#define W 96
#define H 72
#include "render_fixture.h"

#include <stdlib.h>

typedef struct {
    const char *event_in; /* on DEF G */
    const char *node;     /* the geometry, %s where the field goes */
    const char *field, *before, *after;
} Case;

static const Case cases[] = {
    { "set_height", "ElevationGrid { xDimension 3 zDimension 3 solid FALSE %s }", "height",
      "[ 0 0 0 0 0 0 0 0 0 ]", "[ 0 1 0 1 2 1 0 1 0 ]" },
    { "set_spine", "Extrusion { solid FALSE %s }", "spine", "[ 0 -1 0, 0 1 0 ]", "[ 0 -1 0, 1 1 0 ]" },
    { "set_crossSection", "Extrusion { solid FALSE %s }", "crossSection", "[ 1 1, 1 -1, -1 -1, -1 1, 1 1 ]",
      "[ 1 0, -1 1, -1 -1, 1 0 ]" },
    { "set_scale", "Extrusion { solid FALSE %s }", "scale", "[ 1 1 ]", "[ 0.5 0.5, 1.2 0.3 ]" },
    { "set_orientation", "Extrusion { solid FALSE %s }", "orientation", "[ 0 0 1 0 ]",
      "[ 0 1 0 0.7, 1 0 0 0.4 ]" },
    { "set_coordIndex",
      "IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] } %s }", "coordIndex",
      "[ 0 1 2 3 ]", "[ 0 1 2 ]" },
    { "set_colorIndex",
      "IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] } coordIndex [ 0 1 2 3 ]"
      " colorPerVertex FALSE color Color { color [ 1 0 0, 0 1 0 ] } %s }",
      "colorIndex", "[ 0 ]", "[ 1 ]" },
    { "set_normalIndex",
      "IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] } coordIndex [ 0 1 2 3 -1 ]"
      " normal Normal { vector [ 0 0 1, 0.6 0 0.8 ] } %s }",
      "normalIndex", "[ 0 0 0 0 -1 ]", "[ 1 0 1 0 -1 ]" },
    { "set_texCoordIndex",
      "IndexedFaceSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] } coordIndex [ 0 1 2 3 -1 ]"
      " texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1, 0 1 ] } %s }",
      "texCoordIndex", "[ 0 1 2 3 -1 ]", "[ 2 3 0 1 -1 ]" },
    { "set_coordIndex",
      "IndexedLineSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0 ] } %s }", "coordIndex",
      "[ 0 1 2 ]", "[ 0 2 ]" },
    { "set_colorIndex",
      "IndexedLineSet { coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0 ] } coordIndex [ 0 1 2 ]"
      " colorPerVertex FALSE color Color { color [ 1 0 0, 0 0 1 ] } %s }",
      "colorIndex", "[ 0 ]", "[ 1 ]" },
};

/* The world around the geometry: lit, with a 2x2 intensity texture (6.33; it modulates
 * the Color node, Table 4.6). */
static char *world_text(const Case *c, const char *value)
{
    char field[256], node[1024];
    snprintf(field, sizeof field, "%s %s", c->field, value);
    snprintf(node, sizeof node, c->node, field);
    char *text = malloc(4096);
    assert_non_null(text);
    snprintf(text, 4096,
             "#VRML V2.0 utf8\n"
             "Viewpoint { position 0.6 0.9 6 orientation 1 0 0 -0.15 }\n"
             "DirectionalLight { direction -0.3 -0.5 -1 }\n"
             "Transform { rotation 1 1 0 0.6 children Shape {\n"
             "  appearance Appearance {\n"
             "    material Material { diffuseColor 0.8 0.7 0.3 emissiveColor 0.1 0.2 0.3 }\n"
             "    texture PixelTexture { image 2 2 1 0xFF 0x60 0x30 0xC0 }\n"
             "  }\n"
             "  geometry DEF G %s\n"
             "} }\n",
             node);
    return text;
}

static unsigned char *frame_copy(Gpu *g, const Scene *s)
{
    unsigned char *px = malloc(W * H * 4);
    assert_non_null(px);
    memcpy(px, draw_scene(g, s), W * H * 4);
    return px;
}

static void test_each_event_in(void **state)
{
    Gpu *g = *state;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const Case *c = &cases[k];
        char *before = world_text(c, c->before), *after = world_text(c, c->after);
        Parsed pb, pa;
        parse_scene(g, &pa, after);
        unsigned char *want = frame_copy(g, pa.scene);
        parse_scene(g, &pb, before);
        SimClock clock;
        sim_clock_init(&clock, 0);
        World *w = world_new(pb.scene, &clock.base);
        assert_non_null(w);
        world_tick(w);
        unsigned char *old = frame_copy(g, pb.scene);
        Node *geometry = world_find(w, "G");
        assert_non_null(geometry);
        int field = node_type_field(geometry->type, c->event_in);
        assert_true(field >= 0);
        Value v;
        DiagList d;
        diag_init(&d);
        assert_true(vrml_parse_value_text(c->after, geometry->type->fields[field].type, &v, &d));
        assert_true(world_send(w, geometry, field, &v, 1.0));
        value_free(&v);
        diag_free(&d);
        sim_clock_set(&clock, 1.0);
        world_tick(w);
        unsigned char *now = frame_copy(g, pb.scene);
        if (memcmp(old, want, W * H * 4) == 0 || memcmp(now, want, W * H * 4) != 0)
            fprintf(stderr, "%s.%s: before %s the written value, after %s it\n", geometry->type->name,
                    c->event_in, memcmp(old, want, W * H * 4) ? "differs from" : "equals",
                    memcmp(now, want, W * H * 4) ? "differs from" : "equals");
        assert_memory_not_equal(old, want, W * H * 4);
        assert_memory_equal(now, want, W * H * 4);
        world_free(w);
        free(old);
        free(now);
        free(want);
        parsed_free(&pb);
        parsed_free(&pa);
        free(before);
        free(after);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_each_event_in),
    };
    return run_both_ways(tests);
}
