/* Light lists and their uniforms (light_lists.h). */
#include "light_lists.h"

#include "../nodes/catalog.h"
#include "camera.h"
#include "light_params.h"
#include "plan.h"

static bool is_directional(const LightItem *li) { return li->node->type->standard == STANDARD_DirectionalLight; }

const LightList *light_list_of(LightLists *ll, unsigned frame, const Frame *f, const DrawItem *d)
{
    for (int k = 0; k < LIGHT_LISTS; k++) {
        const LightList *l = &ll->lists[k];
        if (l->serial && l->frame == frame && plan_same_scope(f, l->shape, d))
            return l;
    }
    LightList *l = &ll->lists[ll->next++ % LIGHT_LISTS];
    Light found[SHADER_MAX_LIGHTS + 1]; /* the last: one that did not fit */
    int n = 0;
    size_t left_out = 0;
    if (camera_headlight_on(f))
        headlight_params(f, &found[n++]);
    for (size_t j = 0; j < d->scope_count + f->nlights; j++) {
        const LightItem *li = j < d->scope_count ? &f->lights[f->scope_ids[d->scope_first + j]]
                                                 : &f->lights[j - d->scope_count];
        if (j >= d->scope_count && is_directional(li))
            continue; /* the scoped ones came first */
        light_params(li, &found[n]);
        if (found[n].on && n < SHADER_MAX_LIGHTS)
            n++;
        else if (found[n].on)
            left_out++;
    }
    if (left_out > ll->dropped)
        ll->dropped = left_out;
    int k = 0;
    for (int kind = LIGHT_DIRECTIONAL; kind <= LIGHT_SPOT; kind++) {
        l->count[kind] = 0;
        for (int j = 0; j < n; j++)
            if (found[j].kind == (LightKind)kind) {
                l->lights[k++] = found[j];
                l->count[kind]++;
            }
    }
    l->serial = ++ll->serial; /* 64 bits: never wraps */
    l->frame = frame;
    l->shape = d;
    return l;
}

void affine_to_float(const Affine *a, float m[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            m[c * 4 + r] = r < 3 ? (float)a->m[r][c] : (c == 3 ? 1.0f : 0.0f);
}

/* One light's uniforms: the parameters the CPU reference uses too. */
static void upload_light(Program *p, int k, const Light *l)
{
    program_set_array_vec3(p, "u_light_color", k, l->color);
    program_set_array_float(p, "u_light_intensity", k, l->intensity);
    program_set_array_float(p, "u_light_ambient", k, l->ambient_intensity);
    program_set_array_vec3(p, "u_light_direction", k, l->direction);
    program_set_array_vec3(p, "u_light_location", k, l->location);
    program_set_array_vec3(p, "u_light_local_location", k, l->local_location);
    program_set_array_vec3(p, "u_light_attenuation", k, l->attenuation);
    program_set_array_float(p, "u_light_radius", k, l->radius);
    program_set_array_float(p, "u_light_beam", k, l->beam_width);
    program_set_array_float(p, "u_light_cutoff", k, l->cut_off_angle);
    float m[16];
    affine_to_float(&l->to_local, m);
    program_set_array_matrix(p, "u_light_to_local", k, m);
}

void light_list_upload(Program *p, const LightList *l)
{
    if (p->light_serial == l->serial)
        return;
    for (int k = 0; k < l->count[0] + l->count[1] + l->count[2]; k++)
        upload_light(p, k, &l->lights[k]);
    p->light_serial = l->serial;
}
