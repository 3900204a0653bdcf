/* MovieTexture (6.28) on the time-dependent node rules (4.6.9,
 * time_dependent.h): its movie loaded at the world's first tick and when
 * its url changes, duration_changed sent at the tick (-1 when
 * none of its urls reads), isActive, and the movie time its frame shows
 * (NodeMedia.time, read by the renderer's image step).
 *
 * The cycle is duration / |speed|. The movie time of an active node is
 * the time since startTime scaled by |speed|, modulo the duration
 * (counted backwards from the end when speed is negative); 6.28's formula
 * leaves out the scaling by speed, which its own words ("a speed of 2
 * indicates the movie plays twice as fast") ask for. At the end of a
 * cycle it shows the last frame (the first, backwards), as TimeSensor's
 * fraction is 1 there. An inactive node keeps the frame of the time it
 * stopped; before it ever ran, frame 0 (the last when speed is negative).
 * speed 0 shows frame 0, and a node with no movie never becomes active
 * (it has no cycle). */
#include "behaviours.h"

#include "catalog.h"
#include "media.h"
#include "time_dependent.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
    Timed timed;
    NodeMedia media;
    bool loaded;          /* its url read (at the first tick: the world's
                             loader and warnings are set up by then) */
    bool told;            /* duration_changed sent for this movie */
    bool ran;             /* it has been active */
} MovieState;

static double duration_of(const MovieState *s) { return s->media.movie ? s->media.movie->info.duration : -1; }

static TimedFields fields_of(const Node *n, const MovieState *s)
{
    double d = duration_of(s), speed = fabs(n->values[F_MovieTexture_speed].u.f);
    double cycle = d > 0 ? (speed > 0 ? d / speed : INFINITY) : 0;
    return (TimedFields){ n->values[F_MovieTexture_startTime].u.t, n->values[F_MovieTexture_stopTime].u.t, cycle,
                          n->values[F_MovieTexture_loop].u.b, true };
}

/* The movie time at world time t of a run that began at startTime. */
static double movie_time_at(const Node *n, const MovieState *s, double t)
{
    double d = duration_of(s), speed = n->values[F_MovieTexture_speed].u.f;
    if (!(d > 0) || speed == 0)
        return 0;
    double x = (t - n->values[F_MovieTexture_startTime].u.t) * fabs(speed);
    double m = fmod(x, d);
    if (m == 0 && x > 0)
        m = d; /* the end of a cycle */
    return speed > 0 ? m : d - m;
}

/* Frame 0, or the last when speed is negative (6.28: inactive at load). */
static double resting_time(const Node *n, const MovieState *s)
{
    return n->values[F_MovieTexture_speed].u.f < 0 && duration_of(s) > 0 ? duration_of(s) : 0;
}

static void load(World *w, Node *n, MovieState *s)
{
    s->loaded = true;
    movie_free(s->media.movie);
    char why[600];
    s->media.movie = movie_load(w, n, &n->values[F_MovieTexture_url], why, sizeof why);
    s->told = false;
    s->ran = false;
    s->media.time = resting_time(n, s);
    size_t urls = n->values[F_MovieTexture_url].u.mf.count;
    if (!s->media.movie && urls) {
        char what[800];
        snprintf(what, sizeof what, "MovieTexture: none of its %zu url%s could be read as a movie (%s); drawn untextured",
                 urls, urls == 1 ? "" : "s", why);
        world_warn_at(w, n, what);
    }
}

static bool mt_init(World *w, Node *n)
{
    MovieState *s = calloc(1, sizeof *s);
    if (!s)
        return false;
    world_set_state(w, n, s);
    n->media = &s->media;
    return true;
}

static void mt_destroy(World *w, Node *n)
{
    MovieState *s = world_state(w, n);
    if (s)
        movie_free(s->media.movie);
    free(s);
    n->media = NULL;
    world_set_state(w, n, NULL);
}

static void emit_bool(World *w, Node *n, int field, bool b)
{
    Value v;
    value_init(&v, VT_SFBool);
    v.u.b = b;
    world_send_out(w, n, field, &v);
}

static void finish(World *w, Node *n, double end)
{
    MovieState *s = world_state(w, n);
    s->media.time = movie_time_at(n, s, end);
    timed_stop(&s->timed, world_now(w));
    emit_bool(w, n, F_MovieTexture_isActive, false);
}

static void mt_tick(World *w, Node *n, double now)
{
    MovieState *s = world_state(w, n);
    if (!s)
        return;
    if (!s->loaded)
        load(w, n, s);
    if (!s->told) {
        /* 6.28: sent as soon as the movie is loaded */
        s->told = true;
        Value v;
        value_init(&v, VT_SFTime);
        v.u.t = duration_of(s);
        world_send_out(w, n, F_MovieTexture_duration_changed, &v);
    }
    TimedFields f = fields_of(n, s);
    bool new_cycle;
    double end;
    switch (timed_tick(&s->timed, &f, now, &new_cycle, &end)) {
    case TIMED_IDLE:
        if (!s->ran && !s->timed.active)
            s->media.time = resting_time(n, s); /* speed may have changed */
        return;
    case TIMED_ENDS:
        finish(w, n, end);
        return;
    case TIMED_STARTS:
        s->ran = true;
        s->media.time = movie_time_at(n, s, now);
        emit_bool(w, n, F_MovieTexture_isActive, true);
        return;
    case TIMED_RUNS:
        s->media.time = movie_time_at(n, s, now);
        return;
    }
}

static bool mt_event_in(World *w, Node *n, int field, const Value *v)
{
    MovieState *s = world_state(w, n);
    if (!s)
        return false;
    if (field == F_MovieTexture_url) {
        world_set_field(w, n, field, v);
        if (s->timed.active)
            finish(w, n, world_now(w));
        load(w, n, s); /* a new movie: duration_changed at the next tick */
        return true;
    }
    TimedFields f = fields_of(n, s);
    TimedField which = field == F_MovieTexture_startTime ? TIMED_START
                       : field == F_MovieTexture_stopTime ? TIMED_STOP
                       : field == F_MovieTexture_loop     ? TIMED_LOOP
                       : field == F_MovieTexture_speed    ? TIMED_CYCLE
                                                          : TIMED_OTHER;
    return timed_event_in(&s->timed, &f, which, w, n, field, v, finish);
}

const NodeBehaviour movie_texture_behaviour = {
    .init = mt_init,
    .destroy = mt_destroy,
    .event_in = mt_event_in,
    .tick = mt_tick,
};
