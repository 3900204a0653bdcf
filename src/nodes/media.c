/* Loading media through the decoder libraries (media.h). */
#include "media.h"

#include "../core/plugin.h"

#include <errno.h>
#include <math.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A resource found as a local file that cannot be read: why, in words
 * of our own (the decoders' would say "System error"). */
static bool unreadable(const Resource *r, const char *url, char *why, size_t whyn)
{
    if (!r->path || access(r->path, R_OK) == 0)
        return false;
    snprintf(why, whyn, "\"%s\": %s", url, errno == ENOENT ? "no such file" : strerror(errno));
    return true;
}

/* One of our decoder libraries, opened at most once a world. */
typedef struct {
    bool tried;
    const void *api;         /* its API struct, whose first member is its
                                version; NULL: it could not be had */
    char why[512];
} Library;

/* The decoder libraries a world has opened (a world extension). */
typedef struct {
    Library movie, sound;
} Libraries;

static const WorldExtension libraries_ops = { .free = free };

/* The API of library `name` (what, for messages), by its one function
 * `symbol`, when its version is `version`; NULL with why. The library
 * stays mapped (plugin.h): its handle is not kept. */
static const void *library_api(World *w, Library *(*which)(Libraries *), const char *name, const char *symbol,
                               int version, const char *what, char *why, size_t whyn)
{
    Libraries *all = world_extension(w, &libraries_ops);
    if (!all) {
        all = calloc(1, sizeof *all);
        if (all && !world_extend(w, &libraries_ops, all)) {
            free(all);
            all = NULL;
        }
    }
    if (!all) {
        snprintf(why, whyn, "out of memory");
        return NULL;
    }
    Library *l = which(all);
    if (!l->tried) {
        l->tried = true;
        char reason[256] = "";
        void *lib = plugin_open(name, reason, sizeof reason);
        const void *(*fn)(void) = lib ? (const void *(*)(void))plugin_function(lib, symbol) : NULL;
        const void *api = fn ? fn() : NULL;
        if (api && *(const int *)api == version)
            l->api = api;
        else
            snprintf(l->why, sizeof l->why, "the %s %s could not be opened (%s)", what, name,
                     reason[0] ? reason : "wrong version");
    }
    if (!l->api)
        snprintf(why, whyn, "%s", l->why);
    return l->api;
}

static Library *movie_library(Libraries *all) { return &all->movie; }
static Library *sound_library(Libraries *all) { return &all->sound; }

static const MovieApi *movie_api(World *w, char *why, size_t whyn)
{
    return library_api(w, movie_library, MOVIE_LIBRARY_NAME, MOVIE_API_SYMBOL, MOVIE_API_VERSION, "movie decoder",
                       why, whyn);
}

static const SoundApi *sound_api(World *w, char *why, size_t whyn)
{
    return library_api(w, sound_library, SOUND_LIBRARY_NAME, SOUND_API_SYMBOL, SOUND_API_VERSION, "sound reader",
                       why, whyn);
}

Movie *movie_load(World *w, const Node *n, const Value *urls, char *why, size_t whyn)
{
    snprintf(why, whyn, "it has no url");
    const MovieApi *api = NULL;
    const char *base = scene_node_url(world_scene(w), n);
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        const char *url = ((char **)urls->u.mf.data)[k];
        char reason[600];
        Movie *m = calloc(1, sizeof *m);
        if (!m) {
            snprintf(why, whyn, "out of memory");
            return NULL;
        }
        bool ok = loader_load(world_loader(w), base, url, &m->resource, reason, sizeof reason);
        if (ok && unreadable(&m->resource, url, reason, sizeof reason))
            ok = false;
        if (ok && !api && !(api = movie_api(w, reason, sizeof reason)))
            ok = false;
        if (ok) {
            char decode[300];
            m->api = api;
            m->decoder = api->open(m->resource.path, (const unsigned char *)m->resource.data, m->resource.size,
                                   &m->info, decode, sizeof decode);
            if (!m->decoder)
                snprintf(reason, sizeof reason, "\"%s\": %s", url, decode);
            else if (m->info.width <= 0)
                snprintf(reason, sizeof reason, "\"%s\": it has no video", url);
            ok = m->decoder && m->info.width > 0;
        }
        if (ok)
            return m;
        if (k == 0)
            snprintf(why, whyn, "%s", reason);
        movie_free(m);
        if (!api && strstr(reason, MOVIE_LIBRARY_NAME))
            return NULL; /* no decoder: no other URL can do better */
    }
    return NULL;
}

void movie_free(Movie *m)
{
    if (!m)
        return;
    if (m->decoder)
        m->api->close(m->decoder);
    resource_free(&m->resource);
    free(m);
}

const unsigned char *movie_frame(Movie *m, double t, long *index)
{
    return m && m->decoder ? m->api->frame(m->decoder, t, index) : NULL;
}

/* ---- Sounds ---- */

/* Whether the resource starts as a MIDI file does ("MThd"). */
static bool is_midi(const Resource *r)
{
    unsigned char head[4] = { 0 };
    if (r->path) {
        FILE *f = fopen(r->path, "rb");
        if (!f)
            return false;
        size_t n = fread(head, 1, 4, f);
        fclose(f);
        if (n < 4)
            return false;
    } else if (r->size >= 4) {
        memcpy(head, r->data, 4);
    }
    return memcmp(head, "MThd", 4) == 0;
}

SoundClip *sound_load(World *w, const Node *n, const Value *urls, char *why, size_t whyn)
{
    snprintf(why, whyn, "it has no url");
    const char *base = scene_node_url(world_scene(w), n);
    const SoundApi *api = NULL;
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        const char *url = ((char **)urls->u.mf.data)[k];
        char reason[600];
        Resource res;
        bool ok = loader_load(world_loader(w), base, url, &res, reason, sizeof reason);
        SoundClip *c = NULL;
        if (ok && unreadable(&res, url, reason, sizeof reason)) {
            /* why says so */
        } else if (ok && is_midi(&res)) {
            snprintf(reason, sizeof reason, "\"%s\": a MIDI file, which is not played (no synthesizer is installed)",
                     url);
        } else if (ok && (api || (api = sound_api(w, reason, sizeof reason)))) {
            c = calloc(1, sizeof *c);
            char decode[300];
            if (c)
                c->samples = api->read(res.path, (const unsigned char *)res.data, res.size, MEDIA_MAX_SOUND_SECONDS,
                                       &c->frames, &c->rate, &c->channels, decode, sizeof decode);
            if (c && c->samples) {
                c->duration = (double)c->frames / c->rate;
            } else {
                snprintf(reason, sizeof reason, "\"%s\": %s", url, c ? decode : "out of memory");
                sound_clip_free(c);
                c = NULL;
            }
        }
        if (ok)
            resource_free(&res);
        if (c)
            return c;
        if (k == 0)
            snprintf(why, whyn, "%s", reason);
        if (ok && !api && strstr(reason, SOUND_LIBRARY_NAME))
            return NULL; /* no reader: no other URL can do better */
    }
    return NULL;
}

void sound_clip_free(SoundClip *c)
{
    if (c)
        free(c->samples);
    free(c);
}

const SoundClip *media_sound(NodeMedia *m)
{
    if (!m->sound && !m->sound_tried && m->movie && m->movie->info.has_audio) {
        m->sound_tried = true;
        SoundClip *c = calloc(1, sizeof *c);
        if (!c)
            return NULL;
        c->samples = m->movie->api->audio(m->movie->decoder, MEDIA_MAX_SOUND_SECONDS, &c->frames, &c->rate,
                                          &c->channels);
        if (c->samples && c->rate > 0) {
            c->duration = (double)c->frames / c->rate;
            m->sound = c;
        } else {
            sound_clip_free(c);
        }
    }
    return m->sound;
}

void media_run_begin(NodeMedia *m, double from, double start, double rate, double duration)
{
    m->runs[m->nruns++ % MEDIA_RUNS] = (SoundRun){ from, INFINITY, start, rate, duration };
}

void media_run_end(NodeMedia *m, double to)
{
    if (m->nruns) {
        SoundRun *r = &m->runs[(m->nruns - 1) % MEDIA_RUNS];
        if (r->to > to)
            r->to = to;
    }
}
