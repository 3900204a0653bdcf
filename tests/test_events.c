#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* The event API: routes made and deleted while running, redundant routes
 * (4.10.2), labels, the simulated clock. */
#include "test_util.h"

#include "../src/events/world.h"

#include <stdlib.h>

typedef struct {
    Parsed p;
    SimClock clock;
    World *w;
    char *out;
    size_t len;
    FILE *trace;
} Run;

static void start(Run *r, const char *text)
{
    parsed_text(&r->p, text);
    assert_non_null(r->p.scene);
    sim_clock_init(&r->clock, 0.0);
    r->w = world_new(r->p.scene, &r->clock.base);
    assert_non_null(r->w);
    r->trace = open_memstream(&r->out, &r->len);
    world_set_trace(r->w, r->trace);
}

static const char *trace_text(Run *r)
{
    fflush(r->trace);
    return r->out;
}

static void stop(Run *r)
{
    world_free(r->w);
    fclose(r->trace);
    free(r->out);
    parsed_free(&r->p);
}

static Value sffloat(float f)
{
    Value v;
    value_init(&v, VT_SFFloat);
    v.u.f = f;
    return v;
}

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

/* Nodes made while the world runs (as an Inline's file or a Script's
 * createVrmlFromString will make them): parsed on their own, absorbed into
 * the scene, adopted by the world. Their routes, ticks and labels work;
 * let go, nothing of them is left: no event from or to them, no label. */
static void test_nodes_adopted_and_released(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF A PointLight {}\n");
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w);
    DiagList d;
    diag_init(&d);
    Scene *more = vrml_parse_memory(&r.p.reg, "more.wrl",
                                    "#VRML V2.0 utf8\nDEF T TimeSensor { loop TRUE cycleInterval 2 }\n"
                                    "DEF P PointLight {}\nROUTE T.fraction_changed TO P.set_intensity\n",
                                    strlen("#VRML V2.0 utf8\nDEF T TimeSensor { loop TRUE cycleInterval 2 }\n"
                                           "DEF P PointLight {}\nROUTE T.fraction_changed TO P.set_intensity\n"),
                                    &d);
    assert_non_null(more);
    size_t first = r.p.scene->node_count;
    Value roots;
    assert_true(scene_absorb(r.p.scene, more, &roots));
    assert_int_equal(roots.u.mf.count, 2);
    assert_true(world_adopt(r.w));
    Node *t = world_find(r.w, "T"), *p = world_find(r.w, "P"), *a = world_find(r.w, "A");
    assert_ptr_equal(t, ((Node **)roots.u.mf.data)[0]);
    assert_true(t && p && t->id >= first && p->id >= first && t->serial == a->serial);
    int ai = node_type_field(a->type, "intensity"), pi = node_type_field(p->type, "intensity");
    assert_true(world_add_route(r.w, a, ai, p, pi));
    Value v = sffloat(0.25f);
    world_send(r.w, a, ai, &v, 1.0);
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    /* the new TimeSensor runs from its startTime 0: fraction 0.5 at 1; the
     * event into A goes on to P, and P takes T's (4.10.4: the first) */
    assert_string_equal(trace_text(&r), "1.000000 - A.set_intensity 0.25\n"
                                        "1.000000 A.intensity_changed P.set_intensity 0.25\n");
    sim_clock_set(&r.clock, 1.5);
    world_tick(r.w);
    assert_non_null(strstr(trace_text(&r), "1.500000 T.fraction_changed P.set_intensity 0.75\n"));
    world_release(r.w, roots.u.mf.data, roots.u.mf.count);
    assert_null(world_find(r.w, "T"));
    assert_null(world_find(r.w, "P"));
    assert_null(r.p.scene->nodes[first]);
    size_t before = strlen(trace_text(&r));
    v = sffloat(0.5f);
    world_send(r.w, a, ai, &v, 2.0);
    sim_clock_set(&r.clock, 2.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r) + before, "2.000000 - A.set_intensity 0.5\n");
    value_free(&roots);
    diag_free(&d);
    stop(&r);
}

/* A bound Viewpoint let go: the next on its stack is bound (4.6.10),
 * and sends isBound TRUE; the one let go sends nothing. */
static void test_bound_node_released(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF V1 Viewpoint {}\nDEF V2 Viewpoint {}\nDEF L PointLight { on FALSE }\n"
              "DEF M PointLight { on TRUE }\nROUTE V1.isBound TO L.set_on\nROUTE V2.isBound TO M.set_on\n");
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w); /* V1 bound: L on */
    Node *v2 = world_find(r.w, "V2");
    Value t;
    value_init(&t, VT_SFBool);
    t.u.b = true;
    world_send(r.w, v2, node_type_field(v2->type, "set_bind"), &t, 1.0);
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w); /* V2 on top, V1 under it */
    sim_clock_set(&r.clock, 2.0);
    world_tick(r.w);
    world_release(r.w, &v2, 1);
    assert_string_equal(trace_text(&r), "0.000000 V1.isBound L.set_on TRUE\n"
                                        "1.000000 - V2.set_bind TRUE\n"
                                        "1.000000 V1.isBound L.set_on FALSE\n"
                                        "1.000000 V2.isBound M.set_on TRUE\n"
                                        "2.000000 V1.isBound L.set_on TRUE\n");
    assert_null(world_find(r.w, "V2"));
    stop(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_redundant_routes_ignored),
        cmocka_unit_test(test_routes_added_and_deleted_while_running),
        cmocka_unit_test(test_labels),
        cmocka_unit_test(test_nodes_adopted_and_released),
        cmocka_unit_test(test_bound_node_released),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
