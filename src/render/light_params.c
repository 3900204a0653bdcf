/* Light and fog parameters from the scene. */
#include "light_params.h"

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

void light_params(const LightItem *li, Light *out)
{
    const Node *n = li->node;
    memset(out, 0, sizeof *out);
    const char *t = n->type->name;
    out->kind = strcmp(t, "DirectionalLight") == 0 ? LIGHT_DIRECTIONAL
              : strcmp(t, "PointLight") == 0 ? LIGHT_POINT : LIGHT_SPOT;
    out->on = node_field(n, "on")->u.b;
    out->intensity = node_field(n, "intensity")->u.f;
    out->ambient_intensity = node_field(n, "ambientIntensity")->u.f;
    const float *c = node_field(n, "color")->u.v;
    for (int k = 0; k < 3; k++)
        out->color[k] = c[k];
    if (out->kind != LIGHT_POINT) {
        const float *d = node_field(n, "direction")->u.v;
        double dv[3] = { d[0], d[1], d[2] };
        mat4_vector(&li->model, dv, out->direction);
        unit(out->direction);
    }
    if (out->kind != LIGHT_DIRECTIONAL) {
        const float *l = node_field(n, "location")->u.v, *a = node_field(n, "attenuation")->u.v;
        for (int k = 0; k < 3; k++) {
            out->local_location[k] = l[k];
            out->attenuation[k] = a[k];
        }
        mat4_point(&li->model, out->local_location, out->location);
        out->radius = node_field(n, "radius")->u.f;
        Mat4 inv;
        if (!mat4_invert(&li->model, &inv))
            mat4_identity(&inv);
        to_affine(&inv, &out->to_local);
        if (out->kind == LIGHT_SPOT) {
            out->beam_width = node_field(n, "beamWidth")->u.f;
            out->cut_off_angle = node_field(n, "cutOffAngle")->u.f;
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
    double range = node_field(f->fog, "visibilityRange")->u.f;
    if (!(range > 0.0))
        return;
    const char *type = node_field(f->fog, "fogType")->u.s;
    out->kind = type && strcmp(type, "EXPONENTIAL") == 0 ? FOG_EXPONENTIAL : FOG_LINEAR;
    out->visibility_range = range;
    const float *c = node_field(f->fog, "color")->u.v;
    for (int k = 0; k < 3; k++)
        out->color[k] = c[k];
    Mat4 inv;
    if (!mat4_invert(&f->fog_model, &inv))
        mat4_identity(&inv);
    to_affine(&inv, &out->to_local);
}
