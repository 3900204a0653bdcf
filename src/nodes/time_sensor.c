/* TimeSensor (6.50) and the time-dependent node rules (4.6.9).
 *
 * Sampled at frames. A sensor becomes due when the clock reaches a
 * startTime it was given (by an event, or in the file for a start later
 * than the load), and stays due until it finishes. At load only a looping
 * sensor that is running is due: 4.6.9 makes a node with default values
 * inactive after reading, and a non-looping sensor whose startTime is the
 * load time or earlier counts as finished, as it would in a browser whose
 * clock is far past such times. A startTime at or before `now` that
 * arrives while inactive makes it due at once (4.6.9: active when now >=
 * startTime): TimeSensor.cycleTime or TouchSensor.touchTime routed to
 * set_startTime starts it in the same timestamp. If the cascade that
 * brings it comes after the sensor's own evaluation in this tick, the
 * world evaluates it again at the end of the tick (world_tick_again).
 *
 * An enabled due sensor is active while it is running at `now` (now >=
 * startTime, before a stopTime > startTime, and looping or within the
 * first cycle); enabled FALSE stops it, TRUE lets it run on within its
 * cycle. An active one emits, each as its own cascade and in this order:
 * isActive TRUE (on becoming active), cycleTime (at activation and when a
 * new cycle begins), fraction_changed, time; then isActive FALSE when it
 * stops. Its final fraction_changed and time are evaluated at the end
 * time (the cycle's end or stopTime, whichever is less), not at the tick
 * that found it. */
#include "behaviours.h"

#include "catalog.h"

#include <math.h>
#include <stdlib.h>

typedef struct {
    bool active;
    bool due;           /* startTime reached, not finished (see above) */
    bool start_given;   /* a startTime to wait for (an event, a later one) */
    bool ticked;        /* a tick has happened: last_tick is set */
    double last_tick;
    bool stopped;       /* it stopped at stopped_at (isActive FALSE sent) */
    double stopped_at;
    double cycle_start; /* the beginning of the current cycle */
} TimeSensorState;

static bool ts_init(World *w, Node *n)
{
    TimeSensorState *s = calloc(1, sizeof *s);
    if (!s)
        return false;
    world_set_state(w, n, s);
    return true;
}

static void ts_destroy(World *w, Node *n)
{
    free(world_state(w, n));
    world_set_state(w, n, NULL);
}

static double fv(const Node *n, int k) { return n->values[k].u.t; }

/* 6.50: f = fractionalPart((t - startTime) / cycleInterval), except 1 at
 * the end of a cycle after startTime. */
static float fraction_at(const Node *n, double t)
{
    double start = fv(n, F_TimeSensor_startTime), cycle = fv(n, F_TimeSensor_cycleInterval);
    double temp = (t - start) / cycle;
    double f = temp - floor(temp);
    if (f == 0.0 && t > start)
        f = 1.0;
    return (float)f;
}

static double cycle_begin(const Node *n, double t)
{
    double start = fv(n, F_TimeSensor_startTime), cycle = fv(n, F_TimeSensor_cycleInterval);
    return start + floor((t - start) / cycle) * cycle;
}

static void emit_bool(World *w, Node *n, int field, bool b)
{
    Value v;
    value_init(&v, VT_SFBool);
    v.u.b = b;
    world_send_out(w, n, field, &v);
}

static void emit_time(World *w, Node *n, int field, double t)
{
    Value v;
    value_init(&v, VT_SFTime);
    v.u.t = t;
    world_send_out(w, n, field, &v);
}

static void emit_fraction(World *w, Node *n, float f)
{
    Value v;
    value_init(&v, VT_SFFloat);
    v.u.f = f;
    world_send_out(w, n, F_TimeSensor_fraction_changed, &v);
}

/* Final events evaluated at time `end`, then isActive FALSE. */
static void finish(World *w, Node *n, TimeSensorState *s, double end)
{
    emit_fraction(w, n, fraction_at(n, end));
    emit_time(w, n, F_TimeSensor_time, end);
    s->active = false;
    s->due = false;
    s->stopped = true;
    s->stopped_at = world_now(w);
    emit_bool(w, n, F_TimeSensor_isActive, false);
}

static bool running_at(const Node *n, double now)
{
    double start = fv(n, F_TimeSensor_startTime), stop = fv(n, F_TimeSensor_stopTime);
    double cycle = fv(n, F_TimeSensor_cycleInterval);
    if (!(cycle > 0.0) || now < start)
        return false; /* 6.50: cycleInterval <= 0 is undefined: never runs */
    if (stop > start && now >= stop)
        return false;
    return n->values[F_TimeSensor_loop].u.b || now < start + cycle;
}

/* When an active sensor's run ends: the end of its cycle (loop FALSE) or
 * its stopTime (when later than startTime), whichever is first. */
static double end_time(const Node *n, const TimeSensorState *s)
{
    double start = fv(n, F_TimeSensor_startTime), stop = fv(n, F_TimeSensor_stopTime);
    double end = INFINITY;
    if (!n->values[F_TimeSensor_loop].u.b)
        end = s->cycle_start + fv(n, F_TimeSensor_cycleInterval);
    if (stop > start && stop < end)
        end = stop;
    return end;
}

static void ts_tick(World *w, Node *n, double now)
{
    TimeSensorState *s = world_state(w, n);
    if (!s)
        return;
    double start = fv(n, F_TimeSensor_startTime);
    if (s->active && s->ticked && s->last_tick == now)
        return; /* evaluated again this tick (world_tick_again): done */
    if (!s->ticked) {
        s->due = n->values[F_TimeSensor_loop].u.b && running_at(n, now);
        if (start > now)
            s->start_given = true; /* a start after the load */
    }
    if (s->start_given && start <= now) {
        s->start_given = false;
        s->due = true;
    }
    s->ticked = true;
    s->last_tick = now;
    if (!n->values[F_TimeSensor_enabled].u.b)
        return;
    if (!s->active) {
        if (!s->due)
            return;
        if (!running_at(n, now)) {
            s->due = false; /* it ended while disabled */
            return;
        }
        /* 4.6.9's restart (set_stopTime now, then set_startTime now): it
         * sent isActive FALSE at this timestamp, and 4.10.4 would drop a
         * TRUE now, so it starts again at the next tick */
        if (s->stopped && s->stopped_at == now)
            return;
        s->active = true;
        s->cycle_start = cycle_begin(n, now);
        emit_bool(w, n, F_TimeSensor_isActive, true);
        emit_time(w, n, F_TimeSensor_cycleTime, s->cycle_start);
        emit_fraction(w, n, fraction_at(n, now));
        emit_time(w, n, F_TimeSensor_time, now);
        return;
    }
    double end = end_time(n, s);
    if (now >= end) {
        finish(w, n, s, end);
        return;
    }
    double begin = cycle_begin(n, now);
    if (begin > s->cycle_start) {
        s->cycle_start = begin;
        emit_time(w, n, F_TimeSensor_cycleTime, begin);
    }
    emit_fraction(w, n, fraction_at(n, now));
    emit_time(w, n, F_TimeSensor_time, now);
}

static bool ts_event_in(World *w, Node *n, int field, const Value *v)
{
    TimeSensorState *s = world_state(w, n);
    if (!s)
        return false;
    double now = world_now(w);
    if (s->active && field == F_TimeSensor_startTime && now >= end_time(n, s)) {
        /* its run ends at this timestamp, which it has not been evaluated
         * at yet (it comes later in the file): it ends first, then takes
         * the startTime as an inactive sensor, as in the other order */
        finish(w, n, s, end_time(n, s));
    }
    if (!s->active) {
        /* inactive: every exposedField takes its event; a startTime is
         * waited for, and one already reached after this tick evaluated
         * the sensor is evaluated at the end of the tick */
        if (field == F_TimeSensor_startTime) {
            s->start_given = true;
            if (v->u.t <= now && s->ticked && s->last_tick == now)
                world_tick_again(w, n);
        }
        return false;
    }
    if (field == F_TimeSensor_startTime || field == F_TimeSensor_cycleInterval)
        return true; /* 6.50: ignored while active, no _changed */
    if (field == F_TimeSensor_stopTime) {
        if (v->u.t <= fv(n, F_TimeSensor_startTime))
            return true; /* 4.6.9: ignored */
        world_set_field(w, n, field, v);
        if (v->u.t <= now)
            finish(w, n, s, now); /* as if stopTime were now */
        return true;
    }
    if (field == F_TimeSensor_loop && !v->u.b) {
        /* 4.6.9: runs to the end of the cycle it is in now */
        s->cycle_start = cycle_begin(n, now);
        return false;
    }
    if (field == F_TimeSensor_enabled && !v->u.b) {
        /* 6.50: send the outputs at now, isActive FALSE, then disable; it
         * stays due, so enabling it again lets it run on */
        finish(w, n, s, now);
        s->due = true;
        world_set_field(w, n, field, v);
        return true;
    }
    return false;
}

const NodeBehaviour time_sensor_behaviour = {
    .init = ts_init,
    .destroy = ts_destroy,
    .event_in = ts_event_in,
    .tick = ts_tick,
};
