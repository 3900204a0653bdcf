/* Loading media through the decoder libraries (media.h). */
#include "media.h"

#include "../core/plugin.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The decoder libraries a world has opened (a world extension). */
typedef struct {
    bool movie_tried;
    const MovieApi *movie;
    char movie_why[512];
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
