/* The 4.6.9 rules shared by the time-dependent nodes (time_dependent.h). */
#include "time_dependent.h"

#include <math.h>

static bool running_at(const TimedFields *f, double now)
{
    if (!(f->cycle > 0.0) || now < f->start)
        return false;
    if (f->stop > f->start && now >= f->stop)
        return false;
    return f->loop || now < f->start + f->cycle;
}

void timed_send_bool(World *w, Node *n, int field, bool b)
{
    Value v;
    value_init(&v, VT_SFBool);
    v.u.b = b;
    world_send_out(w, n, field, &v);
}

void timed_send_time(World *w, Node *n, int field, double t)
{
    Value v;
    value_init(&v, VT_SFTime);
    v.u.t = t;
    world_send_out(w, n, field, &v);
}

double timed_cycle_begin(const TimedFields *f, double t)
{
    if (!isfinite(f->cycle))
        return f->start; /* one endless cycle */
    return f->start + floor((t - f->start) / f->cycle) * f->cycle;
}

double timed_end(const Timed *s, const TimedFields *f)
{
    double end = INFINITY;
    if (!f->loop)
        end = s->cycle_start + f->cycle;
    if (f->stop > f->start && f->stop < end)
        end = f->stop;
    return end;
}

void timed_stop(Timed *s, double now)
{
    s->active = false;
    s->due = false;
    s->stopped = true;
    s->stopped_at = now;
}

TimedStep timed_tick(Timed *s, const TimedFields *f, double now, bool *new_cycle, double *end)
{
    *new_cycle = false;
    if (s->active && s->ticked && s->last_tick == now)
        return TIMED_IDLE; /* evaluated again this tick (world_tick_again): done */
    if (!s->ticked) {
        s->due = f->loop && running_at(f, now);
        if (f->start > now)
            s->start_given = true; /* a start after the load */
    }
    if (s->start_given && f->start <= now) {
        s->start_given = false;
        s->due = true;
    }
    s->ticked = true;
    s->last_tick = now;
    if (!f->enabled)
        return TIMED_IDLE;
    if (!s->active) {
        if (!s->due)
            return TIMED_IDLE;
        if (!running_at(f, now)) {
            s->due = false; /* it ended while disabled */
            return TIMED_IDLE;
        }
        /* 4.6.9's restart (set_stopTime now, then set_startTime now): it
         * sent isActive FALSE at this timestamp, and 4.10.4 would drop a
         * TRUE now, so it starts again at the next tick */
        if (s->stopped && s->stopped_at == now)
            return TIMED_IDLE;
        s->active = true;
        s->cycle_start = timed_cycle_begin(f, now);
        *new_cycle = true;
        return TIMED_STARTS;
    }
    *end = timed_end(s, f);
    if (now >= *end)
        return TIMED_ENDS;
    double begin = timed_cycle_begin(f, now);
    if (begin > s->cycle_start) {
        s->cycle_start = begin;
        *new_cycle = true;
    }
    return TIMED_RUNS;
}

bool timed_event_in(Timed *s, const TimedFields *f, TimedField which, World *w, Node *n, int field, const Value *v,
                    void (*finish)(World *w, Node *n, double end))
{
    double now = world_now(w);
    if (s->active && which == TIMED_START && now >= timed_end(s, f)) {
        /* its run ends at this timestamp, which it has not been evaluated
         * at yet (it comes later in the file): it ends first, then takes
         * the startTime as an inactive node, as in the other order */
        finish(w, n, timed_end(s, f));
    }
    if (!s->active) {
        /* inactive: every exposedField takes its event; a startTime is
         * waited for, and one already reached after this tick evaluated
         * the node is evaluated at the end of the tick */
        if (which == TIMED_START) {
            s->start_given = true;
            if (v->u.t <= now && s->ticked && s->last_tick == now)
                world_tick_again(w, n);
        }
        return false;
    }
    if (which == TIMED_START || which == TIMED_CYCLE)
        return true; /* ignored while active, no _changed (6.50, 6.28, 6.4) */
    if (which == TIMED_STOP) {
        if (v->u.t <= f->start)
            return true; /* 4.6.9: ignored */
        world_set_field(w, n, field, v);
        if (v->u.t <= now)
            finish(w, n, now); /* as if stopTime were now */
        return true;
    }
    if (which == TIMED_LOOP && !v->u.b) {
        /* 4.6.9: runs to the end of the cycle it is in now */
        s->cycle_start = timed_cycle_begin(f, now);
        return false;
    }
    if (which == TIMED_ENABLED && !v->u.b) {
        /* 6.50: send the outputs at now, isActive FALSE, then disable; it
         * stays due, so enabling it again lets it run on */
        finish(w, n, now);
        s->due = true;
        world_set_field(w, n, field, v);
        return true;
    }
    return false;
}
