/* The frame plan (src/render/plan.h) on the CPU, no GL: the order of the
 * draws, the runs that become batches, the sets of lights, the far
 * plane. The shapes come from a parsed world's scene walk; their meshes
 * are described by hand (unit boxes, 24 vertices). */
#include "test_util.h"

#include "../src/render/plan.h"
#include "../src/render/shaders.h"

#include <math.h>

/* Shapes A..H in scene order. A and B share a Group's DirectionalLight;
 * C, D, E, F, H are at the top; D and E are transparent (E nearer); F is
 * textured; G is mirrored inside a Transform; H is solid FALSE. */
static const char world[] =
    "#VRML V2.0 utf8\nViewpoint { position 0 0 10 }\n"
    "Group { children [ DirectionalLight {}\n"
    "  Shape { appearance Appearance { material Material {} } geometry Box {} }\n"
    "  Shape { appearance Appearance { material Material {} } geometry Box {} } ] }\n"
    "Shape { appearance Appearance { material Material {} } geometry Box {} }\n"
    "Transform { translation 0 0 -5 children Shape { appearance Appearance { material Material { transparency 0.5 } }"
    " geometry Box {} } }\n"
    "Transform { translation 0 0 2 children Shape { appearance Appearance { material Material { transparency 0.5 } }"
    " geometry Box {} } }\n"
    "Shape { appearance Appearance { material Material {} texture PixelTexture {} } geometry Box {} }\n"
    "Transform { scale -1 1 1 children Shape { appearance Appearance { material Material {} } geometry Box {} } }\n"
    "Shape { appearance Appearance { material Material {} } geometry IndexedFaceSet { solid FALSE } }\n";

enum { A, B, C, D, E, F, G, H, SHAPES };

typedef struct {
    Parsed p;
    Frame f;
    MeshFacts mesh[SHAPES];
    float positions[24 * 3];
    Draw draws[SHAPES];
} Fixture;

static void setup(Fixture *x)
{
    parsed_text(&x->p, world);
    assert_non_null(x->p.scene);
    assert_true(frame_collect(x->p.scene, NULL, &x->f));
    assert_int_equal(x->f.count, SHAPES);
    for (int k = 0; k < SHAPES; k++) {
        MeshFacts *m = &x->mesh[k];
        memset(m, 0, sizeof *m);
        m->primitive = MESH_TRIANGLES;
        m->solid = k != H;
        for (int c = 0; c < 3; c++) {
            m->bbox_min[c] = -1;
            m->bbox_max[c] = 1;
        }
        m->index_count = 36;
        m->cpu_positions = x->positions; /* a CPU copy: batchable */
        m->cpu_vertices = 24;
        x->draws[k] = (Draw){ &x->f.items[k], m, 0, 0, k == D || k == E, NO_INDEX };
    }
}

static void teardown(Fixture *x)
{
    frame_free(&x->f);
    parsed_free(&x->p);
}

static int index_of(const Fixture *x, const Draw *d) { return (int)(d->item - x->f.items); }

/* Opaque in scene order, then transparent ones farthest first: D (box
 * centre at z -5, 15 away) before E (at 2, 8 away). */
static void test_order(void **state)
{
    (void)state;
    static Fixture x;
    setup(&x);
    plan_order(&x.f, x.draws, SHAPES);
    static const int want[SHAPES] = { A, B, C, F, G, H, D, E };
    for (int k = 0; k < SHAPES; k++)
        assert_int_equal(index_of(&x, &x.draws[k]), want[k]);
    assert_true(fabs(x.draws[6].depth - 15.0) < 1e-9 && fabs(x.draws[7].depth - 8.0) < 1e-9);
    teardown(&x);
}

/* Runs: A B (same light scope); C alone (another scope, and F after it is
 * textured); F, G (mirrored), H (not solid) alone; D E transparent
 * together. A vertex bound splits a run. */
static void test_batch_runs(void **state)
{
    (void)state;
    static Fixture x;
    setup(&x);
    plan_order(&x.f, x.draws, SHAPES);
    static const size_t want[SHAPES] = { 2, 1, 1, 1, 1, 1, 2, 1 };
    for (size_t k = 0; k < SHAPES; k++)
        assert_int_equal(plan_batch_run(&x.f, x.draws, SHAPES, k), want[k]);
    x.mesh[B].cpu_vertices = BATCH_MAX_VERTICES; /* A's 24 and B's no longer fit */
    assert_int_equal(plan_batch_run(&x.f, x.draws, SHAPES, 0), 1);
    x.mesh[B].cpu_vertices = 24;
    x.mesh[B].cpu_positions = NULL; /* no CPU copy: not batchable */
    assert_int_equal(plan_batch_run(&x.f, x.draws, SHAPES, 0), 1);
    assert_true(plan_same_scope(&x.f, &x.f.items[C], &x.f.items[F]));
    assert_false(plan_same_scope(&x.f, &x.f.items[A], &x.f.items[C]));
    teardown(&x);
}

/* Opaque lit drawables get the number of their scope's set; transparent
 * and unlit ones none; past the bound, none. */
static void test_light_sets(void **state)
{
    (void)state;
    static Fixture x;
    setup(&x);
    plan_order(&x.f, x.draws, SHAPES);
    Drawable drs[SHAPES];
    for (size_t k = 0; k < SHAPES; k++)
        drs[k] = (Drawable){ k, 1, NO_INDEX, NO_INDEX, SHADER_LIT, x.draws[k].transparent, 0 };
    drs[5].key = 0; /* H unlit */
    const DrawItem *sets[4];
    assert_int_equal(plan_light_sets(&x.f, x.draws, drs, SHAPES, sets, 4), 2);
    static const int want[SHAPES] = { 1, 1, 2, 2, 2, 0, 0, 0 };
    for (int k = 0; k < SHAPES; k++)
        assert_int_equal(drs[k].light_set, want[k]);
    assert_ptr_equal(sets[0], &x.f.items[A]);
    assert_ptr_equal(sets[1], &x.f.items[C]);
    for (size_t k = 0; k < SHAPES; k++)
        drs[k].light_set = 0;
    assert_int_equal(plan_light_sets(&x.f, x.draws, drs, SHAPES, sets, 1), 1);
    assert_int_equal(drs[2].light_set, 0); /* C's set is past the bound: forward */
    teardown(&x);
}

/* The far plane lies past every box: D's farthest corner, at z -6, x and
 * y 1, from the eye at z 10: sqrt(1 + 1 + 256) * 1.01 + near. */
static void test_far_plane(void **state)
{
    (void)state;
    static Fixture x;
    setup(&x);
    double far = plan_far_plane(&x.f, x.draws, SHAPES, 0.125);
    assert_true(fabs(far - (sqrt(258.0) * 1.01 + 0.125)) < 1e-9);
    teardown(&x);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order),
        cmocka_unit_test(test_batch_runs),
        cmocka_unit_test(test_light_sets),
        cmocka_unit_test(test_far_plane),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
