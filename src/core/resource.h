/* Sources of world bytes for the lexer: a local file (plain or gzip, told
 * by its first bytes, whatever its name says) or a memory buffer; and the
 * local-file loader (loader.h) that finds them. */
#ifndef VRML_RESOURCE_H
#define VRML_RESOURCE_H

#include "loader.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct Source Source;

/* Opens path; on failure returns NULL and writes the reason to err. */
Source *source_open_file(const char *path, char *err, size_t errn);
/* Reads the bytes in place; they must outlive the source. */
Source *source_open_memory(const char *data, size_t size);
/* A loaded resource's bytes: its file or its data (which must outlive the
 * source). */
Source *source_open_resource(const Resource *r, char *err, size_t errn);
void source_close(Source *s);
/* A LexReadFn over the source. */
size_t source_read(void *source, char *dst, size_t n, bool *failed);

/* Resolves a relative reference against the base path's folder (4.5.3).
 * Returns a malloc'd path, or NULL for what is not a local file (http:,
 * urn:, ...). The "#name" part, if any, is cut off into *fragment
 * (malloc'd; NULL when there is none). loader_local's rule. */
char *resource_resolve_local(const char *base, const char *ref, char **fragment);

#endif
