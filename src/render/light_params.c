/* Light and fog parameters from the scene. */
#include "light_params.h"

#include "../nodes/catalog.h"

#include <math.h>
#include <string.h>

static void to_affine(const Mat4 *m, Affine *a)
{
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 4; c++)
            a->m[r][c] = m->m[c * 4 + r];
}

static void unit(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3 && l > 0.0; k++)
        v[k] /= l;
}

/* The light fields of the three kinds (6.16, 6.35, 6.45), by LightKind;
 * -1 where a kind has none. */
static const struct {
    int on, intensity, ambient, color, direction, location, attenuation, radius, beam_width, cut_off;
} light_fields[3] = {
    { F_DirectionalLight_on, F_DirectionalLight_intensity, F_DirectionalLight_ambientIntensity,
      F_DirectionalLight_color, F_DirectionalLight_direction, -1, -1, -1, -1, -1 },
    { F_PointLight_on, F_PointLight_intensity, F_PointLight_ambientIntensity, F_PointLight_color, -1,
      F_PointLight_location, F_PointLight_attenuation, F_PointLight_radius, -1, -1 },
    { F_SpotLight_on, F_SpotLight_intensity, F_SpotLight_ambientIntensity, F_SpotLight_color,
      F_SpotLight_direction, F_SpotLight_location, F_SpotLight_attenuation, F_SpotLight_radius,
      F_SpotLight_beamWidth, F_SpotLight_cutOffAngle },
};

void light_params(const LightItem *li, Light *out)
{
    const Node *n = li->node;
    memset(out, 0, sizeof *out);
    out->kind = n->type->standard == STANDARD_DirectionalLight ? LIGHT_DIRECTIONAL
              : n->type->standard == STANDARD_PointLight     ? LIGHT_POINT
                                                             : LIGHT_SPOT;
    const Value *v = n->values;
    int k = out->kind;
    out->on = v[light_fields[k].on].u.b;
    out->intensity = v[light_fields[k].intensity].u.f;
    out->ambient_intensity = v[light_fields[k].ambient].u.f;
    const float *c = v[light_fields[k].color].u.v;
    for (int j = 0; j < 3; j++)
        out->color[j] = c[j];
    if (out->kind != LIGHT_POINT) {
        const float *d = v[light_fields[k].direction].u.v;
        double dv[3] = { d[0], d[1], d[2] };
        mat4_vector(&li->model, dv, out->direction);
        unit(out->direction);
    }
    if (out->kind != LIGHT_DIRECTIONAL) {
        const float *l = v[light_fields[k].location].u.v, *a = v[light_fields[k].attenuation].u.v;
        for (int j = 0; j < 3; j++) {
            out->local_location[j] = l[j];
            out->attenuation[j] = a[j];
        }
        mat4_point(&li->model, out->local_location, out->location);
        out->radius = v[light_fields[k].radius].u.f;
        Mat4 inv;
        if (!mat4_invert(&li->model, &inv))
            mat4_identity(&inv);
        to_affine(&inv, &out->to_local);
        if (out->kind == LIGHT_SPOT) {
            out->beam_width = v[light_fields[k].beam_width].u.f;
            out->cut_off_angle = v[light_fields[k].cut_off].u.f;
        }
    } else {
        affine_identity(&out->to_local);
    }
}

void headlight_params(const Frame *f, Light *out)
{
    memset(out, 0, sizeof *out);
    out->kind = LIGHT_DIRECTIONAL;
    out->on = true;
    out->intensity = 1.0;
    out->color[0] = out->color[1] = out->color[2] = 1.0;
    Mat4 cam;
    if (!mat4_invert(&f->view, &cam))
        mat4_identity(&cam);
    double fwd[3] = { 0, 0, -1 };
    mat4_vector(&cam, fwd, out->direction);
    unit(out->direction);
    affine_identity(&out->to_local);
}

void fog_params(const Frame *f, Fog *out)
{
    memset(out, 0, sizeof *out);
    affine_identity(&out->to_local);
    if (!f->fog)
        return;
    double range = f->fog->values[F_Fog_visibilityRange].u.f;
    if (!(range > 0.0))
        return;
    const char *type = f->fog->values[F_Fog_fogType].u.s;
    out->kind = type && strcmp(type, "EXPONENTIAL") == 0 ? FOG_EXPONENTIAL : FOG_LINEAR;
    out->visibility_range = range;
    const float *c = f->fog->values[F_Fog_color].u.v;
    for (int k = 0; k < 3; k++)
        out->color[k] = c[k];
    Mat4 inv;
    if (!mat4_invert(&f->fog_model, &inv))
        mat4_identity(&inv);
    to_affine(&inv, &out->to_local);
}
