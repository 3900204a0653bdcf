/* The URL loader. See url_loader.h. */
#include "url_loader.h"
#include "alloc.h"
#include "plugin.h"
#include "string_hash.h"
#include "url.h"

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void url_options_default(UrlOptions *o)
{
    memset(o, 0, sizeof *o);
    o->net.max_bytes = 100LL * 1000 * 1000;
    o->net.timeout = 30.0;
    o->net.max_redirects = 5;
    o->max_downloads = 10000;
}

/* The network library, opened at the first network URL. */
static bool open_network(UrlLoader *u)
{
    if (u->fetcher)
        return true;
    if (u->net_failed)
        return false;
    char why[300] = "";
    u->library = plugin_open(NET_LIBRARY_NAME, why, sizeof why);
    NetApiFn fn = u->library ? (NetApiFn)plugin_function(u->library, NET_API_SYMBOL) : NULL;
    u->api = fn ? fn() : NULL;
    if (u->library && (!u->api || u->api->version != NET_API_VERSION))
        snprintf(why, sizeof why, "it is not version %d of %s", NET_API_VERSION, NET_API_SYMBOL);
    if (u->api && u->api->version == NET_API_VERSION) {
        u->fetcher = u->api->open(&u->opt.net, why, sizeof why);
        if (u->fetcher)
            return true;
    }
    snprintf(u->net_why, sizeof u->net_why, "cannot load the network library %s: %.230s", NET_LIBRARY_NAME, why);
    u->net_failed = true;
    return false;
}

/* Why a file of base may not read url: the sandbox (issue 11), or a
 * protocol this loader does not read. NULL when it may. */
static bool refused(const char *base, const char *url, UrlKind kind, char *why, size_t whyn)
{
    bool from_network = base && url_kind(base) == URL_HTTP;
    if (from_network && (kind == URL_LOCAL || kind == URL_FILE)) {
        snprintf(why, whyn, "'%s' is refused: a world from the network may not read local files", url);
        return true;
    }
    if (kind == URL_SCRIPT) {
        snprintf(why, whyn, "'%.40s...' is Script code, not a file to read", url);
        return true;
    }
    if (kind == URL_OTHER) {
        snprintf(why, whyn, "unknown protocol '%.*s:'", (int)url_scheme_length(url), url);
        return true;
    }
    return false;
}

static void request_free(NetRequest *r)
{
    free(r->path);
    free(r->final_url);
}

/* A batch for the urls not fetched yet (each once, copied): those past
 * the download cap, or all when the network library cannot be had, get
 * their reason and go last; *asked are the first ones, for the network. */
static NetRequest *prepare(UrlLoader *u, char *const *urls, size_t n, size_t *count, size_t *asked)
{
    NetRequest *batch = calloc(n ? n : 1, sizeof *batch);
    NameMap seen;
    name_map_init(&seen);
    *count = *asked = 0;
    for (size_t k = 0; batch && k < n; k++) {
        if (name_map_get(&u->fetched, urls[k]) || name_map_get(&seen, urls[k]))
            continue;
        char *copy = str_dup(urls[k]);
        if (!copy || !name_map_put(&seen, urls[k], copy)) {
            free(copy);
            continue;
        }
        batch[(*count)++].url = copy;
    }
    name_map_free(&seen);
    bool network = *count && open_network(u);
    for (size_t k = 0; k < *count; k++) {
        NetRequest *r = &batch[k];
        if (!network)
            memcpy(r->why, u->net_why, sizeof r->why);
        else if (u->downloads >= u->opt.max_downloads)
            snprintf(r->why, sizeof r->why, "more than %ld downloads for one world: not fetched", u->opt.max_downloads);
        else
            u->downloads++;
        r->ok = false;
    }
    for (size_t k = 0; network && k < *count; k++)
        if (!batch[k].why[0]) {
            NetRequest t = batch[*asked];
            batch[(*asked)++] = batch[k];
            batch[k] = t;
        }
    return batch;
}

/* The batch's results join the table (but for a URL fetched meanwhile:
 * the first answer stays, so every load sees the same bytes). */
static void store(UrlLoader *u, NetRequest *batch, size_t count)
{
    for (size_t k = 0; k < count; k++) {
        NetRequest *keep = malloc(sizeof *keep);
        if (!keep || name_map_get(&u->fetched, batch[k].url) ||
            !GROW(u->requests, u->requests_cap, u->nrequests + 1, 16) ||
            !name_map_put(&u->fetched, batch[k].url, keep)) {
            free(keep);
            free((char *)batch[k].url);
            request_free(&batch[k]);
            continue;
        }
        *keep = batch[k];
        u->requests[u->nrequests++] = keep;
    }
    free(batch);
}

/* The requests for urls not fetched yet, fetched together, now. */
static void fetch_new(UrlLoader *u, char *const *urls, size_t n)
{
    size_t count, asked;
    NetRequest *batch = prepare(u, urls, n, &count, &asked);
    if (!batch)
        return;
    if (asked)
        u->api->fetch(u->fetcher, batch, asked);
    store(u, batch, count);
}

/* ---- Fetching in the background (the player) ---- */

static void *background_fetch(void *arg)
{
    UrlLoader *u = arg;
    u->api->fetch(u->job_fetcher, u->job, u->job_asked);
    atomic_store(&u->job_done, true);
    return NULL;
}

/* A batch fetched while the caller goes on (now, when no thread can be
 * had). */
static void fetch_in_background(UrlLoader *u, char *const *urls, size_t n)
{
    url_loader_wait(u); /* one batch at a time */
    size_t count, asked;
    NetRequest *batch = prepare(u, urls, n, &count, &asked);
    if (!batch)
        return;
    char why[300];
    if (asked && !u->job_fetcher) /* its own: the calling thread keeps the other */
        u->job_fetcher = u->api->open(&u->opt.net, why, sizeof why);
    if (!asked || !u->job_fetcher) {
        if (asked)
            u->api->fetch(u->fetcher, batch, asked);
        store(u, batch, count);
        return;
    }
    u->job = batch;
    u->job_count = count;
    u->job_asked = asked;
    atomic_store(&u->job_done, false);
    if (pthread_create(&u->job_thread, NULL, background_fetch, u) != 0) {
        u->job = NULL;
        u->api->fetch(u->fetcher, batch, asked);
        store(u, batch, count);
    }
}

void url_loader_set_background(UrlLoader *u, bool background) { u->background = background; }

/* Whether url is in the batch in flight (its urls are not written while
 * it runs). */
static bool in_job(const UrlLoader *u, const char *url)
{
    for (size_t k = 0; u->job && k < u->job_count; k++)
        if (strcmp(u->job[k].url, url) == 0)
            return true;
    return false;
}

size_t url_loader_fetching(UrlLoader *u)
{
    if (u->job && atomic_load(&u->job_done))
        url_loader_wait(u);
    return u->job ? u->job_asked : 0;
}

void url_loader_wait(UrlLoader *u)
{
    if (!u->job)
        return;
    pthread_join(u->job_thread, NULL);
    store(u, u->job, u->job_count);
    u->job = NULL;
}

/* The name a data: URL's resource goes by (in diagnostics, and as the
 * base of what it names): itself when short, else its start and a hash
 * of all of it, so that two are never taken for one file; then "@" and a
 * hash of the base that named it: the same data: URL named by two files
 * is two resources, each with its file's sandbox. */
static char *data_name(const char *url, const char *base)
{
    char buf[128];
    int n = strlen(url) <= 64 ? snprintf(buf, sizeof buf, "%s", url)
                              : snprintf(buf, sizeof buf, "%.48s...(%016llx)", url, (unsigned long long)string_hash(STRING_HASH_START, url));
    if (base && n > 0 && (size_t)n < sizeof buf)
        snprintf(buf + n, sizeof buf - (size_t)n, "@%08llx", (unsigned long long)(string_hash(STRING_HASH_START, base) & 0xffffffffu));
    return str_dup(buf);
}

/* The base that stands for base: a data: resource's is the base of the
 * file that named it (what it names resolves against that, and is
 * sandboxed as that file's, issue 11); NULL for a data: URL given as the
 * world itself. */
static const char *effective_base(const UrlLoader *u, const char *base)
{
    if (!base || url_kind(base) != URL_DATA)
        return base;
    const char *referrer = name_map_get(&u->data_referrers, base);
    return referrer && referrer[0] ? referrer : NULL;
}

/* Remembers the base of the file that named the data: resource name. */
static bool remember_referrer(UrlLoader *u, const char *name, const char *base)
{
    char *copy = str_dup(base ? base : "");
    if (!copy || !GROW(u->referrers, u->referrers_cap, u->nreferrers + 1, 8) ||
        !name_map_put(&u->data_referrers, name, copy)) {
        free(copy);
        return false;
    }
    u->referrers[u->nreferrers++] = copy;
    return true;
}

static void prefetch(const Loader *l, const char *const *bases, const char *const *refs, size_t n)
{
    UrlLoader *u = l->user;
    char **urls = calloc(n ? n : 1, sizeof *urls);
    size_t count = 0;
    for (size_t k = 0; urls && k < n; k++) {
        char *fragment = NULL, *url = url_resolve(effective_base(u, bases[k]), refs[k], &fragment);
        free(fragment);
        if (url && url_kind(url) == URL_HTTP)
            urls[count++] = url;
        else
            free(url);
    }
    if (urls && u->background)
        fetch_in_background(u, urls, count);
    else if (urls)
        fetch_new(u, urls, count);
    for (size_t k = 0; k < count; k++)
        free(urls[k]);
    free(urls);
}

static bool load(const Loader *l, const char *base, const char *ref, Resource *out, char *why, size_t whyn)
{
    UrlLoader *u = l->user;
    memset(out, 0, sizeof *out);
    base = effective_base(u, base);
    char *url = url_resolve(base, ref, &out->fragment);
    if (!url) {
        snprintf(why, whyn, "out of memory");
        resource_free(out);
        return false;
    }
    UrlKind kind = url_kind(url);
    bool ok = !refused(base, url, kind, why, whyn);
    if (ok && kind == URL_DATA) {
        ok = url_data_decode(url, &out->data, &out->size, why, whyn) && (out->url = data_name(url, base)) &&
             remember_referrer(u, out->url, base);
        if (!ok && out->data)
            snprintf(why, whyn, "out of memory");
    } else if (ok && kind == URL_HTTP) {
        if (in_job(u, url)) /* on its way already: no second download */
            url_loader_wait(u);
        fetch_new(u, &url, 1);
        const NetRequest *r = name_map_get(&u->fetched, url);
        ok = r && r->ok;
        if (!r)
            snprintf(why, whyn, "out of memory");
        else if (!ok)
            snprintf(why, whyn, "%s", r->why);
        else
            ok = (out->path = str_dup(r->path)) && (out->url = str_dup(r->final_url));
        out->max_size = u->opt.net.max_bytes;
    } else if (ok) {
        ok = (out->path = url_local_path(url)) && (out->url = str_dup(out->path));
        if (!ok)
            snprintf(why, whyn, "'%s' names no local file", url);
    }
    free(url);
    if (!ok)
        resource_free(out);
    return ok;
}

bool url_loader_init(UrlLoader *u, const UrlOptions *o)
{
    memset(u, 0, sizeof *u);
    u->opt = *o;
    if (o->net.cache_dir && !(u->cache_dir = str_dup(o->net.cache_dir)))
        return false;
    u->opt.net.cache_dir = u->cache_dir;
    u->loader = (Loader){ .load = load, .prefetch = prefetch, .user = u };
    name_map_init(&u->fetched);
    name_map_init(&u->data_referrers);
    return true;
}

void url_loader_free(UrlLoader *u)
{
    if (u->job) /* quitting while a level loads: no waiting for it */
        u->api->cancel(u->job_fetcher);
    url_loader_wait(u);
    if (u->job_fetcher)
        u->api->close(u->job_fetcher);
    for (size_t k = 0; k < u->nrequests; k++) {
        request_free(u->requests[k]);
        free((char *)u->requests[k]->url);
        free(u->requests[k]);
    }
    free(u->requests);
    name_map_free(&u->fetched);
    for (size_t k = 0; k < u->nreferrers; k++)
        free(u->referrers[k]);
    free(u->referrers);
    name_map_free(&u->data_referrers);
    if (u->fetcher)
        u->api->close(u->fetcher);
    free(u->cache_dir);
    memset(u, 0, sizeof *u);
}
