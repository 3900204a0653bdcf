/* The environment sensors, evaluated every tick from the first (4.6.7.2):
 * ProximitySensor (6.38) and VisibilitySensor (6.54). A sensor whose
 * condition holds at the first tick sends isActive TRUE then. A DEF/USE'd
 * sensor is one sensor: active while any of its places holds; its pose
 * events are in the coordinates of the first place (scene order) that
 * holds the viewer. */
#include "interaction_internal.h"
#include "../core/alloc.h"

#include "catalog.h"
#include "viewer.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static EnvSensor *state_of(Interaction *ia, Node *n)
{
    for (size_t k = 0; k < ia->nenv; k++)
        if (ia->env[k].node == n)
            return &ia->env[k];
    if (!GROW(ia->env, ia->env_cap, ia->nenv + 1, 8))
        return NULL;
    EnvSensor *e = &ia->env[ia->nenv++];
    memset(e, 0, sizeof *e);
    e->node = n;
    return e;
}

/* 6.38: inside the box, boundary included; a box of size 0 in any
 * dimension senses nothing. */
static bool inside(const float c[3], const float s[3], const double p[3])
{
    for (int k = 0; k < 3; k++)
        if (!(s[k] > 0.0f) || fabs(p[k] - c[k]) > s[k] / 2.0)
            return false;
    return true;
}

static void proximity(Interaction *ia, EnvSensor *e, const SensorItem *place, const Mat4 *camera, double now)
{
    World *w = ia->w;
    Node *n = e->node;
    bool on = place != NULL;
    if (on != e->active) {
        e->active = on;
        send_bool(w, n, F_ProximitySensor_isActive, on);
        send_time(w, n, on ? F_ProximitySensor_enterTime : F_ProximitySensor_exitTime, now);
        if (!on)
            e->has_pose = false;
    }
    if (!on)
        return;
    /* the viewer's pose in the sensor's coordinates */
    Mat4 inv, local;
    if (!mat4_invert(&place->model, &inv))
        return;
    mat4_mul(&inv, camera, &local);
    double at[3] = { local.m[12], local.m[13], local.m[14] };
    viewer_clean(at, 3);
    float pos[3] = { (float)at[0], (float)at[1], (float)at[2] }, ori[4];
    rotation_of_matrix(&local, ori);
    if (!e->has_pose || memcmp(pos, e->position, sizeof pos) != 0) {
        Value v = { .type = VT_SFVec3f, .u.v = { pos[0], pos[1], pos[2], 0 } };
        world_send_out(w, n, F_ProximitySensor_position_changed, &v);
    }
    if (!e->has_pose || memcmp(ori, e->orientation, sizeof ori) != 0) {
        Value v = { .type = VT_SFRotation, .u.v = { ori[0], ori[1], ori[2], ori[3] } };
        world_send_out(w, n, F_ProximitySensor_orientation_changed, &v);
    }
    memcpy(e->position, pos, sizeof pos);
    memcpy(e->orientation, ori, sizeof ori);
    e->has_pose = true;
}

static void visibility(Interaction *ia, EnvSensor *e, bool seen, double now)
{
    if (seen == e->active)
        return;
    e->active = seen;
    send_bool(ia->w, e->node, F_VisibilitySensor_isActive, seen);
    send_time(ia->w, e->node, seen ? F_VisibilitySensor_enterTime : F_VisibilitySensor_exitTime, now);
}

/* Whether the scene has any environment sensor at all (looked for again
 * when it gains nodes), so that worlds without them pay nothing. */
static bool any_env(Interaction *ia)
{
    Scene *s = world_scene(ia->w);
    if (s->node_count != ia->env_scanned) {
        ia->env_scanned = s->node_count;
        ia->env_any = false;
        for (size_t k = 0; k < s->node_count && !ia->env_any; k++) {
            const Node *n = s->nodes[k];
            ia->env_any = n && (n->type->standard == STANDARD_ProximitySensor ||
                                n->type->standard == STANDARD_VisibilitySensor);
        }
    }
    return ia->env_any || ia->nenv;
}

void env_sensors_tick(Interaction *ia, double now)
{
    if (!any_env(ia) || !interaction_scene(ia))
        return;
    const Frame *f = &ia->frame;
    size_t n = f->nenv;
    /* the frame may be made again by the events sent: keep its list */
    SensorItem *places = malloc((n ? n : 1) * sizeof *places);
    if (!places)
        return;
    if (n)
        memcpy(places, f->env, n * sizeof *places);
    Frame view = *f; /* the camera of this tick, for every sensor */
    for (size_t k = 0; k < n; k++) {
        Node *s = (Node *)places[k].node;
        bool first = true;
        for (size_t j = 0; j < k && first; j++)
            first = places[j].node != s;
        if (!first)
            continue; /* done with its first place */
        EnvSensor *e = state_of(ia, s);
        if (!e)
            break;
        bool prox = s->type->standard == STANDARD_ProximitySensor;
        int enabled = prox ? F_ProximitySensor_enabled : F_VisibilitySensor_enabled;
        const float *c = s->values[prox ? F_ProximitySensor_center : F_VisibilitySensor_center].u.v;
        const float *sz = s->values[prox ? F_ProximitySensor_size : F_VisibilitySensor_size].u.v;
        const SensorItem *holds = NULL;
        for (size_t j = k; j < n && !holds && s->values[enabled].u.b; j++) {
            if (places[j].node != s)
                continue;
            if (prox) {
                Mat4 inv;
                double p[3];
                if (mat4_invert(&places[j].model, &inv)) {
                    mat4_point(&inv, view.eye, p);
                    if (inside(c, sz, p))
                        holds = &places[j];
                }
            } else if (sz[0] > 0.0f && sz[1] > 0.0f && sz[2] > 0.0f &&
                       viewer_sees_box(&view, ia->width, ia->height, &places[j].model, c, sz)) {
                holds = &places[j];
            }
        }
        if (prox)
            proximity(ia, e, holds, &view.camera, now);
        else
            visibility(ia, e, holds != NULL, now);
    }
    /* sensors no longer on a drawn path (a Switch turned away) stop */
    for (size_t k = 0; k < ia->nenv; k++) {
        EnvSensor *e = &ia->env[k];
        bool placed = false;
        for (size_t j = 0; j < n && !placed; j++)
            placed = places[j].node == e->node;
        if (!placed && e->active) {
            bool prox = e->node->type->standard == STANDARD_ProximitySensor;
            if (prox)
                proximity(ia, e, NULL, &view.camera, now);
            else
                visibility(ia, e, false, now);
        }
    }
    free(places);
}

void env_forget(Interaction *ia, const bool *gone, size_t count)
{
    size_t keep = 0;
    for (size_t k = 0; k < ia->nenv; k++)
        if (!(ia->env[k].node->id < count && gone[ia->env[k].node->id]))
            ia->env[keep++] = ia->env[k];
    ia->nenv = keep;
}
