/* The lighting equations of 4.14.4, term by term with the spec's names:
 *
 *   Irgb = IFrgb (1 - f0) + f0 (OErgb + SUM(on_i att_i spot_i ILrgb_i
 *                                        (ambient_i + diffuse_i + specular_i)))
 *   att_i      = 1 / max(c1 + c2 dL + c3 dL^2, 1)
 *   ambient_i  = Iia ODrgb Oa
 *   diffuse_i  = Ii ODrgb (N . L)
 *   specular_i = Ii OSrgb (N . ((L + V) / |L + V|))^(shininess 128)
 *
 * where "." is the dot product clamped below at 0. Unlit shapes take
 * Table 4.5 and then the same fog blend. */
#include "lighting.h"

#include <math.h>
#include <string.h>

void affine_identity(Affine *a)
{
    memset(a, 0, sizeof *a);
    a->m[0][0] = a->m[1][1] = a->m[2][2] = 1.0;
}

void affine_apply(const Affine *a, const double p[3], double out[3])
{
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = a->m[i][0] * p[0] + a->m[i][1] * p[1] + a->m[i][2] * p[2] + a->m[i][3];
    memcpy(out, r, sizeof r);
}

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double clamped_dot(const double a[3], const double b[3]) { double d = dot(a, b); return d < 0.0 ? 0.0 : d; }
static double length(const double a[3]) { return sqrt(dot(a, a)); }
static double clamp01(double x) { return x < 0.0 ? 0.0 : x > 1.0 ? 1.0 : x; }

static void normalize(double v[3])
{
    double l = length(v);
    if (l > 0.0)
        for (int k = 0; k < 3; k++)
            v[k] /= l;
}

double lighting_attenuation(const double c[3], double d)
{
    double q = c[0] + c[1] * d + c[2] * d * d;
    return 1.0 / (q > 1.0 ? q : 1.0);
}

/* Table 4.7, conditions in order. */
double lighting_spot_factor(double spot_angle, double beam_width, double cut_off)
{
    if (spot_angle >= cut_off)
        return 0.0;
    if (spot_angle <= beam_width)
        return 1.0;
    return (spot_angle - cut_off) / (beam_width - cut_off);
}

/* Table 4.8, as written (dV equal to the range counts as beyond it). */
double lighting_fog_interpolant(FogKind kind, double visibility, double dv)
{
    if (kind == FOG_NONE || visibility <= 0.0)
        return 1.0; /* 6.19: visibilityRange 0 disables fog */
    if (dv >= visibility)
        return 0.0;
    if (kind == FOG_LINEAR)
        return (visibility - dv) / visibility;
    return exp(-dv / (visibility - dv));
}

/* Table 4.5 (unlit) or 4.6 (lit): the colour the equations start from and
 * the alpha. For unlit shapes `od` is the final colour. */
static void base_colour(const Surface *s, double od[3], double *alpha)
{
    const double *c = s->has_color ? s->color : NULL;
    double white[3] = { 1, 1, 1 };
    const double *base = c ? c : s->lit ? s->diffuse : white;
    *alpha = s->lit ? 1.0 - s->transparency : 1.0;
    switch (s->texture_components) {
    case 1: case 2:
        for (int k = 0; k < 3; k++)
            od[k] = s->tex[0] * base[k];
        if (s->texture_components == 2)
            *alpha = s->tex[1];
        break;
    case 3: case 4:
        memcpy(od, s->tex, 3 * sizeof(double));
        if (s->texture_components == 4)
            *alpha = s->tex[3];
        break;
    default:
        memcpy(od, base, 3 * sizeof(double));
        break;
    }
}

void lighting_evaluate(const Surface *s, const Light *lights, int count,
                       const Fog *fog, const double p[3], const double n[3],
                       const double eye[3], double rgba[4])
{
    double od[3], alpha, colour[3];
    base_colour(s, od, &alpha);
    if (!s->lit) {
        memcpy(colour, od, sizeof colour);
    } else {
        double N[3] = { n[0], n[1], n[2] }, V[3] = { eye[0] - p[0], eye[1] - p[1], eye[2] - p[2] };
        normalize(N);
        normalize(V);
        double sum[3] = { 0, 0, 0 };
        for (int i = 0; i < count; i++) {
            const Light *li = &lights[i];
            if (!li->on)
                continue;
            double L[3], att = 1.0, spot = 1.0;
            if (li->kind == LIGHT_DIRECTIONAL) {
                for (int k = 0; k < 3; k++)
                    L[k] = -li->direction[k];
                normalize(L);
            } else {
                /* dL and radius in the light's coordinate system */
                double lp[3];
                affine_apply(&li->to_local, p, lp);
                double d[3] = { lp[0] - li->local_location[0], lp[1] - li->local_location[1],
                                lp[2] - li->local_location[2] };
                double dl = length(d);
                if (dl > li->radius)
                    continue; /* on_i = 0 beyond radius */
                att = lighting_attenuation(li->attenuation, dl);
                for (int k = 0; k < 3; k++)
                    L[k] = li->location[k] - p[k];
                normalize(L);
                if (li->kind == LIGHT_SPOT) {
                    double sd[3] = { li->direction[0], li->direction[1], li->direction[2] };
                    normalize(sd);
                    double c = -dot(L, sd);
                    double angle = acos(c > 1.0 ? 1.0 : c < -1.0 ? -1.0 : c);
                    spot = lighting_spot_factor(angle, li->beam_width, li->cut_off_angle);
                }
            }
            double H[3] = { L[0] + V[0], L[1] + V[1], L[2] + V[2] };
            normalize(H);
            double ndl = clamped_dot(N, L);
            double spec = pow(clamped_dot(N, H), s->shininess * 128.0);
            for (int k = 0; k < 3; k++) {
                double ambient = li->ambient_intensity * od[k] * s->ambient_intensity;
                double diffuse = li->intensity * od[k] * ndl;
                double specular = li->intensity * s->specular[k] * spec;
                sum[k] += att * spot * li->color[k] * (ambient + diffuse + specular);
            }
        }
        for (int k = 0; k < 3; k++)
            colour[k] = s->emissive[k] + sum[k];
    }
    double f0 = 1.0;
    if (fog && fog->kind != FOG_NONE) {
        double fp[3], fe[3];
        affine_apply(&fog->to_local, p, fp);
        affine_apply(&fog->to_local, eye, fe);
        double d[3] = { fp[0] - fe[0], fp[1] - fe[1], fp[2] - fe[2] };
        f0 = lighting_fog_interpolant(fog->kind, fog->visibility_range, length(d));
    }
    for (int k = 0; k < 3; k++)
        rgba[k] = clamp01((fog ? fog->color[k] : 0.0) * (1.0 - f0) + f0 * colour[k]);
    rgba[3] = clamp01(alpha);
}
