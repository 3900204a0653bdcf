/* Shared between the parser's files (parser.c, parse_values.c,
 * parse_proto.c, parse_route.c, parse_script.c, externproto.c); not part
 * of the core API. */
#ifndef VRML_PARSER_INTERNAL_H
#define VRML_PARSER_INTERNAL_H

#include "lexer.h"
#include "loader.h"
#include "name_map.h"
#include "parser.h"

/* PROTO names visible where the parser is: a PROTO body or an interface
 * default value opens a scope inside the enclosing one (4.8.3). */
typedef struct ProtoScope {
    NameMap names; /* name -> ProtoDef* */
    struct ProtoScope *parent;
} ProtoScope;

/* The files read for a world's EXTERNPROTOs, each once (4.9: many
 * EXTERNPROTOs name one library), up to PARSE_MAX_FILES: by URL with "./"
 * steps taken out; the scene read, or why there is none. The scenes
 * belong to the world's scene (its externals), which outlives them all. */
typedef struct {
    char *url;
    Scene *scene;           /* NULL: not readable */
    char *why;
} LoadedFile;

typedef struct {
    Scene *world;
    LoadedFile *items;
    size_t count, cap;
} LoadedFiles;

/* The files being read, innermost first, to stop EXTERNPROTO loops. */
typedef struct LoadChain {
    const char *path;
    const struct LoadChain *parent;
    int depth;
    LoadedFiles *files;     /* the world's, shared down the chain */
} LoadChain;

typedef struct {
    Lexer lx;
    Scene *scene;
    const Registry *reg;
    DiagList *diags;
    NameMap *defs;         /* the DEF scope in effect (4.6.2) */
    ProtoScope *protos;
    ProtoDef *proto;       /* the PROTO whose body is read: IS is allowed */
    int template_depth;    /* > 0: nodes are templates, not expanded */
    int nesting;
    const LoadChain *chain;
    const Loader *loader;  /* every URL the world names (loader.h) */
} Parser;

void parse_error(Parser *P, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
void parse_warning(Parser *P, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* An "out of memory" error; false. */
bool oom_at(Parser *P, int line, int col);
/* The next token is of that kind / an identifier (read into t); else an
 * "expected WHAT, found ..." error and false. */
bool expect(Parser *P, TokenKind kind, const char *what);
bool expect_id(Parser *P, Token *t, const char *what);
/* "OWNER.FIELD" for messages, malloc'd on the heap (NULL when out of
 * memory): names may be 4 KB long, and the parser's frames recurse. */
char *where_name(const char *owner, const char *field);

/* Statements of the file or of a PROTO body (in_body: up to a '}', which
 * this consumes). */
bool parse_statements(Parser *P, StatementList *out, bool in_body, const char *what);

/* parse_proto.c: the PROTO of that name in scope, or NULL; the access
 * keyword w; "TYPE name" after it, added to t (with a value into its
 * default when with_value: PROTO fields), its index or -1; PROTO and
 * EXTERNPROTO statements whose keyword kw was read; "IS name" on field
 * `field` of n, used with access `used`, whose IS was read. */
ProtoDef *find_proto(const Parser *P, const char *name);
bool parse_access(const char *w, Access *a);
int parse_declaration(Parser *P, NodeType *t, Access acc, bool with_value, const char *owner);
bool parse_proto(Parser *P, StatementList *out, const Token *kw);
bool parse_externproto(Parser *P, StatementList *out, const Token *kw);
bool add_is(Parser *P, Node *n, int field, Access used, const Token *is_tok);

/* parse_route.c: "a.eventOut TO b.eventIn" after ROUTE (4.10.2). */
bool parse_route(Parser *P, Route **out);

/* parse_script.c: a Script node's own type, made from the catalogue's;
 * a declaration with keyword kw (access acc) in a Script's body. */
const NodeType *script_type(Parser *P, const NodeType *base, int line, int col);
bool parse_script_declaration(Parser *P, Node *n, const Token *kw, Access acc);

/* Reads the value of a field of the given type into v (freeing the old
 * value). allowed: NK_ mask for node values; where: "Transform.children"
 * for messages. */
bool parse_field_value(Parser *P, ValueType type, Value *v, unsigned allowed,
                       const char *where);
/* A node statement whose first token t was already read. */
bool parse_node_statement(Parser *P, const Token *t, Node **out);

/* EXTERNPROTO: finds the PROTO its URLs name (4.9); warns when none. */
bool externproto_resolve(Parser *P, ProtoDef *p, int line, int col);

/* Parses a whole loaded file as part of a load chain (EXTERNPROTO files),
 * its nodes nested `nesting` deep already: PARSE_MAX_NESTING bounds the
 * nesting through every file of the chain, which share one C stack. */
Scene *parse_resource_chained(const Registry *reg, const Loader *loader, const Resource *res, DiagList *diags,
                              const LoadChain *chain, int nesting);

/* The describing name of a kind mask ("a children node", ...). */
const char *node_kind_description(unsigned allowed);

#endif
