/* Ear clipping (see triangulate.h). The polygon is projected onto the
 * coordinate plane its Newell normal is most nearly perpendicular to,
 * oriented so that it runs counter-clockwise there; then, around the
 * ring, a convex corner whose triangle holds no other reflex corner is
 * cut off as an ear, until three corners are left. */
#include "triangulate.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

void polygon_newell_normal(const float *points, const uint32_t *corner_points, size_t n,
                           double normal[3])
{
    normal[0] = normal[1] = normal[2] = 0.0;
    for (size_t k = 0; k < n; k++) {
        const float *a = points + 3 * (size_t)corner_points[k];
        const float *b = points + 3 * (size_t)corner_points[(k + 1) % n];
        normal[0] += ((double)a[1] - b[1]) * ((double)a[2] + b[2]);
        normal[1] += ((double)a[2] - b[2]) * ((double)a[0] + b[0]);
        normal[2] += ((double)a[0] - b[0]) * ((double)a[1] + b[1]);
    }
}

typedef struct {
    const double *xy;   /* 2 per corner, counter-clockwise */
    size_t *prev, *next;
    double eps;         /* areas at or below this count as zero */
} Ring;

/* Twice the signed area of triangle (a, b, c): > 0 when counter-clockwise. */
static double cross(const Ring *r, size_t a, size_t b, size_t c)
{
    const double *pa = r->xy + 2 * a, *pb = r->xy + 2 * b, *pc = r->xy + 2 * c;
    return (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
}

static bool same_point(const Ring *r, size_t a, size_t b)
{
    return r->xy[2 * a] == r->xy[2 * b] && r->xy[2 * a + 1] == r->xy[2 * b + 1];
}

/* Whether a reflex corner of the ring lies in or on triangle (p, i, q).
 * Only reflex corners need testing: if the triangle holds any corner it
 * holds a reflex one. Corners at the triangle's own points (the two
 * sides of a keyhole bridge) do not block it. */
static bool blocks_ear(const Ring *r, size_t p, size_t i, size_t q)
{
    for (size_t k = r->next[q]; k != p; k = r->next[k]) {
        if (cross(r, r->prev[k], k, r->next[k]) > r->eps)
            continue; /* convex */
        if (same_point(r, k, p) || same_point(r, k, i) || same_point(r, k, q))
            continue;
        if (cross(r, p, i, k) >= -r->eps && cross(r, i, q, k) >= -r->eps &&
            cross(r, q, p, k) >= -r->eps)
            return true;
    }
    return false;
}

static void unlink_corner(Ring *r, size_t i)
{
    r->next[r->prev[i]] = r->next[i];
    r->prev[r->next[i]] = r->prev[i];
}

long triangulate_polygon(const float *points, const uint32_t *corner_points, size_t n,
                         uint32_t *tris)
{
    if (n < 3)
        return 0;
    double normal[3];
    polygon_newell_normal(points, corner_points, n, normal);
    int axis = 0;
    for (int k = 1; k < 3; k++)
        if (fabs(normal[k]) > fabs(normal[axis]))
            axis = k;
    if (normal[axis] == 0.0)
        return 0; /* no area at all */
    /* (u, v) cyclic after the dropped axis keeps the sense of normal[axis];
     * flipping v when that is negative makes the ring counter-clockwise */
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    double flip = normal[axis] > 0 ? 1.0 : -1.0;

    double *xy = malloc(2 * n * sizeof *xy);
    size_t *links = malloc(2 * n * sizeof *links);
    if (!xy || !links) {
        free(xy);
        free(links);
        return -1;
    }
    double lo[2] = { INFINITY, INFINITY }, hi[2] = { -INFINITY, -INFINITY };
    for (size_t k = 0; k < n; k++) {
        const float *p = points + 3 * (size_t)corner_points[k];
        xy[2 * k] = p[u];
        xy[2 * k + 1] = flip * p[v];
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], xy[2 * k + d]);
            hi[d] = fmax(hi[d], xy[2 * k + d]);
        }
    }
    double extent = fmax(hi[0] - lo[0], hi[1] - lo[1]);
    Ring r = { .xy = xy, .prev = links, .next = links + n, .eps = extent * extent * 1e-12 };
    for (size_t k = 0; k < n; k++) {
        r.prev[k] = (k + n - 1) % n;
        r.next[k] = (k + 1) % n;
    }

    long count = 0;
    size_t remaining = n, i = 0, tried = 0;
    while (remaining > 3) {
        size_t p = r.prev[i], q = r.next[i];
        double c = cross(&r, p, i, q);
        bool collinear = fabs(c) <= r.eps;
        bool ear = c > r.eps && !blocks_ear(&r, p, i, q);
        if (!collinear && !ear && ++tried <= remaining) {
            i = q;
            continue;
        }
        if (!collinear && !ear) {
            /* a whole lap without an ear: not simple (undefined in
             * 4.6.3.4); cut the first convex corner regardless */
            size_t k = i;
            do
                k = r.next[k];
            while (k != i && cross(&r, r.prev[k], k, r.next[k]) <= r.eps);
            i = k;
            p = r.prev[i];
            q = r.next[i];
            ear = cross(&r, p, i, q) > r.eps;
        }
        if (ear) {
            tris[3 * count] = (uint32_t)p;
            tris[3 * count + 1] = (uint32_t)i;
            tris[3 * count + 2] = (uint32_t)q;
            count++;
        }
        /* a collinear corner (or spike) goes without a triangle: the
         * polygon's area is unchanged */
        unlink_corner(&r, i);
        remaining--;
        i = p; /* the corner before may have become an ear */
        tried = 0;
    }
    size_t p = r.prev[i], q = r.next[i];
    if (cross(&r, p, i, q) > r.eps) {
        tris[3 * count] = (uint32_t)p;
        tris[3 * count + 1] = (uint32_t)i;
        tris[3 * count + 2] = (uint32_t)q;
        count++;
    }
    free(xy);
    free(links);
    return count;
}
