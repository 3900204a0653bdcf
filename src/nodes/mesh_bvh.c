/* The triangle BVH of mesh_bvh.h: a binned SAH build (Wald, "On fast
 * Construction of SAH-based Bounding Volume Hierarchies", 2007), the two
 * children of a node side by side, one iterative walk for every query,
 * nearest child first. Triangles are copied in leaf order as doubles, so
 * a leaf reads one contiguous run; boxes stay in float, which is exact:
 * a box is the min/max of float positions.
 *
 * Rounding: the ray-triangle test is the watertight one of Woop, Benthin
 * and Wald (JCGT 2013), so a ray through a shared edge cannot slip
 * between the two triangles. Boxes are culled with a small allowance
 * (`slack`), so a box test that rounds the other way from a triangle
 * test never hides a triangle, nor one tied for nearest: culling only
 * ever errs towards visiting more. */
#include "mesh_bvh.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LEAF_SIZE 4  /* triangles a leaf at most (issue 10: ~4) */
#define BINS 16      /* SAH candidate planes per axis: BINS - 1 */
#define SAH_DEPTH 48 /* deeper nodes are halved by count, which bounds the depth */
/* The deepest tree: SAH_DEPTH levels, then halving takes at most 31 more
 * to get under 2^32 triangles down to LEAF_SIZE; the walk keeps at most
 * one pending node a level, the build two. */
#define STACK (SAH_DEPTH + 48)
/* The allowance, relative to the coordinates' size: far above the error
 * of the double tests, far below anything a caller can see. */
#define SLACK 1e-12

/* Plain comparisons, not fminf/fmaxf: those are library calls where NaN
 * rules apply, and were a third of the build (no NaN gets that far). */
#define MIN(a, b) ((a) < (b) ? (a) : (b))
#define MAX(a, b) ((a) > (b) ? (a) : (b))

typedef struct { float lo[3], hi[3]; } Box;

typedef struct {
    Box box;
    uint32_t index; /* inner: the first child, the second at index + 1; leaf: first triangle */
    uint32_t count; /* triangles in a leaf; 0 for an inner node */
} BvhNode;

struct MeshBvh {
    BvhNode *nodes; /* nodes[0] is the root */
    uint32_t node_count, tri_count;
    double *tris;   /* 9 a triangle (corners A, B, C), in leaf order */
    uint32_t *ids;  /* per triangle in leaf order: its index in the mesh */
    double scale;   /* the largest |coordinate|: the size of rounding errors */
};

static void sub3(const double a[3], const double b[3], double o[3])
{
    o[0] = a[0] - b[0], o[1] = a[1] - b[1], o[2] = a[2] - b[2];
}
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void cross3(const double a[3], const double b[3], double o[3])
{
    o[0] = a[1] * b[2] - a[2] * b[1], o[1] = a[2] * b[0] - a[0] * b[2], o[2] = a[0] * b[1] - a[1] * b[0];
}
static bool finite3(const double v[3]) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }
static double max_abs3(const double v[3]) { return MAX(fabs(v[0]), MAX(fabs(v[1]), fabs(v[2]))); }

/* ---- Build ---- */

static void box_empty(Box *b)
{
    for (int k = 0; k < 3; k++)
        b->lo[k] = FLT_MAX, b->hi[k] = -FLT_MAX;
}

static void box_add(Box *b, const Box *o)
{
    for (int k = 0; k < 3; k++)
        b->lo[k] = MIN(b->lo[k], o->lo[k]), b->hi[k] = MAX(b->hi[k], o->hi[k]);
}

/* Half the surface area: what SAH weighs a child by; 0 when empty. */
static double box_area(const Box *b)
{
    double e[3];
    for (int k = 0; k < 3; k++)
        e[k] = (double)b->hi[k] - (double)b->lo[k];
    return e[0] < 0.0 ? 0.0 : e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}

/* A triangle being sorted into leaves, with its index in the mesh:
 * moved, not referred to, so each pass of the build reads memory in order. */
typedef struct { Box box; uint32_t id; } Prim;
typedef struct { uint32_t node, begin, end, depth; Box box; } BuildItem; /* prims[begin .. end) */
typedef struct { Box box; uint32_t count; } Bin;

/* The centre of its box stands for a triangle; halves first, as lo + hi
 * may overflow a float. */
static float centre(const Prim *p, int axis) { return 0.5f * p->box.lo[axis] + 0.5f * p->box.hi[axis]; }

static int bin_of(float c, double lo, double inv)
{
    int k = (int)(((double)c - lo) * inv);
    return k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
}

/* Splits it into prims[begin .. *mid) and [*mid .. end) with their boxes:
 * by binned SAH, ties to the lower axis and plane so the tree is the same
 * every run; halved as they stand where every centre is the same point
 * or the node is too deep for SAH (the overlap costs time, not results). */
static void split(Prim *prims, const BuildItem *it, uint32_t *mid, Box *left, Box *right)
{
    box_empty(left);
    box_empty(right);
    float cmin[3] = { FLT_MAX, FLT_MAX, FLT_MAX }, cmax[3] = { -FLT_MAX, -FLT_MAX, -FLT_MAX };
    for (uint32_t i = it->begin; i < it->end; i++)
        for (int a = 0; a < 3; a++) {
            float c = centre(&prims[i], a);
            cmin[a] = MIN(cmin[a], c), cmax[a] = MAX(cmax[a], c);
        }
    double inv[3];
    Bin bins[3][BINS];
    for (int a = 0; a < 3; a++) {
        inv[a] = cmax[a] > cmin[a] ? BINS / ((double)cmax[a] - (double)cmin[a]) : 0.0;
        for (int k = 0; k < BINS; k++)
            box_empty(&bins[a][k].box), bins[a][k].count = 0;
    }
    for (uint32_t i = it->begin; i < it->end; i++)
        for (int a = 0; a < 3; a++) {
            Bin *bin = &bins[a][bin_of(centre(&prims[i], a), cmin[a], inv[a])];
            box_add(&bin->box, &prims[i].box);
            bin->count++;
        }
    double best = INFINITY;
    int best_axis = -1, best_plane = 0;
    for (int a = 0; a < 3 && it->depth < SAH_DEPTH; a++) {
        if (inv[a] == 0.0)
            continue;
        double right_cost[BINS]; /* [k]: the bins above plane k, swept from the top */
        Box acc;
        box_empty(&acc);
        uint32_t n = 0;
        for (int k = BINS - 1; k > 0; k--) {
            box_add(&acc, &bins[a][k].box);
            n += bins[a][k].count;
            right_cost[k - 1] = n ? box_area(&acc) * n : INFINITY;
        }
        box_empty(&acc);
        n = 0;
        for (int k = 0; k < BINS - 1; k++) {
            box_add(&acc, &bins[a][k].box);
            n += bins[a][k].count;
            double cost = n ? box_area(&acc) * n + right_cost[k] : INFINITY;
            if (cost < best)
                best = cost, best_axis = a, best_plane = k;
        }
    }
    if (best_axis < 0) {
        *mid = it->begin + (it->end - it->begin) / 2;
        for (uint32_t i = it->begin; i < it->end; i++)
            box_add(i < *mid ? left : right, &prims[i].box);
        return;
    }
    for (int k = 0; k < BINS; k++)
        box_add(k <= best_plane ? left : right, &bins[best_axis][k].box);
    /* partition in place by the same bin_of the bins were filled with */
    uint32_t i = it->begin, j = it->end;
    while (i < j) {
        if (bin_of(centre(&prims[i], best_axis), cmin[best_axis], inv[best_axis]) <= best_plane) {
            i++;
        } else {
            Prim t = prims[i];
            prims[i] = prims[--j];
            prims[j] = t;
        }
    }
    *mid = i;
}

/* Triangle t's corners, or false when it is left out (see the header). */
static bool triangle_corners(const Mesh *m, uint32_t t, const float *p[3])
{
    for (int c = 0; c < 3; c++) {
        uint32_t v = m->indices[3 * (size_t)t + c];
        if (v >= m->vertex_count)
            return false;
        p[c] = m->positions + 3 * (size_t)v;
        if (!isfinite(p[c][0]) || !isfinite(p[c][1]) || !isfinite(p[c][2]))
            return false;
    }
    double e1[3], e2[3], n[3];
    for (int k = 0; k < 3; k++)
        e1[k] = (double)p[1][k] - p[0][k], e2[k] = (double)p[2][k] - p[0][k];
    cross3(e1, e2, n);
    return n[0] != 0.0 || n[1] != 0.0 || n[2] != 0.0;
}

MeshBvh *mesh_bvh_build(const Mesh *m)
{
    if (!m || m->primitive != MESH_TRIANGLES || !m->positions || !m->indices || m->index_count < 3)
        return NULL;
    uint32_t n = m->index_count / 3, kept = 0;
    Prim *prims = malloc(sizeof *prims * n);
    MeshBvh *b = calloc(1, sizeof *b);
    if (!prims || !b)
        goto fail;
    Box root;
    box_empty(&root);
    for (uint32_t t = 0; t < n; t++) {
        const float *p[3];
        if (!triangle_corners(m, t, p))
            continue;
        Prim *pr = &prims[kept++];
        pr->id = t;
        for (int k = 0; k < 3; k++) {
            pr->box.lo[k] = MIN(p[0][k], MIN(p[1][k], p[2][k]));
            pr->box.hi[k] = MAX(p[0][k], MAX(p[1][k], p[2][k]));
            b->scale = MAX(b->scale, MAX(fabs((double)pr->box.lo[k]), fabs((double)pr->box.hi[k])));
        }
        box_add(&root, &pr->box);
    }
    if (kept == 0)
        goto fail;
    /* a binary tree with at most `kept` leaves has at most 2 kept - 1 nodes */
    b->nodes = malloc(sizeof *b->nodes * (2 * (size_t)kept - 1));
    b->tris = malloc(sizeof *b->tris * 9 * (size_t)kept);
    b->ids = malloc(sizeof *b->ids * kept);
    if (!b->nodes || !b->tris || !b->ids)
        goto fail;
    BuildItem stack[STACK];
    int sp = 0;
    stack[sp++] = (BuildItem){ 0, 0, kept, 0, root };
    b->node_count = 1;
    while (sp > 0) {
        BuildItem it = stack[--sp];
        BvhNode *nd = &b->nodes[it.node];
        nd->box = it.box;
        if (it.end - it.begin <= LEAF_SIZE) {
            nd->index = it.begin;
            nd->count = it.end - it.begin;
            continue;
        }
        uint32_t mid;
        Box left, right;
        split(prims, &it, &mid, &left, &right);
        nd->index = b->node_count;
        nd->count = 0;
        b->node_count += 2;
        stack[sp++] = (BuildItem){ nd->index + 1, mid, it.end, it.depth + 1, right };
        stack[sp++] = (BuildItem){ nd->index, it.begin, mid, it.depth + 1, left };
    }
    BvhNode *shrunk = realloc(b->nodes, sizeof *b->nodes * b->node_count);
    if (shrunk)
        b->nodes = shrunk;
    for (uint32_t i = 0; i < kept; i++) {
        b->ids[i] = prims[i].id;
        for (int c = 0; c < 9; c++)
            b->tris[9 * (size_t)i + c] =
                m->positions[3 * (size_t)m->indices[3 * (size_t)prims[i].id + c / 3] + c % 3];
    }
    b->tri_count = kept;
    free(prims);
    return b;
fail:
    free(prims);
    mesh_bvh_free(b);
    return NULL;
}

void mesh_bvh_free(MeshBvh *b)
{
    if (b)
        free(b->nodes), free(b->tris), free(b->ids), free(b);
}

size_t mesh_bvh_bytes(const MeshBvh *b)
{
    return b ? sizeof *b + sizeof *b->nodes * b->node_count +
                   (sizeof *b->tris * 9 + sizeof *b->ids) * (size_t)b->tri_count
             : 0;
}

uint32_t mesh_bvh_triangle_count(const MeshBvh *b) { return b ? b->tri_count : 0; }

/* ---- The walk ---- */

/* What a query asks of the walk. The walk visits the boxes whose key
 * (entry t along a segment, squared distance from a point) is at most
 * best + slack, the nearest first, and hands the leaves to `leaf`, which
 * lowers best as it finds something nearer. */
typedef struct Query Query;
struct Query {
    double (*key)(const Query *q, const BvhNode *n); /* INFINITY: out of reach */
    void (*leaf)(Query *q, const MeshBvh *b, uint32_t first, uint32_t count);
    double best, slack;
    double o[3], d[3], inv[3]; /* the segment o + t d (t in [0, best]), or the point o */
    double grow;               /* a sweep's radius: its boxes grow by it */
    int kx, ky, kz;            /* a ray: kz is the axis dir is longest along, */
    double sx, sy, sz;         /* the shear maps dir onto it (Woop et al., 3) */
    uint32_t id, at;           /* the best triangle (UINT32_MAX: none yet), its leaf slot */
    double u, v, closest[3];   /* what was found there */
};

/* A key of INFINITY is out of reach even when best is (a ray's tmax). */
static bool in_reach(const Query *q, double key) { return key < INFINITY && key <= q->best + q->slack; }

static void walk(const MeshBvh *b, Query *q)
{
    struct { uint32_t node; double key; } stack[STACK];
    int sp = 0;
    uint32_t cur = 0;
    if (!in_reach(q, q->key(q, &b->nodes[0])))
        return;
    for (;;) {
        const BvhNode *n = &b->nodes[cur];
        if (n->count) {
            q->leaf(q, b, n->index, n->count);
        } else {
            uint32_t near = n->index, far = n->index + 1;
            double kn = q->key(q, &b->nodes[near]), kf = q->key(q, &b->nodes[far]);
            if (kf < kn) {
                double k = kn;
                kn = kf, kf = k, near = far, far = n->index;
            }
            if (in_reach(q, kn)) {
                if (in_reach(q, kf))
                    stack[sp].node = far, stack[sp++].key = kf;
                cur = near;
                continue;
            }
        }
        do { /* the next pending node still in reach of the best so far */
            if (sp == 0)
                return;
        } while (!in_reach(q, stack[--sp].key));
        cur = stack[sp].node;
    }
}

/* The slab test: where o + t d (t in [0, best]) enters box n grown by
 * grow. A zero d component has inv +inf (never -inf: -0.0 is made +0.0),
 * and 0 * inf is NaN where o lies on a slab face with d along it: the
 * comparisons then leave the interval as it is, the segment being in
 * that slab's plane. */
static double segment_key(const Query *q, const BvhNode *n)
{
    double t0 = 0.0, t1 = q->best;
    for (int k = 0; k < 3; k++) {
        double a = ((double)n->box.lo[k] - q->grow - q->o[k]) * q->inv[k];
        double b = ((double)n->box.hi[k] + q->grow - q->o[k]) * q->inv[k];
        if (a > b) {
            double x = a;
            a = b, b = x;
        }
        if (a > t0)
            t0 = a;
        if (b < t1)
            t1 = b;
    }
    return t0 <= t1 + q->slack ? t0 : INFINITY;
}

static void segment_init(Query *q, const MeshBvh *b, const double o[3], const double d[3], double grow,
                         double limit)
{
    for (int k = 0; k < 3; k++)
        q->o[k] = o[k], q->d[k] = d[k], q->inv[k] = 1.0 / (d[k] == 0.0 ? 0.0 : d[k]);
    q->key = segment_key;
    q->grow = grow;
    q->slack = SLACK * (b->scale + max_abs3(o) + grow) / max_abs3(d);
    q->best = limit;
    q->id = UINT32_MAX;
}

/* ---- Rays ---- */

/* The watertight test: the corners sheared so the ray is the z axis; the
 * point is inside when the three edge functions agree in sign (zero
 * counts with either, so edges and corners are inside). */
static bool ray_triangle(const Query *q, const double *v, double *t, double *u, double *w)
{
    const double *o = q->o;
    double az = v[q->kz] - o[q->kz], bz = v[3 + q->kz] - o[q->kz], cz = v[6 + q->kz] - o[q->kz];
    double ax = v[q->kx] - o[q->kx] - q->sx * az, ay = v[q->ky] - o[q->ky] - q->sy * az;
    double bx = v[3 + q->kx] - o[q->kx] - q->sx * bz, by = v[3 + q->ky] - o[q->ky] - q->sy * bz;
    double cx = v[6 + q->kx] - o[q->kx] - q->sx * cz, cy = v[6 + q->ky] - o[q->ky] - q->sy * cz;
    double ea = cx * by - cy * bx, eb = ax * cy - ay * cx, ec = bx * ay - by * ax;
    if ((ea < 0.0 || eb < 0.0 || ec < 0.0) && (ea > 0.0 || eb > 0.0 || ec > 0.0))
        return false;
    double det = ea + eb + ec;
    if (det == 0.0) /* the ray lies in the triangle's plane */
        return false;
    *t = q->sz * (ea * az + eb * bz + ec * cz) / det;
    *u = eb / det;
    *w = ec / det;
    return *t >= 0.0 && *t <= q->best; /* false for NaN (overflow) too */
}

static void ray_leaf(Query *q, const MeshBvh *b, uint32_t first, uint32_t count)
{
    for (uint32_t i = first; i < first + count; i++) {
        double t, u, v;
        /* ties to the lowest index, whatever order the leaves came in */
        if (ray_triangle(q, b->tris + 9 * (size_t)i, &t, &u, &v) && (t < q->best || b->ids[i] < q->id))
            q->best = t, q->id = b->ids[i], q->at = i, q->u = u, q->v = v;
    }
}

bool mesh_bvh_ray(const MeshBvh *b, const double origin[3], const double dir[3], double tmax, BvhHit *hit)
{
    if (!b || !finite3(origin) || !finite3(dir) || !(tmax >= 0.0) || max_abs3(dir) == 0.0)
        return false;
    Query q;
    segment_init(&q, b, origin, dir, 0.0, tmax);
    q.leaf = ray_leaf;
    double ad[3] = { fabs(dir[0]), fabs(dir[1]), fabs(dir[2]) };
    q.kz = ad[0] >= ad[1] ? (ad[0] >= ad[2] ? 0 : 2) : (ad[1] >= ad[2] ? 1 : 2);
    q.kx = (q.kz + 1) % 3;
    q.ky = (q.kx + 1) % 3;
    q.sx = dir[q.kx] / dir[q.kz];
    q.sy = dir[q.ky] / dir[q.kz];
    q.sz = 1.0 / dir[q.kz];
    walk(b, &q);
    if (q.id == UINT32_MAX)
        return false;
    if (hit) {
        /* the front: where the ray runs against (B - A) x (C - A) */
        const double *a = b->tris + 9 * (size_t)q.at;
        double e1[3], e2[3], nrm[3];
        sub3(a + 3, a, e1);
        sub3(a + 6, a, e2);
        cross3(e1, e2, nrm);
        *hit = (BvhHit){ q.best, q.id, q.u, q.v, dot3(dir, nrm) < 0.0 };
    }
    return true;
}

/* ---- Nearest point ---- */

/* The point of triangle v closest to p (Ericson, Real-Time Collision
 * Detection, 5.1.5: by the Voronoi regions of corners, edges and face). */
static void closest_on_triangle(const double p[3], const double *v, double out[3])
{
    const double *a = v, *b = v + 3, *c = v + 6;
    double ab[3], ac[3], bc[3], ap[3], bp[3], cp[3];
    sub3(b, a, ab), sub3(c, a, ac), sub3(c, b, bc);
    sub3(p, a, ap), sub3(p, b, bp), sub3(p, c, cp);
    double d1 = dot3(ab, ap), d2 = dot3(ac, ap), d3 = dot3(ab, bp), d4 = dot3(ac, bp);
    double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
    double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    const double *base = a, *dir = ab;
    double f = 0.0; /* out = base + f dir */
    if (d1 <= 0.0 && d2 <= 0.0)
        base = a;
    else if (d3 >= 0.0 && d4 <= d3)
        base = b;
    else if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        f = d1 / (d1 - d3);
    else if (d6 >= 0.0 && d5 <= d6)
        base = c;
    else if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        dir = ac, f = d2 / (d2 - d6);
    else if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
        base = b, dir = bc, f = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    else { /* inside the face */
        double s = vb / (va + vb + vc), t = vc / (va + vb + vc);
        for (int k = 0; k < 3; k++)
            out[k] = a[k] + s * ab[k] + t * ac[k];
        return;
    }
    for (int k = 0; k < 3; k++)
        out[k] = base[k] + f * dir[k];
}

static double point_key(const Query *q, const BvhNode *n)
{
    double s = 0.0;
    for (int k = 0; k < 3; k++) {
        double e = MAX((double)n->box.lo[k] - q->o[k], q->o[k] - (double)n->box.hi[k]);
        if (e > 0.0)
            s += e * e;
    }
    return s;
}

static void point_leaf(Query *q, const MeshBvh *b, uint32_t first, uint32_t count)
{
    for (uint32_t i = first; i < first + count; i++) {
        double c[3], e[3];
        closest_on_triangle(q->o, b->tris + 9 * (size_t)i, c);
        sub3(c, q->o, e);
        double d2 = dot3(e, e);
        if (d2 < q->best || (d2 == q->best && b->ids[i] < q->id)) /* ties: the lowest index */
            q->best = d2, q->id = b->ids[i], memcpy(q->closest, c, sizeof c);
    }
}

bool mesh_bvh_nearest(const MeshBvh *b, const double p[3], double radius, double *distance, double closest[3])
{
    if (!b || !finite3(p) || !(radius >= 0.0))
        return false;
    Query q;
    memcpy(q.o, p, sizeof q.o);
    q.key = point_key;
    q.leaf = point_leaf;
    q.best = radius * radius; /* may be INFINITY */
    double size = b->scale + max_abs3(p);
    q.slack = SLACK * size * size;
    q.id = UINT32_MAX;
    walk(b, &q);
    if (q.id == UINT32_MAX || !(sqrt(q.best) <= radius))
        return false;
    if (distance)
        *distance = sqrt(q.best);
    if (closest)
        memcpy(closest, q.closest, sizeof q.closest);
    return true;
}

/* ---- Sweeps ---- */

/* The first s >= 0 with |w + s d| = r from outside (c > 0): the lower
 * root of a s^2 + 2 h s + c, in the form without cancellation. INFINITY
 * when the path is not heading in, or never gets that close. */
static double first_root(double a, double h, double c)
{
    double disc = h * h - a * c;
    return a > 0.0 && h < 0.0 && disc >= 0.0 ? c / (-h + sqrt(disc)) : INFINITY;
}

/* When the sphere of radius r at p + s d, s from 0, first touches
 * triangle v: the earliest entry into the triangle grown by r, the union
 * of the slab over its face, the cylinders round its edges and the balls
 * round its corners (each convex, so entering it is a root of its
 * surface). 0 when it touches at s = 0. */
static double sweep_triangle(const double p[3], const double d[3], double r, const double *v)
{
    double e1[3], e2[3], nrm[3], w[3];
    sub3(v + 3, v, e1), sub3(v + 6, v, e2), sub3(p, v, w);
    cross3(e1, e2, nrm);
    double len = sqrt(dot3(nrm, nrm));
    for (int k = 0; k < 3; k++)
        nrm[k] /= len;
    /* face: when the centre reaches height +-r, if the point below it
     * then lies in the triangle; a wall of the slab is inside a cylinder */
    double h0 = dot3(nrm, w), hd = dot3(nrm, d), side = h0 >= 0.0 ? r : -r, best = INFINITY;
    double s = fabs(h0) <= r ? 0.0 : h0 * hd < 0.0 ? (h0 - side) / -hd : INFINITY;
    if (s < INFINITY) {
        bool inside = true;
        for (int c = 0; c < 3 && inside; c++) {
            double ed[3], xd[3], cr[3];
            sub3(v + 3 * ((c + 1) % 3), v + 3 * c, ed);
            for (int k = 0; k < 3; k++)
                xd[k] = p[k] + s * d[k] - side * nrm[k] - v[3 * c + k];
            cross3(ed, xd, cr);
            inside = dot3(cr, nrm) >= 0.0;
        }
        if (inside)
            best = s;
    }
    for (int c = 0; c < 3; c++) {
        const double *q0 = v + 3 * c, *q1 = v + 3 * ((c + 1) % 3);
        double e[3], ed[3], ew[3];
        sub3(q1, q0, e), sub3(p, q0, w);
        /* edge: the distance to its line is |e x (w + s d)| / |e| (kept
         * as cross products: ee dd - (e.d)^2 would cancel), then the
         * foot of the perpendicular must fall on the segment; past its
         * ends the corner balls take over */
        cross3(e, d, ed), cross3(e, w, ew);
        double ee = dot3(e, e), cc = dot3(ew, ew) - r * r * ee;
        s = cc <= 0.0 ? 0.0 : first_root(dot3(ed, ed), dot3(ed, ew), cc);
        if (s < best) {
            double f = (dot3(e, w) + s * dot3(e, d)) / ee;
            if (f >= 0.0 && f <= 1.0)
                best = s;
        }
        cc = dot3(w, w) - r * r; /* corner q0: |w + s d| = r */
        s = cc <= 0.0 ? 0.0 : first_root(dot3(d, d), dot3(d, w), cc);
        best = MIN(best, s);
    }
    return best;
}

static void sweep_leaf(Query *q, const MeshBvh *b, uint32_t first, uint32_t count)
{
    for (uint32_t i = first; i < first + count; i++) {
        double s = sweep_triangle(q->o, q->d, q->grow, b->tris + 9 * (size_t)i);
        q->best = MIN(q->best, s);
    }
}

double mesh_bvh_sweep(const MeshBvh *b, const double from[3], const double to[3], double r)
{
    if (!b || !finite3(from) || !finite3(to) || !(r >= 0.0) || !isfinite(r))
        return INFINITY;
    double d[3];
    sub3(to, from, d);
    if (!finite3(d))
        return INFINITY;
    if (max_abs3(d) == 0.0) /* not moving: touching already, or never */
        return mesh_bvh_nearest(b, from, r, NULL, NULL) ? 0.0 : INFINITY;
    Query q;
    /* the limit just past 1, so that a contact at exactly 1 is told from none */
    segment_init(&q, b, from, d, r, nextafter(1.0, 2.0));
    q.leaf = sweep_leaf;
    walk(b, &q);
    return q.best <= 1.0 ? q.best : INFINITY;
}
