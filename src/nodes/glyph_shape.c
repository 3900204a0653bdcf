/* Glyph outlines to triangles (glyph_shape.h). */
#include "glyph_shape.h"

#include "../core/alloc.h"

#include <GL/glu.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Curves are flattened until no chord strays more than about this many
 * ems from the curve: a tenth of a pixel for an em 100 pixels high. */
#define FLATNESS (1.0 / 1024.0)
#define MAX_CURVE_SEGMENTS 64

typedef struct {
    GLUtesselator *tess;
    double tolerance;       /* FLATNESS in font units */
    double *points;         /* 2 per vertex: the outline's, then the
                               tessellator's new crossings */
    size_t npoints, points_cap;
    uint32_t *corners;      /* vertex numbers, 3 per triangle */
    size_t ncorners, corners_cap;
    bool in_contour;
    size_t contour_first;   /* the current contour's first point */
    double last[2];         /* its latest point */
    bool failed;
} Shaper;

static void *point_data(size_t k) { return (void *)(uintptr_t)(k + 1); }
static size_t point_index(void *data) { return (size_t)(uintptr_t)data - 1; }

static bool add_point(Shaper *s, double x, double y)
{
    if (!GROW(s->points, s->points_cap, 2 * (s->npoints + 1), 256)) {
        s->failed = true;
        return false;
    }
    s->points[2 * s->npoints] = x;
    s->points[2 * s->npoints + 1] = y;
    s->npoints++;
    return true;
}

/* A point of the current contour; one equal to the one before adds no
 * edge, and is left out (the tessellator dislikes zero-length edges). */
static void contour_point(Shaper *s, double x, double y)
{
    if (s->failed || (x == s->last[0] && y == s->last[1]))
        return;
    if (add_point(s, x, y)) {
        s->last[0] = x;
        s->last[1] = y;
    }
}

/* The contour goes to the tessellator whole, its closing point (FreeType
 * ends each contour back at its start) dropped: a point equal to the
 * start in its middle is a corner like any other. */
static void end_contour(Shaper *s)
{
    if (!s->in_contour)
        return;
    s->in_contour = false;
    size_t first = s->contour_first;
    if (s->npoints - first > 1 && s->points[2 * first] == s->last[0] && s->points[2 * first + 1] == s->last[1])
        s->npoints--;
    if (s->failed || s->npoints - first < 3)
        return; /* a point or a line encloses nothing */
    gluTessBeginContour(s->tess);
    for (size_t k = first; k < s->npoints; k++) {
        GLdouble at[3] = { s->points[2 * k], s->points[2 * k + 1], 0 };
        gluTessVertex(s->tess, at, point_data(k));
    }
    gluTessEndContour(s->tess);
}

static int move_to(const FT_Vector *to, void *user)
{
    Shaper *s = user;
    end_contour(s);
    s->in_contour = true;
    s->contour_first = s->npoints;
    s->last[0] = NAN; /* nothing equals it: the first point goes in */
    contour_point(s, (double)to->x, (double)to->y);
    return 0;
}

static int line_to(const FT_Vector *to, void *user)
{
    contour_point(user, (double)to->x, (double)to->y);
    return 0;
}

/* How many chords a curve gets: its second difference d bounds how far
 * the curve strays from n chords by about d / n^2. */
static int segments_for(double d, double tolerance)
{
    double n = ceil(sqrt(d / tolerance));
    return n < 1 ? 1 : n > MAX_CURVE_SEGMENTS ? MAX_CURVE_SEGMENTS : (int)n;
}

static int conic_to(const FT_Vector *c, const FT_Vector *to, void *user)
{
    Shaper *s = user;
    double x0 = s->last[0], y0 = s->last[1], cx = (double)c->x, cy = (double)c->y;
    double x1 = (double)to->x, y1 = (double)to->y;
    int n = segments_for(hypot(x0 - 2 * cx + x1, y0 - 2 * cy + y1) / 4, s->tolerance);
    for (int k = 1; k <= n; k++) {
        double t = (double)k / n, u = 1 - t;
        double x = u * u * x0 + 2 * u * t * cx + t * t * x1;
        double y = u * u * y0 + 2 * u * t * cy + t * t * y1;
        contour_point(s, k == n ? (double)to->x : x, k == n ? (double)to->y : y);
    }
    return 0;
}

static int cubic_to(const FT_Vector *c1, const FT_Vector *c2, const FT_Vector *to, void *user)
{
    Shaper *s = user;
    double x0 = s->last[0], y0 = s->last[1];
    double ax = (double)c1->x, ay = (double)c1->y, bx = (double)c2->x, by = (double)c2->y;
    double x1 = (double)to->x, y1 = (double)to->y;
    double d = fmax(hypot(x0 - 2 * ax + bx, y0 - 2 * ay + by), hypot(ax - 2 * bx + x1, ay - 2 * by + y1));
    int n = segments_for(d * 3 / 4, s->tolerance);
    for (int k = 1; k <= n; k++) {
        double t = (double)k / n, u = 1 - t;
        double x = u * u * u * x0 + 3 * u * u * t * ax + 3 * u * t * t * bx + t * t * t * x1;
        double y = u * u * u * y0 + 3 * u * u * t * ay + 3 * u * t * t * by + t * t * t * y1;
        contour_point(s, k == n ? (double)to->x : x, k == n ? (double)to->y : y);
    }
    return 0;
}

/* ---- The tessellator's callbacks ---- */

static void GLAPIENTRY on_begin(GLenum type, void *user)
{
    (void)type; /* always GL_TRIANGLES: an edge-flag callback is set */
    (void)user;
}

static void GLAPIENTRY on_edge_flag(GLboolean flag, void *user)
{
    (void)flag;
    (void)user;
}

static void GLAPIENTRY on_vertex(void *data, void *user)
{
    Shaper *s = user;
    if (s->failed)
        return;
    if (!GROW(s->corners, s->corners_cap, s->ncorners + 1, 256)) {
        s->failed = true;
        return;
    }
    s->corners[s->ncorners++] = (uint32_t)point_index(data);
}

/* Where contours cross, a new vertex (its coordinates are all the
 * triangles need). */
static void GLAPIENTRY on_combine(GLdouble coords[3], void *data[4], GLfloat weight[4], void **out, void *user)
{
    (void)data;
    (void)weight;
    Shaper *s = user;
    *out = add_point(s, coords[0], coords[1]) ? point_data(s->npoints - 1) : point_data(0);
}

static void GLAPIENTRY on_error(GLenum error, void *user)
{
    (void)error;
    ((Shaper *)user)->failed = true;
}

bool glyph_shape(const FT_Outline *outline, double units_per_em, GlyphShape *out)
{
    memset(out, 0, sizeof *out);
    if (outline->n_contours <= 0 || outline->n_points <= 0)
        return true;
    Shaper s = { .tolerance = FLATNESS * units_per_em };
    s.tess = gluNewTess();
    if (!s.tess)
        return false;
    gluTessProperty(s.tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
    gluTessNormal(s.tess, 0, 0, 1);
    gluTessCallback(s.tess, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)on_begin);
    gluTessCallback(s.tess, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)on_edge_flag);
    gluTessCallback(s.tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)on_vertex);
    gluTessCallback(s.tess, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)on_combine);
    gluTessCallback(s.tess, GLU_TESS_ERROR_DATA, (_GLUfuncptr)on_error);
    const FT_Outline_Funcs funcs = { move_to, line_to, conic_to, cubic_to, 0, 0 };
    gluTessBeginPolygon(s.tess, &s);
    bool decomposed = FT_Outline_Decompose((FT_Outline *)outline, &funcs, &s) == 0;
    end_contour(&s);
    gluTessEndPolygon(s.tess);
    gluDeleteTess(s.tess);
    bool ok = decomposed && !s.failed && s.ncorners % 3 == 0;
    /* the points the triangles use, renumbered in order of first use */
    uint32_t *number = ok ? malloc((s.npoints + 1) * sizeof *number) : NULL;
    float *points = ok ? malloc((s.npoints + 1) * 2 * sizeof *points) : NULL;
    uint32_t *triangles = ok ? malloc((s.ncorners + 1) * sizeof *triangles) : NULL;
    ok = ok && number && points && triangles;
    uint32_t np = 0, nt = 0;
    for (size_t k = 0; ok && k < s.npoints; k++)
        number[k] = UINT32_MAX;
    for (size_t t = 0; ok && t < s.ncorners; t += 3) {
        const uint32_t *c = &s.corners[t];
        const double *a = &s.points[2 * c[0]], *b = &s.points[2 * c[1]], *d = &s.points[2 * c[2]];
        double area = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
        if (area == 0)
            continue; /* a sliver where contours touch */
        uint32_t order[3] = { c[0], area > 0 ? c[1] : c[2], area > 0 ? c[2] : c[1] };
        for (int k = 0; k < 3; k++) {
            uint32_t v = order[k];
            if (number[v] == UINT32_MAX) {
                points[2 * np] = (float)(s.points[2 * v] / units_per_em);
                points[2 * np + 1] = (float)(s.points[2 * v + 1] / units_per_em);
                number[v] = np++;
            }
            triangles[nt++] = number[v];
        }
    }
    free(number);
    free(s.points);
    free(s.corners);
    if (!ok || nt == 0) {
        free(points);
        free(triangles);
        return ok;
    }
    out->points = points;
    out->point_count = np;
    out->triangles = triangles;
    out->index_count = nt;
    return true;
}
