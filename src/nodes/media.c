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

/* The decoder libraries a world has opened (a world extension). */
typedef struct {
    bool movie_tried, sound_tried;
    const MovieApi *movie;
    const SoundApi *sound;
    char movie_why[512], sound_why[512];
} Libraries;

static const WorldExtension libraries_ops = { .free = free };

static Libraries *libraries(World *w)
{
    Libraries *l = world_extension(w, &libraries_ops);
    if (l)
        return l;
    l = calloc(1, sizeof *l);
    if (l && !world_extend(w, &libraries_ops, l)) {
        free(l);
        return NULL;
    }
    return l;
}

static const SoundApi *sound_api(World *w, char *why, size_t whyn)
{
    Libraries *l = libraries(w);
    if (!l) {
        snprintf(why, whyn, "out of memory");
        return NULL;
    }
    if (!l->sound_tried) {
        l->sound_tried = true;
        char reason[256] = "";
        void *lib = plugin_open(SOUND_LIBRARY_NAME, reason, sizeof reason);
        SoundApiFn fn = lib ? (SoundApiFn)plugin_function(lib, SOUND_API_SYMBOL) : NULL;
        const SoundApi *api = fn ? fn() : NULL;
        if (api && api->version == SOUND_API_VERSION)
            l->sound = api;
        else
            snprintf(l->sound_why, sizeof l->sound_why, "the sound reader %s could not be opened (%s)",
                     SOUND_LIBRARY_NAME, reason[0] ? reason : "wrong version");
    }
    if (!l->sound)
        snprintf(why, whyn, "%s", l->sound_why);
    return l->sound;
}

static const MovieApi *movie_api(World *w, char *why, size_t whyn)
{
    Libraries *l = libraries(w);
    if (!l) {
        snprintf(why, whyn, "out of memory");
        return NULL;
    }
    if (!l->movie_tried) {
        l->movie_tried = true;
        char reason[256] = "";
        /* the library stays mapped (plugin.h): its handle is not kept */
        void *lib = plugin_open(MOVIE_LIBRARY_NAME, reason, sizeof reason);
        MovieApiFn fn = lib ? (MovieApiFn)plugin_function(lib, MOVIE_API_SYMBOL) : NULL;
        const MovieApi *api = fn ? fn() : NULL;
        if (api && api->version == MOVIE_API_VERSION)
            l->movie = api;
        else
            snprintf(l->movie_why, sizeof l->movie_why, "the movie decoder %s could not be opened (%s)",
                     MOVIE_LIBRARY_NAME, reason[0] ? reason : "wrong version");
    }
    if (!l->movie)
        snprintf(why, whyn, "%s", l->movie_why);
    return l->movie;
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
