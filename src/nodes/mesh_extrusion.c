/* Extrusion (6.18): the cross-section, scaled and rotated by orientation
 * in each spine point's spine-aligned cross-section plane (SCP, 6.18.2),
 * joined ring to ring by quadrilaterals, with planar caps (6.18.5).
 *
 * Decisions where 6.18 is silent or undefined:
 * - Coincident consecutive spine points share one SCP (6.18.3), computed
 *   on the spine with the repeats taken out.
 * - Where (spine[i+1] - spine[i-1]) is zero (the spine doubles back), the
 *   Y axis is the incoming segment's direction.
 * - An entirely collinear spine: at each point the rotation taking +Y to
 *   that point's Y axis (for a straight spine, the one rotation of
 *   6.18.3); +Y to -Y turns about X.
 * - Fewer scale/orientation values than spine points (but more than one,
 *   undefined): the last value carries on; none at all: 1 1 and no turn.
 * - U along the cross-section and V along the spine go by arc length.
 * - Caps are flat: they get their own vertices and never smooth with the
 *   sides (their normals lie along the SCP's Y axis, 6.18.5), whatever
 *   creaseAngle is. Caps take crossSection without a closing repeat.
 * - For creaseAngle the sides share points where the surface closes: the
 *   last cross-section point with the first when the cross-section is
 *   closed, the last ring with the first when the spine is closed and the
 *   two rings coincide. */
#include "mesh.h"

#include "catalog.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    double x[3], y[3], z[3];
} Frame;

static void sub(const double a[3], const double b[3], double out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = a[k] - b[k];
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    double r[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
    memcpy(out, r, sizeof r);
}

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double length3(const double a[3])
{
    return sqrt(dot3(a, a));
}

static bool normalise3(double a[3])
{
    double len = length3(a);
    if (!(len > 0.0))
        return false;
    for (int k = 0; k < 3; k++)
        a[k] /= len;
    return true;
}

/* v rotated by the rotation taking unit a to unit b along the shortest
 * arc (R = I + K + K^2 / (1 + cos), K the cross matrix of a x b); for b
 * = -a, a half turn about X. */
static void rotate_between(const double a[3], const double b[3], const double v[3], double out[3])
{
    double c = dot3(a, b);
    if (c < -1.0 + 1e-12) {
        double r[3] = { v[0], -v[1], -v[2] };
        memcpy(out, r, sizeof r);
        return;
    }
    double k[3], kv[3], kkv[3];
    cross3(a, b, k);
    cross3(k, v, kv);
    cross3(k, kv, kkv);
    for (int d = 0; d < 3; d++)
        out[d] = v[d] + kv[d] + kkv[d] / (1.0 + c);
}

static void frame_turning_y(const double y[3], Frame *f)
{
    static const double ex[3] = { 1, 0, 0 }, ey[3] = { 0, 1, 0 }, ez[3] = { 0, 0, 1 };
    rotate_between(ey, y, ex, f->x);
    memcpy(f->y, y, sizeof f->y);
    rotate_between(ey, y, ez, f->z);
}

static bool same_point3(const float *a, const float *b)
{
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/* The Z axis at distinct spine point i (6.18.2 steps 4-5), or false when
 * its three points are collinear. */
static bool raw_z(const double (*s)[3], size_t u, bool closed, size_t i, double z[3])
{
    size_t prev, next;
    if (i > 0 && i + 1 < u)
        prev = i - 1, next = i + 1;
    else if (closed)
        prev = u - 2, next = 1, i = 0;
    else
        return false; /* open ends copy a neighbour: step 6 */
    double a[3], b[3];
    sub(s[next], s[i], a);
    sub(s[prev], s[i], b);
    cross3(a, b, z);
    /* collinear up to float rounding of the input: sin < 1e-5 */
    return length3(z) > 1e-5 * length3(a) * length3(b);
}

/* The SCP of every distinct spine point s[0..u) (6.18.2, 6.18.3). */
static void distinct_frames(const double (*s)[3], size_t u, bool closed, Frame *f)
{
    static const double ey[3] = { 0, 1, 0 };
    if (u < 2) {
        frame_turning_y(ey, &f[0]);
        return;
    }
    /* Y axes (steps 1-3) */
    for (size_t i = 0; i < u; i++) {
        double *y = f[i].y;
        if (i > 0 && i + 1 < u)
            sub(s[i + 1], s[i - 1], y);
        else if (closed)
            sub(s[1], s[u - 2], y);
        else if (i == 0)
            sub(s[1], s[0], y);
        else
            sub(s[u - 1], s[u - 2], y);
        if (!normalise3(y)) { /* doubling back: the incoming segment */
            sub(s[i], s[i > 0 ? i - 1 : u - 1], y);
            if (!normalise3(y))
                memcpy(y, ey, sizeof ey);
        }
    }
    /* Z axes (steps 4-7): an undefined one takes the previous point's, or
     * before any is defined the first defined one (6.18.3) */
    double first_z[3];
    bool any = false;
    for (size_t i = 0; i < u && !any; i++) {
        size_t at = closed ? i : i == 0 ? 1 : i + 1 == u ? u - 2 : i;
        any = at < u && raw_z(s, u, closed, at, first_z);
    }
    if (!any) { /* 6.18.3: the entire spine is collinear */
        for (size_t i = 0; i < u; i++)
            frame_turning_y(f[i].y, &f[i]);
        return;
    }
    for (size_t i = 0; i < u; i++) {
        double z[3];
        size_t at = closed ? i : i == 0 ? 1 : i + 1 == u ? u - 2 : i;
        if (!raw_z(s, u, closed, at, z))
            memcpy(z, i == 0 ? first_z : f[i - 1].z, sizeof z);
        if (i > 0 && dot3(z, f[i - 1].z) < 0.0) /* step 7 */
            for (int d = 0; d < 3; d++)
                z[d] = -z[d];
        /* a borrowed Z need not be perpendicular to this Y */
        double along = dot3(z, f[i].y);
        for (int d = 0; d < 3; d++)
            z[d] -= along * f[i].y[d];
        if (!normalise3(z)) {
            frame_turning_y(f[i].y, &f[i]);
            continue;
        }
        memcpy(f[i].z, z, sizeof z);
        cross3(f[i].y, f[i].z, f[i].x);
    }
    if (closed) /* steps 2 and 5: the first and last SCP are the same */
        f[u - 1] = f[0];
}

/* The SCP of each of the n spine points; false when out of memory. */
static bool spine_frames(const float *spine, size_t n, Frame *frames)
{
    double (*s)[3] = malloc(n * sizeof *s);
    size_t *distinct_of = malloc(n * sizeof *distinct_of);
    Frame *f = malloc(n * sizeof *f);
    if (!s || !distinct_of || !f) {
        free(s);
        free(distinct_of);
        free(f);
        return false;
    }
    size_t u = 0;
    for (size_t i = 0; i < n; i++) {
        if (i == 0 || !same_point3(spine + 3 * i, spine + 3 * (i - 1))) {
            for (int d = 0; d < 3; d++)
                s[u][d] = spine[3 * i + d];
            u++;
        }
        distinct_of[i] = u - 1;
    }
    /* 6.18.2: closed when the first and last points are the same; with
     * fewer than four distinct points there is no loop to follow */
    bool closed = u >= 4 && same_point3(spine, spine + 3 * (n - 1));
    distinct_frames((const double (*)[3])s, u, closed, f);
    for (size_t i = 0; i < n; i++)
        frames[i] = f[distinct_of[i]];
    free(s);
    free(distinct_of);
    free(f);
    return true;
}

/* v rotated by the axis-angle rotation r (SFRotation: axis, angle). */
static void rotate_axis_angle(const float r[4], const double v[3], double out[3])
{
    double axis[3] = { r[0], r[1], r[2] };
    if (!normalise3(axis) || r[3] == 0.0f) {
        memcpy(out, v, 3 * sizeof *v);
        return;
    }
    double c = cos(r[3]), sn = sin(r[3]), kv[3], k_dot_v = dot3(axis, v);
    cross3(axis, v, kv);
    for (int d = 0; d < 3; d++)
        out[d] = v[d] * c + kv[d] * sn + axis[d] * k_dot_v * (1.0 - c);
}

/* Cumulative arc length of a polyline, as fractions 0..1 (by index when
 * it has no length). */
static void arc_fractions(const float *pts, size_t n, int width, float *out)
{
    double total = 0.0;
    out[0] = 0.0f;
    for (size_t i = 1; i < n; i++) {
        double d2 = 0.0;
        for (int k = 0; k < width; k++) {
            double d = (double)pts[width * i + k] - pts[width * (i - 1) + k];
            d2 += d * d;
        }
        total += sqrt(d2);
        out[i] = (float)total;
    }
    for (size_t i = 0; i < n; i++)
        out[i] = total > 0.0 ? (float)(out[i] / total) : (float)i / (float)(n - 1);
}

typedef struct {
    const float *cs, *spine, *scale, *orientation;
    size_t cs_count, spine_count, scale_count, orientation_count;
} ExtrusionFields;

/* The ring of cross-section points at each spine point, then copies of
 * the first and last rings for the caps: (spine_count + 2) x cs_count. */
static void place_rings(const ExtrusionFields *e, const Frame *frames, float *points)
{
    static const float no_turn[4] = { 0, 0, 1, 0 }, unit_scale[2] = { 1, 1 };
    for (size_t i = 0; i < e->spine_count; i++) {
        const float *sc = e->scale_count
                              ? e->scale + 2 * (i < e->scale_count ? i : e->scale_count - 1)
                              : unit_scale;
        const float *turn = e->orientation_count
                                ? e->orientation + 4 * (i < e->orientation_count ? i : e->orientation_count - 1)
                                : no_turn;
        const Frame *f = &frames[i];
        for (size_t k = 0; k < e->cs_count; k++) {
            /* 6.18.2: scale in the Y=0 plane, orient relative to the SCP,
             * then place at the spine point */
            double local[3] = { (double)sc[0] * e->cs[2 * k], 0.0, (double)sc[1] * e->cs[2 * k + 1] }, r[3];
            rotate_axis_angle(turn, local, r);
            float *p = points + 3 * (i * e->cs_count + k);
            for (int d = 0; d < 3; d++)
                p[d] = (float)(e->spine[3 * i + d] + f->x[d] * r[0] + f->y[d] * r[1] + f->z[d] * r[2]);
        }
    }
    size_t ring = e->cs_count * 3, last = (e->spine_count - 1) * ring;
    memcpy(points + e->spine_count * ring, points, ring * sizeof *points);
    memcpy(points + (e->spine_count + 1) * ring, points + last, ring * sizeof *points);
}

/* 6.18.5: S and T follow X and Z of the cross-section, scaled together
 * so that its larger dimension spans 0..1. */
static void cap_texcoord(const ExtrusionFields *e, size_t k, float st[2])
{
    float lo[2] = { e->cs[0], e->cs[1] }, hi[2] = { e->cs[0], e->cs[1] };
    for (size_t j = 1; j < e->cs_count; j++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fminf(lo[d], e->cs[2 * j + d]);
            hi[d] = fmaxf(hi[d], e->cs[2 * j + d]);
        }
    float size = fmaxf(hi[0] - lo[0], hi[1] - lo[1]);
    for (int d = 0; d < 2; d++)
        st[d] = size > 0.0f ? (e->cs[2 * k + d] - lo[d]) / size : 0.0f;
}

static void add_cap(FaceList *fl, const ExtrusionFields *e, size_t first_point, size_t corners,
                    bool reversed)
{
    face_list_begin_face(fl);
    for (size_t j = 0; j < corners; j++) {
        size_t k = reversed ? corners - 1 - j : j;
        float st[2];
        cap_texcoord(e, k, st);
        face_list_corner(fl, (uint32_t)(first_point + k), NULL, NULL, st);
    }
}

bool mesh_build_extrusion(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    ExtrusionFields e;
    e.cs = mesh_floats(n, F_Extrusion_crossSection, &e.cs_count);
    e.spine = mesh_floats(n, F_Extrusion_spine, &e.spine_count);
    e.scale = mesh_floats(n, F_Extrusion_scale, &e.scale_count);
    e.orientation = mesh_floats(n, F_Extrusion_orientation, &e.orientation_count);
    FaceOptions opt = {
        .ccw = n->values[F_Extrusion_ccw].u.b,
        .solid = n->values[F_Extrusion_solid].u.b,
        .convex = n->values[F_Extrusion_convex].u.b,
        .crease_angle = n->values[F_Extrusion_creaseAngle].u.f,
        .lit_allowed = true,
    };
    if (e.cs_count < 2 || e.spine_count < 2) {
        e.cs_count = e.spine_count = 0; /* nothing to extrude */
    } else if ((uint64_t)(e.spine_count + 2) * e.cs_count > MESH_MAX_VERTICES) {
        return false;
    }
    size_t ncs = e.cs_count, nsp = e.spine_count, point_count = (nsp + 2) * ncs;

    float *points = malloc((point_count ? point_count : 1) * 3 * sizeof *points);
    Frame *frames = malloc((nsp ? nsp : 1) * sizeof *frames);
    float *u = malloc((ncs ? ncs : 1) * sizeof *u), *v = malloc((nsp ? nsp : 1) * sizeof *v);
    bool ok = points && frames && u && v && (nsp == 0 || spine_frames(e.spine, nsp, frames));
    FaceList fl;
    face_list_init(&fl, points, (uint32_t)point_count, false, false, true);
    if (ok && nsp > 0) {
        place_rings(&e, frames, points);
        arc_fractions(e.cs, ncs, 2, u);
        arc_fractions(e.spine, nsp, 3, v);
        bool cs_closed = e.cs[0] == e.cs[2 * (ncs - 1)] && e.cs[1] == e.cs[2 * (ncs - 1) + 1];
        bool rings_meet = same_point3(e.spine, e.spine + 3 * (nsp - 1));
        for (size_t k = 0; rings_meet && k < ncs; k++)
            rings_meet = same_point3(points + 3 * k, points + 3 * ((nsp - 1) * ncs + k));
        /* 6.18.5: spine[i](cs[k], cs[k+1]), spine[i+1](cs[k+1], cs[k]) */
        for (size_t i = 0; i + 1 < nsp; i++)
            for (size_t k = 0; k + 1 < ncs; k++) {
                const size_t corner[4][2] = { { i, k }, { i, k + 1 }, { i + 1, k + 1 }, { i + 1, k } };
                face_list_begin_face(&fl);
                for (int c = 0; c < 4; c++) {
                    size_t ring = corner[c][0], at = corner[c][1];
                    float st[2] = { u[at], v[ring] };
                    if (cs_closed && at == ncs - 1)
                        at = 0;
                    if (rings_meet && ring == nsp - 1)
                        ring = 0;
                    face_list_corner(&fl, (uint32_t)(ring * ncs + at), NULL, NULL, st);
                }
            }
        size_t cap_corners = cs_closed ? ncs - 1 : ncs;
        /* cross-section counter-clockwise seen from +Y of the SCP: the end
         * cap faces +Y as listed, the begin cap -Y reversed (6.18.5) */
        if (cap_corners >= 3 && n->values[F_Extrusion_beginCap].u.b)
            add_cap(&fl, &e, nsp * ncs, cap_corners, true);
        if (cap_corners >= 3 && n->values[F_Extrusion_endCap].u.b)
            add_cap(&fl, &e, (nsp + 1) * ncs, cap_corners, false);
    }
    ok = ok && face_list_to_mesh(&fl, &opt, out);
    face_list_free(&fl);
    free(points);
    free(frames);
    free(u);
    free(v);
    return ok;
}
