/* The VRML97 parser (spec Annex A, 4.6-4.9): statements, nodes, field
 * values, DEF/USE, ROUTE, PROTO/EXTERNPROTO with IS, Script interfaces.
 * PROTO instances are expanded as they are read (proto.h). */
#ifndef VRML_PARSER_H
#define VRML_PARSER_H

#include "diag.h"
#include "loader.h"
#include "scene.h"

/* Bounds for bad input (each is an error with a diagnostic). The parser's
 * recursion costs under 1 KB of C stack a nesting level and PROTO copying
 * under 200 bytes a node level, so the deepest input these allow parses
 * on a 512 KB stack (tests/test_small_stack.c). */
#define PARSE_MAX_NESTING 200        /* nodes, values and PROTOs inside each other,
                                        through every EXTERNPROTO file */
#define PARSE_MAX_FILE_DEPTH 16      /* EXTERNPROTO files loading others */
#define PARSE_MAX_FILES 256          /* files read for EXTERNPROTOs, a world */
#ifndef PARSE_MAX_INPUT                /* the fuzz build sets less */
#define PARSE_MAX_INPUT (1LL << 31)  /* bytes of (decompressed) input */
#endif

/* How a world is read: the loader of every URL it names, the world's own
 * included (NULL: loader_local, plain paths and file: URLs). */
typedef struct {
    const Loader *loader;
    bool fragment;    /* vrml_parse_text: statements without the header
                         line (Browser.createVrmlFromString, 4.12.10.8) */
} ParseOptions;

/* Parses the world at url (opt may be NULL). Returns the scene, or NULL
 * when there were errors; the diagnostics (errors and warnings) go to
 * diags either way. */
Scene *vrml_parse(const Registry *reg, const char *url, const ParseOptions *opt, DiagList *diags);
/* Parses a loaded resource (loader.h): its file or bytes, named by its
 * URL. */
Scene *vrml_parse_resource(const Registry *reg, const Resource *res, const ParseOptions *opt, DiagList *diags);
/* Parses a world held in memory, named name (its URLs are relative to
 * that name). */
Scene *vrml_parse_text(const Registry *reg, const char *name, const char *data, size_t size,
                       const ParseOptions *opt, DiagList *diags);
/* The file at path, taken as it is ('#' and ':' are part of the name),
 * its URLs found as local files. */
Scene *vrml_parse_file(const Registry *reg, const char *path, DiagList *diags);
/* The world a command line names: a URL when it starts with http:,
 * https:, file: or data:, else a path taken as it is; its URLs through
 * opt's loader. */
Scene *vrml_parse_argument(const Registry *reg, const char *arg, const ParseOptions *opt, DiagList *diags);
Scene *vrml_parse_memory(const Registry *reg, const char *name, const char *data, size_t size, DiagList *diags);

/* Parses one field value written as VRML text (used for the catalogue's
 * default values). Node values other than NULL are not accepted. */
bool vrml_parse_value_text(const char *text, ValueType type, Value *out,
                           DiagList *diags);

#endif
