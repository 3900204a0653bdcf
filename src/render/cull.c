/* Conservative triangle culling. See cull.h. */
#include "cull.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Bits 0-5 of a vertex's code: beyond a clip plane (x > w, x < -w, y > w,
 * y < -w, z > w, z < -w: the near plane), by more than the margin.
 * NEAR_EYE: not clearly in front of the near plane, where clipping makes
 * a new polygon and window coordinates mean nothing. */
#define NEAR_EYE 64u

/* The shader computes in float, in two products (model, then view and
 * projection): an error bound, generously, per unit of the sum of the
 * terms' magnitudes through both. */
#define FLOAT_ERROR 1e-5
/* llvmpipe snaps window coordinates to 1/256 of a pixel; four times
 * that, in pixels, widens bounding boxes and, per unit of perimeter, the
 * signed area's tolerance */
#define SNAP_MARGIN (1.0 / 64.0)

typedef struct {
    double x, y;   /* window coordinates, when code has no NEAR_EYE */
    double margin; /* their error bound in pixels, SNAP_MARGIN included */
    unsigned code;
} Projected;

static void project(const CullView *v, const float *p, Projected *out)
{
    const double *m = v->model.m, *vp = v->view_projection.m;
    double world[3], world_size[3], c[4], size[4];
    for (int r = 0; r < 3; r++) {
        world[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
        world_size[r] = fabs(m[r] * p[0]) + fabs(m[4 + r] * p[1]) + fabs(m[8 + r] * p[2]) + fabs(m[12 + r]);
    }
    for (int r = 0; r < 4; r++) {
        c[r] = vp[r] * world[0] + vp[4 + r] * world[1] + vp[8 + r] * world[2] + vp[12 + r];
        size[r] = fabs(vp[r]) * world_size[0] + fabs(vp[4 + r]) * world_size[1] + fabs(vp[8 + r]) * world_size[2] +
                  fabs(vp[12 + r]);
    }
    double w = c[3];
    unsigned code = 0;
    for (int a = 0; a < 3; a++) {
        double margin = FLOAT_ERROR * (size[a] + size[3]);
        if (c[a] > w + margin)
            code |= 1u << (2 * a);
        if (c[a] < -w - margin)
            code |= 2u << (2 * a);
    }
    if (!(c[2] > -w + FLOAT_ERROR * (size[2] + size[3])) || !(w > FLOAT_ERROR * size[3])) {
        code |= NEAR_EYE;
    } else {
        out->x = (c[0] / w * 0.5 + 0.5) * v->width;
        out->y = (c[1] / w * 0.5 + 0.5) * v->height;
        /* x / w off by (dx + |x / w| dw) / w, in pixels times width / 2 */
        double ex = FLOAT_ERROR * (size[0] + fabs(c[0] / w) * size[3]) / w * 0.5 * v->width;
        double ey = FLOAT_ERROR * (size[1] + fabs(c[1] / w) * size[3]) / w * 0.5 * v->height;
        out->margin = SNAP_MARGIN + fmax(ex, ey);
    }
    out->code = code;
}

/* The pixel centres k + 0.5 (0 <= k < n) in [lo, hi] widened by margin:
 * k from *first to *last, none when *first > *last. */
static void centres(double lo, double hi, double margin, int n, double *first, double *last)
{
    *first = fmax(ceil(lo - margin - 0.5), 0.0);
    *last = fmin(floor(hi + margin - 0.5), n - 1.0);
}

/* Whether p may be inside the triangle: no edge has it clearly outside.
 * Each edge function moves by at most 2 margin (|edge| + |p - start|)
 * when the corners move by margin. */
static bool may_hold(const Projected *t[3], double sign, double px, double py, double margin)
{
    for (int k = 0; k < 3; k++) {
        const Projected *a = t[k], *b = t[(k + 1) % 3];
        double ex = b->x - a->x, ey = b->y - a->y, qx = px - a->x, qy = py - a->y;
        double e = sign * (ex * qy - ey * qx);
        if (e < -2.0 * margin * (fabs(ex) + fabs(ey) + fabs(qx) + fabs(qy)))
            return false;
    }
    return true;
}

static bool may_draw(const CullView *v, const Projected *a, const Projected *b, const Projected *c)
{
    if (a->code & b->code & c->code & ~NEAR_EYE)
        return false; /* all beyond one plane: clipped away */
    if ((a->code | b->code | c->code) & NEAR_EYE)
        return true;
    double margin = fmax(a->margin, fmax(b->margin, c->margin));
    /* moving each corner by margin moves twice the area by at most
     * margin times the perimeter (L1), twice over */
    double area2 = (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
    double perimeter = fabs(b->x - a->x) + fabs(b->y - a->y) + fabs(c->x - b->x) + fabs(c->y - b->y) +
                       fabs(a->x - c->x) + fabs(a->y - c->y);
    double area_tolerance = 2.0 * margin * perimeter + 1e-9;
    double facing = v->front_cw ? -area2 : area2;
    if (v->cull_back && facing < -area_tolerance)
        return false;
    double x0, x1, y0, y1;
    centres(fmin(a->x, fmin(b->x, c->x)), fmax(a->x, fmax(b->x, c->x)), margin, v->width, &x0, &x1);
    centres(fmin(a->y, fmin(b->y, c->y)), fmax(a->y, fmax(b->y, c->y)), margin, v->height, &y0, &y1);
    if (x0 > x1 || y0 > y1)
        return false;
    /* a small triangle: is one of the few centres in its box inside it? */
    if ((x1 - x0 + 1.0) * (y1 - y0 + 1.0) > 4.0 || fabs(area2) <= area_tolerance)
        return true;
    const Projected *t[3] = { a, b, c };
    for (double x = x0; x <= x1; x++)
        for (double y = y0; y <= y1; y++)
            if (may_hold(t, area2 > 0.0 ? 1.0 : -1.0, x + 0.5, y + 0.5, margin))
                return true;
    return false;
}

uint64_t cull_view_signature(const CullView *v)
{
    enum { M = sizeof v->model.m };
    unsigned char bytes[2 * M + 2 * sizeof(int) + 2];
    memcpy(bytes, v->model.m, M);
    memcpy(bytes + M, v->view_projection.m, M);
    memcpy(bytes + 2 * M, &v->width, sizeof(int));
    memcpy(bytes + 2 * M + sizeof(int), &v->height, sizeof(int));
    bytes[sizeof bytes - 2] = v->cull_back;
    bytes[sizeof bytes - 1] = v->front_cw;
    uint64_t h = 1469598103934665603ull;
    for (size_t k = 0; k < sizeof bytes; k++)
        h = (h ^ bytes[k]) * 1099511628211ull;
    return h;
}

size_t cull_triangles(const CullView *v, const float *positions, uint32_t first_vertex, uint32_t vertex_count,
                      const uint32_t *indices, size_t index_count, uint32_t *out)
{
    Projected *p = malloc((vertex_count ? vertex_count : 1) * sizeof *p);
    if (!p)
        return SIZE_MAX;
    for (uint32_t k = 0; k < vertex_count; k++)
        project(v, positions + 3 * ((size_t)first_vertex + k), &p[k]);
    size_t n = 0;
    for (size_t k = 0; k + 2 < index_count; k += 3) {
        const uint32_t *t = indices + k;
        /* unsigned: an index below first_vertex wraps past vertex_count */
        uint32_t a = t[0] - first_vertex, b = t[1] - first_vertex, c = t[2] - first_vertex;
        bool keep = a >= vertex_count || b >= vertex_count || c >= vertex_count || may_draw(v, &p[a], &p[b], &p[c]);
        if (keep) {
            memcpy(out + n, t, 3 * sizeof *t);
            n += 3;
        }
    }
    free(p);
    return n;
}
