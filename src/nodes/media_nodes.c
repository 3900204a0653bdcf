/* MovieTexture (6.28) and AudioClip (6.4) on the time-dependent node
 * rules (4.6.9, time_dependent.h): their media loaded at the world's
 * first tick (the world's loader and warnings are set up by then) and
 * when url changes; duration_changed sent at that tick (-1 when none of
 * the urls reads); isActive; the movie time a MovieTexture's frame shows
 * (NodeMedia.time, read by the renderer's image step); and each run of
 * the node for the sound mixer (NodeMedia.runs, sound_mix.h).
 *
 * The cycle is duration / |speed| (duration / pitch). The movie time of
 * an active MovieTexture is the time since startTime scaled by |speed|,
 * modulo the duration (counted backwards from the end when speed is
 * negative); 6.28's formula leaves out the scaling by speed, which its own
 * words ("a speed of 2 indicates the movie plays twice as fast") ask
 * for, and 6.4's the scaling by pitch likewise. At the end of a cycle it
 * shows the last frame (the first, backwards), as TimeSensor's fraction is
 * 1 there. An inactive node keeps the frame of the time it stopped;
 * before it ever ran, frame 0 (the last when speed is negative). speed 0
 * shows frame 0. A node with nothing loaded, or an AudioClip whose pitch
 * is not > 0 (6.4: undefined), has no cycle and never becomes active.
 *
 * A run is heard from startTime, or from the tick before the one that
 * started it when startTime is older (a start given late), to the end
 * the rules give it. */
#include "behaviours.h"

#include "catalog.h"
#include "media.h"
#include "time_dependent.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* The fields of one of the two types. */
typedef struct {
    const char *type;
    bool movie;
    int loop, start, stop, url, rate, duration_changed, is_active;
} MediaFields;

static const MediaFields movie_fields = { "MovieTexture",
                                          true,
                                          F_MovieTexture_loop,
                                          F_MovieTexture_startTime,
                                          F_MovieTexture_stopTime,
                                          F_MovieTexture_url,
                                          F_MovieTexture_speed,
                                          F_MovieTexture_duration_changed,
                                          F_MovieTexture_isActive };
static const MediaFields clip_fields = { "AudioClip",
                                         false,
                                         F_AudioClip_loop,
                                         F_AudioClip_startTime,
                                         F_AudioClip_stopTime,
                                         F_AudioClip_url,
                                         F_AudioClip_pitch,
                                         F_AudioClip_duration_changed,
                                         F_AudioClip_isActive };

typedef struct {
    const MediaFields *f;
    Timed timed;
    NodeMedia media;
    bool loaded;          /* its url read */
    bool told;            /* duration_changed sent for it */
    bool ran;             /* it has been active */
} MediaState;

static double duration_of(const MediaState *s)
{
    if (s->media.movie)
        return s->media.movie->info.duration;
    return s->media.sound ? s->media.sound->duration : -1;
}

static double rate_of(const Node *n, const MediaState *s) { return n->values[s->f->rate].u.f; }

static TimedFields fields_of(const Node *n, const MediaState *s)
{
    double d = duration_of(s), rate = rate_of(n, s);
    double speed = s->f->movie ? fabs(rate) : rate > 0 ? rate : 0;
    double cycle = d > 0 && (speed > 0 || s->f->movie) ? (speed > 0 ? d / speed : INFINITY) : 0;
    return (TimedFields){ n->values[s->f->start].u.t, n->values[s->f->stop].u.t, cycle, n->values[s->f->loop].u.b,
                          true };
}

/* The movie time at world time t of a run that began at startTime. */
static double movie_time_at(const Node *n, const MediaState *s, double t)
{
    double d = duration_of(s), speed = rate_of(n, s);
    if (!(d > 0) || speed == 0)
        return 0;
    double x = (t - n->values[s->f->start].u.t) * fabs(speed);
    double m = fmod(x, d);
    if (m == 0 && x > 0)
        m = d; /* the end of a cycle */
    return speed > 0 ? m : d - m;
}

/* Frame 0, or the last when speed is negative (6.28: inactive at load). */
static double resting_time(const Node *n, const MediaState *s)
{
    return rate_of(n, s) < 0 && duration_of(s) > 0 ? duration_of(s) : 0;
}

static void unload(MediaState *s)
{
    movie_free(s->media.movie);
    sound_clip_free(s->media.sound);
    s->media.movie = NULL;
    s->media.sound = NULL;
    s->media.sound_tried = false;
}

static void load(World *w, Node *n, MediaState *s)
{
    s->loaded = true;
    unload(s);
    char why[600];
    const Value *urls = &n->values[s->f->url];
    bool ok;
    if (s->f->movie)
        ok = (s->media.movie = movie_load(w, n, urls, why, sizeof why)) != NULL;
    else
        ok = (s->media.sound = sound_load(w, n, urls, why, sizeof why)) != NULL;
    s->told = false;
    s->ran = false;
    s->media.time = resting_time(n, s);
    size_t count = urls->u.mf.count;
    if (!ok && count) {
        char what[800];
        snprintf(what, sizeof what, "%s: none of its %zu url%s could be read as a %s (%s); %s", s->f->type, count,
                 count == 1 ? "" : "s", s->f->movie ? "movie" : "sound", why,
                 s->f->movie ? "drawn untextured" : "nothing is heard");
        world_warn_at(w, n, what);
    }
}

static bool init_with(World *w, Node *n, const MediaFields *f)
{
    MediaState *s = calloc(1, sizeof *s);
    if (!s)
        return false;
    s->f = f;
    world_set_state(w, n, s);
    n->media = &s->media;
    return true;
}

static bool movie_init(World *w, Node *n) { return init_with(w, n, &movie_fields); }
static bool clip_init(World *w, Node *n) { return init_with(w, n, &clip_fields); }

static void media_destroy(World *w, Node *n)
{
    MediaState *s = world_state(w, n);
    if (s)
        unload(s);
    free(s);
    n->media = NULL;
    world_set_state(w, n, NULL);
}

static void finish(World *w, Node *n, double end)
{
    MediaState *s = world_state(w, n);
    s->media.time = movie_time_at(n, s, end);
    media_run_end(&s->media, end);
    timed_stop(&s->timed, world_now(w));
    timed_send_bool(w, n, s->f->is_active, false);
}

static void media_tick(World *w, Node *n, double now)
{
    MediaState *s = world_state(w, n);
    if (!s)
        return;
    if (!s->loaded)
        load(w, n, s);
    if (!s->told) {
        /* 6.28, 6.4: sent as soon as the media is loaded */
        s->told = true;
        timed_send_time(w, n, s->f->duration_changed, duration_of(s));
    }
    double before = s->timed.ticked ? s->timed.last_tick : now;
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
        media_run_begin(&s->media, fmax(f.start, fmin(before, now)), f.start, rate_of(n, s), duration_of(s));
        timed_send_bool(w, n, s->f->is_active, true);
        return;
    case TIMED_RUNS:
        s->media.time = movie_time_at(n, s, now);
        return;
    }
}

static bool media_event_in(World *w, Node *n, int field, const Value *v)
{
    MediaState *s = world_state(w, n);
    if (!s)
        return false;
    if (field == s->f->url) {
        world_set_field(w, n, field, v);
        if (s->timed.active)
            finish(w, n, world_now(w));
        load(w, n, s); /* new media: duration_changed at the next tick */
        /* and a new cycle: the rules start afresh, as at the load (a
         * looping node that is running plays the new media at once) */
        s->timed = (Timed){ 0 };
        return true;
    }
    TimedFields f = fields_of(n, s);
    TimedField which = field == s->f->start  ? TIMED_START
                       : field == s->f->stop ? TIMED_STOP
                       : field == s->f->loop ? TIMED_LOOP
                       : field == s->f->rate ? TIMED_CYCLE
                                             : TIMED_OTHER;
    return timed_event_in(&s->timed, &f, which, w, n, field, v, finish);
}

const NodeBehaviour movie_texture_behaviour = {
    .init = movie_init,
    .destroy = media_destroy,
    .event_in = media_event_in,
    .tick = media_tick,
};

const NodeBehaviour audio_clip_behaviour = {
    .init = clip_init,
    .destroy = media_destroy,
    .event_in = media_event_in,
    .tick = media_tick,
};
