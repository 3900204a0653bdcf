/* The loader of every URL a world names (issue 11; 4.5): plain paths
 * and file: URLs read in place, data: URLs decoded (4.5.4), http: and
 * https: fetched by the network library (src/net/net_fetch.h), opened the
 * first time one is needed. javascript: and vrmlscript: are Script's own
 * (4.5.5); other protocols are refused by name.
 *
 * The sandbox: what a file from the network names may come from the
 * network only (never file: or a local path); a data: resource counts
 * as the file that named it (its relative URLs resolve against that
 * file's too); at most max_downloads fetches for a world. A URL is fetched once per loader: every later
 * load of it gets the same bytes (snap and trace stay deterministic
 * whatever the server does meanwhile). */
#ifndef VRML_URL_LOADER_H
#define VRML_URL_LOADER_H

#include "../net/net_fetch.h"
#include "loader.h"
#include "name_map.h"

#include <pthread.h>
#include <stdatomic.h>

typedef struct {
    NetOptions net;
    long max_downloads;
} UrlOptions;

typedef struct UrlLoader {
    Loader loader;          /* what the parser and the rest are given */
    UrlOptions opt;
    char *cache_dir;        /* the copy opt.net.cache_dir points at */
    void *library;          /* the network library, once opened */
    const NetApi *api;
    NetFetcher *fetcher;
    bool net_failed;        /* it could not be opened: net_why says why */
    char net_why[300];
    NameMap fetched;        /* absolute URL -> NetRequest (malloc'd) */
    NetRequest **requests;  /* every one, to free */
    size_t nrequests, requests_cap;
    long downloads;         /* fetches asked of the network library */
    NameMap data_referrers; /* a data: resource's name -> the base of the
                               file that named it ("": none) */
    char **referrers;       /* those bases, to free */
    size_t nreferrers, referrers_cap;
    /* url_loader_set_background: prefetches run on a thread of their
     * own, with a fetcher of their own; only the job's batch and that
     * fetcher are shared, and only the caller's thread touches the
     * table (the results join it in url_loader_wait) */
    bool background;
    NetFetcher *job_fetcher;
    NetRequest *job;        /* the batch in flight; NULL: none */
    size_t job_count, job_asked;
    pthread_t job_thread;
    atomic_bool job_done;
} UrlLoader;

/* The defaults of issue 11: 100 MB a download, 30 s, 5 redirects, 10,000
 * downloads, the user's cache. */
void url_options_default(UrlOptions *o);
/* False when out of memory. */
bool url_loader_init(UrlLoader *u, const UrlOptions *o);
void url_loader_free(UrlLoader *u);

/* The player's loading (issue 11: the world shows at once, its parts as
 * they come): with background set, a prefetch (loader_prefetch) starts
 * its downloads on a thread and returns; loads meanwhile fetch what they
 * need themselves. url_loader_fetching says how many downloads are still
 * on the way (0: the prefetch is done, and its results are in);
 * url_loader_wait waits for them. */
void url_loader_set_background(UrlLoader *u, bool background);
size_t url_loader_fetching(UrlLoader *u);
void url_loader_wait(UrlLoader *u);

#endif
