/* TimeSensor (6.50) on the time-dependent node rules (4.6.9,
 * time_dependent.h).
 *
 * An enabled due sensor is active while it is running at `now`; enabled
 * FALSE stops it, TRUE lets it run on within its cycle. An active one
 * emits, each as its own cascade and in this order: isActive TRUE (on
 * becoming active), cycleTime (at activation and when a new cycle
 * begins), fraction_changed, time; then isActive FALSE when it stops. Its
 * final fraction_changed and time are evaluated at the end time (the
 * cycle's end or stopTime, whichever is less), not at the tick that found
 * it. */
#include "behaviours.h"

#include "catalog.h"
#include "time_dependent.h"

#include <math.h>
#include <stdlib.h>

static bool ts_init(World *w, Node *n)
{
    Timed *s = calloc(1, sizeof *s);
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

static void emit_fraction(World *w, Node *n, float f)
{
    Value v;
    value_init(&v, VT_SFFloat);
    v.u.f = f;
    world_send_out(w, n, F_TimeSensor_fraction_changed, &v);
}

static TimedFields fields_of(const Node *n)
{
    return (TimedFields){ fv(n, F_TimeSensor_startTime), fv(n, F_TimeSensor_stopTime),
                          fv(n, F_TimeSensor_cycleInterval), n->values[F_TimeSensor_loop].u.b,
                          n->values[F_TimeSensor_enabled].u.b };
}

/* Final events evaluated at time `end`, then isActive FALSE. */
static void finish(World *w, Node *n, double end)
{
    emit_fraction(w, n, fraction_at(n, end));
    timed_send_time(w, n, F_TimeSensor_time, end);
    timed_stop(world_state(w, n), world_now(w));
    timed_send_bool(w, n, F_TimeSensor_isActive, false);
}

static void ts_tick(World *w, Node *n, double now)
{
    Timed *s = world_state(w, n);
    if (!s)
        return;
    TimedFields f = fields_of(n);
    bool new_cycle;
    double end;
    switch (timed_tick(s, &f, now, &new_cycle, &end)) {
    case TIMED_IDLE:
        return;
    case TIMED_ENDS:
        finish(w, n, end);
        return;
    case TIMED_STARTS:
        timed_send_bool(w, n, F_TimeSensor_isActive, true);
        break;
    case TIMED_RUNS:
        break;
    }
    if (new_cycle)
        timed_send_time(w, n, F_TimeSensor_cycleTime, s->cycle_start);
    emit_fraction(w, n, fraction_at(n, now));
    timed_send_time(w, n, F_TimeSensor_time, now);
}

static bool ts_event_in(World *w, Node *n, int field, const Value *v)
{
    Timed *s = world_state(w, n);
    if (!s)
        return false;
    TimedFields f = fields_of(n);
    TimedField which = field == F_TimeSensor_startTime       ? TIMED_START
                       : field == F_TimeSensor_stopTime      ? TIMED_STOP
                       : field == F_TimeSensor_loop          ? TIMED_LOOP
                       : field == F_TimeSensor_cycleInterval ? TIMED_CYCLE
                       : field == F_TimeSensor_enabled       ? TIMED_ENABLED
                                                             : TIMED_OTHER;
    return timed_event_in(s, &f, which, w, n, field, v, finish);
}

const NodeBehaviour time_sensor_behaviour = {
    .init = ts_init,
    .destroy = ts_destroy,
    .event_in = ts_event_in,
    .tick = ts_tick,
};
