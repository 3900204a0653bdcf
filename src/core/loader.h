/* Where the bytes of every URL in a world come from (4.5): one interface,
 * passed in through the parse options and to whatever else reads URLs
 * (EXTERNPROTO files here; textures in the renderer's image step; Inline,
 * movies, sounds and Script files later), so that nothing else opens
 * files. The local-file loader (resource.c) reads plain paths and file:
 * URLs; the URL loader (url_loader.h) reads those, data: and, through
 * libcurl, http: and https:; the fuzz targets use one that refuses
 * everything. */
#ifndef VRML_LOADER_H
#define VRML_LOADER_H

#include "diag.h"

#include <stdbool.h>
#include <stddef.h>

/* What a URL was found as. */
typedef struct {
    char *url;        /* resolved against the base: the base for the URLs
                         inside it (4.5.3); malloc'd */
    char *path;       /* a local file holding the bytes (the file itself,
                         or a cache's copy); malloc'd, NULL when data is */
    char *data;       /* or the bytes themselves (malloc'd, size of them) */
    size_t size;
    char *fragment;   /* the "#name" part, without '#'; NULL when none */
    long long max_size; /* bytes it may hold once gunzipped (a download's
                           cap, --max-fetch); 0: the parser's own bound */
} Resource;

typedef struct Loader Loader;
struct Loader {
    /* Finds ref relative to base (the URL of the file that names it, NULL
     * for the current folder) and fills *out; false with why ("no such
     * file", "HTTP 404", "not a local file") and *out empty. */
    bool (*load)(const Loader *l, const char *base, const char *ref, Resource *out, char *why, size_t whyn);
    /* Optional: the n refs (refs[k] relative to bases[k]) will be
     * loaded soon; a network loader fetches them all at once (issue 11:
     * a world of 100 Inlines is not 100 round trips). NULL: nothing to
     * do ahead. */
    void (*prefetch)(const Loader *l, const char *const *bases, const char *const *refs, size_t n);
    void *user;
};

/* Plain paths and file: URLs, relative to the base's folder. */
extern const Loader loader_local;
/* Refuses everything: a world is read from memory only. */
extern const Loader loader_none;

/* ref through l (NULL: loader_local). */
void loader_prefetch(const Loader *l, const char *const *bases, const char *const *refs, size_t n);
bool loader_load(const Loader *l, const char *base, const char *ref, Resource *out, char *why, size_t whyn);
void resource_free(Resource *r);

#endif
