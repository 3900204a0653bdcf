/* CPU triangle culling (src/render/cull.h), on a 10 x 10 viewport whose
 * pixel centres are at k + 0.5. The view is the identity, so a vertex's
 * window coordinates are ((x + 1) * 5, (y + 1) * 5): the tests place
 * triangles by window coordinates, worked out by hand against the
 * centres, and a perspective view checks clipping against the eye. */
#include "test_util.h"

#include "../src/render/cull.h"

#define N 10

static CullView identity_view(bool cull_back, bool front_cw)
{
    CullView v;
    mat4_identity(&v.model);
    mat4_identity(&v.view_projection);
    v.width = v.height = N;
    v.cull_back = cull_back;
    v.front_cw = front_cw;
    return v;
}

/* One triangle given by window coordinates: is it kept? */
static bool kept(const CullView *v, const double win[3][2])
{
    float p[9];
    for (int k = 0; k < 3; k++) {
        p[3 * k] = (float)(win[k][0] / 5.0 - 1.0);
        p[3 * k + 1] = (float)(win[k][1] / 5.0 - 1.0);
        p[3 * k + 2] = 0.0f;
    }
    const uint32_t idx[3] = { 0, 1, 2 };
    uint32_t out[3] = { 9, 9, 9 };
    size_t n = cull_triangles(v, p, 0, 3, idx, 3, out);
    assert_true(n == 0 || n == 3);
    if (n == 3)
        assert_true(out[0] == 0 && out[1] == 1 && out[2] == 2);
    return n == 3;
}

static void test_facing(void **state)
{
    (void)state;
    const double ccw[3][2] = { { 1, 1 }, { 8, 1 }, { 1, 8 } }, cw[3][2] = { { 1, 1 }, { 1, 8 }, { 8, 1 } };
    CullView back = identity_view(true, false), none = identity_view(false, false);
    CullView back_cw = identity_view(true, true);
    assert_true(kept(&back, ccw));
    assert_false(kept(&back, cw));    /* a back face */
    assert_true(kept(&none, cw));     /* solid FALSE: both sides drawn */
    assert_true(kept(&back_cw, cw));  /* glFrontFace(GL_CW): front */
    assert_false(kept(&back_cw, ccw));
    /* nearly edge-on: the signed area is within what snapping could
     * turn around, so GL decides */
    const double sliver[3][2] = { { 1, 1.5 }, { 8, 1.5 }, { 4.5, 1.49 } };
    assert_true(kept(&back, sliver));
}

static void test_pixel_centres(void **state)
{
    (void)state;
    CullView v = identity_view(false, false);
    /* its box, x and y in [1.6, 2.4], holds no centre (1.5 and 2.5 lie
     * outside) */
    const double between[3][2] = { { 1.6, 1.6 }, { 2.4, 1.6 }, { 2.0, 2.4 } };
    assert_false(kept(&v, between));
    const double around[3][2] = { { 2.2, 2.2 }, { 2.9, 2.2 }, { 2.5, 2.9 } }; /* holds (2.5, 2.5) */
    assert_true(kept(&v, around));
    /* the box holds (2.5, 2.5) but the triangle does not: x + y <= 4.8
     * there, the centre is 0.14 px beyond the long edge */
    const double box_only[3][2] = { { 2.0, 2.0 }, { 2.8, 2.0 }, { 2.0, 2.8 } };
    assert_false(kept(&v, box_only));
    /* 0.0035 px beyond the edge: inside the snapping margin, kept */
    const double near_edge[3][2] = { { 2.0, 2.0 }, { 2.995, 2.0 }, { 2.0, 2.995 } };
    assert_true(kept(&v, near_edge));
    /* an edge (x = 2.495) just short of the centre, within the margin */
    const double short_box[3][2] = { { 1.6, 2.2 }, { 2.495, 2.2 }, { 2.495, 2.9 } };
    assert_true(kept(&v, short_box));
    /* centres outside the viewport do not count */
    const double beside[3][2] = { { 10.1, 2 }, { 12, 2 }, { 11, 4 } };
    assert_false(kept(&v, beside));
    const double astride[3][2] = { { 9.2, 2 }, { 12, 2 }, { 9.2, 4 } }; /* holds (9.5, 2.5) */
    assert_true(kept(&v, astride));
}

/* A large translation that the view cancels: in float the shader's
 * world coordinates near 1e6 are good to 1/16 only, so a triangle that
 * misses a centre by 0.14 px can no longer be told from one that holds
 * it, and is kept. */
static void test_float_error(void **state)
{
    (void)state;
    CullView v = identity_view(false, false);
    const double box_only[3][2] = { { 2.0, 2.0 }, { 2.8, 2.0 }, { 2.0, 2.8 } };
    assert_false(kept(&v, box_only));
    mat4_translate(&v.model, 1e6, 0, 0);
    mat4_translate(&v.view_projection, -1e6, 0, 0);
    assert_true(kept(&v, box_only));
}

/* A perspective view from the origin down -Z, near 1, far 100. */
static void test_clipping(void **state)
{
    (void)state;
    CullView v = identity_view(false, false);
    mat4_perspective(&v.view_projection, 1.0, 1.0, 1.0, 100.0);
    const uint32_t idx[3] = { 0, 1, 2 };
    uint32_t out[3];
    const float in_view[9] = { -1, -1, -5, 1, -1, -5, 0, 1, -5 };
    assert_int_equal(cull_triangles(&v, in_view, 0, 3, idx, 3, out), 3);
    const float behind[9] = { -1, -1, 5, 1, -1, 5, 0, 1, 5 }; /* all behind the eye */
    assert_int_equal(cull_triangles(&v, behind, 0, 3, idx, 3, out), 0);
    const float too_near[9] = { -0.1f, -0.1f, -0.5f, 0.1f, -0.1f, -0.5f, 0, 0.1f, -0.5f };
    assert_int_equal(cull_triangles(&v, too_near, 0, 3, idx, 3, out), 0);
    const float too_far[9] = { -1, -1, -200, 1, -1, -200, 0, 1, -200 };
    assert_int_equal(cull_triangles(&v, too_far, 0, 3, idx, 3, out), 0);
    /* from in front of the eye to behind it: clipped by GL, kept */
    const float crossing[9] = { -1, -1, -5, 1, -1, -5, 0, 1, 5 };
    assert_int_equal(cull_triangles(&v, crossing, 0, 3, idx, 3, out), 3);
    /* wholly left of the view, though it spans the depth range */
    const float left[9] = { -50, 0, -5, -40, 0, -5, -45, 1, -50 };
    assert_int_equal(cull_triangles(&v, left, 0, 3, idx, 3, out), 0);
    /* an index past the vertices: GL's to judge */
    const uint32_t bad[3] = { 0, 1, 7 };
    assert_int_equal(cull_triangles(&v, behind, 0, 3, bad, 3, out), 3);
}

/* The kept triangles keep their order; a trailing partial triangle goes. */
static void test_order(void **state)
{
    (void)state;
    CullView v = identity_view(true, false);
    const float p[12] = { -0.8f, -0.8f, 0, 0.8f, -0.8f, 0, -0.8f, 0.8f, 0, 0.8f, 0.8f, 0 };
    const uint32_t idx[11] = { 0, 1, 2, 0, 2, 1, 1, 3, 2, 0, 1 }; /* front, back, front, 2 left over */
    uint32_t out[11];
    assert_int_equal(cull_triangles(&v, p, 0, 4, idx, 11, out), 6);
    const uint32_t want[6] = { 0, 1, 2, 1, 3, 2 };
    assert_memory_equal(out, want, sizeof want);
}

static void test_signature(void **state)
{
    (void)state;
    CullView a = identity_view(true, false), b = a;
    assert_true(cull_view_signature(&a) == cull_view_signature(&b));
    b.width = 11;
    assert_true(cull_view_signature(&a) != cull_view_signature(&b));
    b = a;
    b.front_cw = true;
    assert_true(cull_view_signature(&a) != cull_view_signature(&b));
    b = a;
    b.view_projection.m[12] = 1e-9;
    assert_true(cull_view_signature(&a) != cull_view_signature(&b));
    b = a;
    b.model.m[12] = 1e-9;
    assert_true(cull_view_signature(&a) != cull_view_signature(&b));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_facing),     cmocka_unit_test(test_pixel_centres), cmocka_unit_test(test_clipping),
        cmocka_unit_test(test_order),      cmocka_unit_test(test_signature),     cmocka_unit_test(test_float_error),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
