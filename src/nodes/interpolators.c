/* The six interpolators (4.6.8; 6.10, 6.13, 6.31, 6.32, 6.37, 6.39).
 *
 * set_fraction t evaluates the piecewise-linear f(t): v0 below the first
 * key, the last value above the last key, v_i at a key k_i (the last of
 * equal keys: the limit from the right), and between keys the linear
 * interpolant of the kind's space: straight lines for scalars, positions
 * and coordinates; HSV for colours (6.10); the shortest great arc for
 * orientations (6.32) and normals (6.31). value_changed carries the
 * set_fraction's timestamp. With fewer values than keys only the keys
 * that have values count (the spec leaves this undefined). */
#include "behaviours.h"

#include "catalog.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Where t falls: *i is a value index; when *s > 0 the result lies *s of
 * the way from value i to value i+1. */
static void locate(const float *keys, size_t n, float t, size_t *i, double *s)
{
    *s = 0.0;
    if (t < keys[0]) {
        *i = 0;
        return;
    }
    /* the last key <= t (keys are nondecreasing) */
    size_t lo = 0, hi = n - 1;
    while (lo < hi) {
        size_t mid = (lo + hi + 1) / 2;
        if (keys[mid] <= t)
            lo = mid;
        else
            hi = mid - 1;
    }
    *i = lo;
    if (lo + 1 < n && keys[lo] < t)
        *s = ((double)t - keys[lo]) / ((double)keys[lo + 1] - keys[lo]);
}

typedef void (*Blend)(const float *a, const float *b, double s, float *out, int width);

static void blend_linear(const float *a, const float *b, double s, float *out, int width)
{
    for (int k = 0; k < width; k++)
        out[k] = (float)(a[k] + ((double)b[k] - a[k]) * s);
}

/* RGB <-> HSV with hue in [0, 6). */
static void rgb_to_hsv(const float *c, double *h, double *sat, double *val)
{
    double r = c[0], g = c[1], b = c[2];
    double mx = fmax(r, fmax(g, b)), mn = fmin(r, fmin(g, b)), d = mx - mn;
    *val = mx;
    *sat = mx > 0.0 ? d / mx : 0.0;
    if (d <= 0.0)
        *h = 0.0;
    else if (mx == r)
        *h = fmod((g - b) / d + 6.0, 6.0);
    else if (mx == g)
        *h = (b - r) / d + 2.0;
    else
        *h = (r - g) / d + 4.0;
}

static void hsv_to_rgb(double h, double s, double v, float *out)
{
    double c = v * s, x = c * (1.0 - fabs(fmod(h, 2.0) - 1.0)), m = v - c;
    double r = 0, g = 0, b = 0;
    switch ((int)floor(h) % 6) {
    case 0: r = c; g = x; break;
    case 1: r = x; g = c; break;
    case 2: g = c; b = x; break;
    case 3: g = x; b = c; break;
    case 4: r = x; b = c; break;
    default: r = c; b = x; break;
    }
    out[0] = (float)(r + m);
    out[1] = (float)(g + m);
    out[2] = (float)(b + m);
}

/* 6.10: linear in HSV; hue the short way round; a grey has no hue, so it
 * takes the other colour's. */
static void blend_hsv(const float *a, const float *b, double s, float *out, int width)
{
    (void)width;
    double ha, sa, va, hb, sb, vb;
    rgb_to_hsv(a, &ha, &sa, &va);
    rgb_to_hsv(b, &hb, &sb, &vb);
    if (sa == 0.0)
        ha = hb;
    if (sb == 0.0)
        hb = ha;
    double dh = hb - ha;
    if (dh > 3.0)
        dh -= 6.0;
    else if (dh < -3.0)
        dh += 6.0;
    double h = fmod(ha + dh * s + 6.0, 6.0);
    hsv_to_rgb(h, sa + (sb - sa) * s, va + (vb - va) * s, out);
}

static double norm3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* 6.32: rotations as unit quaternions, slerp on the shorter arc (an arc
 * over pi is replaced by its complement). */
static void blend_rotation(const float *a, const float *b, double s, float *out, int width)
{
    (void)width;
    double q[2][4];
    const float *r[2] = { a, b };
    for (int k = 0; k < 2; k++) {
        double ax[3] = { r[k][0], r[k][1], r[k][2] }, len = norm3(ax);
        double half = r[k][3] / 2.0, sn = len > 0.0 ? sin(half) / len : 0.0;
        q[k][0] = ax[0] * sn;
        q[k][1] = ax[1] * sn;
        q[k][2] = ax[2] * sn;
        q[k][3] = len > 0.0 ? cos(half) : 1.0;
    }
    double dot = q[0][0] * q[1][0] + q[0][1] * q[1][1] + q[0][2] * q[1][2] + q[0][3] * q[1][3];
    if (dot < 0.0) {
        dot = -dot;
        for (int k = 0; k < 4; k++)
            q[1][k] = -q[1][k];
    }
    double w0 = 1.0 - s, w1 = s;
    if (dot < 0.9999995) {
        double theta = acos(dot);
        w0 = sin((1.0 - s) * theta) / sin(theta);
        w1 = sin(s * theta) / sin(theta);
    }
    double x[4], len = 0.0;
    for (int k = 0; k < 4; k++) {
        x[k] = w0 * q[0][k] + w1 * q[1][k];
        len += x[k] * x[k];
    }
    len = sqrt(len);
    for (int k = 0; k < 4; k++)
        x[k] /= len;
    if (x[3] < 0.0)
        for (int k = 0; k < 4; k++)
            x[k] = -x[k];
    double sn = norm3(x);
    if (sn < 1e-12) {
        /* no rotation: keep the first key's axis */
        double ax[3] = { a[0], a[1], a[2] }, al = norm3(ax);
        out[0] = al > 0.0 ? (float)(ax[0] / al) : 0.0f;
        out[1] = al > 0.0 ? (float)(ax[1] / al) : 0.0f;
        out[2] = al > 0.0 ? (float)(ax[2] / al) : 1.0f;
        out[3] = 0.0f;
        return;
    }
    out[0] = (float)(x[0] / sn);
    out[1] = (float)(x[1] / sn);
    out[2] = (float)(x[2] / sn);
    out[3] = (float)(2.0 * atan2(sn, x[3]));
}

/* 6.31: normals move along the great arc between them, unit length. */
static void blend_normals(const float *a, const float *b, double s, float *out, int width)
{
    for (int e = 0; e < width; e += 3) {
        double u[3] = { a[e], a[e + 1], a[e + 2] }, v[3] = { b[e], b[e + 1], b[e + 2] };
        double lu = norm3(u), lv = norm3(v);
        for (int k = 0; k < 3 && lu > 0.0 && lv > 0.0; k++) {
            u[k] /= lu;
            v[k] /= lv;
        }
        double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
        double w0 = 1.0 - s, w1 = s;
        if (dot < 0.9999995 && dot > -0.9999995) {
            double theta = acos(dot);
            w0 = sin((1.0 - s) * theta) / sin(theta);
            w1 = sin(s * theta) / sin(theta);
        }
        double x[3];
        for (int k = 0; k < 3; k++)
            x[k] = w0 * u[k] + w1 * v[k];
        double lx = norm3(x);
        for (int k = 0; k < 3; k++)
            out[e + k] = (float)(lx > 0.0 ? x[k] / lx : u[k]);
    }
}

typedef struct {
    ValueType out_type; /* value_changed */
    Blend blend;
    bool multiple;      /* Coordinate/Normal: keyValue holds n*m values */
} InterpolatorKind;

/* The six share their interface's order (the spec boxes): one set of
 * indices serves them all. */
#define SAME_LAYOUT(node)                                                                               \
    _Static_assert((int)F_##node##_set_fraction == (int)F_ScalarInterpolator_set_fraction &&                    \
                       (int)F_##node##_key == (int)F_ScalarInterpolator_key &&                                    \
                       (int)F_##node##_keyValue == (int)F_ScalarInterpolator_keyValue &&                          \
                       (int)F_##node##_value_changed == (int)F_ScalarInterpolator_value_changed,                  \
                   #node " fields in the interpolators' order");
SAME_LAYOUT(ColorInterpolator)
SAME_LAYOUT(CoordinateInterpolator)
SAME_LAYOUT(NormalInterpolator)
SAME_LAYOUT(OrientationInterpolator)
SAME_LAYOUT(PositionInterpolator)

static bool interp_event_in(World *w, Node *n, int field, const Value *v, const InterpolatorKind *kind)
{
    if (field != F_ScalarInterpolator_set_fraction)
        return false;
    const Value *keys = &n->values[F_ScalarInterpolator_key];
    const Value *vals = &n->values[F_ScalarInterpolator_keyValue];
    int out_field = F_ScalarInterpolator_value_changed;
    size_t nk = keys->u.mf.count, nv = vals->u.mf.count;
    int fw = value_type_float_count(vals->type);
    size_t per_key = kind->multiple ? (nk ? nv / nk : 0) : 1;
    size_t usable = kind->multiple ? nk : (nk < nv ? nk : nv);
    if (usable == 0 || per_key == 0)
        return true; /* nothing to interpolate: no event */
    size_t i;
    double s;
    locate(keys->u.mf.data, usable, v->u.f, &i, &s);
    int width = fw * (int)per_key;
    const float *data = vals->u.mf.data;
    Value out;
    value_init(&out, kind->out_type);
    float *dst = out.u.v;
    if (kind->multiple) {
        out.u.mf.data = malloc((size_t)width * sizeof(float));
        if (!out.u.mf.data)
            return true;
        out.u.mf.count = per_key;
        dst = out.u.mf.data;
    }
    const float *a = data + i * (size_t)width;
    if (s > 0.0)
        kind->blend(a, a + width, s, dst, width);
    else
        memcpy(dst, a, (size_t)width * sizeof(float));
    node_take_value(n, out_field, &out); /* an eventOut's last value */
    world_emit(w, n, out_field, &n->values[out_field]);
    return true;
}

#define INTERPOLATOR(name, type, blend_fn, multi)                                 \
    static const InterpolatorKind name##_kind = { type, blend_fn, multi };        \
    static bool name##_event_in(World *w, Node *n, int field, const Value *v)     \
    {                                                                             \
        return interp_event_in(w, n, field, v, &name##_kind);                     \
    }                                                                             \
    const NodeBehaviour name##_behaviour = { .event_in = name##_event_in };

INTERPOLATOR(scalar_interpolator, VT_SFFloat, blend_linear, false)
INTERPOLATOR(position_interpolator, VT_SFVec3f, blend_linear, false)
INTERPOLATOR(color_interpolator, VT_SFColor, blend_hsv, false)
INTERPOLATOR(orientation_interpolator, VT_SFRotation, blend_rotation, false)
INTERPOLATOR(coordinate_interpolator, VT_MFVec3f, blend_linear, true)
INTERPOLATOR(normal_interpolator, VT_MFVec3f, blend_normals, true)
