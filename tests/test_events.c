#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* The event API: routes made and deleted while running, redundant routes
 * (4.10.2), labels, the simulated clock. */
#include "test_util.h"

#include "../src/events/world.h"

#include <stdlib.h>

#include "world_run.h"

static void test_redundant_routes_ignored(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF A PointLight {}\nDEF B PointLight {}\n"
              "ROUTE A.intensity_changed TO B.set_intensity\n"
              "ROUTE A.intensity TO B.intensity\n");
    Node *a = world_find(r.w, "A");
    assert_non_null(a);
    Value v = sffloat(0.5f);
    assert_true(world_send(r.w, a, node_type_field(a->type, "intensity"), &v, 1.0));
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "1.000000 - A.set_intensity 0.5\n"
                                        "1.000000 A.intensity_changed B.set_intensity 0.5\n");
    assert_int_equal(world_events_delivered(r.w), 2);
    stop(&r);
}

static void test_routes_added_and_deleted_while_running(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF A PointLight {}\nDEF B PointLight {}\nDEF C SpotLight {}\n");
    Node *a = world_find(r.w, "A"), *b = world_find(r.w, "B"), *c = world_find(r.w, "C");
    int ai = node_type_field(a->type, "intensity"), bi = node_type_field(b->type, "intensity");
    int cr = node_type_field(c->type, "radius"), con = node_type_field(c->type, "on");
    assert_true(world_add_route(r.w, a, ai, b, bi));
    assert_true(world_add_route(r.w, a, ai, c, cr));
    assert_true(world_add_route(r.w, a, ai, b, bi)); /* again: ignored */
    assert_false(world_add_route(r.w, a, ai, c, con)); /* SFFloat to SFBool */
    Value v = sffloat(0.25f);
    world_send(r.w, a, ai, &v, 1.0);
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    assert_true(world_delete_route(r.w, a, ai, b, bi));
    assert_false(world_delete_route(r.w, a, ai, b, bi));
    v = sffloat(0.75f);
    world_send(r.w, a, ai, &v, 2.0);
    sim_clock_set(&r.clock, 2.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "1.000000 - A.set_intensity 0.25\n"
                                        "1.000000 A.intensity_changed B.set_intensity 0.25\n"
                                        "1.000000 A.intensity_changed C.set_radius 0.25\n"
                                        "2.000000 - A.set_intensity 0.75\n"
                                        "2.000000 A.intensity_changed C.set_radius 0.75\n");
    assert_true(b->values[bi].u.f == 0.25f);
    assert_true(c->values[cr].u.f == 0.75f);
    stop(&r);
}

static void test_labels(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\n"
              "PROTO P [ ] { Group { children DEF In Shape {} } }\n"
              "Shape {}\nDEF Named Shape {}\nShape {}\nP {}\nDEF Q P {}\n");
    Node *third = top_node(r.p.scene, 2);
    assert_string_equal(world_label(r.w, top_node(r.p.scene, 0)), "Shape#1");
    assert_string_equal(world_label(r.w, top_node(r.p.scene, 1)), "Named");
    assert_string_equal(world_label(r.w, third), "Shape#3");
    assert_ptr_equal(world_find(r.w, "Shape#3"), third);
    assert_string_equal(world_label(r.w, top_node(r.p.scene, 3)), "P#1");
    assert_non_null(world_find(r.w, "P#1/In"));
    assert_non_null(world_find(r.w, "Q/In"));
    assert_null(world_find(r.w, "In")); /* the body's names are its own */
    stop(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_redundant_routes_ignored),
        cmocka_unit_test(test_routes_added_and_deleted_while_running),
        cmocka_unit_test(test_labels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
