/* Sources of world bytes, and the local-file loader. zlib's gzread reads
 * plain files transparently and decompresses gzip ones, deciding by the
 * magic bytes; memory sources that start with them are inflated the same
 * way (a file fetched over the network arrives as bytes). */
#include "resource.h"
#include "alloc.h"
#include "url.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

struct Source {
    gzFile gz;          /* file sources */
    const char *data;   /* memory sources */
    size_t size, pos;
    bool inflating;     /* data is gzip: z inflates it */
    bool ended;         /* the last gzip member ended */
    z_stream z;
};

Source *source_open_file(const char *path, char *err, size_t errn)
{
    Source *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, errn, "out of memory");
        return NULL;
    }
    errno = 0;
    s->gz = gzopen(path, "rb");
    if (!s->gz) {
        snprintf(err, errn, "cannot open '%s': %s", path, errno ? strerror(errno) : "out of memory");
        free(s);
        return NULL;
    }
    gzbuffer(s->gz, 128 * 1024);
    return s;
}

static bool is_gzip(const char *data, size_t size)
{
    return size >= 2 && (unsigned char)data[0] == 0x1f && (unsigned char)data[1] == 0x8b;
}

Source *source_open_memory(const char *data, size_t size)
{
    Source *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->data = data;
    s->size = size;
    if (is_gzip(data, size)) {
        /* 16 + MAX_WBITS: a gzip header and trailer around deflate data */
        if (inflateInit2(&s->z, 16 + MAX_WBITS) != Z_OK) {
            free(s);
            return NULL;
        }
        s->inflating = true;
        s->z.next_in = (Bytef *)data;
        s->z.avail_in = 0;
    }
    return s;
}

/* Inflates up to n bytes into dst; members follow each other (RFC 1952
 * 2.2), as gzread reads them. */
static size_t inflate_read(Source *s, char *dst, size_t n, bool *failed)
{
    if (n > (1u << 30))
        n = 1u << 30;
    s->z.next_out = (Bytef *)dst;
    s->z.avail_out = (uInt)n;
    while (s->z.avail_out && !s->ended) {
        if (!s->z.avail_in) {
            size_t left = s->size - s->pos, chunk = left < (1u << 30) ? left : (1u << 30);
            if (!chunk) {
                *failed = true; /* the stream stops before its end */
                break;
            }
            s->z.next_in = (Bytef *)(s->data + s->pos);
            s->z.avail_in = (uInt)chunk;
            s->pos += chunk;
        }
        int rc = inflate(&s->z, Z_NO_FLUSH);
        if (rc == Z_STREAM_END) {
            /* on from the byte after this member */
            s->pos = (size_t)((const char *)s->z.next_in - s->data);
            s->z.avail_in = 0;
            if (is_gzip(s->data + s->pos, s->size - s->pos))
                inflateReset(&s->z);
            else
                s->ended = true; /* what follows the last member is ignored */
        } else if (rc != Z_OK && !(rc == Z_BUF_ERROR && s->z.avail_in == 0)) {
            *failed = true;
            break;
        }
    }
    return n - s->z.avail_out;
}

void source_close(Source *s)
{
    if (!s)
        return;
    if (s->gz)
        gzclose(s->gz);
    if (s->inflating)
        inflateEnd(&s->z);
    free(s);
}

size_t source_read(void *source, char *dst, size_t n, bool *failed)
{
    Source *s = source;
    if (s->inflating)
        return inflate_read(s, dst, n, failed);
    if (!s->gz) {
        size_t k = s->size - s->pos < n ? s->size - s->pos : n;
        memcpy(dst, s->data + s->pos, k);
        s->pos += k;
        return k;
    }
    if (n > (1u << 30))
        n = 1u << 30;
    int got = gzread(s->gz, dst, (unsigned)n);
    if (got < 0) {
        *failed = true;
        return 0;
    }
    if (got == 0) {
        int e;
        gzerror(s->gz, &e);
        /* a truncated gzip stream reads as end of data with Z_BUF_ERROR */
        if (e != Z_OK && e != Z_STREAM_END)
            *failed = true;
    }
    return (size_t)got;
}

char *resource_resolve_local(const char *base, const char *ref, char **fragment)
{
    *fragment = NULL;
    UrlKind kind = url_kind(ref);
    if (kind != URL_LOCAL && kind != URL_FILE)
        return NULL;
    return url_resolve(base && url_kind(base) == URL_HTTP ? NULL : base, ref, fragment);
}

Source *source_open_resource(const Resource *r, char *err, size_t errn)
{
    if (r->path)
        return source_open_file(r->path, err, errn);
    Source *s = source_open_memory(r->data, r->size);
    if (!s)
        snprintf(err, errn, "out of memory");
    return s;
}

void resource_free(Resource *r)
{
    free(r->url);
    free(r->path);
    free(r->data);
    free(r->fragment);
    memset(r, 0, sizeof *r);
}

static bool load_local(const Loader *l, const char *base, const char *ref, Resource *out, char *why, size_t whyn)
{
    (void)l;
    memset(out, 0, sizeof *out);
    char *path = resource_resolve_local(base, ref, &out->fragment);
    if (!path) {
        snprintf(why, whyn, "'%s' is not a local file (URL fetching is not supported yet)", ref);
        resource_free(out);
        return false;
    }
    out->path = path;
    out->url = str_dup(path);
    if (!out->url) {
        snprintf(why, whyn, "out of memory");
        resource_free(out);
        return false;
    }
    return true;
}

static bool load_none(const Loader *l, const char *base, const char *ref, Resource *out, char *why, size_t whyn)
{
    (void)l;
    (void)base;
    memset(out, 0, sizeof *out);
    snprintf(why, whyn, "'%s' is not read: this world is read from memory only", ref);
    return false;
}

const Loader loader_local = { .load = load_local };
const Loader loader_none = { .load = load_none };

void loader_prefetch(const Loader *l, const char *const *bases, const char *const *refs, size_t n)
{
    if (l && l->prefetch)
        l->prefetch(l, bases, refs, n);
}

bool loader_load(const Loader *l, const char *base, const char *ref, Resource *out, char *why, size_t whyn)
{
    if (!l)
        l = &loader_local;
    return l->load(l, base, ref, out, why, whyn);
}
