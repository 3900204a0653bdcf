/* The scene walk that prepares a frame. See collect.h. */
#include "scene_walk.h"
#include "../core/alloc.h"

#include "catalog.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

const Node *node_standing_for(const Node *n)
{
    for (int depth = 0; n && n->type->proto && depth <= SCENE_MAX_PROTO_DEPTH; depth++)
        n = n->instance && n->instance->root_count ? n->instance->roots[0] : NULL;
    return n && n->type->proto ? NULL : n;
}

const Node *node_in_field(const Node *n, WellKnownField name)
{
    const Value *v = node_known(n, name);
    return v && v->type == VT_SFNode && v->u.node ? node_standing_for(v->u.node) : NULL;
}

const Node *node_typed_in_field(const Node *n, WellKnownField name, int type)
{
    const Node *c = node_in_field(n, name);
    return c && c->type->standard == type ? c : NULL;
}

static bool is_type(const Node *n, StandardNode type) { return n->type->standard == (int)type; }

/* 6.52: P' = T C R SR S -SR -C P */
static void transform_matrix(const Node *n, Mat4 *m)
{
    const float *t = node_known(n, WF_translation)->u.v, *c = node_known(n, WF_center)->u.v;
    const float *r = node_known(n, WF_rotation)->u.v, *s = node_known(n, WF_scale)->u.v;
    const float *so = node_known(n, WF_scaleOrientation)->u.v;
    mat4_translate(m, t[0], t[1], t[2]);
    mat4_translate(m, c[0], c[1], c[2]);
    mat4_rotate(m, r[0], r[1], r[2], r[3]);
    mat4_rotate(m, so[0], so[1], so[2], so[3]);
    mat4_scale(m, s[0], s[1], s[2]);
    mat4_rotate(m, so[0], so[1], so[2], -so[3]);
    mat4_translate(m, -c[0], -c[1], -c[2]);
}

typedef struct {
    Frame *f;
    const Bound *bound;
    bool viewer_known;  /* pass 2: eye is set, LOD and Billboard work */
    bool ok;
    size_t *stack;      /* directional lights in scope */
    size_t depth, stack_cap;
    int nesting;
    bool *on_path;      /* by node id: a node inside itself (addChildren
                           of an ancestor, 4.4.2.1 undefined) is skipped */
    size_t node_count;
    size_t sensor_first, sensor_count; /* the lowest enabled sensors */
    size_t collision;                  /* the innermost Collision + 1 */
    bool collidable;
    /* pass 1: the Transforms above the node walked, whose matrices only a
     * bound node's place needs (computed then, not for every node) */
    const Node **path;
    size_t path_len, path_cap;
} Walk;

static bool is_pointer_sensor(const Node *c)
{
    int t = c->type->standard;
    return t == STANDARD_TouchSensor || t == STANDARD_PlaneSensor || t == STANDARD_SphereSensor ||
           t == STANDARD_CylinderSensor;
}

static bool add_sensor(SensorItem **list, size_t *count, size_t *cap, const Node *n, const Mat4 *m)
{
    if (!GROW(*list, *cap, *count + 1, 16))
        return false;
    (*list)[(*count)++] = (SensorItem){ n, *m };
    return true;
}

/* 4.6.7.3: a group's enabled pointing-device sensors (and an Anchor
 * itself) take over from those above for the geometry under it. */
static void group_sensors(Walk *w, const Node *group, const Value *children, const Mat4 *m)
{
    Frame *f = w->f;
    size_t first = f->nsensors;
    if (group && is_type(group, STANDARD_Anchor) && !add_sensor(&f->sensors, &f->nsensors, &f->sensors_cap, group, m))
        w->ok = false;
    Node *const *kids = children->u.mf.data;
    for (size_t k = 0; k < children->u.mf.count && w->ok; k++) {
        const Node *c = node_standing_for(kids[k]);
        if (c && is_pointer_sensor(c) && node_known(c, WF_enabled)->u.b &&
            !add_sensor(&f->sensors, &f->nsensors, &f->sensors_cap, c, m))
            w->ok = false;
    }
    if (f->nsensors > first) {
        w->sensor_first = first;
        w->sensor_count = f->nsensors - first;
    }
}

/* Pass 1 finds the bound node (or, with no World, the first) and the
 * transform it stands under: only Transforms change the matrix in pass 1
 * (Billboards turn to a viewer not known yet), so it is theirs on the
 * path, applied in the same order as pass 2 does. */
static void bind_node(Walk *w, const Node *n, const Node *want, const Node **slot, Mat4 *model)
{
    bool match = w->bound ? n == want : !*slot;
    if (match && !w->viewer_known) {
        *slot = n;
        if (model) {
            mat4_identity(model);
            for (size_t k = 0; k < w->path_len; k++)
                transform_matrix(w->path[k], model);
        }
    }
}

static void walk_node(Walk *w, const Node *n, const Mat4 *m);

/* group: the grouping node whose children these are (NULL for the file's
 * top level, which counts as a group for its sensors too); sensing: they
 * are a group's children, not a Switch's choices or LOD's levels. */
static void walk_children(Walk *w, const Node *group, bool sensing, const Value *children, const Mat4 *m)
{
    if (!children || children->type != VT_MFNode)
        return;
    Node *const *kids = children->u.mf.data;
    size_t saved = w->depth;
    size_t saved_first = w->sensor_first, saved_count = w->sensor_count;
    if (sensing && w->viewer_known)
        group_sensors(w, group, children, m);
    /* 4.6.6: the group's DirectionalLights light all of its subtree */
    for (size_t k = 0; k < children->u.mf.count && w->viewer_known; k++) {
        const Node *c = node_standing_for(kids[k]);
        if (!c || !is_type(c, STANDARD_DirectionalLight))
            continue;
        Frame *f = w->f;
        if (!GROW(f->lights, f->lights_cap, f->nlights + 1, 64) ||
            !GROW(w->stack, w->stack_cap, w->depth + 1, 64)) {
            w->ok = false;
            return;
        }
        f->lights[f->nlights] = (LightItem){ c, *m };
        w->stack[w->depth++] = f->nlights++;
    }
    for (size_t k = 0; k < children->u.mf.count; k++)
        walk_node(w, kids[k], m);
    w->depth = saved;
    w->sensor_first = saved_first;
    w->sensor_count = saved_count;
}

static void walk_shape(Walk *w, const Node *n, const Mat4 *m)
{
    const Value *g = node_known(n, WF_geometry), *a = node_known(n, WF_appearance);
    const Node *geometry = g->u.node ? node_standing_for(g->u.node) : NULL;
    if (!geometry || !w->viewer_known)
        return;
    Frame *f = w->f;
    if (!GROW(f->items, f->cap, f->count + 1, 64) ||
        !GROW(f->scope_ids, f->scope_cap, f->nscope + w->depth, 64)) {
        w->ok = false;
        return;
    }
    DrawItem *d = &f->items[f->count++];
    d->shape = n;
    d->geometry = geometry;
    d->appearance = a->u.node ? node_standing_for(a->u.node) : NULL;
    if (d->appearance && !is_type(d->appearance, STANDARD_Appearance))
        d->appearance = NULL; /* a wrong kind of node there: a load warning */
    d->model = *m;
    d->scope_first = f->nscope;
    d->scope_count = w->depth;
    if (w->depth)
        memcpy(f->scope_ids + f->nscope, w->stack, w->depth * sizeof *w->stack);
    f->nscope += w->depth;
    d->sensor_first = w->sensor_first;
    d->sensor_count = w->sensor_count;
    d->collision = w->collision;
    /* 6.47.3: Text does not take part in collision detection */
    d->collidable = w->collidable && !is_type(d->geometry, STANDARD_Text);
}

/* 6.8: a Collision's proxy is collided with in place of its children,
 * and never drawn. */
static void walk_proxy(Walk *w, const Node *raw, const Mat4 *parent, size_t collision)
{
    const Node *n = node_standing_for(raw);
    if (!n || !w->ok || w->nesting > 1000 || (n->id < w->node_count && w->on_path[n->id]))
        return; /* a node inside itself: skipped, as in walk_node */
    if (n->id < w->node_count)
        w->on_path[n->id] = true;
    w->nesting++;
    Mat4 m = *parent;
    if (is_type(n, STANDARD_Transform))
        transform_matrix(n, &m);
    if (is_type(n, STANDARD_Shape)) {
        const Value *g = node_known(n, WF_geometry);
        const Node *geometry = g->u.node ? node_standing_for(g->u.node) : NULL;
        Frame *f = w->f;
        if (geometry) {
            if (!GROW(f->proxies, f->proxies_cap, f->nproxies + 1, 16))
                w->ok = false;
            else
                f->proxies[f->nproxies++] = (ProxyItem){ geometry, collision, m };
        }
    } else {
        const Value *kids = is_type(n, STANDARD_Inline) ? n->inlined : node_known(n, WF_children);
        if (!kids && is_type(n, STANDARD_Switch)) {
            const Value *choice = node_known(n, WF_choice);
            int32_t which = node_known(n, WF_whichChoice)->u.i;
            if (which >= 0 && (size_t)which < choice->u.mf.count)
                walk_proxy(w, ((Node *const *)choice->u.mf.data)[which], &m, collision);
        }
        if (!kids && is_type(n, STANDARD_LOD) && node_known(n, WF_level)->u.mf.count)
            walk_proxy(w, ((Node *const *)node_known(n, WF_level)->u.mf.data)[0], &m, collision);
        for (size_t k = 0; kids && kids->type == VT_MFNode && k < kids->u.mf.count; k++)
            walk_proxy(w, ((Node *const *)kids->u.mf.data)[k], &m, collision);
    }
    w->nesting--;
    if (n->id < w->node_count)
        w->on_path[n->id] = false;
}

static void walk_collision(Walk *w, const Node *n, const Mat4 *m)
{
    size_t saved = w->collision;
    bool saved_ok = w->collidable;
    Frame *f = w->f;
    if (w->viewer_known) {
        if (!GROW(f->collisions, f->collisions_cap, f->ncollisions + 1, 16)) {
            w->ok = false;
            return;
        }
        f->collisions[f->ncollisions++] = (CollisionItem){ n, saved };
        w->collision = f->ncollisions;
    }
    const Value *proxy = &n->values[F_Collision_proxy];
    if (w->viewer_known && w->collidable && n->values[F_Collision_collide].u.b && proxy->u.node)
        walk_proxy(w, proxy->u.node, m, w->collision);
    /* collide FALSE, or a proxy: the children are not collided with */
    w->collidable = w->collidable && n->values[F_Collision_collide].u.b && !proxy->u.node;
    walk_children(w, n, true, node_known(n, WF_children), m);
    w->collision = saved;
    w->collidable = saved_ok;
}

/* 6.26: the level whose range interval holds the viewer's distance. */
static const Node *lod_level(Walk *w, const Node *n, const Mat4 *m)
{
    const Value *levels = node_known(n, WF_level), *range = &n->values[F_LOD_range];
    size_t count = levels->u.mf.count;
    if (!count)
        return NULL;
    /* the viewer in the LOD's own coordinates, scale included */
    const float *c = node_known(n, WF_center)->u.v;
    Mat4 inv;
    double e[3] = { w->f->eye[0], w->f->eye[1], w->f->eye[2] };
    if (mat4_invert(m, &inv))
        mat4_point(&inv, w->f->eye, e);
    double d = sqrt((c[0] - e[0]) * (c[0] - e[0]) + (c[1] - e[1]) * (c[1] - e[1]) + (c[2] - e[2]) * (c[2] - e[2]));
    const float *r = range->u.mf.data;
    size_t k = 0;
    while (k < range->u.mf.count && d >= r[k])
        k++;
    if (k >= count)
        k = count - 1;
    return ((Node *const *)levels->u.mf.data)[k];
}

/* 6.6: rotate about axisOfRotation so that local +Z points as near to the
 * viewer as it can; axis 0 0 0 turns Z to the viewer and Y to the
 * viewer's up. */
static void billboard_matrix(Walk *w, const Node *n, Mat4 *m)
{
    Mat4 inv;
    if (!mat4_invert(m, &inv))
        return;
    double e[3];
    mat4_point(&inv, w->f->eye, e);
    const float *ax = n->values[F_Billboard_axisOfRotation].u.v;
    double a[3] = { ax[0], ax[1], ax[2] }, al = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (al == 0.0) {
        /* 6.6 viewer-aligned: local Z towards the viewer, Y as near the
         * viewer's up as it can be, X = Y x Z */
        Mat4 cam;
        if (!mat4_invert(&w->f->view, &cam))
            return;
        double up[3] = { 0, 1, 0 }, wu[3], lu[3];
        mat4_vector(&cam, up, wu);
        mat4_vector(&inv, wu, lu);
        double zl = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        if (zl < 1e-12)
            return;
        double z[3] = { e[0] / zl, e[1] / zl, e[2] / zl };
        double x[3] = { lu[1] * z[2] - lu[2] * z[1], lu[2] * z[0] - lu[0] * z[2], lu[0] * z[1] - lu[1] * z[0] };
        double xl = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        if (xl < 1e-12)
            return;
        for (int k = 0; k < 3; k++)
            x[k] /= xl;
        double y[3] = { z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0] };
        Mat4 r;
        mat4_identity(&r);
        for (int k = 0; k < 3; k++) {
            r.m[k] = x[k];
            r.m[4 + k] = y[k];
            r.m[8 + k] = z[k];
        }
        mat4_mul(m, &r, m);
        return;
    }
    for (int k = 0; k < 3; k++)
        a[k] /= al;
    /* project the eye direction and +Z onto the plane normal to the axis */
    double ed = e[0] * a[0] + e[1] * a[1] + e[2] * a[2];
    double pe[3] = { e[0] - ed * a[0], e[1] - ed * a[1], e[2] - ed * a[2] };
    double pz[3] = { -a[2] * a[0], -a[2] * a[1], 1.0 - a[2] * a[2] };
    double le = sqrt(pe[0] * pe[0] + pe[1] * pe[1] + pe[2] * pe[2]);
    double lz = sqrt(pz[0] * pz[0] + pz[1] * pz[1] + pz[2] * pz[2]);
    if (le < 1e-12 || lz < 1e-12)
        return; /* viewer on the axis, or the axis is Z: undefined, no turn */
    double cosang = (pe[0] * pz[0] + pe[1] * pz[1] + pe[2] * pz[2]) / (le * lz);
    double cr[3] = { pz[1] * pe[2] - pz[2] * pe[1], pz[2] * pe[0] - pz[0] * pe[2], pz[0] * pe[1] - pz[1] * pe[0] };
    double sinang = (cr[0] * a[0] + cr[1] * a[1] + cr[2] * a[2]) / (le * lz);
    mat4_rotate(m, a[0], a[1], a[2], atan2(sinang, cosang));
}

static void walk_node(Walk *w, const Node *raw, const Mat4 *parent)
{
    const Node *n = node_standing_for(raw);
    if (!n || !w->ok || w->nesting > 1000 || (n->id < w->node_count && w->on_path[n->id]))
        return;
    if (n->id < w->node_count)
        w->on_path[n->id] = true;
    w->nesting++;
    Mat4 m = *parent;
    Frame *f = w->f;
    if (is_type(n, STANDARD_Transform)) {
        if (w->viewer_known) {
            transform_matrix(n, &m);
            walk_children(w, n, true, node_known(n, WF_children), &m);
        } else if (GROW(w->path, w->path_cap, w->path_len + 1, 16)) {
            w->path[w->path_len++] = n;
            walk_children(w, n, true, node_known(n, WF_children), &m);
            w->path_len--;
        } else {
            w->ok = false;
        }
    } else if (is_type(n, STANDARD_Group) || is_type(n, STANDARD_Anchor)) {
        walk_children(w, n, true, node_known(n, WF_children), &m);
    } else if (is_type(n, STANDARD_Inline)) {
        if (n->inlined) /* 6.25: a group of the file's top-level nodes */
            walk_children(w, n, true, n->inlined, &m);
    } else if (is_type(n, STANDARD_Collision)) {
        walk_collision(w, n, &m);
    } else if (is_type(n, STANDARD_Billboard)) {
        if (w->viewer_known)
            billboard_matrix(w, n, &m);
        walk_children(w, n, true, node_known(n, WF_children), &m);
    } else if (is_type(n, STANDARD_Sound)) {
        /* 6.42: heard only where it is traversed */
        if (w->viewer_known && !add_sensor(&f->sounds, &f->nsounds, &f->sounds_cap, n, &m))
            w->ok = false;
    } else if (is_type(n, STANDARD_ProximitySensor) || is_type(n, STANDARD_VisibilitySensor)) {
        if (w->viewer_known && !add_sensor(&f->env, &f->nenv, &f->env_cap, n, &m))
            w->ok = false;
    } else if (is_type(n, STANDARD_Switch)) {
        const Value *choice = node_known(n, WF_choice);
        int32_t which = node_known(n, WF_whichChoice)->u.i;
        if (!w->viewer_known)
            walk_children(w, NULL, false, choice, &m); /* a bound node may be in any */
        else if (which >= 0 && (size_t)which < choice->u.mf.count)
            walk_node(w, ((Node *const *)choice->u.mf.data)[which], &m);
    } else if (is_type(n, STANDARD_LOD)) {
        if (w->viewer_known) {
            const Node *level = lod_level(w, n, &m);
            if (level)
                walk_node(w, level, &m);
        } else {
            /* bindables may sit in any level: look in all of them */
            walk_children(w, NULL, false, node_known(n, WF_level), &m);
        }
    } else if (is_type(n, STANDARD_Shape)) {
        walk_shape(w, n, &m);
    } else if (is_type(n, STANDARD_PointLight) || is_type(n, STANDARD_SpotLight)) {
        if (w->viewer_known) {
            if (!GROW(f->lights, f->lights_cap, f->nlights + 1, 64))
                w->ok = false;
            else
                f->lights[f->nlights++] = (LightItem){ n, m };
        }
    } else if (is_type(n, STANDARD_Viewpoint)) {
        bind_node(w, n, w->bound ? w->bound->viewpoint : NULL, &f->viewpoint, &f->viewpoint_model);
    } else if (is_type(n, STANDARD_NavigationInfo)) {
        bind_node(w, n, w->bound ? w->bound->navigation : NULL, &f->navigation, NULL);
    } else if (is_type(n, STANDARD_Background)) {
        bind_node(w, n, w->bound ? w->bound->background : NULL, &f->background, &f->background_model);
    } else if (is_type(n, STANDARD_Fog)) {
        bind_node(w, n, w->bound ? w->bound->fog : NULL, &f->fog, &f->fog_model);
    }
    w->nesting--;
    if (n->id < w->node_count)
        w->on_path[n->id] = false;
}

void viewpoint_pose(const Node *vp, const Mat4 *model, Mat4 *cam)
{
    mat4_identity(cam);
    if (vp) {
        const float *p = vp->values[F_Viewpoint_position].u.v;
        const float *o = vp->values[F_Viewpoint_orientation].u.v;
        *cam = *model;
        mat4_translate(cam, p[0], p[1], p[2]);
        mat4_rotate(cam, o[0], o[1], o[2], o[3]);
    } else {
        mat4_translate(cam, 0, 0, 10);
    }
}

/* The viewer: the Viewpoint's pose, or the user's, moved as the
 * Viewpoint moved since (exactly the user's while it has not). */
static void place_viewer(Frame *f, const Bound *bound)
{
    viewpoint_pose(f->viewpoint, &f->viewpoint_model, &f->camera);
    Mat4 inv;
    if (bound && bound->camera) {
        if (memcmp(&f->camera, bound->camera_from, sizeof f->camera) == 0) {
            f->camera = *bound->camera;
        } else if (mat4_invert(bound->camera_from, &inv)) {
            mat4_mul(&f->camera, &inv, &f->camera);
            mat4_mul(&f->camera, bound->camera, &f->camera);
        }
    }
    double origin[3] = { 0, 0, 0 };
    mat4_point(&f->camera, origin, f->eye);
    if (!mat4_invert(&f->camera, &f->view))
        mat4_identity(&f->view);
    f->headlight = f->navigation ? f->navigation->values[F_NavigationInfo_headlight].u.b : true;
    if (bound && bound->headlight_flipped)
        f->headlight = !f->headlight;
}

/* The file's top level is one group: its DirectionalLights light every
 * root node (4.6.6). */
static void walk_all(Walk *w, const Scene *s)
{
    Mat4 id;
    mat4_identity(&id);
    Node **roots = malloc((s->statements.count ? s->statements.count : 1) * sizeof *roots);
    if (!roots) {
        w->ok = false;
        return;
    }
    Value top;
    value_init(&top, VT_MFNode);
    for (size_t k = 0; k < s->statements.count; k++)
        if (s->statements.items[k].kind == ST_NODE)
            roots[top.u.mf.count++] = s->statements.items[k].u.node;
    top.u.mf.data = roots;
    w->sensor_count = 0;
    w->collision = 0;
    w->collidable = true;
    walk_children(w, NULL, true, &top, &id);
    free(roots);
}

bool frame_collect(const Scene *s, const Bound *bound, Frame *frame)
{
    memset(frame, 0, sizeof *frame);
    frame->base_url = s->url;
    frame->scene = s;
    mat4_identity(&frame->viewpoint_model);
    mat4_identity(&frame->background_model);
    mat4_identity(&frame->fog_model);
    Walk w = { .f = frame, .bound = bound, .ok = true, .node_count = s->node_count };
    w.on_path = calloc(s->node_count ? s->node_count : 1, sizeof *w.on_path);
    if (!w.on_path)
        return false;
    walk_all(&w, s); /* pass 1: the bound nodes */
    if (bound) {
        /* bound but not on a drawn path (a later body node of a PROTO
         * instance): it still applies, in the world's coordinates */
        if (!frame->viewpoint)
            frame->viewpoint = bound->viewpoint;
        if (!frame->navigation)
            frame->navigation = bound->navigation;
        if (!frame->background)
            frame->background = bound->background;
        if (!frame->fog)
            frame->fog = bound->fog;
    }
    place_viewer(frame, bound);
    w.viewer_known = true;
    walk_all(&w, s); /* pass 2: what is drawn, and lights */
    free(w.stack);
    free(w.path);
    free(w.on_path);
    return w.ok;
}

void frame_free(Frame *frame)
{
    free(frame->items);
    free(frame->lights);
    free(frame->scope_ids);
    free(frame->sensors);
    free(frame->env);
    free(frame->sounds);
    free(frame->proxies);
    free(frame->collisions);
    memset(frame, 0, sizeof *frame);
}
