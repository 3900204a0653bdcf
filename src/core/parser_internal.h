/* Shared between the parser's files (parser.c, parse_values.c,
 * externproto.c); not part of the core API. */
#ifndef VRML_PARSER_INTERNAL_H
#define VRML_PARSER_INTERNAL_H

#include "lexer.h"
#include "name_map.h"
#include "parser.h"

/* PROTO names visible where the parser is: a PROTO body or an interface
 * default value opens a scope inside the enclosing one (4.8.3). */
typedef struct ProtoScope {
    NameMap names; /* name -> ProtoDef* */
    struct ProtoScope *parent;
} ProtoScope;

/* The files being read, innermost first, to stop EXTERNPROTO loops. */
typedef struct LoadChain {
    const char *path;
    const struct LoadChain *parent;
    int depth;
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
} Parser;

void parse_error(Parser *P, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
void parse_warning(Parser *P, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Reads the value of a field of the given type into v (freeing the old
 * value). allowed: NK_ mask for node values; where: "Transform.children"
 * for messages. */
bool parse_field_value(Parser *P, ValueType type, Value *v, unsigned allowed,
                       const char *where);
/* A node statement whose first token t was already read. */
bool parse_node_statement(Parser *P, const Token *t, Node **out);

/* EXTERNPROTO: finds the PROTO its URLs name (4.9); warns when none. */
bool externproto_resolve(Parser *P, ProtoDef *p, int line, int col);

/* Parses a whole file as part of a load chain (EXTERNPROTO files), its
 * nodes nested `nesting` deep already: PARSE_MAX_NESTING bounds the
 * nesting through every file of the chain, which share one C stack. */
Scene *parse_file_chained(const Registry *reg, const char *path,
                          DiagList *diags, const LoadChain *chain, int nesting);

/* The describing name of a kind mask ("a children node", ...). */
const char *node_kind_description(unsigned allowed);

#endif
