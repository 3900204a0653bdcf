/* Geometry meshing (src/nodes/mesh.h) against values worked out by hand
 * from the node texts of spec 6 (6.7, 6.11, 6.14, 6.17, 6.18, 6.23,
 * 6.24, 6.36, 6.43) and 4.6.3. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "test_util.h"
#include "mesh_text.h"

#include <math.h>

#define EPS 1e-5
#define SQRT2 1.41421356237309504880

static void near(double got, double want)
{
    if (fabs(got - want) > EPS) {
        print_error("got %.9g, want %.9g\n", got, want);
        fail();
    }
}

/* The mesh of the world `body` (mesh_text.h). */
static bool try_build(const char *body, Mesh *m) { return mesh_from_text(body, m); }

static void build(const char *body, Mesh *m)
{
    assert_true(try_build(body, m));
}

static const float *pos(const Mesh *m, uint32_t v) { return m->positions + 3 * (size_t)v; }
static const float *nrm(const Mesh *m, uint32_t v) { return m->normals + 3 * (size_t)v; }
static const float *col(const Mesh *m, uint32_t v) { return m->colors + 3 * (size_t)v; }
static const float *tex(const Mesh *m, uint32_t v) { return m->texcoords + 2 * (size_t)v; }

static uint32_t triangle_count(const Mesh *m)
{
    assert_int_equal(m->primitive, MESH_TRIANGLES);
    assert_int_equal(m->index_count % 3, 0);
    return m->index_count / 3;
}

/* (b - a) x (c - a) of triangle t: along its front normal when it is
 * wound counter-clockwise seen from the front; twice its area long. */
static void triangle_cross(const Mesh *m, uint32_t t, double out[3])
{
    const float *a = pos(m, m->indices[3 * t]), *b = pos(m, m->indices[3 * t + 1]),
                *c = pos(m, m->indices[3 * t + 2]);
    double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
}

static double triangle_area(const Mesh *m, uint32_t t)
{
    double c[3];
    triangle_cross(m, t, c);
    return sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / 2.0;
}

static double total_area(const Mesh *m)
{
    double sum = 0.0;
    for (uint32_t t = 0; t < triangle_count(m); t++)
        sum += triangle_area(m, t);
    return sum;
}

static void triangle_unit_normal(const Mesh *m, uint32_t t, double out[3])
{
    triangle_cross(m, t, out);
    double len = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    assert_true(len > 0.0);
    for (int d = 0; d < 3; d++)
        out[d] /= len;
}

/* Normals are unit length, every index is in range, and every triangle
 * is wound counter-clockwise about the normals of its corners. */
static void check_consistent(const Mesh *m)
{
    for (uint32_t i = 0; i < m->index_count; i++)
        assert_true(m->indices[i] < m->vertex_count);
    if (m->primitive != MESH_TRIANGLES)
        return;
    assert_non_null(m->normals);
    for (uint32_t v = 0; v < m->vertex_count; v++) {
        const float *n = nrm(m, v);
        near(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0);
    }
    for (uint32_t t = 0; t < triangle_count(m); t++) {
        double c[3], along = 0.0;
        triangle_cross(m, t, c);
        for (int k = 0; k < 3; k++) {
            const float *n = nrm(m, m->indices[3 * t + k]);
            along += c[0] * n[0] + c[1] * n[1] + c[2] * n[2];
        }
        assert_true(along > 0.0);
    }
}

/* Every triangle of a convex shape faces away from a point inside. */
static void check_outward(const Mesh *m, double cx, double cy, double cz)
{
    for (uint32_t t = 0; t < triangle_count(m); t++) {
        double c[3], mid[3] = { 0, 0, 0 };
        triangle_cross(m, t, c);
        for (int k = 0; k < 3; k++)
            for (int d = 0; d < 3; d++)
                mid[d] += pos(m, m->indices[3 * t + k])[d] / 3.0;
        double out = c[0] * (mid[0] - cx) + c[1] * (mid[1] - cy) + c[2] * (mid[2] - cz);
        assert_true(out > 0.0);
    }
}

static bool close3(const float *a, double x, double y, double z)
{
    return fabs(a[0] - x) < EPS && fabs(a[1] - y) < EPS && fabs(a[2] - z) < EPS;
}

static void near3(const float *a, double x, double y, double z)
{
    if (!close3(a, x, y, z)) {
        print_error("got (%.7g %.7g %.7g), want (%.7g %.7g %.7g)\n", a[0], a[1], a[2], x, y, z);
        fail();
    }
}

/* The first vertex at (x, y, z) whose normal is n (n NULL: any), or -1. */
static long vertex_at(const Mesh *m, double x, double y, double z, const double *n)
{
    for (uint32_t v = 0; v < m->vertex_count; v++)
        if (close3(pos(m, v), x, y, z) && (!n || close3(nrm(m, v), n[0], n[1], n[2])))
            return v;
    return -1;
}

static uint32_t count_at(const Mesh *m, double x, double y, double z)
{
    uint32_t k = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        k += close3(pos(m, v), x, y, z);
    return k;
}

static uint32_t count_normals(const Mesh *m, double x, double y, double z)
{
    uint32_t k = 0;
    for (uint32_t v = 0; v < m->vertex_count; v++)
        k += close3(nrm(m, v), x, y, z);
    return k;
}

static void check_bbox(const Mesh *m, double x0, double y0, double z0, double x1, double y1, double z1)
{
    near3(m->bbox_min, x0, y0, z0);
    near3(m->bbox_max, x1, y1, z1);
}

/* ---- Box (6.7) ---- */

static void test_box_bounds_and_outward_winding(void **state)
{
    (void)state;
    Mesh m;
    build("Shape { geometry Box { size 2 4 6 } }", &m);
    assert_int_equal(m.vertex_count, 24); /* 6 faces x 4 corners */
    assert_int_equal(triangle_count(&m), 12);
    check_bbox(&m, -1, -2, -3, 1, 2, 3);
    assert_true(m.solid);
    assert_true(m.ccw);
    assert_true(m.lit_allowed);
    assert_null(m.colors);
    check_consistent(&m);
    check_outward(&m, 0, 0, 0);
    /* every corner is a corner of the box; each triangle's normal is its
     * face's axis, pointing out */
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        near(fabs(pos(&m, v)[0]), 1);
        near(fabs(pos(&m, v)[1]), 2);
        near(fabs(pos(&m, v)[2]), 3);
    }
    for (uint32_t t = 0; t < 12; t++) {
        double n[3];
        triangle_unit_normal(&m, t, n);
        const float *p = pos(&m, m.indices[3 * t]);
        int axis = fabs(n[0]) > 0.5 ? 0 : fabs(n[1]) > 0.5 ? 1 : 2;
        near(fabs(n[axis]), 1.0);
        assert_true(n[axis] * p[axis] > 0);
        near3(nrm(&m, m.indices[3 * t]), n[0], n[1], n[2]);
    }
    assert_int_equal(count_normals(&m, 0, 0, 1), 4);
    assert_int_equal(count_normals(&m, 0, -1, 0), 4);
    near(total_area(&m), 2 * (2 * 4 + 4 * 6 + 2 * 6));
    mesh_free(&m);
}

static void test_box_texture_orientation(void **state)
{
    (void)state;
    Mesh m;
    build("Box { size 2 4 6 }", &m);
    const double front[3] = { 0, 0, 1 }, top[3] = { 0, 1, 0 }, bottom[3] = { 0, -1, 0 },
                 right[3] = { 1, 0, 0 }, back[3] = { 0, 0, -1 };
    long v;
    /* front, seen from +Z with +Y up: the image as in 2D */
    v = vertex_at(&m, -1, -2, 3, front);
    assert_true(v >= 0);
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 0);
    v = vertex_at(&m, 1, 2, 3, front);
    near(tex(&m, v)[0], 1), near(tex(&m, v)[1], 1);
    /* back, seen from -Z: +X is on the left */
    v = vertex_at(&m, 1, -2, -3, back);
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 0);
    /* right, seen from +X: +Z is on the left */
    v = vertex_at(&m, 1, -2, 3, right);
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 0);
    v = vertex_at(&m, 1, 2, -3, right);
    near(tex(&m, v)[0], 1), near(tex(&m, v)[1], 1);
    /* top, seen from above with -Z up: (-1, 2, -3) is the top left */
    v = vertex_at(&m, -1, 2, -3, top);
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 1);
    /* bottom, seen from below with +Z up: (-1, -2, 3) is the top left */
    v = vertex_at(&m, -1, -2, 3, bottom);
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 1);
    mesh_free(&m);
}

/* ---- Sphere (6.43), Cylinder (6.14), Cone (6.11) ---- */

static void test_sphere(void **state)
{
    (void)state;
    Mesh m;
    build("Sphere { radius 2 }", &m);
    const uint32_t N = MESH_CIRCLE_SEGMENTS, S = MESH_SPHERE_STACKS;
    assert_int_equal(m.vertex_count, (N + 1) * (S + 1));
    assert_int_equal(triangle_count(&m), 2 * N * (S - 1));
    check_consistent(&m);
    check_outward(&m, 0, 0, 0);
    check_bbox(&m, -2, -2, -2, 2, 2, 2);
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        const float *p = pos(&m, v);
        near(sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 2.0);
        near3(nrm(&m, v), p[0] / 2, p[1] / 2, p[2] / 2);
    }
    /* the seam at the back (-Z), s growing counter-clockwise seen from
     * above: -X at s = 1/4, the front at 1/2, +X at 3/4 */
    long v = vertex_at(&m, -2, 0, 0, NULL);
    near(tex(&m, v)[0], 0.25), near(tex(&m, v)[1], 0.5);
    v = vertex_at(&m, 0, 0, 2, NULL);
    near(tex(&m, v)[0], 0.5);
    v = vertex_at(&m, 2, 0, 0, NULL);
    near(tex(&m, v)[0], 0.75);
    assert_int_equal(count_at(&m, 0, 0, -2), 2); /* s = 0 and s = 1 */
    v = vertex_at(&m, 0, 2, 0, NULL);
    near(tex(&m, v)[1], 1.0); /* the north pole is the image's top */
    /* a sphere of enough triangles is close to the true area 4 pi r^2 */
    assert_true(fabs(total_area(&m) - 16 * 3.14159265) < 0.02 * 16 * 3.14159265);
    mesh_free(&m);
}

static void test_cylinder_without_top(void **state)
{
    (void)state;
    Mesh m;
    build("Cylinder { top FALSE height 4 radius 0.5 }", &m);
    const uint32_t N = MESH_CIRCLE_SEGMENTS;
    /* side: two rows of N+1; bottom: centre + N rim (mesh.h) */
    assert_int_equal(m.vertex_count, 2 * (N + 1) + 1 + N);
    assert_int_equal(triangle_count(&m), 2 * N + N);
    check_bbox(&m, -0.5, -2, -0.5, 0.5, 2, 0.5);
    check_consistent(&m);
    check_outward(&m, 0, 0, 0);
    assert_int_equal(count_normals(&m, 0, 1, 0), 0); /* no top */
    assert_int_equal(count_normals(&m, 0, -1, 0), 1 + N);
    /* 6.14: the side's texture wraps counter-clockwise from the back */
    const double minus_x[3] = { -1, 0, 0 }, minus_y[3] = { 0, -1, 0 };
    long v = vertex_at(&m, -0.5, -2, 0, minus_x);
    assert_true(v >= 0);
    near(tex(&m, v)[0], 0.25), near(tex(&m, v)[1], 0);
    v = vertex_at(&m, 0, 2, 0.5, NULL);
    near(tex(&m, v)[0], 0.5), near(tex(&m, v)[1], 1);
    /* the bottom is right side up with the top tilted toward -Z: +Z of
     * the cap is the image's top */
    v = vertex_at(&m, 0, -2, 0.5, minus_y);
    near(tex(&m, v)[0], 0.5), near(tex(&m, v)[1], 1);
    v = vertex_at(&m, 0.5, -2, 0, minus_y);
    near(tex(&m, v)[0], 1), near(tex(&m, v)[1], 0.5);
    mesh_free(&m);

    build("Cylinder { side FALSE bottom FALSE }", &m);
    assert_int_equal(m.vertex_count, 1 + N);
    assert_int_equal(triangle_count(&m), N);
    const double plus_y[3] = { 0, 1, 0 };
    /* the top is right side up with the top tilted toward +Z: -Z up */
    v = vertex_at(&m, 0, 1, -1, plus_y);
    near(tex(&m, v)[0], 0.5), near(tex(&m, v)[1], 1);
    check_outward(&m, 0, 0, 0);
    mesh_free(&m);
}

static void test_cone(void **state)
{
    (void)state;
    Mesh m;
    build("Cone { }", &m);
    const uint32_t N = MESH_CIRCLE_SEGMENTS;
    assert_int_equal(m.vertex_count, (N + 1) + N + (1 + N));
    assert_int_equal(triangle_count(&m), N + N);
    check_bbox(&m, -1, -1, -1, 1, 1, 1);
    check_consistent(&m);
    check_outward(&m, 0, 0, 0);
    assert_int_equal(count_at(&m, 0, 1, 0), N); /* the apex, once per segment */
    /* the slant from (r, -h/2) to (0, h/2) has normal (h, r)/|.|: at the
     * front rim (0, 2, 1)/sqrt 5 */
    long v = vertex_at(&m, 0, -1, 1, NULL);
    const float *n = nrm(&m, v);
    if (n[1] < 0) /* that was the bottom cap's copy */
        v = vertex_at(&m, 0, -1, 1, (const double[3]){ 0, 1 / sqrt(5.0), 2 / sqrt(5.0) });
    assert_true(v >= 0);
    near(tex(&m, v)[0], 0.5), near(tex(&m, v)[1], 0);
    mesh_free(&m);

    build("Cone { side FALSE }", &m);
    assert_int_equal(triangle_count(&m), N);
    mesh_free(&m);
}

/* ---- IndexedFaceSet (6.23) ---- */

static void test_concave_l_polygon(void **state)
{
    (void)state;
    /* an L of area 2 x 2 - 1 x 1 = 3, counter-clockwise seen from +Z,
     * without collinear corners: 6 corners give 6 - 2 = 4 triangles */
    Mesh m;
    build("IndexedFaceSet { convex FALSE coord Coordinate { point [ 0 0 0, 2 0 0, 2 1 0,"
          " 1 1 0, 1 2 0, 0 2 0 ] } coordIndex [ 0 1 2 3 4 5 ] }",
          &m);
    assert_int_equal(triangle_count(&m), 4);
    near(total_area(&m), 3.0);
    check_consistent(&m);
    for (uint32_t t = 0; t < 4; t++) {
        double n[3];
        triangle_unit_normal(&m, t, n);
        near(n[2], 1.0); /* all counter-clockwise seen from +Z */
    }
    assert_int_equal(count_normals(&m, 0, 0, 1), 6);
    mesh_free(&m);

    /* the same L in the YZ plane, listed from another corner: projected
     * onto the dominant plane of its normal (+X) */
    build("IndexedFaceSet { convex FALSE coord Coordinate { point [ 5 0 0, 5 2 0, 5 2 1,"
          " 5 1 1, 5 1 2, 5 0 2 ] } coordIndex [ 3 4 5 0 1 2 -1 ] }",
          &m);
    assert_int_equal(triangle_count(&m), 4);
    near(total_area(&m), 3.0);
    for (uint32_t t = 0; t < 4; t++) {
        double n[3];
        triangle_unit_normal(&m, t, n);
        near(n[0], 1.0);
    }
    mesh_free(&m);

    /* a comb: three teeth 1 wide and 2 tall on a 5 x 1 base, area
     * 5 + 3 x 2 = 11; at most 12 - 2 triangles (fewer where clipping
     * leaves collinear corners on y = 1, which need none) */
    build("IndexedFaceSet { convex FALSE coord Coordinate { point [ 0 0 0, 5 0 0, 5 3 0,"
          " 4 3 0, 4 1 0, 3 1 0, 3 3 0, 2 3 0, 2 1 0, 1 1 0, 1 3 0, 0 3 0 ] }"
          " coordIndex [ 0 1 2 3 4 5 6 7 8 9 10 11 ] }",
          &m);
    assert_true(triangle_count(&m) <= 10);
    near(total_area(&m), 5 * 1 + 3 * (1 * 2));
    check_consistent(&m);
    mesh_free(&m);
}

static void test_ccw_false_flips_winding(void **state)
{
    (void)state;
    const char *tri = "IndexedFaceSet { ccw %s solid FALSE coord Coordinate { point [ 0 0 0,"
                      " 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 ] }";
    char text[512];
    Mesh m;
    double n[3];
    snprintf(text, sizeof text, tri, "TRUE");
    build(text, &m);
    assert_int_equal(triangle_count(&m), 1);
    triangle_unit_normal(&m, 0, n);
    near(n[2], 1.0);
    near3(nrm(&m, 0), 0, 0, 1);
    assert_true(m.ccw);
    assert_false(m.solid);
    mesh_free(&m);

    /* 4.6.3.4: ccw FALSE puts the front on the other side: the normal is
     * -Z and the triangle, emitted ccw seen from the front, turns over */
    snprintf(text, sizeof text, tri, "FALSE");
    build(text, &m);
    assert_int_equal(triangle_count(&m), 1);
    triangle_unit_normal(&m, 0, n);
    near(n[2], -1.0);
    for (uint32_t v = 0; v < 3; v++)
        near3(nrm(&m, v), 0, 0, -1);
    assert_false(m.ccw);
    check_consistent(&m);
    mesh_free(&m);
}

#define CUBE_POINTS                                                                          \
    "coord Coordinate { point [ -1 -1 -1, 1 -1 -1, 1 1 -1, -1 1 -1, -1 -1 1, 1 -1 1, 1 1 1," \
    " -1 1 1 ] }"
/* the six faces, each counter-clockwise seen from outside */
#define CUBE_FACES "coordIndex [ 4 5 6 7 -1 1 0 3 2 -1 5 1 2 6 -1 0 4 7 3 -1 7 6 2 3 -1 0 1 5 4 -1 ]"

static void cube(const char *extra, Mesh *m)
{
    char text[1024];
    snprintf(text, sizeof text, "IndexedFaceSet { %s " CUBE_POINTS " " CUBE_FACES " }", extra);
    build(text, m);
}

static void test_crease_angle_cube(void **state)
{
    (void)state;
    Mesh m;
    const double r3 = 1.0 / sqrt(3.0);
    /* creaseAngle 0 (the default): flat faces */
    cube("", &m);
    assert_int_equal(m.vertex_count, 24);
    assert_int_equal(triangle_count(&m), 12);
    check_consistent(&m);
    check_outward(&m, 0, 0, 0);
    for (uint32_t t = 0; t < 12; t++) {
        double n[3];
        triangle_unit_normal(&m, t, n);
        for (int k = 0; k < 3; k++)
            near3(nrm(&m, m.indices[3 * t + k]), n[0], n[1], n[2]);
    }
    assert_int_equal(count_normals(&m, r3, r3, r3), 0);
    mesh_free(&m);

    /* creaseAngle 3.14: the faces meet at pi/2 < 3.14, so each corner
     * averages its three faces: (1,1,1)/sqrt 3 at (1,1,1) */
    cube("creaseAngle 3.14", &m);
    check_consistent(&m);
    /* the three corners there are equal now, and welded into one */
    assert_int_equal(count_at(&m, 1, 1, 1), 1);
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        const float *p = pos(&m, v);
        near3(nrm(&m, v), p[0] * r3, p[1] * r3, p[2] * r3);
    }
    mesh_free(&m);

    /* 4.6.3.5 smooths where the angle is less than the crease angle */
    cube("creaseAngle 1.5", &m);
    assert_int_equal(count_normals(&m, r3, r3, r3), 0);
    mesh_free(&m);
    cube("creaseAngle 1.6", &m);
    assert_int_equal(count_normals(&m, r3, r3, r3), 1); /* welded */
    mesh_free(&m);
}

static void test_face_colours(void **state)
{
    (void)state;
    const char *two = "IndexedFaceSet { colorPerVertex %s %s color Color { color [ 1 0 0,"
                      " 0 1 0, 0 0 1, 1 1 0 ] } coord Coordinate { point [ 0 0 0, 1 0 0,"
                      " 1 1 0, 0 1 0 ] } coordIndex [ 0 1 2 -1 0 2 3 ] }";
    char text[512];
    Mesh m;
    /* per face, no colorIndex: the colours in face order */
    snprintf(text, sizeof text, two, "FALSE", "");
    build(text, &m);
    assert_non_null(m.colors);
    assert_int_equal(m.vertex_count, 6);
    for (uint32_t t = 0; t < 2; t++)
        for (int k = 0; k < 3; k++)
            near3(col(&m, m.indices[3 * t + k]), t == 0, t == 1, 0);
    mesh_free(&m);

    /* per face with colorIndex: face 0 takes colour 3, face 1 colour 2 */
    snprintf(text, sizeof text, two, "FALSE", "colorIndex [ 3 2 ]");
    build(text, &m);
    for (int k = 0; k < 3; k++) {
        near3(col(&m, m.indices[k]), 1, 1, 0);
        near3(col(&m, m.indices[3 + k]), 0, 0, 1);
    }
    mesh_free(&m);

    /* per vertex without colorIndex: chosen by coordIndex, so a point
     * keeps its colour in both faces */
    snprintf(text, sizeof text, two, "TRUE", "");
    build(text, &m);
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        const float *p = pos(&m, v), *c = col(&m, v);
        if (close3(p, 0, 0, 0))
            near3(c, 1, 0, 0);
        if (close3(p, 1, 1, 0))
            near3(c, 0, 0, 1);
        if (close3(p, 0, 1, 0))
            near3(c, 1, 1, 0);
    }
    mesh_free(&m);

    /* per vertex with colorIndex: same places as coordIndex */
    snprintf(text, sizeof text, two, "TRUE", "colorIndex [ 3 3 3 -1 1 1 0 ]");
    build(text, &m);
    for (int k = 0; k < 3; k++)
        near3(col(&m, m.indices[k]), 1, 1, 0);
    assert_int_equal(count_at(&m, 0, 1, 0), 1);
    near3(col(&m, (uint32_t)vertex_at(&m, 0, 1, 0, NULL)), 1, 0, 0);
    mesh_free(&m);
}

static void test_given_normals(void **state)
{
    (void)state;
    Mesh m;
    /* per face by normalIndex; given normals are normalised, not replaced */
    build("IndexedFaceSet { normalPerVertex FALSE normal Normal { vector [ 0 0 2, 0 3 4 ] }"
          " normalIndex [ 1 0 ] coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }"
          " coordIndex [ 0 1 2 -1 0 2 3 ] }",
          &m);
    for (int k = 0; k < 3; k++) {
        near3(nrm(&m, m.indices[k]), 0, 0.6, 0.8);
        near3(nrm(&m, m.indices[3 + k]), 0, 0, 1);
    }
    mesh_free(&m);
}

static void test_default_texture_mapping(void **state)
{
    (void)state;
    Mesh m;
    /* bounding box 4 (X) by 1 (Y) by 2 (Z): S = x / 4 along X, T along Z
     * scaled by the same 4, so T runs 0 .. 0.5 (6.23, Figure 6.10) */
    build("IndexedFaceSet { coord Coordinate { point [ 0 0 0, 4 0 0, 4 0 2, 0 0 2, 0 1 2,"
          " 0 1 0 ] } coordIndex [ 0 3 2 1 -1 0 5 4 3 ] }",
          &m);
    long v = vertex_at(&m, 4, 0, 2, NULL);
    near(tex(&m, v)[0], 1), near(tex(&m, v)[1], 0.5);
    v = vertex_at(&m, 0, 1, 2, NULL);
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 0.5);
    v = vertex_at(&m, 4, 0, 0, NULL);
    near(tex(&m, v)[0], 1), near(tex(&m, v)[1], 0);
    mesh_free(&m);

    /* a cube: all sides tie, so S is X and T is Y */
    cube("", &m);
    v = vertex_at(&m, 1, -1, 1, NULL);
    near(tex(&m, v)[0], 1), near(tex(&m, v)[1], 0);
    v = vertex_at(&m, -1, 1, 1, NULL);
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 1);
    mesh_free(&m);

    /* a TextureCoordinate node without texCoordIndex follows coordIndex */
    build("IndexedFaceSet { texCoord TextureCoordinate { point [ 0 0, 0.5 0, 0.5 0.5 ] }"
          " coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] } coordIndex [ 0 1 2 ] }",
          &m);
    v = vertex_at(&m, 1, 1, 0, NULL);
    near(tex(&m, v)[0], 0.5), near(tex(&m, v)[1], 0.5);
    mesh_free(&m);
}

/* ---- ElevationGrid (6.17) ---- */

static void test_elevation_grid(void **state)
{
    (void)state;
    Mesh m;
    build("ElevationGrid { xDimension 3 zDimension 3 xSpacing 1 zSpacing 2"
          " height [ 0 0.5 1, 0 1 0, 2 0 0 ] }",
          &m);
    assert_int_equal(triangle_count(&m), 8); /* 2 x 2 quads */
    check_consistent(&m);
    const float height[9] = { 0, 0.5f, 1, 0, 1, 0, 2, 0, 0 };
    /* P[i,j] = (xSpacing i, height[i + 3j], zSpacing j), every one used */
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            assert_true(count_at(&m, i, height[i + 3 * j], 2 * j) > 0);
    for (uint32_t v = 0; v < m.vertex_count; v++) {
        const float *p = pos(&m, v);
        double i = p[0], j = p[2] / 2;
        assert_true(i == floor(i) && j == floor(j) && i >= 0 && i <= 2 && j >= 0 && j <= 2);
        near(p[1], height[(int)i + 3 * (int)j]);
        /* default texture: (0,0) at the first vertex, (1,1) at the last */
        near(tex(&m, v)[0], i / 2), near(tex(&m, v)[1], j / 2);
        assert_true(nrm(&m, v)[1] > 0); /* ccw: the normals' Y is positive */
    }
    check_bbox(&m, 0, 0, 0, 2, 2, 4);
    mesh_free(&m);

    /* flat: every normal is +Y; with ccw FALSE, -Y and turned over */
    build("ElevationGrid { xDimension 2 zDimension 3 height [ 0 0 0 0 0 0 ] }", &m);
    assert_int_equal(triangle_count(&m), 4);
    assert_int_equal(count_normals(&m, 0, 1, 0), m.vertex_count);
    check_consistent(&m);
    mesh_free(&m);
    build("ElevationGrid { ccw FALSE xDimension 2 zDimension 3 height [ 0 0 0 0 0 0 ] }", &m);
    assert_int_equal(count_normals(&m, 0, -1, 0), m.vertex_count);
    check_consistent(&m);
    mesh_free(&m);

    /* colour per quadrilateral: QuadColor[i,j] = Color[i + j (xDimension-1)] */
    build("ElevationGrid { xDimension 3 zDimension 3 colorPerVertex FALSE height [ 0 0 0 0 0 0"
          " 0 0 0 ] color Color { color [ 1 0 0, 0 1 0, 0 0 1, 1 1 1 ] } }",
          &m);
    assert_non_null(m.colors);
    near3(col(&m, (uint32_t)vertex_at(&m, 0, 0, 0, NULL)), 1, 0, 0); /* only in quad [0,0] */
    near3(col(&m, (uint32_t)vertex_at(&m, 2, 0, 0, NULL)), 0, 1, 0); /* only in quad [1,0] */
    near3(col(&m, (uint32_t)vertex_at(&m, 0, 0, 2, NULL)), 0, 0, 1); /* only in quad [0,1] */
    near3(col(&m, (uint32_t)vertex_at(&m, 2, 0, 2, NULL)), 1, 1, 1); /* only in quad [1,1] */
    mesh_free(&m);
}

/* ---- Extrusion (6.18) ---- */

static uint32_t triangles_facing(const Mesh *m, double x, double y, double z)
{
    uint32_t k = 0;
    for (uint32_t t = 0; t < triangle_count(m); t++) {
        double n[3];
        triangle_unit_normal(m, t, n);
        k += fabs(n[0] - x) < EPS && fabs(n[1] - y) < EPS && fabs(n[2] - z) < EPS;
    }
    return k;
}

static void test_extrusion_default(void **state)
{
    (void)state;
    /* the default: the square [-1,1]^2 swept from y = 0 to y = 1, caps on:
     * 4 sides of 2 x 1 and 2 caps of 2 x 2, area 8 + 8 = 16 */
    Mesh m;
    build("Extrusion { }", &m);
    assert_int_equal(triangle_count(&m), 4 * 2 + 2 * 2);
    near(total_area(&m), 16.0);
    check_bbox(&m, -1, 0, -1, 1, 1, 1);
    check_consistent(&m);
    check_outward(&m, 0, 0.5, 0);
    assert_true(m.solid);
    /* 6.18.5: the begin cap faces -Y, the end cap +Y */
    assert_int_equal(triangles_facing(&m, 0, -1, 0), 2);
    assert_int_equal(triangles_facing(&m, 0, 1, 0), 2);
    for (uint32_t t = 0; t < triangle_count(&m); t++) {
        double n[3];
        triangle_unit_normal(&m, t, n);
        if (n[1] < -0.5)
            for (int k = 0; k < 3; k++)
                near(pos(&m, m.indices[3 * t + k])[1], 0);
    }
    /* side texture: U along the cross-section from its first point (1,1),
     * V along the spine */
    long v = vertex_at(&m, 1, 1, 1, (const double[3]){ 1, 0, 0 });
    near(tex(&m, v)[0], 0), near(tex(&m, v)[1], 1);
    mesh_free(&m);

    build("Extrusion { beginCap FALSE endCap FALSE }", &m);
    assert_int_equal(triangle_count(&m), 8);
    near(total_area(&m), 8.0);
    mesh_free(&m);

    /* scale 2 at the top: a frustum, still closed and outward */
    build("Extrusion { scale [ 1 1, 2 2 ] }", &m);
    check_bbox(&m, -2, 0, -2, 2, 1, 2);
    check_consistent(&m);
    check_outward(&m, 0, 0.5, 0);
    /* caps 2 x 2 and 4 x 4; sides trapezoids (2 + 4) / 2 by slant sqrt 2 */
    near(total_area(&m), 4.0 + 16.0 + 4 * (2 + 4) / 2.0 * sqrt(2.0));
    mesh_free(&m);

    /* scale 0 at the top: a pyramid. Each side quad collapses to one
     * triangle (base 2, slant height sqrt 2), the end cap to nothing */
    build("Extrusion { scale [ 1 1, 0 0 ] }", &m);
    assert_int_equal(triangle_count(&m), 4 + 2);
    near(total_area(&m), 4.0 + 4 * (2 * sqrt(2.0) / 2));
    check_consistent(&m);
    check_outward(&m, 0, 0.25, 0);
    mesh_free(&m);
}

#define SMALL_SQUARE "crossSection [ 0.5 0.5, 0.5 -0.5, -0.5 -0.5, -0.5 0.5, 0.5 0.5 ]"

static void test_extrusion_closed_spine(void **state)
{
    (void)state;
    Mesh m;
    /* a square loop in y = 0. At spine[0] (closed: 6.18.2 steps 2, 5):
     * Y = spine[1] - spine[n-2] = (4,0,-4) -> (1,0,-1)/sqrt2,
     * Z = (spine[1] - spine[0]) x (spine[n-2] - spine[0]) = (4,0,0) x (0,0,4)
     *   = (0,-16,0) -> (0,-1,0), X = Y x Z = (-1,0,-1)/sqrt2.
     * At spine[1]: Y = (4,0,4) -> (1,0,1)/sqrt2, Z = (0,0,4) x (-4,0,0) =
     * (0,-16,0) -> (0,-1,0), X = (1,0,-1)/sqrt2. */
    build("Extrusion { " SMALL_SQUARE " spine [ 0 0 0, 4 0 0, 4 0 4, 0 0 4, 0 0 0 ] }", &m);
    assert_int_equal(triangle_count(&m), 4 * 4 * 2 + 2 * 2);
    check_consistent(&m);
    const double h = 0.5 / SQRT2;
    /* cross-section point (0.5, 0.5) -> spine + 0.5 X + 0.5 Z */
    assert_true(vertex_at(&m, -h, -0.5, -h, NULL) >= 0);
    assert_true(vertex_at(&m, 4 + h, -0.5, -h, NULL) >= 0);
    /* point (-0.5, 0.5) at spine[1]: 4 - h, -0.5, +h */
    assert_true(vertex_at(&m, 4 - h, -0.5, h, NULL) >= 0);
    /* the first and last SCP are the same: both caps lie in the plane
     * through the origin with normal +-Y(spine[0]), facing apart */
    assert_int_equal(triangles_facing(&m, -1 / SQRT2, 0, 1 / SQRT2), 2);
    assert_int_equal(triangles_facing(&m, 1 / SQRT2, 0, -1 / SQRT2), 2);
    for (uint32_t t = 0; t < triangle_count(&m); t++) {
        double n[3];
        triangle_unit_normal(&m, t, n);
        if (fabs(n[1]) < 0.5 && fabs(fabs(n[0]) - 1 / SQRT2) < EPS)
            for (int k = 0; k < 3; k++) {
                const float *p = pos(&m, m.indices[3 * t + k]);
                near(p[0] - p[2], 0); /* in the plane x = z */
            }
    }
    /* the tube closes: each side point at spine[0] is also one of the
     * last ring's (the last quads end where the first begin) */
    assert_int_equal(count_at(&m, -h, -0.5, -h), 2 /* first quads */ + 2 /* last quads */ + 2 /* caps */);
    /* each segment (4 long, mitred at 45 degrees by the SCP): two
     * trapezoids in y = +-0.5 of area (4+2h + 4-2h)/2 x 2h = 8h, two
     * vertical sides 4+2h and 4-2h by 1; caps 1 x 1 */
    near(total_area(&m), 4 * (16 * h + 8) + 2 * 1);
    mesh_free(&m);

    /* the same spine left open: spine[0] takes Y = spine[1] - spine[0] =
     * (1,0,0) and the Z of spine[1], (0,-1,0) (6.18.2 steps 3, 6), so
     * X = (0,0,-1): point (0.5, 0.5) lands at (0, -0.5, -0.5) */
    build("Extrusion { " SMALL_SQUARE " spine [ 0 0 0, 4 0 0, 4 0 4 ] }", &m);
    assert_true(vertex_at(&m, 0, -0.5, -0.5, NULL) >= 0);
    assert_int_equal(triangles_facing(&m, -1, 0, 0), 2); /* begin cap faces -Y(SCP) */
    check_consistent(&m);
    mesh_free(&m);
}

static void test_extrusion_spine_special_cases(void **state)
{
    (void)state;
    Mesh m;
    /* a collinear spine along +X: the SCP turns +Y onto +X (6.18.3), a
     * quarter turn about -Z, so cross-section X goes to -Y */
    build("Extrusion { " SMALL_SQUARE " spine [ 0 0 0, 1 0 0, 3 0 0 ] }", &m);
    check_bbox(&m, 0, -0.5, -0.5, 3, 0.5, 0.5);
    assert_true(vertex_at(&m, 0, -0.5, 0.5, NULL) >= 0); /* (0.5, 0.5) */
    check_consistent(&m);
    check_outward(&m, 1.5, 0, 0);
    mesh_free(&m);

    /* an S bend in z = 0: Z(spine[1]) = (1,1,0) x (0,-1,0) = (0,0,-1), and
     * at spine[2] (0,1,0) x (-1,-1,0) = (0,0,1), flipped by step 7 to
     * (0,0,-1); Y(spine[2]) = (1,2,0)/sqrt5, X = Y x Z = (-2,1,0)/sqrt5.
     * spine[0] borrows Z(spine[1]): X = (0,1,0) x (0,0,-1) = (-1,0,0). */
    build("Extrusion { " SMALL_SQUARE " spine [ 0 0 0, 0 1 0, 1 2 0, 1 3 0 ] }", &m);
    const double r5 = sqrt(5.0);
    assert_true(vertex_at(&m, 1 - 1 / r5, 2 + 0.5 / r5, -0.5, NULL) >= 0);
    assert_true(vertex_at(&m, -0.5, 0, -0.5, NULL) >= 0);
    check_consistent(&m);
    mesh_free(&m);

    /* coincident spine points share an SCP: the tube is unchanged, with
     * zero-length sides that draw nothing */
    build("Extrusion { " SMALL_SQUARE " spine [ 0 0 0, 0 1 0, 0 1 0, 0 2 0 ] }", &m);
    check_bbox(&m, -0.5, 0, -0.5, 0.5, 2, 0.5);
    near(total_area(&m), 4 * 2 + 2 * 1);
    check_consistent(&m);
    check_outward(&m, 0, 1, 0);
    mesh_free(&m);

    /* orientation twists the cross-section in the SCP: a quarter turn
     * about Y at the top maps (0.5, 0.5) to (0.5, -0.5) in (x, z) */
    build("Extrusion { " SMALL_SQUARE " orientation [ 0 1 0 0, 0 1 0 1.5707963 ] }", &m);
    assert_true(vertex_at(&m, 0.5, 1, -0.5, NULL) >= 0);
    assert_true(vertex_at(&m, 0.5, 0, 0.5, NULL) >= 0);
    mesh_free(&m);
}

static void test_extrusion_crease_seam(void **state)
{
    (void)state;
    /* a closed octagon, counter-clockwise seen from above, first point
     * (1, 0). The two sides at x = 1 meet at 45 degrees = 0.785 rad:
     * smooth for creaseAngle 1, giving (1,0,0) also across the seam where
     * the cross-section closes; creased for 0.5, giving the sides' own
     * normals (cos 22.5, 0, -+sin 22.5) */
    const char *octagon = "Extrusion { creaseAngle %s beginCap FALSE endCap FALSE crossSection [ 1 0,"
                          " 0.70710678 -0.70710678, 0 -1, -0.70710678 -0.70710678, -1 0,"
                          " -0.70710678 0.70710678, 0 1, 0.70710678 0.70710678, 1 0 ] }";
    char text[512];
    Mesh m;
    snprintf(text, sizeof text, octagon, "1");
    build(text, &m);
    check_consistent(&m);
    check_outward(&m, 0, 0.5, 0);
    assert_int_equal(count_at(&m, 1, 0, 0), 2);
    for (uint32_t v = 0; v < m.vertex_count; v++)
        if (close3(pos(&m, v), 1, 0, 0) || close3(pos(&m, v), 1, 1, 0))
            near3(nrm(&m, v), 1, 0, 0);
    mesh_free(&m);

    snprintf(text, sizeof text, octagon, "0.5");
    build(text, &m);
    const double c = cos(3.14159265358979 / 8), s = sin(3.14159265358979 / 8);
    assert_true(vertex_at(&m, 1, 0, 0, (const double[3]){ c, 0, -s }) >= 0);
    assert_true(vertex_at(&m, 1, 0, 0, (const double[3]){ c, 0, s }) >= 0);
    mesh_free(&m);
}

static void test_extrusion_concave_cap(void **state)
{
    (void)state;
    /* an L cross-section (area 3), counter-clockwise seen from above:
     * with convex FALSE both caps are triangulated to the L's area */
    Mesh m;
    build("Extrusion { convex FALSE crossSection [ 0 0, 2 0, 2 -1, 1 -1, 1 -2, 0 -2, 0 0 ] }",
          &m);
    check_consistent(&m);
    double caps = 0.0;
    for (uint32_t t = 0; t < triangle_count(&m); t++) {
        double n[3];
        triangle_unit_normal(&m, t, n);
        if (fabs(n[1]) > 0.5)
            caps += triangle_area(&m, t);
    }
    near(caps, 2 * 3.0);
    near(total_area(&m), 6.0 + 8.0 /* perimeter 8 x height 1 */);
    mesh_free(&m);
}

/* ---- IndexedLineSet (6.24), PointSet (6.36) ---- */

static void test_indexed_line_set(void **state)
{
    (void)state;
    Mesh m;
    /* polylines 0-1-2 and 2-3: 2 + 1 segments; a colour per polyline */
    build("IndexedLineSet { colorPerVertex FALSE color Color { color [ 1 0 0, 0 1 0 ] }"
          " coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }"
          " coordIndex [ 0 1 2 -1 2 3 ] }",
          &m);
    assert_int_equal(m.primitive, MESH_LINES);
    assert_int_equal(m.index_count, 2 * 3);
    assert_false(m.lit_allowed);
    assert_null(m.normals);
    assert_null(m.texcoords);
    check_consistent(&m);
    check_bbox(&m, 0, 0, 0, 1, 1, 0);
    for (uint32_t s = 0; s < 3; s++)
        for (int k = 0; k < 2; k++)
            near3(col(&m, m.indices[2 * s + k]), s < 2, s == 2, 0);
    near3(pos(&m, m.indices[4]), 1, 1, 0);
    near3(pos(&m, m.indices[5]), 0, 1, 0);
    mesh_free(&m);

    /* per vertex, by coordIndex */
    build("IndexedLineSet { color Color { color [ 1 0 0, 0 1 0, 0 0 1 ] }"
          " coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0 ] } coordIndex [ 2 1 0 ] }",
          &m);
    assert_int_equal(m.index_count, 4);
    near3(col(&m, m.indices[0]), 0, 0, 1);
    near3(col(&m, m.indices[3]), 1, 0, 0);
    mesh_free(&m);
}

static void test_point_set(void **state)
{
    (void)state;
    Mesh m;
    build("PointSet { color Color { color [ 1 0 0, 0 1 0, 0 0 1 ] }"
          " coord Coordinate { point [ 0 0 0, 1 2 3, -1 0 5 ] } }",
          &m);
    assert_int_equal(m.primitive, MESH_POINTS);
    assert_int_equal(m.vertex_count, 3);
    assert_int_equal(m.index_count, 3);
    assert_false(m.lit_allowed);
    near3(pos(&m, m.indices[1]), 1, 2, 3);
    near3(col(&m, m.indices[2]), 0, 0, 1);
    check_bbox(&m, -1, 0, 0, 1, 2, 5);
    mesh_free(&m);

    build("PointSet { }", &m); /* no coord: empty (6.36) */
    assert_int_equal(m.vertex_count, 0);
    assert_int_equal(m.index_count, 0);
    mesh_free(&m);
}

/* ---- Bad input ---- */

static void test_bad_indices_skipped(void **state)
{
    (void)state;
    Mesh m;
    /* face 1 loses corner 7 and stays a triangle; face 2 has no good
     * corner; -5 is no separator, just a bad corner */
    build("IndexedFaceSet { coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }"
          " coordIndex [ 0 1 2 -1 0 7 1 -5 2 -1 5 6 9 -1 2000000000 ] }",
          &m);
    assert_int_equal(triangle_count(&m), 2);
    check_consistent(&m);
    mesh_free(&m);

    /* a colorIndex past the colours: the colours are left out */
    build("IndexedFaceSet { colorIndex [ 0 1 9 ] color Color { color [ 1 0 0, 0 1 0 ] }"
          " coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0 1 2 ] }",
          &m);
    assert_int_equal(triangle_count(&m), 1);
    assert_null(m.colors);
    mesh_free(&m);

    /* too few per-face colours and normals: left out; normals generated */
    build("IndexedFaceSet { colorPerVertex FALSE color Color { color [ 1 0 0 ] }"
          " normal Normal { vector [ 0 0 1 ] } normalIndex [ 3 ]"
          " coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0, 1 1 0 ] }"
          " coordIndex [ 0 1 2 -1 1 3 2 ] }",
          &m);
    assert_int_equal(triangle_count(&m), 2);
    assert_null(m.colors);
    assert_int_equal(count_normals(&m, 0, 0, 1), 4); /* 4 points, welded */
    mesh_free(&m);

    /* no coord at all: nothing to draw */
    build("IndexedFaceSet { coordIndex [ 0 1 2 ] }", &m);
    assert_int_equal(m.vertex_count, 0);
    assert_int_equal(m.index_count, 0);
    mesh_free(&m);

    build("IndexedLineSet { coord Coordinate { point [ 0 0 0, 1 0 0 ] }"
          " coordIndex [ 0 5 1 -1 3 0 -1 -7 ] colorIndex [ 4 ] color Color { color [ 1 0 0 ] } }",
          &m);
    assert_int_equal(m.index_count, 2); /* 0-1 with 5 dropped; 3-0 has one good corner */
    assert_null(m.colors);
    mesh_free(&m);

    /* fewer heights than xDimension x zDimension: no grid */
    build("ElevationGrid { xDimension 3 zDimension 3 height [ 0 0 0 ] }", &m);
    assert_int_equal(m.index_count, 0);
    mesh_free(&m);
    build("ElevationGrid { xDimension 100000 zDimension 100000 }", &m);
    assert_int_equal(m.index_count, 0);
    mesh_free(&m);

    /* one spine point, or one cross-section point: nothing to extrude */
    build("Extrusion { spine [ 0 0 0 ] }", &m);
    assert_int_equal(m.index_count, 0);
    mesh_free(&m);
    build("Extrusion { crossSection [ 1 1 ] }", &m);
    assert_int_equal(m.index_count, 0);
    mesh_free(&m);

    /* a self-intersecting bow tie with convex FALSE (undefined): some
     * triangles, no crash */
    build("IndexedFaceSet { convex FALSE coord Coordinate { point [ 0 0 0, 1 1 0, 1 0 0,"
          " 0 1 0, 0.5 0.5 0, 0.5 0.5 0 ] } coordIndex [ 0 1 2 3 -1 4 5 0 -1 0 0 0 0 ] }",
          &m);
    for (uint32_t i = 0; i < m.index_count; i++)
        assert_true(m.indices[i] < m.vertex_count);
    mesh_free(&m);
}

/* ---- Node types and PROTO instances ---- */

static void test_proto_instances_and_other_types(void **state)
{
    (void)state;
    Mesh m;
    /* 4.8.2: an instance stands for its first body node, as geometry and
     * as a property node */
    build("PROTO Brick [ field SFVec3f s 1 1 1 ] { Box { size IS s } }"
          " Shape { geometry Brick { s 2 4 6 } }",
          &m);
    assert_int_equal(triangle_count(&m), 12);
    check_bbox(&m, -1, -2, -3, 1, 2, 3);
    mesh_free(&m);

    build("PROTO Tri [ ] { Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] } }"
          " PROTO Wrap [ field SFNode c NULL ] { IndexedFaceSet { coord IS c coordIndex [ 0 1 2 ] } }"
          " Wrap { c Tri { } }",
          &m);
    assert_int_equal(triangle_count(&m), 1);
    near(total_area(&m), 0.5);
    mesh_free(&m);

    /* not geometry that meshes here */
    assert_false(try_build("Group { }", &m));
    assert_null(m.positions);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_box_bounds_and_outward_winding),
        cmocka_unit_test(test_box_texture_orientation),
        cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_cylinder_without_top),
        cmocka_unit_test(test_cone),
        cmocka_unit_test(test_concave_l_polygon),
        cmocka_unit_test(test_ccw_false_flips_winding),
        cmocka_unit_test(test_crease_angle_cube),
        cmocka_unit_test(test_face_colours),
        cmocka_unit_test(test_given_normals),
        cmocka_unit_test(test_default_texture_mapping),
        cmocka_unit_test(test_elevation_grid),
        cmocka_unit_test(test_extrusion_default),
        cmocka_unit_test(test_extrusion_closed_spine),
        cmocka_unit_test(test_extrusion_spine_special_cases),
        cmocka_unit_test(test_extrusion_crease_seam),
        cmocka_unit_test(test_extrusion_concave_cap),
        cmocka_unit_test(test_indexed_line_set),
        cmocka_unit_test(test_point_set),
        cmocka_unit_test(test_bad_indices_skipped),
        cmocka_unit_test(test_proto_instances_and_other_types),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
