/* URLs as VRML97 uses them (4.5): which protocol a reference names,
 * relative references resolved against the URL of the file that holds
 * them (4.5.3, by RFC 3986 section 5 for network bases), and the bytes
 * of a data: URL (4.5.4, RFC 2397). No network here: the loaders
 * (url_loader.h) use these. */
#ifndef VRML_URL_H
#define VRML_URL_H

#include <stdbool.h>
#include <stddef.h>

typedef enum {
    URL_LOCAL,    /* a plain path (relative or absolute) */
    URL_FILE,     /* file: */
    URL_HTTP,     /* http: or https: */
    URL_DATA,     /* data: (4.5.4) */
    URL_SCRIPT,   /* javascript: or vrmlscript: (4.5.5, Script's own) */
    URL_OTHER     /* any other scheme (ftp:, urn:, ...) */
} UrlKind;

/* The kind of ref by its scheme (case-insensitive; a one-letter "scheme"
 * is a drive letter: a path). */
UrlKind url_kind(const char *ref);
/* The length of ref's scheme ("http" is 4), 0 when it has none. */
size_t url_scheme_length(const char *ref);

/* ref resolved against base (the URL or path of the file that names it;
 * NULL: the current folder), without its "#fragment", which goes to
 * *fragment (malloc'd, NULL when none). A network base resolves by RFC
 * 3986 5.2 (dot segments removed); a local base joins the base's folder.
 * Returns a malloc'd string, NULL when out of memory. */
char *url_resolve(const char *base, const char *ref, char **fragment);

/* The local path a file: URL or a plain path names ("file:///a/b" is
 * "/a/b"; %XX decoded in file: URLs). malloc'd; NULL when out of memory
 * or when url is neither. */
char *url_local_path(const char *url);

/* The bytes of a data: URL (RFC 2397: base64 or percent-encoded); false
 * with why ("malformed data: URL") when it is not one. *data is
 * malloc'd (size bytes, plus a NUL not counted). */
bool url_data_decode(const char *url, char **data, size_t *size, char *why, size_t whyn);

#endif
