/* URLs: kinds, resolution, data: bytes. See url.h. */
#include "url.h"
#include "alloc.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

size_t url_scheme_length(const char *ref)
{
    /* RFC 3986 3.1: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":" */
    const char *p = ref;
    if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z')))
        return 0;
    while ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') || *p == '+' ||
           *p == '-' || *p == '.')
        p++;
    return *p == ':' && p - ref > 1 ? (size_t)(p - ref) : 0; /* one letter: a drive */
}

static bool scheme_is(const char *ref, size_t n, const char *name)
{
    return strlen(name) == n && strncasecmp(ref, name, n) == 0;
}

UrlKind url_kind(const char *ref)
{
    size_t n = url_scheme_length(ref);
    if (!n)
        return URL_LOCAL;
    if (scheme_is(ref, n, "http") || scheme_is(ref, n, "https"))
        return URL_HTTP;
    if (scheme_is(ref, n, "file"))
        return URL_FILE;
    if (scheme_is(ref, n, "data"))
        return URL_DATA;
    if (scheme_is(ref, n, "javascript") || scheme_is(ref, n, "vrmlscript"))
        return URL_SCRIPT;
    return URL_OTHER;
}

/* ---- RFC 3986 references ---- */

/* The parts of a reference (5.2 / appendix B); each a slice of it, with
 * len -1 for a part that is not there. */
typedef struct {
    const char *s;
    int len;
} Part;

typedef struct {
    Part scheme, authority, path, query;
} Ref;

static Ref split_ref(const char *r)
{
    Ref o = { { r, -1 }, { r, -1 }, { r, 0 }, { r, -1 } };
    size_t sl = url_scheme_length(r);
    if (sl) {
        o.scheme = (Part){ r, (int)sl };
        r += sl + 1;
    }
    if (r[0] == '/' && r[1] == '/') {
        r += 2;
        size_t a = strcspn(r, "/?#");
        o.authority = (Part){ r, (int)a };
        r += a;
    }
    size_t p = strcspn(r, "?#");
    o.path = (Part){ r, (int)p };
    r += p;
    if (*r == '?') {
        size_t q = strcspn(r + 1, "#");
        o.query = (Part){ r + 1, (int)q };
    }
    return o;
}

/* 5.2.4: "." and ".." segments of path (len bytes) removed, into out
 * (room for len + 1). */
static void remove_dots(const char *in, size_t len, char *out)
{
    size_t o = 0, i = 0;
    while (i < len) {
        const char *p = in + i;
        size_t left = len - i;
        if (left >= 3 && strncmp(p, "../", 3) == 0)
            i += 3;
        else if (left >= 2 && strncmp(p, "./", 2) == 0)
            i += 2;
        else if (left >= 3 && strncmp(p, "/./", 3) == 0)
            i += 2;
        else if (left == 2 && strncmp(p, "/.", 2) == 0) {
            out[o++] = '/';
            i += 2;
        } else if ((left >= 4 && strncmp(p, "/../", 4) == 0) || (left == 3 && strncmp(p, "/..", 3) == 0)) {
            while (o > 0 && out[o - 1] != '/')
                o--;
            if (o > 0)
                o--; /* the slash before the last segment */
            if (left == 3)
                out[o++] = '/';
            i += 3; /* "/../x" goes on as "/x" */
        } else if ((left == 1 && p[0] == '.') || (left == 2 && strncmp(p, "..", 2) == 0)) {
            i = len;
        } else {
            /* the first segment, with its leading slash */
            size_t k = 1;
            while (k < left && p[k] != '/')
                k++;
            memcpy(out + o, p, k);
            o += k;
            i += k;
        }
    }
    out[o] = '\0';
}

/* Appends n bytes of s to the string being built, escaping what may not
 * appear in a URL unescaped (spaces, controls, bytes over 127), as
 * browsers do with such references. */
static void put(char *out, size_t *o, const char *s, size_t n)
{
    static const char hex[] = "0123456789ABCDEF";
    for (size_t k = 0; k < n; k++) {
        unsigned char c = (unsigned char)s[k];
        if (c <= 0x20 || c >= 0x7f) {
            out[(*o)++] = '%';
            out[(*o)++] = hex[c >> 4];
            out[(*o)++] = hex[c & 15];
        } else {
            out[(*o)++] = (char)c;
        }
    }
}

/* 5.2.2 with strict parsing; ref has no fragment. */
static char *resolve_network(const char *base, const char *ref)
{
    Ref b = split_ref(base), r = split_ref(ref);
    size_t blen = strlen(base), rlen = strlen(ref);
    /* the merged path is at most base's and ref's paths together */
    char *merged = malloc(blen + rlen + 2), *path = malloc(blen + rlen + 2);
    char *out = malloc(3 * (blen + rlen) + 8);
    if (!merged || !path || !out) {
        free(merged);
        free(path);
        free(out);
        return NULL;
    }
    Part scheme = b.scheme, authority = b.authority, query = r.query;
    if (r.scheme.len >= 0) {
        scheme = r.scheme;
        authority = r.authority;
        remove_dots(r.path.s, (size_t)r.path.len, path);
    } else if (r.authority.len >= 0) {
        authority = r.authority;
        remove_dots(r.path.s, (size_t)r.path.len, path);
    } else if (r.path.len == 0) {
        memcpy(path, b.path.s, (size_t)b.path.len);
        path[b.path.len] = '\0';
        if (query.len < 0)
            query = b.query;
    } else if (r.path.s[0] == '/') {
        remove_dots(r.path.s, (size_t)r.path.len, path);
    } else {
        size_t m = 0;
        if (b.authority.len >= 0 && b.path.len == 0) {
            merged[m++] = '/';
        } else {
            const char *slash = NULL;
            for (int k = 0; k < b.path.len; k++)
                if (b.path.s[k] == '/')
                    slash = b.path.s + k;
            if (slash) {
                m = (size_t)(slash - b.path.s) + 1;
                memcpy(merged, b.path.s, m);
            }
        }
        memcpy(merged + m, r.path.s, (size_t)r.path.len);
        m += (size_t)r.path.len;
        remove_dots(merged, m, path);
    }
    size_t o = 0;
    if (scheme.len >= 0) {
        for (int k = 0; k < scheme.len; k++) /* 3.1: schemes compare lowercased */
            out[o++] = (char)(scheme.s[k] >= 'A' && scheme.s[k] <= 'Z' ? scheme.s[k] + 32 : scheme.s[k]);
        out[o++] = ':';
    }
    if (authority.len >= 0) {
        out[o++] = '/';
        out[o++] = '/';
        put(out, &o, authority.s, (size_t)authority.len);
    }
    put(out, &o, path, strlen(path));
    if (query.len >= 0) {
        out[o++] = '?';
        put(out, &o, query.s, (size_t)query.len);
    }
    out[o] = '\0';
    free(merged);
    free(path);
    return out;
}

static int hex_value(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if ((c | 32) >= 'a' && (c | 32) <= 'f')
        return (c | 32) - 'a' + 10;
    return -1;
}

/* %XX decoded in place; the length decoded (a %00 is a byte too). */
static size_t percent_decode(char *s)
{
    char *o = s;
    for (const char *p = s; *p; p++) {
        int hi = p[0] == '%' ? hex_value(p[1]) : -1, lo = hi >= 0 ? hex_value(p[2]) : -1;
        if (lo >= 0) {
            *o++ = (char)(hi * 16 + lo);
            p += 2;
        } else {
            *o++ = *p;
        }
    }
    *o = '\0';
    return (size_t)(o - s);
}

char *url_local_path(const char *url)
{
    UrlKind k = url_kind(url);
    if (k == URL_LOCAL)
        return str_dup(url);
    if (k != URL_FILE)
        return NULL;
    const char *p = url + 5;
    if (strncmp(p, "//", 2) == 0) {
        p += 2; /* file://host/path: only the local host ("" or localhost) */
        if (strncasecmp(p, "localhost", 9) == 0)
            p += 9;
        if (*p != '/')
            return NULL;
    }
    char *path = str_dup(p);
    if (path)
        percent_decode(path);
    return path;
}

/* "." segments and "dir/.." pairs out of a local path, in place, as
 * 4.5.3 resolves URLs (so that one file has one name: Inline cycles are
 * found by it); ".." that climbs above a relative path's start stays,
 * and "/.." is "/". */
static void normalize_local(char *path)
{
    bool absolute = path[0] == '/';
    size_t len = strlen(path);
    bool folder = len && path[len - 1] == '/';
    char *copy = malloc(len + 1);
    if (!copy)
        return; /* left as it is */
    memcpy(copy, path, len + 1);
    char *start = path + absolute, *out = start;
    size_t kept = 0; /* segments in out that a ".." takes back */
    for (const char *in = copy + absolute; *in;) {
        size_t n = strcspn(in, "/");
        const char *seg = in;
        bool dots = n == 2 && seg[0] == '.' && seg[1] == '.';
        in += n + (in[n] == '/');
        if (n == 0 || (n == 1 && seg[0] == '.') || (dots && !kept && absolute))
            continue;
        if (dots && kept) {
            out--; /* the slash after the last segment */
            while (out > start && out[-1] != '/')
                out--;
            kept--;
            continue;
        }
        memcpy(out, seg, n);
        out += n;
        *out++ = '/';
        kept += !dots;
    }
    if (out > start && !folder)
        out--;
    if (out == path && len) /* "." or "a/..": the folder itself */
        *out++ = '.';
    *out = '\0';
    free(copy);
}

/* The base's folder joined with a relative local path (4.5.3). */
static char *join_local(const char *base, const char *path, size_t plen)
{
    size_t dlen = 0;
    if (path[0] != '/' && base) {
        const char *slash = strrchr(base, '/');
        dlen = slash ? (size_t)(slash - base) + 1 : 0;
    }
    char *out = malloc(dlen + plen + 1);
    if (!out)
        return NULL;
    if (dlen)
        memcpy(out, base, dlen);
    memcpy(out + dlen, path, plen);
    out[dlen + plen] = '\0';
    normalize_local(out);
    return out;
}

char *url_resolve(const char *base, const char *ref, char **fragment)
{
    *fragment = NULL;
    UrlKind kind = url_kind(ref);
    if (kind == URL_DATA || kind == URL_SCRIPT)
        return str_dup(ref); /* whole: their '#' is data */
    const char *hash = strchr(ref, '#');
    size_t rlen = hash ? (size_t)(hash - ref) : strlen(ref);
    if (hash && !(*fragment = str_dup(hash + 1)))
        return NULL;
    char *r = malloc(rlen + 1), *out = NULL;
    if (r) {
        memcpy(r, ref, rlen);
        r[rlen] = '\0';
        bool network_base = base && url_kind(base) == URL_HTTP;
        /* a one-letter scheme is a drive letter in a file's world, but
         * in a network world a scheme, as RFC 3986 has it ("g:h") */
        bool one_letter = ((r[0] | 32) >= 'a' && (r[0] | 32) <= 'z') && r[1] == ':';
        if (network_base && kind == URL_LOCAL && one_letter)
            out = str_dup(r);
        else if (kind == URL_HTTP || (kind == URL_LOCAL && network_base))
            out = resolve_network(network_base ? base : r, r);
        else if (kind == URL_FILE) {
            char *p = url_local_path(r);
            /* "file:name" is relative, like a plain path */
            out = p ? join_local(network_base ? NULL : base, p, strlen(p)) : str_dup(r);
            free(p);
        } else if (kind == URL_LOCAL)
            out = join_local(base, r, rlen);
        else
            out = str_dup(r);
    }
    free(r);
    if (!out) {
        free(*fragment);
        *fragment = NULL;
    }
    return out;
}

/* ---- data: (RFC 2397) ---- */

static int base64_value(char c)
{
    if (c >= 'A' && c <= 'Z')
        return c - 'A';
    if (c >= 'a' && c <= 'z')
        return c - 'a' + 26;
    if (c >= '0' && c <= '9')
        return c - '0' + 52;
    if (c == '+' || c == '-')
        return 62;
    if (c == '/' || c == '_')
        return 63;
    return -1;
}

bool url_data_decode(const char *url, char **data, size_t *size, char *why, size_t whyn)
{
    *data = NULL;
    *size = 0;
    const char *comma = url_kind(url) == URL_DATA ? strchr(url, ',') : NULL;
    if (!comma) {
        snprintf(why, whyn, "malformed data: URL (no ',' before the data)");
        return false;
    }
    /* data:[<mediatype>][;base64],<data> */
    size_t head = (size_t)(comma - url);
    bool base64 = head >= 12 && strncasecmp(comma - 7, ";base64", 7) == 0;
    char *text = str_dup(comma + 1);
    if (!text) {
        snprintf(why, whyn, "out of memory");
        return false;
    }
    size_t n = percent_decode(text);
    if (!base64) {
        *size = n;
        *data = text;
        return true;
    }
    size_t o = 0;
    unsigned acc = 0;
    int bits = 0;
    for (size_t k = 0; k < n; k++) {
        char c = text[k];
        if (c == '=' || c == ' ' || c == '\n' || c == '\r' || c == '\t')
            continue;
        int v = base64_value(c);
        if (v < 0) {
            free(text);
            snprintf(why, whyn, "malformed data: URL (a '%c' in its base64)", c);
            return false;
        }
        acc = (acc << 6 | (unsigned)v) & 0xffffff;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            text[o++] = (char)(acc >> bits & 0xff); /* o < k: written behind the reading */
        }
    }
    text[o] = '\0';
    *size = o;
    *data = text;
    return true;
}
