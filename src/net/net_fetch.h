/* The network fetcher: http: and https: downloads through libcurl, many
 * at once (curl multi), behind the sandbox rules and the disk cache of
 * issue 11. It is the shared library libvrml_net_curl.so, which the URL
 * loader (src/core/url_loader.c) opens when a world first names a
 * network URL (plugin.h), so that runs on local files never load curl.
 * This header is the whole contract between the two: plain C types, one
 * function looked up by name. */
#ifndef VRML_NET_FETCH_H
#define VRML_NET_FETCH_H

#include <stdbool.h>
#include <stddef.h>

#define NET_LIBRARY_NAME "libvrml_net_curl.so"
#define NET_API_VERSION 2

typedef struct {
    long long max_bytes;    /* per download (--max-fetch); > 0 */
    double timeout;         /* seconds to connect, and for the whole
                               transfer (--net-timeout); > 0 */
    int max_redirects;      /* followed, each to http(s) only */
    bool no_cache;          /* nothing read from or written to the cache */
    bool offline;           /* the cache only: nothing fetched */
    const char *cache_dir;  /* NULL: $XDG_CACHE_HOME/vrml, ~/.cache/vrml */
} NetOptions;

/* One download: url in; the rest out. */
typedef struct {
    const char *url;        /* absolute http(s) URL, no fragment */
    bool ok;
    char *path;             /* a file holding the body: the cache's copy,
                               or a file of the fetcher's own that lives
                               as long as the fetcher; malloc'd (the
                               caller frees it and final_url) */
    char *final_url;        /* after redirects (the base for the URLs in
                               the body, 4.5.3); malloc'd */
    bool from_cache;        /* no body came over the network */
    char why[300];          /* when not ok: "HTTP 404", "timed out ..." */
} NetRequest;

typedef struct NetFetcher NetFetcher;

typedef struct {
    int version;            /* NET_API_VERSION */
    /* NULL with why when curl cannot start. */
    NetFetcher *(*open)(const NetOptions *o, char *why, size_t whyn);
    /* Fetches all n at once (or finds them in the cache); every request
     * ends ok or with why. */
    void (*fetch)(NetFetcher *f, NetRequest *requests, size_t n);
    /* Closes it, removing its own files. */
    void (*close)(NetFetcher *f);
    /* From any thread: the fetch running in f ends soon, its transfers
     * left "cancelled" (a player that quits while a level loads). */
    void (*cancel)(NetFetcher *f);
} NetApi;

/* The library's one symbol. */
typedef const NetApi *(*NetApiFn)(void);
#define NET_API_SYMBOL "vrml_net_api"

#endif
