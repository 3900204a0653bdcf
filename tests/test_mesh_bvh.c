/* The triangle BVH (src/nodes/mesh_bvh.h): rays, nearest points and
 * sphere sweeps against values worked out by hand on a Box (6.7: the
 * default size 2 2 2, faces at +-1), and against brute force over every
 * triangle, computed here another way (Moller-Trumbore, projection onto
 * the plane, sampling the sweep path), on a Sphere and a random soup. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "test_util.h"
#include "mesh_text.h"
#include "../src/nodes/mesh_bvh.h"

#include <math.h>
#include <stdlib.h>

#define EPS 1e-9

static void near(double got, double want, double eps)
{
    if (!(fabs(got - want) <= eps)) {
        print_error("got %.17g, want %.17g\n", got, want);
        fail();
    }
}

static void near3(const double got[3], double x, double y, double z)
{
    near(got[0], x, EPS);
    near(got[1], y, EPS);
    near(got[2], z, EPS);
}

/* The mesh of the geometry node `body` (mesh_text.h). */
static void build_mesh(const char *body, Mesh *m) { assert_true(mesh_from_text(body, m)); }

static MeshBvh *bvh_of(const char *body)
{
    Mesh m;
    build_mesh(body, &m);
    MeshBvh *b = mesh_bvh_build(&m);
    mesh_free(&m); /* the tree keeps its own copy */
    assert_non_null(b);
    return b;
}

/* A triangle mesh over copies of the given arrays. */
static Mesh mesh_of(const float *pos, uint32_t vertices, const uint32_t *idx, uint32_t indices)
{
    Mesh m;
    memset(&m, 0, sizeof m);
    m.primitive = MESH_TRIANGLES;
    m.positions = malloc(sizeof(float) * 3 * vertices);
    m.indices = malloc(sizeof(uint32_t) * (indices ? indices : 1));
    assert_non_null(m.positions);
    assert_non_null(m.indices);
    memcpy(m.positions, pos, sizeof(float) * 3 * vertices);
    memcpy(m.indices, idx, sizeof(uint32_t) * indices);
    m.vertex_count = vertices;
    m.index_count = indices;
    return m;
}

static bool ray(const MeshBvh *b, double ox, double oy, double oz, double dx, double dy, double dz, double tmax,
                BvhHit *h)
{
    const double o[3] = { ox, oy, oz }, d[3] = { dx, dy, dz };
    return mesh_bvh_ray(b, o, d, tmax, h);
}

/* ---- Rays on the Box ---- */

static void test_box_ray_from_outside(void **state)
{
    (void)state;
    MeshBvh *b = bvh_of("Box { }");
    assert_int_equal(mesh_bvh_triangle_count(b), 12);
    BvhHit h;
    /* straight down onto the front face z = 1: 10 - 1 = 9 */
    assert_true(ray(b, 0, 0, 10, 0, 0, -1, INFINITY, &h));
    near(h.t, 9.0, EPS);
    assert_true(h.front);
    /* (0, 0) is on the diagonal the front face's two triangles (0 and 1,
     * mesh_build_box) share: both are met at t = 9, the lower wins */
    assert_int_equal(h.triangle, 0);
    /* dir need not be unit: twice as long, half the t */
    assert_true(ray(b, 0, 0, 10, 0, 0, -2, INFINITY, &h));
    near(h.t, 4.5, EPS);
    /* from the right at an angle: from (5, 0.5, 0) along (-2, -0.25,
     * 0.25) the face x = 1 is 2 steps away, at (1, 0, 0.5). That face's
     * corners are (1,-1,1) (1,-1,-1) (1,1,-1) (1,1,1); triangle 5 is the
     * half with y + z > 0 */
    assert_true(ray(b, 5, 0.5, 0, -2, -0.25, 0.25, INFINITY, &h));
    near(h.t, 2.0, EPS);
    assert_true(h.front);
    assert_int_equal(h.triangle, 5);
    mesh_bvh_free(b);
}

static void test_box_ray_from_inside(void **state)
{
    (void)state;
    MeshBvh *b = bvh_of("Box { }");
    BvhHit h;
    /* from the centre region up +Z: the front face from behind, at
     * z = 1, t = 1 / 2. Triangle 0 is (-1,-1,1) (1,-1,1) (1,1,1), which
     * holds (0.25, -0.5) below its diagonal: x = -1 + 2u + 2v = 0.25 and
     * y = -1 + 2v = -0.5 give v = 0.25, u = 0.375 */
    assert_true(ray(b, 0.25, -0.5, 0, 0, 0, 2, INFINITY, &h));
    near(h.t, 0.5, EPS);
    assert_false(h.front);
    assert_int_equal(h.triangle, 0);
    near(h.u, 0.375, EPS);
    near(h.v, 0.25, EPS);
    /* above the diagonal, the other triangle (A, C, D = (-1,1,1)):
     * x = -1 + 2u = -0.5, y = -1 + 2u + 2v = 0.5 give u = 0.25, v = 0.5 */
    assert_true(ray(b, -0.5, 0.5, 0, 0, 0, 1, INFINITY, &h));
    assert_int_equal(h.triangle, 1);
    near(h.t, 1.0, EPS);
    near(h.u, 0.25, EPS);
    near(h.v, 0.5, EPS);
    assert_false(h.front);
    mesh_bvh_free(b);
}

static void test_box_ray_misses_and_tmax(void **state)
{
    (void)state;
    MeshBvh *b = bvh_of("Box { }");
    BvhHit h;
    assert_false(ray(b, 2, 0, 10, 0, 0, -1, INFINITY, &h));  /* beside it */
    assert_false(ray(b, 0, 0, 10, 0, 0, 1, INFINITY, &h));   /* away from it */
    assert_false(ray(b, 0, 5, 0, 1, 1, 0, INFINITY, &h));    /* above it, rising */
    /* the face is 9 away: tmax short of it, and tmax exactly at it */
    assert_false(ray(b, 0, 0, 10, 0, 0, -1, 8.999, &h));
    assert_true(ray(b, 0, 0, 10, 0, 0, -1, 9.0, &h));
    near(h.t, 9.0, EPS);
    /* from inside, tmax before the wall */
    assert_false(ray(b, 0, 0, 0, 0, 0, 1, 0.5, &h));
    /* tmax 0 on the face itself: t = 0 counts */
    assert_true(ray(b, 0.5, 0.25, 1, 0, 0, -1, 0.0, &h));
    near(h.t, 0.0, EPS);
    mesh_bvh_free(b);
}

static void test_ties_take_the_lowest_index(void **state)
{
    (void)state;
    MeshBvh *b = bvh_of("Box { }");
    BvhHit h;
    /* through the corner (1, 1, 1): front face triangles 0 and 1, right
     * face 4 or 5, top face 8 all hold it, at t = 1 */
    assert_true(ray(b, 2, 2, 2, -1, -1, -1, INFINITY, &h));
    near(h.t, 1.0, EPS);
    assert_int_equal(h.triangle, 0);
    /* through the edge x = 1, z = 1 at y = 0.25: front (0) and right (5) */
    assert_true(ray(b, 2, 0.25, 2, -1, 0, -1, INFINITY, &h));
    near(h.t, 1.0, EPS);
    assert_int_equal(h.triangle, 0);
    mesh_bvh_free(b);

    /* 10 triangles at z = -1, then 64 copies of one at z = 0: the copies
     * end in several leaves (coincident centroids are halved by count),
     * and whatever leaf is met first the answer is the first copy */
    enum { FAR = 10, COPIES = 64, N = FAR + COPIES };
    float pos[3 * 3 * N];
    uint32_t idx[3 * N];
    for (int t = 0; t < N; t++) {
        float z = t < FAR ? -1.0f : 0.0f;
        float tri[9] = { -1, -1, z, 1, -1, z, 0, 1, z };
        memcpy(pos + 9 * t, tri, sizeof tri);
        for (int c = 0; c < 3; c++)
            idx[3 * t + c] = (uint32_t)(3 * t + c);
    }
    Mesh m = mesh_of(pos, 3 * N, idx, 3 * N);
    b = mesh_bvh_build(&m);
    assert_non_null(b);
    for (int k = 0; k < 5; k++) {
        assert_true(ray(b, 0.1 * k - 0.2, 0.1 * k, 3, 0, 0, -1, INFINITY, &h));
        near(h.t, 3.0, EPS);
        assert_int_equal(h.triangle, FAR);
        /* from below, the far ones come first: the lowest of them */
        assert_true(ray(b, 0.1 * k - 0.2, 0.1 * k, -3, 0, 0, 1, INFINITY, &h));
        near(h.t, 2.0, EPS);
        assert_int_equal(h.triangle, 0);
    }
    mesh_bvh_free(b);
    mesh_free(&m);
}

/* Zero-area triangles are never hit; meshes the tree is not for. */
static void test_degenerate_and_unusable(void **state)
{
    (void)state;
    /* triangle 0 collinear at z = 1 (across the ray), 1 a point, 2 real
     * at z = 0, 3 with an index out of range */
    const float pos[] = { -1, 0, 1, 1, 0, 1, 0, 0, 1, -1, -1, 0, 1, -1, 0, 0, 1, 0 };
    const uint32_t idx[] = { 0, 1, 2, 2, 2, 2, 3, 4, 5, 3, 4, 9 };
    Mesh m = mesh_of(pos, 6, idx, 12);
    MeshBvh *b = mesh_bvh_build(&m);
    assert_non_null(b);
    assert_int_equal(mesh_bvh_triangle_count(b), 1);
    assert_true(mesh_bvh_bytes(b) > 0);
    BvhHit h;
    assert_true(ray(b, 0, 0, 5, 0, 0, -1, INFINITY, &h));
    assert_int_equal(h.triangle, 2);
    near(h.t, 5.0, EPS);
    double p[3] = { 0, 0, 1 }, d, c[3];
    assert_true(mesh_bvh_nearest(b, p, INFINITY, &d, c));
    near(d, 1.0, EPS);
    mesh_bvh_free(b);
    mesh_free(&m);

    /* nothing left to build over */
    m = mesh_of(pos, 6, idx, 6);
    assert_null(mesh_bvh_build(&m));
    m.index_count = 0;
    assert_null(mesh_bvh_build(&m));
    mesh_free(&m);
    assert_null(mesh_bvh_build(NULL));
    Mesh lines;
    build_mesh("IndexedLineSet { coord Coordinate { point [ 0 0 0, 1 0 0 ] } coordIndex [ 0 1 ] }", &lines);
    assert_int_equal(lines.primitive, MESH_LINES);
    assert_null(mesh_bvh_build(&lines));
    mesh_free(&lines);
    mesh_bvh_free(NULL);
    assert_int_equal(mesh_bvh_bytes(NULL), 0);
}

static void test_bad_inputs(void **state)
{
    (void)state;
    MeshBvh *b = bvh_of("Box { }");
    BvhHit h;
    const double nan = NAN, inf = INFINITY;
    assert_false(ray(b, nan, 0, 10, 0, 0, -1, inf, &h));
    assert_false(ray(b, 0, inf, 10, 0, 0, -1, inf, &h));
    assert_false(ray(b, 0, 0, 10, 0, 0, -inf, inf, &h));
    assert_false(ray(b, 0, 0, 10, nan, 0, -1, inf, &h));
    assert_false(ray(b, 0, 0, 10, 0, 0, 0, inf, &h));
    assert_false(ray(b, 0, 0, 10, 0, 0, -1, nan, &h));
    assert_false(ray(b, 0, 0, 10, 0, 0, -1, -1, &h));
    assert_false(ray(NULL, 0, 0, 10, 0, 0, -1, inf, &h));
    /* a ray in the plane of a face: it grazes the face's triangles, and
     * meets the side faces' edges at their ends */
    assert_true(ray(b, -5, 0, 1, 1, 0, 0, inf, &h));
    near(h.t, 4.0, EPS);
    assert_true(ray(b, -5, 0, -1, 1, 0, 0, inf, &h)); /* the same in z = -1 */
    near(h.t, 4.0, EPS);
    assert_true(ray(b, -5, 0, -1, 1, 0, -0.0, inf, &h)); /* a negative zero */
    near(h.t, 4.0, EPS);
    assert_true(ray(b, -5, -0.0, 1, 1, -0.0, -0.0, inf, &h));
    near(h.t, 4.0, EPS);
    /* tiny and huge directions */
    assert_true(ray(b, 0, 0, 10, 0, 0, -1e-300, inf, &h));
    near(h.t, 9e300, 1e288);
    assert_true(ray(b, 0, 0, 10, 0, 0, -1e300, inf, &h));
    near(h.t * 1e300, 9.0, EPS);

    double p[3] = { 0, 0, 3 }, d, c[3];
    assert_false(mesh_bvh_nearest(b, p, nan, &d, c));
    assert_false(mesh_bvh_nearest(b, p, -1, &d, c));
    p[1] = nan;
    assert_false(mesh_bvh_nearest(b, p, inf, &d, c));
    p[1] = inf;
    assert_false(mesh_bvh_nearest(b, p, inf, &d, c));
    assert_false(mesh_bvh_nearest(NULL, p, inf, &d, c));

    double from[3] = { 0, 0, 5 }, to[3] = { 0, 0, 0 };
    assert_true(mesh_bvh_sweep(b, from, to, nan) > 1.0);
    assert_true(mesh_bvh_sweep(b, from, to, inf) > 1.0);
    assert_true(mesh_bvh_sweep(b, from, to, -1) > 1.0);
    assert_true(mesh_bvh_sweep(NULL, from, to, 0.5) > 1.0);
    to[0] = nan;
    assert_true(mesh_bvh_sweep(b, from, to, 0.5) > 1.0);
    to[0] = -inf;
    assert_true(mesh_bvh_sweep(b, from, to, 0.5) > 1.0);
    /* not moving, and far: never */
    to[0] = 0;
    to[2] = 5;
    assert_true(mesh_bvh_sweep(b, from, to, 0.5) > 1.0);
    /* huge but finite: from - to overflows */
    from[0] = 1.7e308;
    to[0] = -1.7e308;
    assert_true(mesh_bvh_sweep(b, from, to, 0.5) > 1.0);
    mesh_bvh_free(b);
}

/* ---- Nearest points and sweeps on the Box ---- */

static void test_box_nearest(void **state)
{
    (void)state;
    MeshBvh *b = bvh_of("Box { }");
    double p[3] = { 0, 0, 3 }, d = -1, c[3];
    assert_true(mesh_bvh_nearest(b, p, INFINITY, &d, c));
    near(d, 2.0, EPS);
    near3(c, 0, 0, 1);
    assert_false(mesh_bvh_nearest(b, p, 1.5, &d, c));
    assert_true(mesh_bvh_nearest(b, p, 2.0, &d, NULL)); /* the radius is inclusive */
    near(d, 2.0, EPS);
    /* inside: the nearest wall */
    p[2] = 0.5;
    assert_true(mesh_bvh_nearest(b, p, INFINITY, &d, c));
    near(d, 0.5, EPS);
    near3(c, 0, 0, 1);
    /* off a corner: (3,3,3) - (1,1,1) is 2 along each axis */
    p[0] = p[1] = p[2] = 3;
    assert_true(mesh_bvh_nearest(b, p, 10, &d, c));
    near(d, 2.0 * sqrt(3.0), EPS);
    near3(c, 1, 1, 1);
    /* off an edge */
    p[2] = 0;
    assert_true(mesh_bvh_nearest(b, p, 10, NULL, c));
    near3(c, 1, 1, 0);
    /* on the surface (radius 0 would ask the rounding for exactly 0) */
    p[0] = -1;
    p[1] = 0.25;
    p[2] = -0.5;
    assert_true(mesh_bvh_nearest(b, p, 1e-12, &d, c));
    near(d, 0.0, EPS);
    near3(c, -1, 0.25, -0.5);
    mesh_bvh_free(b);
}

static double sweep(const MeshBvh *b, double fx, double fy, double fz, double tx, double ty, double tz, double r)
{
    const double from[3] = { fx, fy, fz }, to[3] = { tx, ty, tz };
    return mesh_bvh_sweep(b, from, to, r);
}

static void test_box_sweep(void **state)
{
    (void)state;
    MeshBvh *b = bvh_of("Box { }");
    /* radius 0.5 down +Z onto the face z = 1: the centre stops at 1.5,
     * 3.5 of the 5 */
    near(sweep(b, 0, 0, 5, 0, 0, 0, 0.5), (5.0 - 1.5) / 5.0, EPS);
    /* exactly at the end, and just short of it */
    near(sweep(b, 0, 0, 5, 0, 0, 1.5, 0.5), 1.0, EPS);
    assert_true(sweep(b, 0, 0, 5, 0, 0, 2, 0.5) > 1.0);
    /* onto the edge x = y = 1 along the diagonal of the z = 0 plane: the
     * centre (c, c, 0) is sqrt2 (c - 1) from it, so it touches at
     * c = 1 + 0.5 / sqrt2, (3 - c) / 3 of the way */
    near(sweep(b, 3, 3, 0, 0, 0, 0, 0.5), (3.0 - (1.0 + 0.5 / sqrt(2.0))) / 3.0, EPS);
    /* onto the corner (1,1,1) along the main diagonal: sqrt3 (c - 1) */
    near(sweep(b, 3, 3, 3, 0, 0, 0, 0.5), (3.0 - (1.0 + 0.5 / sqrt(3.0))) / 3.0, EPS);
    /* already within reach at the start */
    near(sweep(b, 0, 0, 1.4, 0, 0, 5, 0.5), 0.0, EPS);
    near(sweep(b, 0, 0, 1.4, 0, 0, 1.4, 0.5), 0.0, EPS); /* not moving */
    /* from the centre, 1 from every wall: out through z = 1, touching
     * it from inside when the centre is at 0.5, a tenth of the way */
    near(sweep(b, 0, 0, 0, 0, 0, 5, 0.5), 0.1, EPS);
    /* passing by: 1.5 from the face x = 1 with radius 0.5, never */
    assert_true(sweep(b, 2.5, -5, 0, 2.5, 5, 0, 0.5) > 1.0);
    /* passing by at exactly the radius: touching counts (the face
     * x = 1, centre at x = 1.5, from y = -5 to 5: first at the edge
     * region's start, y = -1, 4 of the 10) */
    near(sweep(b, 1.5, -5, 0, 1.5, 5, 0, 0.5), 0.4, EPS);
    /* radius 0: the segment against the surface, like a ray */
    near(sweep(b, 0, 0, 5, 0, 0, -5, 0), 0.4, EPS);
    mesh_bvh_free(b);
}

/* ---- Against brute force ---- */

static uint64_t rng_next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

static double rng_range(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * ((double)(rng_next(s) >> 11) / 9007199254740992.0);
}

static void corner(const Mesh *m, uint32_t t, int c, double out[3])
{
    const float *p = m->positions + 3 * (size_t)m->indices[3 * t + c];
    for (int k = 0; k < 3; k++)
        out[k] = p[k];
}

static void sub(const double a[3], const double b[3], double o[3])
{
    for (int k = 0; k < 3; k++)
        o[k] = a[k] - b[k];
}

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* Moller-Trumbore: the brute force's own ray test. */
static bool mt_ray(const Mesh *m, uint32_t t, const double o[3], const double d[3], double *tt, double *u,
                   double *v, bool *front)
{
    double a[3], b[3], c[3], e1[3], e2[3], pv[3], tv[3], qv[3];
    corner(m, t, 0, a);
    corner(m, t, 1, b);
    corner(m, t, 2, c);
    sub(b, a, e1);
    sub(c, a, e2);
    cross(d, e2, pv);
    double det = dot(e1, pv);
    if (det == 0.0)
        return false;
    sub(o, a, tv);
    *u = dot(tv, pv) / det;
    cross(tv, e1, qv);
    *v = dot(d, qv) / det;
    *tt = dot(e2, qv) / det;
    *front = det > 0.0;
    return *u >= 0.0 && *v >= 0.0 && *u + *v <= 1.0 && *tt >= 0.0;
}

static void closest_on_segment(const double p[3], const double a[3], const double b[3], double out[3])
{
    double ab[3], ap[3];
    sub(b, a, ab);
    sub(p, a, ap);
    double f = dot(ap, ab) / dot(ab, ab);
    f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
    for (int k = 0; k < 3; k++)
        out[k] = a[k] + f * ab[k];
}

/* The closest point: the projection onto the plane when it falls inside,
 * else the closest of the three edges'. */
static double brute_triangle_distance(const Mesh *m, uint32_t t, const double p[3], double out[3])
{
    double v[3][3], e1[3], e2[3], n[3], ap[3];
    for (int c = 0; c < 3; c++)
        corner(m, t, c, v[c]);
    sub(v[1], v[0], e1);
    sub(v[2], v[0], e2);
    cross(e1, e2, n);
    sub(p, v[0], ap);
    double h = dot(ap, n) / dot(n, n), q[3];
    for (int k = 0; k < 3; k++)
        q[k] = p[k] - h * n[k];
    bool inside = true;
    for (int c = 0; c < 3; c++) {
        double ed[3], qd[3], cr[3];
        sub(v[(c + 1) % 3], v[c], ed);
        sub(q, v[c], qd);
        cross(ed, qd, cr);
        inside = inside && dot(cr, n) >= 0.0;
    }
    if (!inside) {
        double best = INFINITY;
        for (int c = 0; c < 3; c++) {
            double x[3], e[3];
            closest_on_segment(p, v[c], v[(c + 1) % 3], x);
            sub(x, p, e);
            if (dot(e, e) < best) {
                best = dot(e, e);
                memcpy(q, x, sizeof q);
            }
        }
    }
    double e[3];
    sub(q, p, e);
    if (out)
        memcpy(out, q, sizeof q);
    return sqrt(dot(e, e));
}

/* The mesh with each triangle's bounding box, which lets the brute
 * force skip, exactly, the triangles farther than the best so far. */
typedef struct {
    const Mesh *m;
    double (*box)[6];
} Brute;

static Brute brute_of(const Mesh *m)
{
    Brute b = { m, malloc(sizeof *b.box * (m->index_count / 3 + 1)) };
    assert_non_null(b.box);
    for (uint32_t t = 0; t < m->index_count / 3; t++)
        for (int a = 0; a < 3; a++) {
            double v[3][3];
            for (int c = 0; c < 3; c++)
                corner(m, t, c, v[c]);
            b.box[t][a] = fmin(v[0][a], fmin(v[1][a], v[2][a]));
            b.box[t][3 + a] = fmax(v[0][a], fmax(v[1][a], v[2][a]));
        }
    return b;
}

static double brute_distance(const Brute *b, const double p[3])
{
    double best = INFINITY;
    for (uint32_t t = 0; t < b->m->index_count / 3; t++) {
        double out = 0.0;
        for (int a = 0; a < 3; a++) {
            double e = fmax(b->box[t][a] - p[a], p[a] - b->box[t][3 + a]);
            if (e > 0.0)
                out += e * e;
        }
        if (out <= best * best)
            best = fmin(best, brute_triangle_distance(b->m, t, p, NULL));
    }
    return best;
}

static void compare_rays(const Mesh *m, const MeshBvh *b, uint64_t *seed, int count)
{
    int hits = 0;
    for (int k = 0; k < count; k++) {
        double o[3], target[3], d[3];
        for (int a = 0; a < 3; a++) {
            o[a] = rng_range(seed, -3.0, 3.0);
            target[a] = rng_range(seed, m->bbox_min[a], m->bbox_max[a]);
            d[a] = (target[a] - o[a]) * rng_range(seed, 0.1, 3.0);
        }
        double tmax = k % 3 == 0 ? INFINITY : rng_range(seed, 0.0, 2.0);
        bool want = false, want_front = false;
        uint32_t want_tri = 0;
        double want_t = tmax, want_u = 0, want_v = 0;
        for (uint32_t t = 0; t < m->index_count / 3; t++) {
            double tt, u, v;
            bool front;
            if (mt_ray(m, t, o, d, &tt, &u, &v, &front) && tt <= want_t && (!want || tt < want_t)) {
                want = true;
                want_t = tt;
                want_tri = t;
                want_u = u;
                want_v = v;
                want_front = front;
            }
        }
        BvhHit h;
        bool got = mesh_bvh_ray(b, o, d, tmax, &h);
        if (got != want)
            print_error("ray %d: bvh %d, brute force %d\n", k, got, want);
        assert_int_equal(got, want);
        if (!got)
            continue;
        hits++;
        assert_int_equal(h.triangle, want_tri);
        near(h.t, want_t, EPS * (1.0 + want_t));
        near(h.u, want_u, EPS);
        near(h.v, want_v, EPS);
        assert_int_equal(h.front, want_front);
    }
    /* the rays aim into the bounding box: most of them hit */
    assert_true(hits > count / 4);
}

static void compare_nearest(const Brute *m, const MeshBvh *b, uint64_t *seed, int count)
{
    for (int k = 0; k < count; k++) {
        double p[3], c[3], d;
        for (int a = 0; a < 3; a++)
            p[a] = rng_range(seed, -2.5, 2.5);
        double radius = k % 4 == 0 ? INFINITY : rng_range(seed, 0.0, 1.5);
        double want = brute_distance(m, p);
        bool got = mesh_bvh_nearest(b, p, radius, &d, c);
        /* a distance within rounding of the radius may go either way */
        if (fabs(want - radius) < 1e-12)
            continue;
        assert_int_equal(got, want <= radius);
        if (!got)
            continue;
        near(d, want, EPS);
        double e[3];
        sub(c, p, e);
        near(sqrt(dot(e, e)), d, EPS);       /* the point is at that distance */
        near(brute_distance(m, c), 0.0, EPS); /* and on the mesh */
    }
}

/* The sweep's answer s: the sphere at s touches (within EPS of the
 * length), and at none of SAMPLES points of the path before s is it
 * within reach (so no contact containing a sample was missed). */
static void compare_sweeps(const Brute *m, const MeshBvh *b, uint64_t *seed, int count, double span)
{
    enum { SAMPLES = 64 };
    int contacts = 0, starts = 0;
    for (int k = 0; k < count; k++) {
        double from[3], to[3], dir[3];
        for (int a = 0; a < 3; a++) {
            from[a] = rng_range(seed, -span, span);
            to[a] = rng_range(seed, -span, span);
        }
        double r = rng_range(seed, 0.01, 0.4);
        sub(to, from, dir);
        double len = sqrt(dot(dir, dir)), tol = EPS * (1.0 + len);
        double s = mesh_bvh_sweep(b, from, to, r);
        assert_true(s >= 0.0);
        if (s <= 1.0) {
            double at[3];
            for (int a = 0; a < 3; a++)
                at[a] = from[a] + s * dir[a];
            double dist = brute_distance(m, at);
            if (s == 0.0) {
                starts++;
                assert_true(dist <= r + tol);
            } else {
                contacts++;
                near(dist, r, tol);
            }
        }
        for (int j = 0; j <= SAMPLES; j++) {
            double f = (double)j / SAMPLES, at[3];
            if (f >= s - EPS)
                break;
            for (int a = 0; a < 3; a++)
                at[a] = from[a] + f * dir[a];
            double dist = brute_distance(m, at);
            if (dist < r - tol)
                print_error("sweep %d: s %.17g but within reach at %.17g (%.17g < %.17g)\n", k, s, f, dist, r);
            assert_true(dist >= r - tol);
        }
    }
    /* the paths are long enough to meet the mesh, mostly on the way */
    assert_true(contacts > count / 4);
    assert_true(starts > 0);
}

static void test_sphere_against_brute_force(void **state)
{
    (void)state;
    Mesh m;
    build_mesh("Sphere { }", &m);
    MeshBvh *b = mesh_bvh_build(&m);
    assert_non_null(b);
    assert_int_equal(mesh_bvh_triangle_count(b), 2 * MESH_CIRCLE_SEGMENTS * (MESH_SPHERE_STACKS - 1));
    uint64_t seed = 0x9e3779b97f4a7c15ull;
    Brute brute = brute_of(&m);
    compare_rays(&m, b, &seed, 4000);
    compare_nearest(&brute, b, &seed, 2000);
    compare_sweeps(&brute, b, &seed, 500, 2.5);
    free(brute.box);
    mesh_bvh_free(b);
    mesh_free(&m);
}

static void test_soup_against_brute_force(void **state)
{
    (void)state;
    /* 3,000 triangles of all sizes and directions in [-2, 2]^3 */
    enum { N = 3000 };
    float *pos = malloc(sizeof(float) * 9 * N);
    uint32_t *idx = malloc(sizeof(uint32_t) * 3 * N);
    assert_non_null(pos);
    assert_non_null(idx);
    uint64_t seed = 0x243f6a8885a308d3ull;
    for (int t = 0; t < N; t++) {
        double c[3], size = rng_range(&seed, 0.01, 0.6);
        for (int a = 0; a < 3; a++)
            c[a] = rng_range(&seed, -2.0, 2.0);
        for (int v = 0; v < 3; v++) {
            for (int a = 0; a < 3; a++)
                pos[9 * t + 3 * v + a] = (float)(c[a] + size * rng_range(&seed, -1.0, 1.0));
            idx[3 * t + v] = (uint32_t)(3 * t + v);
        }
    }
    Mesh m = mesh_of(pos, 3 * N, idx, 3 * N);
    free(pos);
    free(idx);
    for (int a = 0; a < 3; a++) {
        m.bbox_min[a] = -2.6f;
        m.bbox_max[a] = 2.6f;
    }
    MeshBvh *b = mesh_bvh_build(&m);
    assert_non_null(b);
    assert_int_equal(mesh_bvh_triangle_count(b), N);
    /* the same tree every build */
    MeshBvh *again = mesh_bvh_build(&m);
    assert_int_equal(mesh_bvh_bytes(again), mesh_bvh_bytes(b));
    mesh_bvh_free(again);
    Brute brute = brute_of(&m);
    compare_rays(&m, b, &seed, 3000);
    compare_nearest(&brute, b, &seed, 1000);
    compare_sweeps(&brute, b, &seed, 200, 4.0);
    free(brute.box);
    mesh_bvh_free(b);
    mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_box_ray_from_outside),
        cmocka_unit_test(test_box_ray_from_inside),
        cmocka_unit_test(test_box_ray_misses_and_tmax),
        cmocka_unit_test(test_ties_take_the_lowest_index),
        cmocka_unit_test(test_degenerate_and_unusable),
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_box_nearest),
        cmocka_unit_test(test_box_sweep),
        cmocka_unit_test(test_sphere_against_brute_force),
        cmocka_unit_test(test_soup_against_brute_force),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
