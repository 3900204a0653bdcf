/* Interaction: the viewer, navigation and the input queue. See
 * interaction.h; the sensors are in pointer_sensors.c and
 * env_sensors.c. */
#include "interaction_internal.h"
#include "../core/alloc.h"

#include "../events/bindable.h"
#include "catalog.h"
#include "viewer.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One key press moves the viewer by speed x KEY_SECONDS (the player
 * sends one every KEY_SECONDS while a key is held) and turns it by
 * KEY_TURN radians. */
#define KEY_SECONDS 0.1
#define KEY_TURN (5.0 * MESH_PI / 180.0)

struct Queued {
    Interaction *ia;
    Input in;
};

void send_bool(World *w, Node *n, int field, bool b)
{
    Value v = { .type = VT_SFBool, .u.b = b };
    world_send_out(w, n, field, &v);
}

void send_time(World *w, Node *n, int field, double t)
{
    Value v = { .type = VT_SFTime, .u.t = t };
    world_send_out(w, n, field, &v);
}

void send_vec3(World *w, Node *n, int field, const double p[3])
{
    double c[3] = { p[0], p[1], p[2] };
    viewer_clean(c, 3);
    Value v = { .type = VT_SFVec3f, .u.v = { (float)c[0], (float)c[1], (float)c[2], 0 } };
    world_send_out(w, n, field, &v);
}

/* ---- the extension ---- */

static bool follow_binding(Interaction *ia);

static void ia_tick(World *w, void *data, double now)
{
    (void)w;
    Interaction *ia = data;
    follow_binding(ia);
    env_sensors_tick(ia, now);
}

static void ia_released(World *w, void *data, const bool *gone, size_t count)
{
    (void)w;
    Interaction *ia = data;
    pointer_forget(ia, gone, count);
    env_forget(ia, gone, count);
    if (ia->vp_seen && ia->vp_seen->id < count && gone[ia->vp_seen->id]) {
        /* the world was replaced (an Anchor, replaceWorld): its first
         * Viewpoint is jumped to (6.53: as loadURL does) */
        ia->vp_seen = NULL;
        ia->replaced = true;
    }
    /* the frame names nodes that go */
    pick_scene_free(&ia->scene);
    frame_free(&ia->frame);
    ia->have_frame = false;
}

static void ia_free(void *data)
{
    Interaction *ia = data;
    for (size_t k = 0; k < ia->nqueued; k++)
        free(ia->queued[k]);
    free(ia->queued);
    pointer_free(ia);
    free(ia->env);
    free(ia->status);
    pick_scene_free(&ia->scene);
    frame_free(&ia->frame);
    pick_cache_free(&ia->cache);
    free(ia);
}

static const WorldExtension interaction_ops = {
    .tick = ia_tick,
    .released = ia_released,
    .free = ia_free,
};

Interaction *interaction_of(World *w) { return world_extension(w, &interaction_ops); }

bool interaction_attach(World *w, int width, int height)
{
    if (interaction_of(w)) { /* attached already: only the size */
        interaction_resize(w, width, height);
        return true;
    }
    Interaction *ia = calloc(1, sizeof *ia);
    if (!ia)
        return false;
    ia->w = w;
    ia->width = width > 0 ? width : 640;
    ia->height = height > 0 ? height : 480;
    ia->px = ia->width / 2.0; /* the pointer starts at the centre */
    ia->py = ia->height / 2.0;
    mat4_identity(&ia->last_camera);
    if (!world_extend(w, &interaction_ops, ia)) {
        free(ia);
        return false;
    }
    return true;
}

void interaction_resize(World *w, int width, int height)
{
    Interaction *ia = interaction_of(w);
    if (ia && width > 0 && height > 0 && (width != ia->width || height != ia->height)) {
        ia->width = width;
        ia->height = height;
        ia->view_version++;
    }
}

/* ---- the viewer and the frame ---- */

static bool collect_from(World *w, const Interaction *ia, const Node *vp, Frame *f)
{
    bool user = ia && ia->moved;
    Bound bound = { vp, world_bound(w, BIND_NAVIGATION),
                    world_bound(w, BIND_BACKGROUND), world_bound(w, BIND_FOG),
                    user ? &ia->camera : NULL, user ? &ia->camera_from : NULL, ia && ia->headlight_flipped };
    if (frame_collect(world_scene(w), &bound, f))
        return true;
    frame_free(f);
    return false;
}

/* The frame from the bound Viewpoint. */
static bool collect(World *w, const Interaction *ia, Frame *f)
{
    return collect_from(w, ia, world_bound(w, BIND_VIEWPOINT), f);
}

/* 6.53: binding a Viewpoint with jump TRUE takes the user to it (the
 * user's pose goes); with jump FALSE the view stays where it is, now
 * moving with the new one. */
static bool follow_binding(Interaction *ia)
{
    const Node *vp = world_bound(ia->w, BIND_VIEWPOINT);
    double bt = vp ? vp->values[F_Viewpoint_bindTime].u.t : 0.0;
    if (vp == ia->vp_seen && bt == ia->vp_bind_time && !ia->replaced)
        return true;
    bool first = !ia->vp_seen && !ia->view_version;
    bool asked = vp && vp == world_jump_requested(ia->w);
    bool jump = !vp || vp->values[F_Viewpoint_jump].u.b || asked || ia->replaced;
    const Node *was = ia->vp_seen;
    if (asked) /* another bind seen first leaves the request for its own */
        world_clear_jump(ia->w);
    ia->replaced = false;
    ia->vp_seen = vp;
    ia->vp_bind_time = bt;
    ia->view_version++;
    if (jump || first) {
        ia->moved = false;
        return true;
    }
    /* where the viewer was: the Viewpoint bound before, with the user's
     * pose; then the new one's own pose */
    Frame before, after;
    if (!collect_from(ia->w, ia, was, &before))
        return false;
    if (!collect(ia->w, NULL, &after)) {
        frame_free(&before);
        return false;
    }
    ia->camera = before.camera;
    ia->camera_from = after.camera;
    ia->moved = true;
    frame_free(&before);
    frame_free(&after);
    return true;
}

const PickScene *interaction_scene(Interaction *ia)
{
    World *w = ia->w;
    Scene *s = world_scene(w);
    if (!follow_binding(ia))
        return NULL;
    if (ia->have_frame && ia->frame_events == world_events_delivered(w) && ia->frame_view == ia->view_version &&
        ia->frame_nodes == s->node_count && ia->frame_roots == s->statements.count)
        return &ia->scene;
    /* the new frame, its queries made from the last one's where the
     * same, then the last one goes */
    Frame f;
    PickScene ps;
    bool ok = collect(w, ia, &f);
    if (ok && !pick_prepare(&ps, &ia->cache, &f, ia->have_frame ? &ia->scene : NULL)) {
        pick_scene_free(&ps);
        frame_free(&f);
        ok = false;
    }
    pick_scene_free(&ia->scene);
    frame_free(&ia->frame);
    ia->have_frame = false;
    if (!ok)
        return NULL;
    ia->frame = f;
    ia->scene = ps;
    ia->scene.frame = &ia->frame;
    ia->last_camera = ia->frame.camera;
    ia->have_frame = true;
    ia->frame_events = world_events_delivered(w);
    ia->frame_view = ia->view_version;
    ia->frame_nodes = s->node_count;
    ia->frame_roots = s->statements.count;
    return &ia->scene;
}

bool interaction_frame(World *w, Frame *f)
{
    Interaction *ia = interaction_of(w);
    if (ia && !follow_binding(ia))
        return false;
    return collect(w, ia, f);
}

bool interaction_headlight(World *w)
{
    Frame f;
    if (!interaction_frame(w, &f))
        return true;
    bool on = f.headlight;
    frame_free(&f);
    return on;
}

/* The viewer's new pose, eye -> world, kept with the Viewpoint's own
 * pose now. */
static void set_camera(Interaction *ia, const Mat4 *camera)
{
    viewpoint_pose(ia->frame.viewpoint, &ia->frame.viewpoint_model, &ia->camera_from);
    ia->camera = *camera;
    ia->moved = true;
    ia->last_camera = *camera;
    ia->view_version++;
}

/* 6.29: the navigation type, the first one supported in the list; ANY
 * alone (or none known) walks. */
typedef enum { NAV_WALK, NAV_FLY, NAV_EXAMINE, NAV_NONE } NavType;

static NavType nav_type(const Node *nav)
{
    if (!nav)
        return NAV_WALK;
    const Value *t = &nav->values[F_NavigationInfo_type];
    char *const *names = t->u.mf.data;
    for (size_t k = 0; k < t->u.mf.count; k++) {
        if (strcmp(names[k], "WALK") == 0 || strcmp(names[k], "ANY") == 0)
            return NAV_WALK;
        if (strcmp(names[k], "FLY") == 0)
            return NAV_FLY;
        if (strcmp(names[k], "EXAMINE") == 0)
            return NAV_EXAMINE;
        if (strcmp(names[k], "NONE") == 0)
            return NAV_NONE;
    }
    return NAV_WALK;
}

/* Up is the Viewpoint's coordinate system's +Y (6.29: gravity is along
 * its -Y), in world coordinates. */
static void up_vector(const Frame *f, double up[3])
{
    double y[3] = { 0, 1, 0 };
    mat4_vector(&f->viewpoint_model, y, up);
    double l = sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
    for (int k = 0; k < 3; k++)
        up[k] = l > 0.0 ? up[k] / l : y[k];
}

/* The camera moved to `to`, its orientation kept. */
static void camera_at(const Mat4 *camera, const double to[3], Mat4 *out)
{
    *out = *camera;
    out->m[12] = to[0];
    out->m[13] = to[1];
    out->m[14] = to[2];
}

/* A straight move toward `to`, stopped short of collidable geometry
 * (avatarSize[0], 6.29): the Collision groups around what it met send
 * collideTime, the innermost first (6.8: "this behaviour is recursive";
 * issue 10 names only the innermost, the spec all of them). */
static void move_to(Interaction *ia, const double to[3], bool walking)
{
    const PickScene *ps = interaction_scene(ia);
    if (!ps)
        return;
    const Frame *f = &ia->frame;
    double from[3] = { f->eye[0], f->eye[1], f->eye[2] }, at[3], r = viewer_avatar(f, 0);
    size_t item = 0;
    double s = pick_sweep(ps, from, to, r, &item);
    double drop = viewer_avatar(f, 1) - viewer_avatar(f, 2) - r;
    if (walking && drop > 0.0) {
        /* 6.29: what is higher than avatarSize[2] stops a walk too: the
         * avatar swept again just above that height */
        double up[3], lf[3], lt[3];
        size_t low_item = 0;
        up_vector(f, up);
        for (int k = 0; k < 3; k++) {
            lf[k] = from[k] - up[k] * drop;
            lt[k] = to[k] - up[k] * drop;
        }
        double low = pick_sweep(ps, lf, lt, r, &low_item);
        if (low < s) {
            s = low;
            item = low_item;
        }
    }
    double k = s < 1.0 ? (s > 0.0 ? s : 0.0) : 1.0;
    for (int j = 0; j < 3; j++)
        at[j] = from[j] + (to[j] - from[j]) * k;
    size_t c = s <= 1.0 ? ps->items[item].collision : 0;
    /* the chain, before the events may make the frame again */
    const Node *chain[64];
    size_t n = 0;
    for (; c && n < 64; c = f->collisions[c - 1].parent)
        chain[n++] = f->collisions[c - 1].node;
    Mat4 cam;
    camera_at(&f->camera, at, &cam);
    set_camera(ia, &cam);
    for (size_t k = 0; k < n; k++)
        send_time(ia->w, (Node *)chain[k], F_Collision_collideTime, world_now(ia->w));
}

/* 6.29 WALK: the viewer's feet follow the ground below (gravity), up
 * steps no higher than avatarSize[2]. */
static void follow_terrain(Interaction *ia)
{
    const PickScene *ps = interaction_scene(ia);
    if (!ps)
        return;
    const Frame *f = &ia->frame;
    double up[3], height = viewer_avatar(f, 1), step = viewer_avatar(f, 2);
    up_vector(f, up);
    double o[3], down[3] = { -up[0], -up[1], -up[2] };
    for (int k = 0; k < 3; k++)
        o[k] = f->eye[k] - up[k] * (height - step);
    PickHit hit;
    if (!pick_ray(ps, o, down, INFINITY, true, &hit))
        return; /* nothing below: the viewer stays */
    double at[3];
    for (int k = 0; k < 3; k++)
        at[k] = hit.point[k] + up[k] * height;
    Mat4 cam;
    camera_at(&f->camera, at, &cam);
    set_camera(ia, &cam);
}

/* The rotation of the camera by angle about the axis through point p. */
static void turn_camera(const Mat4 *camera, const double p[3], const double axis[3], double angle, Mat4 *out)
{
    Mat4 r;
    mat4_identity(&r);
    mat4_translate(&r, p[0], p[1], p[2]);
    mat4_rotate(&r, axis[0], axis[1], axis[2], angle);
    mat4_translate(&r, -p[0], -p[1], -p[2]);
    mat4_mul(&r, camera, out);
}

/* EXAMINE turns about the centre of what is drawn. */
static void examine_centre(Interaction *ia, double c[3])
{
    const PickScene *ps = &ia->scene;
    for (int k = 0; k < 3; k++)
        c[k] = ps->box[k] <= ps->box[3 + k] ? (ps->box[k] + ps->box[3 + k]) / 2.0 : 0.0;
}

/* Forward (+1) or back (-1) by one key's step. */
static void step_forward(Interaction *ia, double sign)
{
    const Frame *f = &ia->frame;
    NavType type = nav_type(f->navigation);
    double d = viewer_speed(f) * KEY_SECONDS * sign;
    double fwd[3] = { -f->camera.m[8], -f->camera.m[9], -f->camera.m[10] }, up[3], to[3];
    up_vector(f, up);
    if (type == NAV_EXAMINE) {
        double c[3];
        examine_centre(ia, c);
        for (int k = 0; k < 3; k++)
            fwd[k] = c[k] - f->eye[k];
    }
    if (type == NAV_WALK) { /* along the ground */
        double dot = fwd[0] * up[0] + fwd[1] * up[1] + fwd[2] * up[2];
        for (int k = 0; k < 3; k++)
            fwd[k] -= dot * up[k];
    }
    double l = sqrt(fwd[0] * fwd[0] + fwd[1] * fwd[1] + fwd[2] * fwd[2]);
    if (l < 1e-12)
        return;
    for (int k = 0; k < 3; k++)
        to[k] = f->eye[k] + fwd[k] / l * d;
    if (type == NAV_EXAMINE) {
        Mat4 cam;
        camera_at(&f->camera, to, &cam);
        set_camera(ia, &cam);
        return;
    }
    move_to(ia, to, type == NAV_WALK);
    if (type == NAV_WALK)
        follow_terrain(ia);
}

static void turn(Interaction *ia, double angle)
{
    const Frame *f = &ia->frame;
    double up[3], c[3] = { f->eye[0], f->eye[1], f->eye[2] };
    up_vector(f, up);
    if (nav_type(f->navigation) == NAV_EXAMINE) {
        examine_centre(ia, c);
        angle = -angle; /* the world turns the other way */
    }
    Mat4 cam;
    turn_camera(&f->camera, c, up, angle, &cam);
    set_camera(ia, &cam);
}

/* PageUp / PageDown: the Viewpoints with a description, in file order. */
static void next_viewpoint(Interaction *ia, int dir)
{
    Scene *s = world_scene(ia->w);
    const Node *bound = world_bound(ia->w, BIND_VIEWPOINT);
    Node **list = malloc((s->node_count + 1) * sizeof *list);
    size_t n = 0, at = SIZE_MAX;
    if (!list)
        return;
    for (size_t k = 0; k < s->node_count; k++) {
        Node *v = s->nodes[k];
        if (v && !v->is_template && v->type->standard == STANDARD_Viewpoint &&
            v->values[F_Viewpoint_description].u.s[0]) {
            if (v == bound)
                at = n;
            list[n++] = v;
        }
    }
    if (n) {
        size_t next = at == SIZE_MAX ? (dir > 0 ? 0 : n - 1) : (at + n + (size_t)(dir > 0 ? 1 : n - 1)) % n;
        Value on = { .type = VT_SFBool, .u.b = true };
        world_send(ia->w, list[next], F_Viewpoint_set_bind, &on, world_now(ia->w));
        world_request_jump(ia->w, list[next]);
    }
    free(list);
}

static void key(Interaction *ia, const char *name)
{
    NavType type = nav_type(ia->frame.navigation);
    bool moves = type != NAV_NONE;
    if (strcmp(name, "Up") == 0 || strcmp(name, "W") == 0) {
        if (moves)
            step_forward(ia, 1.0);
    } else if (strcmp(name, "Down") == 0 || strcmp(name, "S") == 0) {
        if (moves)
            step_forward(ia, -1.0);
    } else if (strcmp(name, "Left") == 0 || strcmp(name, "A") == 0) {
        if (moves)
            turn(ia, KEY_TURN);
    } else if (strcmp(name, "Right") == 0 || strcmp(name, "D") == 0) {
        if (moves)
            turn(ia, -KEY_TURN);
    } else if (strcmp(name, "PageUp") == 0) {
        next_viewpoint(ia, -1);
    } else if (strcmp(name, "PageDown") == 0) {
        next_viewpoint(ia, 1);
    } else if (strcmp(name, "Home") == 0) {
        ia->moved = false;
        ia->view_version++;
    } else if (strcmp(name, "H") == 0) {
        ia->headlight_flipped = !ia->headlight_flipped;
        ia->view_version++;
    }
}

/* ---- input ---- */

static void run_input(World *w, void *arg)
{
    Queued *q = arg;
    Interaction *ia = q->ia;
    Input in = q->in;
    for (size_t k = 0; k < ia->nqueued; k++)
        if (ia->queued[k] == q) {
            memmove(&ia->queued[k], &ia->queued[k + 1], (ia->nqueued - k - 1) * sizeof *ia->queued);
            ia->nqueued--;
            break;
        }
    free(q);
    (void)w;
    if (!interaction_scene(ia))
        return;
    switch (in.kind) {
    case INPUT_POINTER:
        ia->px = in.v[0];
        ia->py = in.v[1];
        pointer_moved(ia);
        break;
    case INPUT_PRESS:
        if (!ia->pressed) {
            ia->pressed = true;
            pointer_pressed(ia);
        }
        break;
    case INPUT_RELEASE:
        if (ia->pressed) {
            ia->pressed = false;
            pointer_released(ia);
        }
        break;
    case INPUT_VIEW: {
        Mat4 cam;
        mat4_identity(&cam);
        mat4_translate(&cam, in.v[0], in.v[1], in.v[2]);
        mat4_rotate(&cam, in.v[3], in.v[4], in.v[5], in.v[6]);
        set_camera(ia, &cam);
        break;
    }
    case INPUT_MOVE:
        move_to(ia, in.v, false);
        break;
    case INPUT_KEY:
        key(ia, in.key);
        break;
    }
}

bool interaction_send(World *w, const Input *in, double t)
{
    Interaction *ia = interaction_of(w);
    if (!ia)
        return false;
    Queued *q = malloc(sizeof *q);
    if (!q || !GROW(ia->queued, ia->queued_cap, ia->nqueued + 1, 16)) {
        free(q);
        return false;
    }
    q->ia = ia;
    q->in = *in;
    if (!world_send_call(w, t, run_input, q)) {
        free(q);
        return false;
    }
    ia->queued[ia->nqueued++] = q;
    return true;
}

/* ---- for the player ---- */

bool interaction_sensor_active(World *w)
{
    Interaction *ia = interaction_of(w);
    return ia && ia->nactive > 0;
}

const char *interaction_status(World *w)
{
    Interaction *ia = interaction_of(w);
    return ia ? ia->status : NULL;
}

const char *interaction_viewpoint_description(World *w)
{
    const Node *vp = world_bound(w, BIND_VIEWPOINT);
    return vp ? vp->values[F_Viewpoint_description].u.s : "";
}

bool interaction_drag_input(World *w, double x0, double y0, double x1, double y1, Input *out)
{
    Interaction *ia = interaction_of(w);
    if (!ia || !interaction_scene(ia))
        return false;
    const Frame *f = &ia->frame;
    NavType type = nav_type(f->navigation);
    if (type == NAV_NONE)
        return false;
    double dx = (x1 - x0) / ia->width, dy = (y1 - y0) / ia->height;
    memset(out, 0, sizeof *out);
    if (type != NAV_EXAMINE && fabs(dy) > fabs(dx)) {
        /* forward and back: as far as speed goes in a second for the
         * whole height of the window */
        double d = -dy * viewer_speed(f) * 10.0, fwd[3] = { -f->camera.m[8], -f->camera.m[9], -f->camera.m[10] };
        if (type == NAV_WALK) { /* along the ground */
            double up[3];
            up_vector(f, up);
            double dot = fwd[0] * up[0] + fwd[1] * up[1] + fwd[2] * up[2];
            for (int k = 0; k < 3; k++)
                fwd[k] -= dot * up[k];
        }
        double l = sqrt(fwd[0] * fwd[0] + fwd[1] * fwd[1] + fwd[2] * fwd[2]);
        if (l < 1e-12)
            return false;
        out->kind = INPUT_MOVE;
        for (int k = 0; k < 3; k++)
            out->v[k] = f->eye[k] + fwd[k] / l * d;
        return true;
    }
    double up[3], c[3] = { f->eye[0], f->eye[1], f->eye[2] };
    up_vector(f, up);
    Mat4 cam = f->camera;
    if (type == NAV_EXAMINE) {
        /* a drag across the window turns the world half round */
        examine_centre(ia, c);
        turn_camera(&cam, c, up, -dx * MESH_PI, &cam);
        double right[3] = { cam.m[0], cam.m[1], cam.m[2] };
        turn_camera(&cam, c, right, -dy * MESH_PI, &cam);
    } else {
        turn_camera(&cam, c, up, -dx * MESH_PI, &cam);
    }
    out->kind = INPUT_VIEW;
    float rot[4];
    rotation_of_matrix(&cam, rot);
    for (int k = 0; k < 3; k++)
        out->v[k] = cam.m[12 + k];
    for (int k = 0; k < 4; k++)
        out->v[3 + k] = rot[k];
    return true;
}
