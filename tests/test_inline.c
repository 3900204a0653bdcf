#define _POSIX_C_SOURCE 200809L /* open_memstream, mkdtemp */
/* Inline (6.25) without a network: its file's top-level nodes become
 * its children in the frame (drawn where the Inline stands, lit by the
 * file's own DirectionalLight), its DEF names are its own (INLINE/NAME);
 * until the file is read, bboxCenter and bboxSize show a box there, which
 * the children replace; an Inline in a PROTO body reads its file
 * relative to the file that instantiates it (4.5.3). */
#include "world_run.h"

#include "../src/nodes/inline.h"
#include "../src/nodes/scene_walk.h"

#include <unistd.h>

static char dir[64];

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/test_inline_XXXXXX");
    assert_non_null(mkdtemp(dir));
    write_file(dir, "part.wrl", "#VRML V2.0 utf8\n"
                           "DEF Sun DirectionalLight { direction 0 -1 0 }\n"
                           "DEF Ball Transform { translation 0 1 0 children Shape { geometry Sphere {} } }\n");
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char path[256];
    snprintf(path, sizeof path, "%s/part.wrl", dir);
    unlink(path);
    rmdir(dir);
    return 0;
}

static void collect(Run *r, Frame *f)
{
    memset(f, 0, sizeof *f);
    assert_true(frame_collect(r->p.scene, NULL, f));
}

static void test_children_drawn_lit_and_named(void **state)
{
    (void)state;
    char text[512];
    snprintf(text, sizeof text,
             "#VRML V2.0 utf8\n"
             "Transform { translation 5 0 0 children DEF Part Inline { url [ \"%s/none.wrl\" \"%s/part.wrl\" ] } }\n",
             dir, dir);
    Run r;
    start(&r, text);
    DiagList warnings;
    diag_init(&warnings);
    world_report_to(r.w, &warnings);
    inline_load_all(r.w);
    /* the first URL failed, with a warning that names it; the second read */
    assert_int_equal(warnings.count, 1);
    assert_non_null(strstr(warnings.items[0].message, "none.wrl"));
    Frame f;
    collect(&r, &f);
    assert_int_equal(f.count, 1);
    assert_int_equal(f.items[0].geometry->type->standard, STANDARD_Sphere);
    /* Inline at x 5, the Ball 1 up in it: column-major translation */
    assert_true(f.items[0].model.m[12] == 5.0 && f.items[0].model.m[13] == 1.0);
    /* the file's DirectionalLight lights its own nodes (4.6.6: the Inline
     * is their group) */
    assert_int_equal(f.items[0].scope_count, 1);
    assert_string_equal(f.lights[f.scope_ids[f.items[0].scope_first]].node->name, "Sun");
    frame_free(&f);
    /* its names are its own */
    assert_null(world_find(r.w, "Ball"));
    Node *ball = world_find(r.w, "Part/Ball");
    assert_non_null(ball);
    assert_string_equal(ball->name, "Ball");
    diag_free(&warnings);
    stop(&r);
}

static void test_bounds_until_read(void **state)
{
    (void)state;
    char text[512];
    snprintf(text, sizeof text,
             "#VRML V2.0 utf8\n"
             "DEF Part Inline { url \"%s/part.wrl\" bboxCenter 1 2 3 bboxSize 2 4 6 }\n"
             "Inline { url \"%s/part.wrl\" }\n", /* no box given: nothing shown */
             dir, dir);
    Run r;
    start(&r, text);
    inline_show_bounds(r.w);
    Frame f;
    collect(&r, &f);
    assert_int_equal(f.count, 1);
    const Node *box = f.items[0].geometry;
    assert_int_equal(box->type->standard, STANDARD_Box);
    const float *size = box->values[node_type_field(box->type, "size")].u.v;
    assert_true(size[0] == 2.0f && size[1] == 4.0f && size[2] == 6.0f);
    assert_true(f.items[0].model.m[12] == 1.0 && f.items[0].model.m[13] == 2.0 && f.items[0].model.m[14] == 3.0);
    frame_free(&f);
    /* read: the box goes, the children are there (both Inlines) */
    inline_load_all(r.w);
    collect(&r, &f);
    assert_int_equal(f.count, 2);
    for (size_t k = 0; k < f.count; k++)
        assert_int_equal(f.items[k].geometry->type->standard, STANDARD_Sphere);
    frame_free(&f);
    stop(&r);
}

/* 4.5.3: a PROTO body's relative URL is relative to the file that
 * instantiates it; here the world, in dir. */
static void test_in_proto_body(void **state)
{
    (void)state;
    char name[256];
    snprintf(name, sizeof name, "%s/world.wrl", dir);
    const char *text = "#VRML V2.0 utf8\n"
                       "PROTO Holder [] { Group { children Inline { url \"part.wrl\" } } }\n"
                       "Holder {}\n";
    Run r;
    parsed_init(&r.p);
    r.p.scene = vrml_parse_memory(&r.p.reg, name, text, strlen(text), &r.p.diags);
    assert_non_null(r.p.scene);
    sim_clock_init(&r.clock, 0.0);
    r.w = world_new(r.p.scene, &r.clock.base);
    r.trace = open_memstream(&r.out, &r.len);
    inline_load_all(r.w);
    Frame f;
    collect(&r, &f);
    assert_int_equal(f.count, 1);
    assert_int_equal(f.items[0].geometry->type->standard, STANDARD_Sphere);
    frame_free(&f);
    stop(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_children_drawn_lit_and_named),
        cmocka_unit_test(test_bounds_until_read),
        cmocka_unit_test(test_in_proto_body),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
