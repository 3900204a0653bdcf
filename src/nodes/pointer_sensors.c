/* The pointing-device sensors (4.6.7.3-4.6.7.5): TouchSensor (6.51),
 * PlaneSensor (6.34), SphereSensor (6.44), CylinderSensor (6.15) and
 * Anchor (6.2) as a sensor.
 *
 * Rules the spec leaves open, fixed here (issue 10): hit events are sent
 * when the point under the pointer changes, entering included, never on
 * press or release; a drag sensor sends only isActive on press, then
 * trackPoint_changed and its value on every pointer move while active;
 * on release isActive FALSE, then touchTime (a TouchSensor still over
 * its geometry) or offset_changed (autoOffset TRUE). An Anchor follows
 * its URL when the button is released over it. Over-state changes only
 * when the pointer moves (6.51: not when geometry moves under it). */
#include "interaction_internal.h"
#include "../core/alloc.h"

#include "../events/bindable.h"
#include "anchor.h"
#include "behaviours.h"
#include "catalog.h"
#include "viewer.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static bool is_type(const Node *n, StandardNode t) { return n->type->standard == (int)t; }

/* What the bearing meets now: the hit, and the sensors it reaches. */
/* The sensors are a copy: events run cascades, which may change what
 * the interaction holds (never the frame, but nothing relies on it). */
typedef struct {
    bool hit;
    PickHit h;
    SensorItem *sensors;
    size_t nsensors;
    double origin[3], dir[3];
} Pointing;

/* A sensor still listens: it may have been disabled by an event sent
 * since the pointer was looked at (an Anchor always does). */
static bool enabled(const Node *n)
{
    int f = n->type->well_known[WF_enabled];
    return f < 0 || n->values[f].u.b;
}

static void point(Interaction *ia, Pointing *p)
{
    memset(p, 0, sizeof *p);
    const PickScene *ps = &ia->scene;
    const Frame *f = &ia->frame;
    viewer_bearing(f, ia->width, ia->height, ia->px, ia->py, p->origin, p->dir);
    /* a pointer outside the image points at nothing */
    if (!(ia->px >= 0 && ia->py >= 0 && ia->px <= ia->width && ia->py <= ia->height))
        return;
    /* what is drawn: between the near plane and visibilityLimit (6.29),
     * planes square to the view, so farther off-centre */
    double ahead = -(p->dir[0] * f->camera.m[8] + p->dir[1] * f->camera.m[9] + p->dir[2] * f->camera.m[10]);
    if (!(ahead > 0.0))
        return;
    double near = viewer_near(f) / ahead, limit = viewer_visibility_limit(f);
    double far = limit > 0.0 ? limit / ahead : INFINITY, o[3];
    for (int k = 0; k < 3; k++)
        o[k] = p->origin[k] + near * p->dir[k];
    if (!pick_ray(ps, o, p->dir, far - near, false, &p->h))
        return;
    p->h.t += near;
    p->hit = true;
    const DrawItem *d = &f->items[p->h.item];
    if (d->sensor_count && (p->sensors = malloc(d->sensor_count * sizeof *p->sensors))) {
        memcpy(p->sensors, f->sensors + d->sensor_first, d->sensor_count * sizeof *p->sensors);
        p->nsensors = d->sensor_count;
    }
}

static void pointing_free(Pointing *p) { free(p->sensors); }

static OverSensor *over_entry(Interaction *ia, const Node *n)
{
    for (size_t k = 0; k < ia->nover; k++)
        if (ia->over[k].node == n)
            return &ia->over[k];
    return NULL;
}

static void over_remove(Interaction *ia, const Node *n)
{
    OverSensor *o = over_entry(ia, n);
    if (o)
        *o = ia->over[--ia->nover];
}

static ActiveSensor *active_entry(Interaction *ia, const Node *n)
{
    for (size_t k = 0; k < ia->nactive; k++)
        if (ia->active[k].node == n)
            return &ia->active[k];
    return NULL;
}

/* The first place of `node` among the sensors reached, or NULL. */
static const SensorItem *reached(const Pointing *p, const Node *node)
{
    for (size_t k = 0; k < p->nsensors; k++)
        if (p->sensors[k].node == node)
            return &p->sensors[k];
    return NULL;
}

static void to_local(const Mat4 *model, const double world[3], double local[3])
{
    Mat4 inv;
    if (mat4_invert(model, &inv))
        mat4_point(&inv, world, local);
    else
        memcpy(local, world, 3 * sizeof *local);
}

/* hitPoint, hitNormal and hitTexCoord of a TouchSensor, in its
 * coordinate system, when the point differs from the last one sent. */
static void send_hit(Interaction *ia, Node *n, const SensorItem *si, const Pointing *p)
{
    double lp[3], ln[3];
    to_local(&si->model, p->h.point, lp);
    viewer_clean(lp, 3);
    OverSensor *o = over_entry(ia, n);
    if (!o || (o->has_point && lp[0] == o->point[0] && lp[1] == o->point[1] && lp[2] == o->point[2]))
        return;
    memcpy(o->point, lp, sizeof lp);
    o->has_point = true;
    /* normals go by the inverse transpose of world -> local: the
     * transpose of the model matrix */
    const double *m = si->model.m;
    for (int k = 0; k < 3; k++)
        ln[k] = m[k * 4 + 0] * p->h.normal[0] + m[k * 4 + 1] * p->h.normal[1] + m[k * 4 + 2] * p->h.normal[2];
    double l = sqrt(ln[0] * ln[0] + ln[1] * ln[1] + ln[2] * ln[2]);
    for (int k = 0; k < 3; k++)
        ln[k] = l > 0.0 ? ln[k] / l : 0.0;
    World *w = ia->w;
    send_vec3(w, n, F_TouchSensor_hitPoint_changed, lp);
    if (enabled(n))
        send_vec3(w, n, F_TouchSensor_hitNormal_changed, ln);
    Value tc = { .type = VT_SFVec2f, .u.v = { (float)p->h.texcoord[0], (float)p->h.texcoord[1], 0, 0 } };
    if (enabled(n))
        world_send_out(w, n, F_TouchSensor_hitTexCoord_changed, &tc);
}

static void set_status(Interaction *ia, const Node *anchor)
{
    ia->anchor = anchor;
    free(ia->status);
    ia->status = NULL;
    if (!anchor)
        return;
    const char *d = anchor->values[F_Anchor_description].u.s;
    const Value *url = &anchor->values[F_Anchor_url];
    if (!d[0] && url->u.mf.count)
        d = ((char *const *)url->u.mf.data)[0];
    ia->status = str_dup(d);
}

/* The TouchSensors (and Anchors) the pointer is over: isOver as it
 * changes (6.51), then the hit events of those over. Entries are looked
 * up by node after every event sent: its cascade may have disabled a
 * sensor (sensor_event_in takes it out). */
static void update_over(Interaction *ia, const Pointing *p)
{
    World *w = ia->w;
    /* the ones left, from a copy: each isOver FALSE may change the list */
    size_t count = ia->nover;
    Node **was = malloc((count ? count : 1) * sizeof *was);
    if (!was)
        return;
    for (size_t k = 0; k < count; k++)
        was[k] = ia->over[k].node;
    for (size_t k = 0; k < count; k++) {
        Node *n = was[k];
        if (reached(p, n) || !over_entry(ia, n))
            continue;
        over_remove(ia, n);
        if (is_type(n, STANDARD_TouchSensor))
            send_bool(w, n, F_TouchSensor_isOver, false);
    }
    free(was);
    const Node *anchor = NULL;
    for (size_t k = 0; k < p->nsensors; k++) {
        const SensorItem *si = &p->sensors[k];
        Node *n = (Node *)si->node;
        bool touch = is_type(n, STANDARD_TouchSensor);
        if ((!touch && !is_type(n, STANDARD_Anchor)) || !enabled(n))
            continue;
        if (reached(p, n) != si)
            continue; /* a DEF/USE'd sensor twice at one level: once */
        if (!anchor && !touch)
            anchor = n;
        if (!over_entry(ia, n)) {
            if (!GROW(ia->over, ia->over_cap, ia->nover + 1, 8))
                continue;
            ia->over[ia->nover++] = (OverSensor){ n, { 0, 0, 0 }, false };
            if (touch)
                send_bool(w, n, F_TouchSensor_isOver, true);
        }
        if (touch && enabled(n))
            send_hit(ia, n, si, p);
    }
    if (anchor != ia->anchor)
        set_status(ia, anchor);
}

/* ---- drag sensors ---- */

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* The bearing in the sensor's coordinates at activation. */
static void local_bearing(const ActiveSensor *a, const Pointing *p, double o[3], double d[3])
{
    mat4_point(&a->inverse, p->origin, o);
    mat4_vector(&a->inverse, p->dir, d);
}

/* The point of the ray o + t d nearest the line through the origin along
 * axis (unit), or on it; t >= 0. */
static double closest_t(const double o[3], const double d[3])
{
    double dd = dot3(d, d);
    double t = dd > 0.0 ? -dot3(o, d) / dd : 0.0;
    return t > 0.0 ? t : 0.0;
}

static bool plane_track(const ActiveSensor *a, const double o[3], const double d[3], int axis, double track[3])
{
    /* the bearing runs along the plane: within what single-precision
     * rotations can tell apart */
    if (fabs(d[axis]) < 1e-6 * sqrt(dot3(d, d)))
        return false;
    double t = (a->hit[axis] - o[axis]) / d[axis];
    if (t < 0.0)
        return false; /* the plane is behind the viewer */
    for (int k = 0; k < 3; k++)
        track[k] = o[k] + t * d[k];
    track[axis] = a->hit[axis];
    return true;
}

/* A drag sensor's two events, a its state (a copy): kept first, as the
 * events' cascades may disable the sensor (then no value follows). */
static void drag_send(Interaction *ia, const ActiveSensor *a, int track_field, const double track[3], int value_field,
                      const Value *v)
{
    ActiveSensor *entry = active_entry(ia, a->node);
    if (!entry)
        return;
    *entry = *a;
    send_vec3(ia->w, a->node, track_field, track);
    if (enabled(a->node) && active_entry(ia, a->node))
        world_send_out(ia->w, a->node, value_field, v);
}

static void drag_plane(Interaction *ia, ActiveSensor *a, const Pointing *p)
{
    double o[3], d[3], track[3];
    local_bearing(a, p, o, d);
    if (!plane_track(a, o, d, 2, track))
        return;
    Node *n = a->node;
    const float *off = n->values[F_PlaneSensor_offset].u.v;
    const float *lo = n->values[F_PlaneSensor_minPosition].u.v, *hi = n->values[F_PlaneSensor_maxPosition].u.v;
    double t[3];
    for (int k = 0; k < 3; k++)
        t[k] = track[k] - a->hit[k] + off[k];
    /* 6.34: clamped where min <= max (min == max: a line sensor) */
    for (int k = 0; k < 2; k++)
        if (lo[k] <= hi[k])
            t[k] = t[k] < lo[k] ? lo[k] : t[k] > hi[k] ? hi[k] : t[k];
    viewer_clean(t, 3);
    Value v = { .type = VT_SFVec3f, .u.v = { (float)t[0], (float)t[1], (float)t[2], 0 } };
    a->last = v;
    a->has_last = true;
    drag_send(ia, a, F_PlaneSensor_trackPoint_changed, track, F_PlaneSensor_translation_changed, &v);
}

/* Quaternions (w, x, y, z) for composing rotations. */
static void quat_of(const double axis[3], double angle, double q[4])
{
    double l = sqrt(dot3(axis, axis));
    double s = l > 0.0 ? sin(angle / 2.0) / l : 0.0;
    q[0] = l > 0.0 ? cos(angle / 2.0) : 1.0;
    for (int k = 0; k < 3; k++)
        q[1 + k] = axis[k] * s;
}

static void quat_mul(const double a[4], const double b[4], double out[4])
{
    double r[4] = { a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0] };
    memcpy(out, r, sizeof r);
}

static void rotation_value(const double q[4], Value *v)
{
    v->type = VT_SFRotation;
    double s = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (s < 1e-12) {
        v->u.v[0] = 0, v->u.v[1] = 0, v->u.v[2] = 1, v->u.v[3] = 0;
        return;
    }
    double w = q[0] < -1.0 ? -1.0 : q[0] > 1.0 ? 1.0 : q[0];
    for (int k = 0; k < 3; k++)
        v->u.v[k] = (float)(q[1 + k] / s);
    v->u.v[3] = (float)(2.0 * atan2(s, w));
}

static void drag_sphere(Interaction *ia, ActiveSensor *a, const Pointing *p)
{
    double o[3], d[3], track[3];
    local_bearing(a, p, o, d);
    double r = a->radius, dd = dot3(d, d), b = dot3(o, d), c = dot3(o, o) - r * r;
    double disc = b * b - dd * c;
    if (disc >= 0.0 && dd > 0.0) {
        double t = (-b - sqrt(disc)) / dd;
        if (t < 0.0)
            t = (-b + sqrt(disc)) / dd;
        for (int k = 0; k < 3; k++)
            track[k] = o[k] + t * d[k];
    } else {
        /* off the sphere: the nearest point of the bearing, on it */
        double t = closest_t(o, d), q[3];
        for (int k = 0; k < 3; k++)
            q[k] = o[k] + t * d[k];
        double l = sqrt(dot3(q, q));
        if (l < 1e-12)
            return;
        for (int k = 0; k < 3; k++)
            track[k] = q[k] / l * r;
    }
    /* the rotation taking the first point to this one, after offset */
    double axis[3] = { a->hit[1] * track[2] - a->hit[2] * track[1], a->hit[2] * track[0] - a->hit[0] * track[2],
                       a->hit[0] * track[1] - a->hit[1] * track[0] };
    double cosang = dot3(a->hit, track) / (sqrt(dot3(a->hit, a->hit)) * sqrt(dot3(track, track)));
    double angle = acos(cosang < -1.0 ? -1.0 : cosang > 1.0 ? 1.0 : cosang);
    Node *n = a->node;
    const float *off = n->values[F_SphereSensor_offset].u.v;
    double qd[4], qo[4], q[4], oa[3] = { off[0], off[1], off[2] };
    quat_of(axis, sqrt(dot3(axis, axis)) > 1e-12 ? angle : 0.0, qd);
    quat_of(oa, off[3], qo);
    quat_mul(qd, qo, q);
    Value v;
    rotation_value(q, &v);
    a->last = v;
    a->has_last = true;
    drag_send(ia, a, F_SphereSensor_trackPoint_changed, track, F_SphereSensor_rotation_changed, &v);
}

/* The right-handed angle about +Y from (a.x, a.z) to (b.x, b.z). */
static double angle_about_y(const double a[3], const double b[3])
{
    return atan2(a[2] * b[0] - a[0] * b[2], a[0] * b[0] + a[2] * b[2]);
}

static void drag_cylinder(Interaction *ia, ActiveSensor *a, const Pointing *p)
{
    double o[3], d[3], track[3];
    local_bearing(a, p, o, d);
    if (a->disk) {
        if (!plane_track(a, o, d, 1, track))
            return;
    } else {
        /* the invisible cylinder x^2 + z^2 = r^2 */
        double r = a->radius, qa = d[0] * d[0] + d[2] * d[2], qb = o[0] * d[0] + o[2] * d[2];
        double qc = o[0] * o[0] + o[2] * o[2] - r * r, disc = qb * qb - qa * qc;
        if (qa > 1e-12 && disc >= 0.0) {
            double t = (-qb - sqrt(disc)) / qa;
            if (t < 0.0)
                t = (-qb + sqrt(disc)) / qa;
            for (int k = 0; k < 3; k++)
                track[k] = o[k] + t * d[k];
        } else {
            /* off the cylinder: the bearing's nearest point to the axis,
             * out to the cylinder */
            double t = qa > 1e-12 ? -qb / qa : 0.0;
            if (t < 0.0)
                t = 0.0;
            for (int k = 0; k < 3; k++)
                track[k] = o[k] + t * d[k];
            double l = sqrt(track[0] * track[0] + track[2] * track[2]);
            if (l < 1e-12)
                return;
            track[0] *= r / l;
            track[2] *= r / l;
        }
    }
    double raw = angle_about_y(a->hit, track), delta = raw - a->last_raw;
    /* unwrapped, so that a drag round and round keeps adding */
    while (delta > MESH_PI)
        delta -= 2.0 * MESH_PI;
    while (delta < -MESH_PI)
        delta += 2.0 * MESH_PI;
    a->angle += delta;
    a->last_raw = raw;
    Node *n = a->node;
    double value = a->angle + n->values[F_CylinderSensor_offset].u.f;
    double lo = n->values[F_CylinderSensor_minAngle].u.f, hi = n->values[F_CylinderSensor_maxAngle].u.f;
    if (lo <= hi) /* 6.15: clamped unless min > max */
        value = value < lo ? lo : value > hi ? hi : value;
    Value v = { .type = VT_SFRotation, .u.v = { 0, 1, 0, (float)value } };
    a->last = v;
    a->has_last = true;
    drag_send(ia, a, F_CylinderSensor_trackPoint_changed, track, F_CylinderSensor_rotation_changed, &v);
}

/* ---- the pointer ---- */

static void drag(Interaction *ia, const Pointing *p)
{
    World *w = ia->w;
    /* the active sensors as they are now, each looked up again in turn:
     * the events of one may disable another */
    size_t count = ia->nactive;
    Node **nodes = malloc(count * sizeof *nodes);
    if (!nodes)
        return;
    for (size_t k = 0; k < count; k++)
        nodes[k] = ia->active[k].node;
    for (size_t k = 0; k < count; k++) {
        Node *n = nodes[k];
        ActiveSensor *entry = active_entry(ia, n);
        if (!entry || !enabled(n))
            continue;
        ActiveSensor a = *entry;
        if (is_type(n, STANDARD_TouchSensor)) {
            /* 6.51: isOver still follows the pointer while active */
            const SensorItem *si = reached(p, n);
            if (si && !over_entry(ia, n) && GROW(ia->over, ia->over_cap, ia->nover + 1, 8))
                ia->over[ia->nover++] = (OverSensor){ n, { 0, 0, 0 }, false };
            else if (!si)
                over_remove(ia, n);
            if ((si != NULL) != a.over) {
                entry->over = si != NULL;
                send_bool(w, n, F_TouchSensor_isOver, si != NULL);
            }
            if (si && enabled(n))
                send_hit(ia, n, si, p);
        } else if (is_type(n, STANDARD_PlaneSensor)) {
            drag_plane(ia, &a, p);
        } else if (is_type(n, STANDARD_SphereSensor)) {
            drag_sphere(ia, &a, p);
        } else if (is_type(n, STANDARD_CylinderSensor)) {
            drag_cylinder(ia, &a, p);
        }
    }
    free(nodes);
}

void pointer_moved(Interaction *ia)
{
    Pointing p;
    point(ia, &p);
    if (ia->nactive)
        drag(ia, &p); /* an active sensor has the pointer (4.6.7.4) */
    else
        update_over(ia, &p);
    pointing_free(&p);
}

static int value_field(const Node *n)
{
    return is_type(n, STANDARD_PlaneSensor) ? F_PlaneSensor_isActive
         : is_type(n, STANDARD_SphereSensor) ? F_SphereSensor_isActive
         : is_type(n, STANDARD_CylinderSensor) ? F_CylinderSensor_isActive
         : is_type(n, STANDARD_TouchSensor) ? F_TouchSensor_isActive : -1;
}

void pointer_pressed(Interaction *ia)
{
    Pointing p;
    point(ia, &p);
    if (!p.hit)
        return;
    /* 4.6.7.3: the lowest enabled sensors, all of them */
    for (size_t k = 0; k < p.nsensors; k++) {
        const SensorItem *si = &p.sensors[k];
        /* one disabled by an event of another pressed now stays out */
        if (reached(&p, si->node) != si || !enabled(si->node) || active_entry(ia, si->node))
            continue;
        if (!GROW(ia->active, ia->active_cap, ia->nactive + 1, 8))
            break;
        ActiveSensor *a = &ia->active[ia->nactive++];
        memset(a, 0, sizeof *a);
        a->node = (Node *)si->node;
        a->model = si->model;
        if (!mat4_invert(&si->model, &a->inverse)) {
            ia->nactive--;
            continue;
        }
        mat4_point(&a->inverse, p.h.point, a->hit);
        a->over = over_entry(ia, a->node) != NULL; /* isOver TRUE was sent */
        if (is_type(a->node, STANDARD_SphereSensor)) {
            a->radius = sqrt(dot3(a->hit, a->hit));
        } else if (is_type(a->node, STANDARD_CylinderSensor)) {
            /* 6.15: the acute angle between the bearing and local Y */
            double o[3], d[3];
            local_bearing(a, &p, o, d);
            double l = sqrt(dot3(d, d));
            double ang = acos(l > 0.0 ? fmin(1.0, fabs(d[1]) / l) : 1.0);
            a->disk = ang < a->node->values[F_CylinderSensor_diskAngle].u.f;
            a->radius = sqrt(a->hit[0] * a->hit[0] + a->hit[2] * a->hit[2]);
        }
        int f = value_field(a->node);
        if (f >= 0)
            send_bool(ia->w, a->node, f, true);
    }
    pointing_free(&p);
}

void pointer_released(Interaction *ia)
{
    Pointing p;
    point(ia, &p);
    World *w = ia->w;
    /* the list may change as events run (enabled FALSE): take it */
    ActiveSensor *active = ia->active;
    size_t n = ia->nactive;
    ia->active = NULL;
    ia->nactive = ia->active_cap = 0;
    const Node *follow = NULL;
    for (size_t k = 0; k < n; k++) {
        ActiveSensor *a = &active[k];
        Node *s = a->node;
        int f = value_field(s);
        if (f >= 0)
            send_bool(w, s, f, false);
        if (!enabled(s))
            continue; /* an earlier event of this release disabled it */
        if (is_type(s, STANDARD_TouchSensor) && reached(&p, s)) {
            send_time(w, s, F_TouchSensor_touchTime, world_now(w));
        } else if (is_type(s, STANDARD_Anchor)) {
            if (reached(&p, s) && !follow)
                follow = s;
        } else if (a->has_last && f >= 0) {
            int auto_offset = node_type_field(s->type, "autoOffset"), offset = node_type_field(s->type, "offset");
            Value last = a->last;
            if (is_type(s, STANDARD_CylinderSensor)) /* its offset is the angle */
                last = (Value){ .type = VT_SFFloat, .u.f = a->last.u.v[3] };
            if (auto_offset >= 0 && offset >= 0 && s->values[auto_offset].u.b) /* 4.6.7.4 */
                world_set_field(w, s, offset, &last);
        }
    }
    free(active);
    update_over(ia, &p);
    pointing_free(&p);
    if (follow) {
        const Node *vp = anchor_follow(w, (Node *)follow);
        if (vp)
            world_request_jump(w, vp);
    }
}

void pointer_forget(Interaction *ia, const bool *gone, size_t count)
{
    size_t keep = 0;
    for (size_t k = 0; k < ia->nactive; k++)
        if (!(ia->active[k].node->id < count && gone[ia->active[k].node->id]))
            ia->active[keep++] = ia->active[k];
    ia->nactive = keep;
    keep = 0;
    for (size_t k = 0; k < ia->nover; k++)
        if (!(ia->over[k].node->id < count && gone[ia->over[k].node->id]))
            ia->over[keep++] = ia->over[k];
    ia->nover = keep;
    if (ia->anchor && ia->anchor->id < count && gone[ia->anchor->id])
        set_status(ia, NULL);
}

void pointer_free(Interaction *ia)
{
    free(ia->active);
    free(ia->over);
}

/* enabled FALSE while active deactivates the sensor: isActive FALSE
 * (6.15, 6.34, 6.44; a TouchSensor stops tracking, 6.51). */
static bool sensor_event_in(World *w, Node *n, int field, const Value *v)
{
    if (field != n->type->well_known[WF_enabled] || v->u.b)
        return false;
    world_set_field(w, n, field, v);
    Interaction *ia = interaction_of(w);
    for (size_t k = 0; ia && k < ia->nactive; k++)
        if (ia->active[k].node == n) {
            memmove(&ia->active[k], &ia->active[k + 1], (ia->nactive - k - 1) * sizeof *ia->active);
            ia->nactive--;
            send_bool(w, n, value_field(n), false);
            break;
        }
    for (size_t k = 0; ia && k < ia->nover; k++)
        if (ia->over[k].node == n && is_type(n, STANDARD_TouchSensor)) {
            ia->over[k] = ia->over[--ia->nover];
            send_bool(w, n, F_TouchSensor_isOver, false);
            break;
        }
    return true;
}

const NodeBehaviour pointer_sensor_behaviour = { .event_in = sensor_event_in };
