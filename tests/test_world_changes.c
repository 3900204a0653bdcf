#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* A World that grows and shrinks while it runs (world_adopt,
 * world_release): nodes from another file join it and leave it, with
 * what they hold, while what the rest still uses stays; a release asked
 * inside a cascade waits for its end; bindings go on (4.6.10). */
#include "world_run.h"

#include "../src/events/bindable.h"

/* Another file's text, absorbed into r's scene and adopted: its top
 * level in *roots. */
static void absorb(Run *r, const char *text, Value *roots)
{
    Scene *more = vrml_parse_memory(&r->p.reg, "more.wrl", text, strlen(text), &r->p.diags);
    if (!more)
        diag_print(&r->p.diags, stderr);
    assert_non_null(more);
    assert_true(scene_absorb(r->p.scene, more, roots));
    assert_true(world_adopt(r->w));
}

static int field(const Node *n, const char *name)
{
    int f = node_type_field(n->type, name);
    assert_true(f >= 0);
    return f;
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
 * and sends isBound TRUE at the next tick, even when it lost the binding
 * at the timestamp of the release (4.10.4 lets isBound send once a
 * timestamp); the one let go sends nothing. */
static void test_bound_node_released(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF V1 Viewpoint {}\nDEF L PointLight { on FALSE }\n"
              "DEF M PointLight { on TRUE }\nROUTE V1.isBound TO L.set_on\n");
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w); /* V1 bound: L on */
    /* V2 comes from another file (as an Inline's): the file's top level
     * holds it not */
    const char *text = "#VRML V2.0 utf8\nDEF V2 Viewpoint {}\n";
    Scene *more = vrml_parse_memory(&r.p.reg, "more.wrl", text, strlen(text), &r.p.diags);
    Value roots;
    assert_true(more && scene_absorb(r.p.scene, more, &roots));
    assert_true(world_adopt(r.w));
    Node *v2 = world_find(r.w, "V2"), *m = world_find(r.w, "M");
    assert_true(world_add_route(r.w, v2, node_type_field(v2->type, "isBound"), m,
                                node_type_field(m->type, "on")));
    Value t;
    value_init(&t, VT_SFBool);
    t.u.b = true;
    world_send(r.w, v2, node_type_field(v2->type, "set_bind"), &t, 1.0);
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w); /* V2 on top, V1 under it */
    world_release(r.w, roots.u.mf.data, roots.u.mf.count);
    value_free(&roots);
    world_tick(r.w); /* 1 again: V1 may not send TRUE yet */
    sim_clock_set(&r.clock, 2.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "0.000000 V1.isBound L.set_on TRUE\n"
                                        "1.000000 - V2.set_bind TRUE\n"
                                        "1.000000 V1.isBound L.set_on FALSE\n"
                                        "1.000000 V2.isBound M.set_on TRUE\n"
                                        "2.000000 V1.isBound L.set_on TRUE\n");
    assert_null(world_find(r.w, "V2"));
    assert_ptr_equal(world_bound(r.w, BIND_VIEWPOINT), world_find(r.w, "V1"));
    stop(&r);
}


/* What a released node holds goes with it: a Group's children, a PROTO
 * instance's copies; a node a kept one holds too (a Shape sent to the
 * file's Group) stays, and a kept copy keeps its instance. */
static void test_release_takes_what_it_holds(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF H Group {}\n");
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w);
    Value roots;
    absorb(&r,
           "#VRML V2.0 utf8\nPROTO Pr [] { Group { children DEF In Shape {} } }\n"
           "DEF G Group { children [ DEF T TimeSensor { loop TRUE } DEF K Shape {} ] }\nDEF P Pr {}\nDEF Q Pr {}\n"
           "DEF L PointLight {}\nROUTE T.fraction_changed TO L.set_intensity\n",
           &roots);
    Node *h = world_find(r.w, "H"), *k = world_find(r.w, "K");
    assert_non_null(world_find(r.w, "P/In"));
    Value add;
    value_init(&add, VT_MFNode);
    Node **two = malloc(2 * sizeof *two);
    assert_non_null(two);
    two[0] = k;
    two[1] = world_find(r.w, "Q/In");
    add.u.mf.data = two;
    add.u.mf.count = 2;
    assert_true(world_send(r.w, h, field(h, "addChildren"), &add, 1.0));
    value_free(&add);
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    assert_int_equal(h->values[F_Group_children].u.mf.count, 2);
    world_release(r.w, roots.u.mf.data, roots.u.mf.count);
    value_free(&roots);
    assert_null(world_find(r.w, "G"));
    assert_null(world_find(r.w, "T"));
    assert_null(world_find(r.w, "P"));
    assert_null(world_find(r.w, "P/In"));
    assert_null(world_find(r.w, "L"));
    assert_ptr_equal(world_find(r.w, "K"), k);
    assert_ptr_equal(((Node **)h->values[F_Group_children].u.mf.data)[0], k);
    assert_non_null(world_find(r.w, "Q"));
    assert_ptr_equal(((Node **)h->values[F_Group_children].u.mf.data)[1], world_find(r.w, "Q/In"));
    size_t before = strlen(trace_text(&r));
    sim_clock_set(&r.clock, 2.0);
    world_tick(r.w); /* T is gone: no fraction to L */
    assert_string_equal(trace_text(&r) + before, "");
    stop(&r);
}

/* A behaviour that lets go of `release` when its eventIn gets an event
 * (as an Inline whose url changes, or a Script, will). */
static Value release;

static bool releaser_event_in(World *w, Node *n, int field, const Value *v)
{
    (void)n, (void)field, (void)v;
    world_release(w, release.u.mf.data, release.u.mf.count);
    value_free(&release); /* asked once; the world keeps the list */
    return true;
}

static const NodeBehaviour releaser = { .event_in = releaser_event_in };

/* The TimeSensor whose isActive leads to its own release runs its tick
 * to the end (fraction_changed after isActive), and goes after it. */
static void test_release_inside_a_cascade(void **state)
{
    (void)state;
    Run r;
    start_with(&r, "#VRML V2.0 utf8\nDEF S Script { eventIn SFBool go }\n", "S", &releaser);
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w);
    absorb(&r,
           "#VRML V2.0 utf8\nDEF T TimeSensor { loop TRUE cycleInterval 4 }\nDEF L PointLight {}\n"
           "ROUTE T.fraction_changed TO L.set_intensity\n",
           &release);
    Node *t = world_find(r.w, "T"), *s = world_find(r.w, "S");
    assert_true(world_add_route(r.w, t, field(t, "isActive"), s, field(s, "go")));
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "1.000000 T.isActive S.go TRUE\n"
                                        "1.000000 T.fraction_changed L.set_intensity 0.25\n");
    assert_null(world_find(r.w, "T"));
    sim_clock_set(&r.clock, 2.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "1.000000 T.isActive S.go TRUE\n"
                                        "1.000000 T.fraction_changed L.set_intensity 0.25\n");
    stop(&r);
}

/* Routes of nodes adopted after a release are connected: the scene's
 * routes close up, and the count the world took in follows. */
static void test_routes_adopted_after_a_release(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nGroup {}\n");
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w);
    Value first, second;
    absorb(&r, "#VRML V2.0 utf8\nDEF A PointLight {}\nDEF B PointLight {}\n"
               "ROUTE A.intensity_changed TO B.set_intensity\n", &first);
    world_release(r.w, first.u.mf.data, first.u.mf.count);
    value_free(&first);
    absorb(&r, "#VRML V2.0 utf8\nDEF C PointLight {}\nDEF D PointLight {}\n"
               "ROUTE C.intensity_changed TO D.set_intensity\n", &second);
    Node *c = world_find(r.w, "C");
    Value v = sffloat(0.5f);
    assert_true(world_send(r.w, c, field(c, "intensity"), &v, 1.0));
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "1.000000 - C.set_intensity 0.5\n"
                                        "1.000000 C.intensity_changed D.set_intensity 0.5\n");
    value_free(&second);
    stop(&r);
}

/* An adopted node whose DEF name the file has already does not take the
 * label: the file's node keeps it, also after the other goes. */
static void test_adopted_name_clash(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF A PointLight {}\n");
    Node *a = world_find(r.w, "A");
    Value roots;
    absorb(&r, "#VRML V2.0 utf8\nDEF A Fog {}\n", &roots);
    assert_ptr_equal(world_find(r.w, "A"), a);
    world_release(r.w, roots.u.mf.data, roots.u.mf.count);
    value_free(&roots);
    assert_ptr_equal(world_find(r.w, "A"), a);
    stop(&r);
}

/* 4.6.10 rule 4 binds the first of each kind in the file: a Viewpoint
 * adopted before the first tick is not it. */
static void test_adopted_not_bound_at_start(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nGroup {}\n");
    Value roots;
    absorb(&r, "#VRML V2.0 utf8\nDEF V Viewpoint {}\nDEF L PointLight { on FALSE }\n"
               "ROUTE V.isBound TO L.set_on\n", &roots);
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "");
    assert_null(world_bound(r.w, BIND_VIEWPOINT));
    value_free(&roots);
    stop(&r);
}

/* A release asked for by a cascade that world_bind starts outside a tick
 * waits until world_bind is done with the nodes it tells: V2 is bound,
 * V1's FALSE makes S let V2 go, and V1 is bound again at the next tick. */
static void test_release_from_a_binding(void **state)
{
    (void)state;
    Run r;
    start_with(&r, "#VRML V2.0 utf8\nDEF V1 Viewpoint {}\nDEF S Script { eventIn SFBool go }\n"
                   "ROUTE V1.isBound TO S.go\n", "S", &releaser);
    Value roots;
    absorb(&r, "#VRML V2.0 utf8\nDEF V2 Viewpoint {}\n", &roots);
    Node *v2 = world_find(r.w, "V2");
    sim_clock_set(&r.clock, 0.0);
    world_tick(r.w); /* V1 bound: S gets TRUE, with nothing to let go */
    assert_true(value_copy(&release, &roots));
    value_free(&roots);
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    world_bind(r.w, v2, true);
    assert_null(world_find(r.w, "V2"));
    assert_ptr_equal(world_bound(r.w, BIND_VIEWPOINT), world_find(r.w, "V1"));
    sim_clock_set(&r.clock, 2.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "0.000000 V1.isBound S.go TRUE\n"
                                        "1.000000 V1.isBound S.go FALSE\n"
                                        "2.000000 V1.isBound S.go TRUE\n");
    stop(&r);
}

/* An event waiting for a node that goes does not keep what it names: a
 * removeChildren for the released Group, naming its TimeSensor. */
static void test_waiting_event_for_a_released_node(void **state)
{
    (void)state;
    Run r;
    start(&r, "#VRML V2.0 utf8\nDEF L PointLight {}\n");
    Value roots;
    absorb(&r, "#VRML V2.0 utf8\nDEF G Group { children DEF T TimeSensor { loop TRUE } }\n", &roots);
    Node *g = world_find(r.w, "G"), *t = world_find(r.w, "T"), *l = world_find(r.w, "L");
    assert_true(world_add_route(r.w, t, field(t, "fraction_changed"), l, field(l, "intensity")));
    Value remove;
    assert_true(value_copy(&remove, &g->values[F_Group_children]));
    assert_true(world_send(r.w, g, field(g, "removeChildren"), &remove, 100.0));
    value_free(&remove);
    world_release(r.w, roots.u.mf.data, roots.u.mf.count);
    value_free(&roots);
    assert_null(world_find(r.w, "T"));
    sim_clock_set(&r.clock, 1.0);
    world_tick(r.w);
    assert_string_equal(trace_text(&r), "");
    stop(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nodes_adopted_and_released),
        cmocka_unit_test(test_bound_node_released),
        cmocka_unit_test(test_release_takes_what_it_holds),
        cmocka_unit_test(test_release_inside_a_cascade),
        cmocka_unit_test(test_routes_adopted_after_a_release),
        cmocka_unit_test(test_adopted_name_clash),
        cmocka_unit_test(test_adopted_not_bound_at_start),
        cmocka_unit_test(test_release_from_a_binding),
        cmocka_unit_test(test_waiting_event_for_a_released_node),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
