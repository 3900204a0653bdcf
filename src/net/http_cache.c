/* The disk cache. See http_cache.h. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, strdup */
#include "http_cache.h"
#include "../core/folders.h"
#include "../core/string_hash.h"

#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static char *user_cache_dir(void)
{
    const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
    char buf[4096];
    if (xdg && xdg[0] == '/') /* the XDG spec: relative ones are ignored */
        snprintf(buf, sizeof buf, "%s/vrml", xdg);
    else if (home && home[0])
        snprintf(buf, sizeof buf, "%s/.cache/vrml", home);
    else
        return NULL;
    return strdup(buf);
}

/* Temporary files a day old: what a process that crashed mid-download
 * left (a live one finishes its files well within that). */
static void sweep(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[4400];
    time_t day_ago = time(NULL) - 86400;
    while (d && (e = readdir(d))) {
        struct stat st;
        if (strncmp(e->d_name, "tmp-", 4) != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (stat(path, &st) == 0 && st.st_mtime < day_ago)
            unlink(path);
    }
    if (d)
        closedir(d);
}

bool http_cache_open(HttpCache *c, const char *dir, bool private_dir, char *why, size_t whyn)
{
    memset(c, 0, sizeof *c);
    if (private_dir) {
        const char *tmp = getenv("TMPDIR");
        char buf[4096];
        snprintf(buf, sizeof buf, "%s/vrml-fetch-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
        if (!mkdtemp(buf)) {
            snprintf(why, whyn, "cannot make a folder for downloads: %s", strerror(errno));
            return false;
        }
        c->dir = strdup(buf);
        c->remove_at_end = true;
    } else {
        c->dir = dir ? strdup(dir) : user_cache_dir();
        c->readable = true;
        if (!c->dir) {
            snprintf(why, whyn, "no cache folder: neither XDG_CACHE_HOME nor HOME is set");
            return false;
        }
        if (!make_folders(c->dir, 0700)) {
            snprintf(why, whyn, "cannot make the cache folder %s: %s", c->dir, strerror(errno));
            free(c->dir);
            c->dir = NULL;
            return false;
        }
        sweep(c->dir);
    }
    return c->dir != NULL;
}

/* Every file in a folder of our own (flat), and the folder. */
static void remove_folder(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[4400];
    while (d && (e = readdir(d))) {
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unlink(path);
    }
    if (d)
        closedir(d);
    rmdir(dir);
}

void http_cache_close(HttpCache *c)
{
    for (size_t k = 0; k < c->nown; k++) {
        unlink(c->own[k]);
        free(c->own[k]);
    }
    free(c->own);
    if (c->dir && c->remove_at_end)
        remove_folder(c->dir);
    free(c->dir);
    memset(c, 0, sizeof *c);
}

/* The file name of url's entry: two string hashes from two starts, as
 * 32 hex digits. The meta holds the URL, so a clash is a miss. */
static void entry_name(const char *url, char out[33])
{
    uint64_t a = string_hash(STRING_HASH_START, url), b = string_hash(0x84222325cbf29ce4u, url);
    snprintf(out, 33, "%016llx%016llx", (unsigned long long)a, (unsigned long long)b);
}

static char *entry_path(const HttpCache *c, const char *url, const char *suffix)
{
    char name[33], buf[4200];
    entry_name(url, name);
    snprintf(buf, sizeof buf, "%s/%s%s", c->dir, name, suffix);
    return strdup(buf);
}

void cache_meta_free(CacheMeta *m)
{
    free(m->final_url);
    free(m->etag);
    free(m->modified);
    memset(m, 0, sizeof *m);
}

/* One "key value" line's value, or NULL. */
static char *meta_value(char *line, const char *key)
{
    size_t n = strlen(key);
    if (strncmp(line, key, n) != 0 || line[n] != ' ')
        return NULL;
    char *v = line + n + 1;
    v[strcspn(v, "\n")] = '\0';
    return v;
}

bool http_cache_find(HttpCache *c, const char *url, char **body, CacheMeta *meta)
{
    memset(meta, 0, sizeof *meta);
    *body = NULL;
    if (!c->readable)
        return false;
    char *mpath = entry_path(c, url, ".meta");
    FILE *f = mpath ? fopen(mpath, "r") : NULL;
    free(mpath);
    if (!f)
        return false;
    char line[8192], *v;
    bool url_matches = false, header = false;
    unsigned long long inode = 0, size = 0; /* what the meta says */
    while (fgets(line, sizeof line, f)) {
        if (strcmp(line, "vrml-cache 1\n") == 0)
            header = true;
        else if ((v = meta_value(line, "url")))
            url_matches = strcmp(v, url) == 0;
        else if ((v = meta_value(line, "final")))
            meta->final_url = strdup(v);
        else if ((v = meta_value(line, "etag")))
            meta->etag = strdup(v);
        else if ((v = meta_value(line, "modified")))
            meta->modified = strdup(v);
        else if ((v = meta_value(line, "stored")))
            meta->stored = strtod(v, NULL);
        else if ((v = meta_value(line, "fresh-until")))
            meta->fresh_until = strtod(v, NULL);
        else if ((v = meta_value(line, "inode")))
            inode = strtoull(v, NULL, 10);
        else if ((v = meta_value(line, "size")))
            size = strtoull(v, NULL, 10);
    }
    fclose(f);
    *body = entry_path(c, url, ".body");
    struct stat st;
    /* the body the meta was written for, whole */
    if (!header || !url_matches || !meta->final_url || !*body || stat(*body, &st) != 0 ||
        (unsigned long long)st.st_ino != inode || (unsigned long long)st.st_size != size) {
        free(*body);
        *body = NULL;
        cache_meta_free(meta);
        return false;
    }
    meta->inode = inode;
    meta->size = size;
    return true;
}

FILE *http_cache_begin(HttpCache *c, char **tmp)
{
    char buf[4200];
    snprintf(buf, sizeof buf, "%s/tmp-%ld-XXXXXX", c->dir, (long)getpid());
    int fd = mkstemp(buf); /* a name no other process has */
    *tmp = fd >= 0 ? strdup(buf) : NULL;
    FILE *f = *tmp ? fdopen(fd, "wb") : NULL;
    if (!f && fd >= 0) {
        close(fd);
        unlink(buf);
        free(*tmp);
        *tmp = NULL;
    }
    return f;
}

/* Writes the meta file of url for the body m names (inode, size): one
 * another writer renamed in meanwhile does not match it. */
static bool write_meta(HttpCache *c, const char *url, const CacheMeta *m)
{
    char *tmp = NULL, *final = entry_path(c, url, ".meta");
    FILE *f = http_cache_begin(c, &tmp);
    bool ok = f && final;
    if (ok) {
        fprintf(f, "vrml-cache 1\nurl %s\nfinal %s\nstored %.3f\nfresh-until %.3f\n", url, m->final_url, m->stored,
                m->fresh_until);
        if (m->etag)
            fprintf(f, "etag %s\n", m->etag);
        if (m->modified)
            fprintf(f, "modified %s\n", m->modified);
        fprintf(f, "inode %llu\nsize %llu\n", m->inode, m->size);
    }
    if (f)
        ok = fclose(f) == 0 && ok;
    ok = ok && rename(tmp, final) == 0;
    if (!ok && tmp)
        unlink(tmp);
    free(tmp);
    free(final);
    return ok;
}

bool http_cache_commit(HttpCache *c, const char *url, const char *tmp, const CacheMeta *meta, bool store,
                       char **body)
{
    if (!store || !c->readable) {
        /* kept apart under its temporary name, the process's own, and
         * removed at the end */
        char **own = realloc(c->own, (c->nown + 1) * sizeof *own);
        *body = strdup(tmp);
        if (own)
            c->own = own;
        if (!own || !*body || !(own[c->nown] = strdup(tmp))) {
            unlink(tmp);
            free(*body);
            *body = NULL;
            return false;
        }
        c->nown++;
        return true;
    }
    *body = entry_path(c, url, ".body");
    struct stat st; /* the inode stays through the rename */
    if (!*body || stat(tmp, &st) != 0 || rename(tmp, *body) != 0) {
        unlink(tmp);
        free(*body);
        *body = NULL;
        return false;
    }
    CacheMeta m = *meta;
    m.inode = (unsigned long long)st.st_ino;
    m.size = (unsigned long long)st.st_size;
    write_meta(c, url, &m); /* without it the body is a miss */
    return true;
}

bool http_cache_refresh(HttpCache *c, const char *url, const CacheMeta *meta)
{
    return write_meta(c, url, meta);
}
