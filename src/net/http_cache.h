/* The disk cache of downloads (issue 11), under $XDG_CACHE_HOME/vrml or
 * ~/.cache/vrml: per URL a body file and a meta file (the URL, when it
 * was stored, until when it is fresh, its validators), each written
 * whole to a temporary file and renamed into place, so that a crash or
 * two processes at once never leave half a file where a reader looks.
 * The meta names the body's inode: a body and a meta from two different
 * writers do not match, and read as a miss. Freshness follows RFC 9111
 * (Cache-Control max-age, no-cache, no-store; Expires; a tenth of the
 * time since Last-Modified when neither says). */
#ifndef VRML_HTTP_CACHE_H
#define VRML_HTTP_CACHE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

typedef struct {
    char *dir;          /* malloc'd */
    bool readable;      /* false for --no-cache's private folder */
    bool remove_at_end; /* a folder of our own: removed with its files */
    char **own;         /* bodies kept apart (no-store): removed at the end */
    size_t nown;
} HttpCache;

typedef struct {
    char *final_url;        /* after redirects */
    char *etag, *modified;  /* validators; NULL when none */
    double stored;          /* seconds since 1970 */
    double fresh_until;     /* seconds since 1970; < stored: stale now */
    unsigned long long inode, size; /* the body it is for (http_cache_find) */
} CacheMeta;

/* The cache in dir (NULL: the user's), made if missing; or, with
 * private_dir, a new temporary folder of the process's own. */
bool http_cache_open(HttpCache *c, const char *dir, bool private_dir, char *why, size_t whyn);
void http_cache_close(HttpCache *c);

/* The entry for url when there is a whole one: its body's path (malloc'd)
 * and meta (cache_meta_free). */
bool http_cache_find(HttpCache *c, const char *url, char **body, CacheMeta *meta);
/* A temporary file to write a body into (its path malloc'd to *tmp). */
FILE *http_cache_begin(HttpCache *c, char **tmp);
/* The written body becomes url's with meta; the body's path to *body
 * (malloc'd). With store false (no-store) it is only kept apart for this
 * process, under a name of its own. */
bool http_cache_commit(HttpCache *c, const char *url, const char *tmp, const CacheMeta *meta, bool store,
                       char **body);
/* A revalidated entry (HTTP 304): its meta replaced, for the body
 * http_cache_find found (meta's inode and size). */
bool http_cache_refresh(HttpCache *c, const char *url, const CacheMeta *meta);
void cache_meta_free(CacheMeta *m);

#endif
