/* The network fetcher through libcurl's multi interface. See net_fetch.h.
 *
 * Sandbox (issue 11): http and https only, for redirects too, at most
 * max_redirects of them; TLS peers verified (curl's default, never
 * turned off); each body capped at max_bytes, counted as it arrives (a
 * server that lies about its length or never stops is cut off); connect
 * and whole-transfer timeouts. */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include "net_fetch.h"
#include "http_cache.h"

#include <curl/curl.h>
#include <stdatomic.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <unistd.h>

#define MAX_IN_FLIGHT 16 /* transfers at once (and files open) */

struct NetFetcher {
    NetOptions opt;
    atomic_bool cancelled;   /* net_cancel, from another thread */
    HttpCache cache;
    bool cache_ok;   /* cache could be opened */
    char cache_why[300];
    CURLM *multi;
};

/* One transfer in flight. */
typedef struct {
    NetRequest *req;
    CURL *easy;
    struct curl_slist *headers;
    FILE *out;
    char *tmp;
    long long bytes, max;
    bool over;
    bool revalidating;      /* a cached entry is being checked */
    char *cached_body;
    CacheMeta cached;
    NetFetcher *f;
} Transfer;

static NetFetcher *net_open(const NetOptions *o, char *why, size_t whyn)
{
    if (curl_global_init(CURL_GLOBAL_DEFAULT) != CURLE_OK) {
        snprintf(why, whyn, "libcurl could not start");
        return NULL;
    }
    NetFetcher *f = calloc(1, sizeof *f);
    if (!f) {
        curl_global_cleanup();
        snprintf(why, whyn, "out of memory");
        return NULL;
    }
    f->opt = *o;
    f->opt.cache_dir = NULL; /* not kept: the caller's string */
    f->cache_ok = http_cache_open(&f->cache, o->cache_dir, o->no_cache, f->cache_why, sizeof f->cache_why);
    if (!f->cache_ok && !o->offline) /* without the user's cache: a private folder */
        f->cache_ok = http_cache_open(&f->cache, NULL, true, f->cache_why, sizeof f->cache_why);
    f->multi = curl_multi_init();
    if (!f->multi) {
        http_cache_close(&f->cache);
        free(f);
        curl_global_cleanup();
        snprintf(why, whyn, "libcurl could not start");
        return NULL;
    }
    return f;
}

static void net_close(NetFetcher *f)
{
    if (!f)
        return;
    curl_multi_cleanup(f->multi);
    http_cache_close(&f->cache);
    free(f);
    curl_global_cleanup();
}

static size_t write_body(char *data, size_t size, size_t n, void *user)
{
    Transfer *t = user;
    size_t len = size * n;
    if (t->bytes + (long long)len > t->max) {
        t->over = true;
        return 0; /* curl stops with CURLE_WRITE_ERROR */
    }
    if (!t->out && !(t->out = http_cache_begin(&t->f->cache, &t->tmp)))
        return 0;
    t->bytes += (long long)len;
    return fwrite(data, 1, len, t->out);
}

/* A header of the last response (after redirects), copied into buf, or
 * NULL: for a list header (Cache-Control) every line of it joined by ", "
 * (RFC 9110 5.3), for another its last line. *over: it did not fit. */
static const char *header(CURL *easy, const char *name, bool list, char *buf, size_t n, bool *over)
{
    struct curl_header *h = NULL;
    size_t used = 0;
    buf[0] = '\0';
    *over = false;
    for (size_t k = 0; curl_easy_header(easy, name, k, CURLH_HEADER, -1, &h) == CURLHE_OK && h; k++) {
        if (!list)
            used = 0;
        int w = snprintf(buf + used, n - used, "%s%s", used ? ", " : "", h->value);
        if (w < 0 || (size_t)w >= n - used) {
            *over = true;
            return NULL;
        }
        used += (size_t)w;
        if (k + 1 >= h->amount)
            break;
    }
    return used ? buf : NULL;
}

/* max-age=N in a Cache-Control value; -1 when absent. */
static double directive_seconds(const char *cc, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = cc; p && *p;) {
        while (*p == ' ' || *p == ',')
            p++;
        if (strncasecmp(p, name, n) == 0 && p[n] == '=')
            return strtod(p + n + 1, NULL);
        p = strchr(p, ',');
    }
    return -1;
}

static bool has_directive(const char *cc, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = cc; p && *p;) {
        while (*p == ' ' || *p == ',')
            p++;
        if (strncasecmp(p, name, n) == 0 && (p[n] == '\0' || p[n] == ',' || p[n] == ' ' || p[n] == '='))
            return true;
        p = strchr(p, ',');
    }
    return false;
}

/* The response's freshness (RFC 9111 4.2) and validators; false for
 * no-store. */
static bool response_meta(CURL *easy, CacheMeta *m, double now)
{
    char b[6][4096];
    bool cc_over, over;
    const char *cc = header(easy, "Cache-Control", true, b[0], sizeof b[0], &cc_over);
    const char *date = header(easy, "Date", false, b[1], sizeof b[1], &over);
    const char *expires = header(easy, "Expires", false, b[2], sizeof b[2], &over);
    const char *modified = header(easy, "Last-Modified", false, b[3], sizeof b[3], &over);
    const char *etag = header(easy, "ETag", false, b[4], sizeof b[4], &over);
    const char *age = header(easy, "Age", false, b[5], sizeof b[5], &over);
    if (cc_over) /* directives we could not read all of: not stored */
        cc = "no-store";
    const char *final = NULL;
    curl_easy_getinfo(easy, CURLINFO_EFFECTIVE_URL, &final);
    m->final_url = final ? strdup(final) : NULL;
    m->etag = etag ? strdup(etag) : NULL;
    m->modified = modified ? strdup(modified) : NULL;
    m->stored = now;
    double served = date ? (double)curl_getdate(date, NULL) : -1;
    if (served < 0)
        served = now;
    double lifetime = 0, max_age = directive_seconds(cc, "max-age");
    if (has_directive(cc, "no-cache"))
        lifetime = 0; /* stored, but checked every time */
    else if (max_age >= 0)
        lifetime = max_age;
    else if (expires) {
        double e = (double)curl_getdate(expires, NULL);
        lifetime = e > served ? e - served : 0;
    } else if (modified) {
        /* 4.2.2: a tenth of the time since it last changed, at most a day */
        double lm = (double)curl_getdate(modified, NULL);
        lifetime = lm >= 0 && served > lm ? (served - lm) / 10 : 0;
        if (lifetime > 86400)
            lifetime = 86400;
    }
    double already = age ? strtod(age, NULL) : 0;
    m->fresh_until = now + lifetime - (already > 0 ? already : 0);
    return !has_directive(cc, "no-store");
}

static void fail(NetRequest *r, const char *fmt, const char *arg)
{
    r->ok = false;
    snprintf(r->why, sizeof r->why, fmt, arg);
}

/* Why a transfer failed, in the words of issue 11. */
static void explain(Transfer *t, CURLcode rc)
{
    NetRequest *r = t->req;
    const NetOptions *o = &t->f->opt;
    long os_errno = 0;
    curl_easy_getinfo(t->easy, CURLINFO_OS_ERRNO, &os_errno);
    switch (rc) {
    case CURLE_COULDNT_RESOLVE_HOST:
        fail(r, "host not found", NULL);
        break;
    case CURLE_COULDNT_CONNECT:
        if (os_errno == ECONNREFUSED)
            fail(r, "connection refused", NULL);
        else
            fail(r, "cannot connect: %s", os_errno ? strerror((int)os_errno) : "no route");
        break;
    case CURLE_OPERATION_TIMEDOUT:
        snprintf(r->why, sizeof r->why, "timed out after %g s (--net-timeout)", o->timeout);
        break;
    case CURLE_TOO_MANY_REDIRECTS:
        snprintf(r->why, sizeof r->why, "more than %d redirects", o->max_redirects);
        break;
    case CURLE_UNSUPPORTED_PROTOCOL:
        fail(r, "redirected to a protocol other than http or https: refused", NULL);
        break;
    case CURLE_FILESIZE_EXCEEDED:
        snprintf(r->why, sizeof r->why, "larger than %lld bytes (--max-fetch)", o->max_bytes);
        break;
    case CURLE_WRITE_ERROR:
        if (t->over)
            snprintf(r->why, sizeof r->why, "larger than %lld bytes (--max-fetch)", o->max_bytes);
        else
            fail(r, "cannot write the download: %s", t->tmp ? strerror(errno) : "no cache folder");
        break;
    case CURLE_PEER_FAILED_VERIFICATION:
    case CURLE_SSL_CACERT_BADFILE:
    case CURLE_SSL_CONNECT_ERROR:
        fail(r, "TLS: %s", curl_easy_strerror(rc));
        break;
    case CURLE_URL_MALFORMAT:
        fail(r, "malformed URL", NULL);
        break;
    case CURLE_PARTIAL_FILE:
    case CURLE_RECV_ERROR:
    case CURLE_GOT_NOTHING:
        fail(r, "the server closed the connection early (%s)", curl_easy_strerror(rc));
        break;
    default:
        fail(r, "%s", curl_easy_strerror(rc));
        break;
    }
    r->ok = false;
}

static bool start(NetFetcher *f, Transfer *t)
{
    const NetOptions *o = &f->opt;
    NetRequest *r = t->req;
    t->f = f;
    t->max = o->max_bytes;
    t->easy = curl_easy_init();
    if (!t->easy) {
        fail(r, "out of memory", NULL);
        return false;
    }
    CURL *e = t->easy;
    /* the sandbox first: without it, no transfer */
    if (curl_easy_setopt(e, CURLOPT_PROTOCOLS_STR, "http,https") != CURLE_OK ||
        curl_easy_setopt(e, CURLOPT_REDIR_PROTOCOLS_STR, "http,https") != CURLE_OK) {
        fail(r, "this libcurl cannot be limited to http and https: nothing fetched", NULL);
        curl_easy_cleanup(e);
        t->easy = NULL;
        return false;
    }
    curl_easy_setopt(e, CURLOPT_URL, r->url);
    curl_easy_setopt(e, CURLOPT_FOLLOWLOCATION, 1L);
    curl_easy_setopt(e, CURLOPT_MAXREDIRS, (long)o->max_redirects);
    curl_easy_setopt(e, CURLOPT_CONNECTTIMEOUT_MS, (long)(o->timeout * 1000));
    curl_easy_setopt(e, CURLOPT_TIMEOUT_MS, (long)(o->timeout * 1000));
    curl_easy_setopt(e, CURLOPT_MAXFILESIZE_LARGE, (curl_off_t)o->max_bytes);
    curl_easy_setopt(e, CURLOPT_ACCEPT_ENCODING, ""); /* gzip bodies counted as inflated */
    curl_easy_setopt(e, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(e, CURLOPT_USERAGENT, "vrml97-runtime/1 (libcurl)");
    curl_easy_setopt(e, CURLOPT_WRITEFUNCTION, write_body);
    curl_easy_setopt(e, CURLOPT_WRITEDATA, t);
    curl_easy_setopt(e, CURLOPT_PRIVATE, t);
    if (t->revalidating) {
        char line[1200];
        if (t->cached.etag) {
            snprintf(line, sizeof line, "If-None-Match: %s", t->cached.etag);
            t->headers = curl_slist_append(t->headers, line);
        }
        if (t->cached.modified) {
            snprintf(line, sizeof line, "If-Modified-Since: %s", t->cached.modified);
            t->headers = curl_slist_append(t->headers, line);
        }
        curl_easy_setopt(e, CURLOPT_HTTPHEADER, t->headers);
    }
    if (curl_multi_add_handle(f->multi, e) != CURLM_OK) {
        fail(r, "libcurl refused the transfer", NULL);
        curl_easy_cleanup(e);
        t->easy = NULL;
        return false;
    }
    return true;
}

static void from_cache(NetRequest *r, char **body, CacheMeta *m)
{
    r->ok = true;
    r->from_cache = true;
    r->path = *body;
    r->final_url = m->final_url;
    *body = NULL;
    m->final_url = NULL;
}

/* A transfer ended with rc: the request gets its body or its reason. */
static void finish(NetFetcher *f, Transfer *t, CURLcode rc)
{
    NetRequest *r = t->req;
    long status = 0;
    curl_easy_getinfo(t->easy, CURLINFO_RESPONSE_CODE, &status);
    if (t->out && fclose(t->out) != 0 && rc == CURLE_OK)
        rc = CURLE_WRITE_ERROR;
    t->out = NULL;
    double now = (double)time(NULL);
    CacheMeta m = { 0 };
    if (rc != CURLE_OK) {
        explain(t, rc);
    } else if (status == 304 && t->revalidating) {
        bool store = response_meta(t->easy, &m, now);
        free(m.final_url);
        m.final_url = strdup(t->cached.final_url);
        /* RFC 9111 4.3.4: the stored validators stay where the 304 has
         * none; the body is the one found */
        if (!m.etag && t->cached.etag)
            m.etag = strdup(t->cached.etag);
        if (!m.modified && t->cached.modified)
            m.modified = strdup(t->cached.modified);
        m.inode = t->cached.inode;
        m.size = t->cached.size;
        if (store)
            http_cache_refresh(&f->cache, r->url, &m);
        from_cache(r, &t->cached_body, &t->cached);
    } else if (status < 200 || status > 299) {
        snprintf(r->why, sizeof r->why, "HTTP %ld", status);
    } else {
        if (!t->tmp) { /* an empty body: an empty file */
            FILE *empty = http_cache_begin(&f->cache, &t->tmp);
            if (empty)
                fclose(empty);
        }
        bool store = response_meta(t->easy, &m, now) && status == 200;
        if (t->tmp && m.final_url && http_cache_commit(&f->cache, r->url, t->tmp, &m, store, &r->path)) {
            r->ok = true;
            r->final_url = m.final_url;
            m.final_url = NULL;
        } else {
            fail(r, "cannot keep the download: %.200s", f->cache.dir ? strerror(errno) : f->cache_why);
        }
        free(t->tmp);
        t->tmp = NULL;
    }
    cache_meta_free(&m);
    if (t->tmp) { /* what a failed transfer wrote */
        unlink(t->tmp);
        free(t->tmp);
        t->tmp = NULL;
    }
    curl_multi_remove_handle(f->multi, t->easy);
    curl_easy_cleanup(t->easy);
    t->easy = NULL;
    curl_slist_free_all(t->headers);
    t->headers = NULL;
    free(t->cached_body);
    t->cached_body = NULL;
    cache_meta_free(&t->cached);
}

/* A transfer stopped before its end: nothing of it is kept. */
static void finish_cancelled(NetFetcher *f, Transfer *t)
{
    if (t->out)
        fclose(t->out);
    t->out = NULL;
    if (t->tmp)
        unlink(t->tmp);
    free(t->tmp);
    t->tmp = NULL;
    t->req->ok = false;
    curl_multi_remove_handle(f->multi, t->easy);
    curl_easy_cleanup(t->easy);
    t->easy = NULL;
}

static void net_cancel(NetFetcher *f)
{
    atomic_store(&f->cancelled, true);
    curl_multi_wakeup(f->multi); /* out of its poll at once */
}

static void net_fetch(NetFetcher *f, NetRequest *reqs, size_t n)
{
    Transfer *ts = calloc(n ? n : 1, sizeof *ts);
    if (!ts) {
        for (size_t k = 0; k < n; k++)
            fail(&reqs[k], "out of memory", NULL);
        return;
    }
    double now = (double)time(NULL);
    size_t next = 0, running = 0;
    for (size_t k = 0; k < n; k++) {
        NetRequest *r = &reqs[k];
        Transfer *t = &ts[k];
        t->req = r;
        r->ok = false;
        r->from_cache = false;
        r->why[0] = '\0';
        if (!f->cache_ok) {
            snprintf(r->why, sizeof r->why, "%s", f->cache_why);
            t->req = NULL;
            continue;
        }
        if (http_cache_find(&f->cache, r->url, &t->cached_body, &t->cached)) {
            if (f->opt.offline || now < t->cached.fresh_until) {
                from_cache(r, &t->cached_body, &t->cached);
                cache_meta_free(&t->cached);
                t->req = NULL;
                continue;
            }
            /* validators go with the request only when no redirect led
             * to the body: curl would send them to every hop */
            t->revalidating = (t->cached.etag || t->cached.modified) && strcmp(t->cached.final_url, r->url) == 0;
        } else if (f->opt.offline) {
            snprintf(r->why, sizeof r->why, "not in the cache (--offline)");
            t->req = NULL;
        }
    }
    for (;;) {
        if (atomic_load(&f->cancelled)) { /* what is left ends here */
            for (size_t k = 0; k < n; k++)
                if (ts[k].easy) {
                    snprintf(ts[k].req->why, sizeof ts[k].req->why, "cancelled");
                    finish_cancelled(f, &ts[k]);
                }
            for (; next < n; next++)
                if (ts[next].req)
                    snprintf(ts[next].req->why, sizeof ts[next].req->why, "cancelled");
            break;
        }
        while (running < MAX_IN_FLIGHT && next < n) {
            Transfer *t = &ts[next++];
            if (t->req && start(f, t))
                running++;
        }
        if (!running)
            break;
        int still = 0;
        curl_multi_perform(f->multi, &still);
        CURLMsg *msg;
        int left;
        while ((msg = curl_multi_info_read(f->multi, &left))) {
            if (msg->msg != CURLMSG_DONE)
                continue;
            Transfer *t = NULL;
            curl_easy_getinfo(msg->easy_handle, CURLINFO_PRIVATE, (char **)&t);
            CURLcode rc = msg->data.result;
            finish(f, t, rc);
            running--;
        }
        if (running && still)
            curl_multi_poll(f->multi, NULL, 0, 200, NULL);
    }
    for (size_t k = 0; k < n; k++) { /* those that never started */
        curl_slist_free_all(ts[k].headers);
        free(ts[k].cached_body);
        cache_meta_free(&ts[k].cached);
    }
    free(ts);
}

static const NetApi api = { NET_API_VERSION, net_open, net_fetch, net_close, net_cancel };

__attribute__((visibility("default"))) const NetApi *vrml_net_api(void) { return &api; }
