/* The VRML97 parser: statements and nodes (spec A.2-A.3, 4.6). The rest
 * has a file each: field values (parse_values.c), PROTO and EXTERNPROTO
 * declarations and IS (parse_proto.c), ROUTE (parse_route.c), Script
 * interfaces (parse_script.c), EXTERNPROTO resolution (externproto.c),
 * instance expansion (proto.c). */
#include "parser_internal.h"
#include "alloc.h"

#include "proto.h"
#include "resource.h"
#include "url.h"

#include <stdlib.h>
#include <string.h>

void parse_error(Parser *P, int line, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_addv(P->diags, DIAG_ERROR, P->lx.file, line, col, fmt, ap);
    va_end(ap);
}

void parse_warning(Parser *P, int line, int col, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_addv(P->diags, DIAG_WARNING, P->lx.file, line, col, fmt, ap);
    va_end(ap);
}

bool oom_at(Parser *P, int line, int col)
{
    parse_error(P, line, col, "out of memory");
    return false;
}

bool expect(Parser *P, TokenKind kind, const char *what)
{
    Token t;
    if (!lex_next(&P->lx, &t))
        return false;
    if (t.kind == kind)
        return true;
    char found[128];
    lex_describe(&t, found, sizeof found);
    parse_error(P, t.line, t.col, "expected %s, found %s", what, found);
    return false;
}

bool expect_id(Parser *P, Token *t, const char *what)
{
    if (!lex_next(&P->lx, t))
        return false;
    if (t->kind == TK_ID)
        return true;
    char found[128];
    lex_describe(t, found, sizeof found);
    parse_error(P, t->line, t->col, "expected %s, found %s", what, found);
    return false;
}

static bool inner_statement(Parser *P, Node *n, const Token *t)
{
    if (!n->inner && !(n->inner = calloc(1, sizeof *n->inner)))
        return oom_at(P, t->line, t->col);
    if (strcmp(t->text, "PROTO") == 0)
        return parse_proto(P, n->inner, t);
    if (strcmp(t->text, "EXTERNPROTO") == 0)
        return parse_externproto(P, n->inner, t);
    Route *r;
    return parse_route(P, &r) && (statements_append(n->inner, ST_ROUTE, r) || oom_at(P, t->line, t->col));
}

static bool parse_node_body(Parser *P, Node *n, bool *set)
{
    const char *tname = n->type->name;
    for (;;) {
        Token t;
        if (!lex_next(&P->lx, &t))
            return false;
        if (t.kind == TK_RBRACE)
            return true;
        if (t.kind != TK_ID) {
            char found[128];
            lex_describe(&t, found, sizeof found);
            parse_error(P, t.line, t.col, "expected a field name or '}' in %s, found %s", tname, found);
            return false;
        }
        if (strcmp(t.text, "PROTO") == 0 || strcmp(t.text, "EXTERNPROTO") == 0 ||
            strcmp(t.text, "ROUTE") == 0) {
            if (!inner_statement(P, n, &t))
                return false;
            continue;
        }
        Access acc;
        if (n->type->is_script && parse_access(t.text, &acc)) {
            if (acc == ACC_EXPOSED) {
                parse_error(P, t.line, t.col, "a Script node cannot declare an exposedField (spec 6.40)");
                return false;
            }
            if (!parse_script_declaration(P, n, &t, acc))
                return false;
            continue;
        }
        /* looked up before the next token (t.text is the lexer's) */
        int k = node_type_field(n->type, t.text);
        Access used = k >= 0 ? n->type->fields[k].access : ACC_FIELD;
        if (k < 0) {
            k = node_type_event(n->type, t.text, true, &used);
            if (k < 0)
                k = node_type_event(n->type, t.text, false, &used);
        }
        if (k < 0) {
            parse_error(P, t.line, t.col, "unknown field '%s' in %s", t.text, tname);
            return false;
        }
        if (lex_peek_word(&P->lx, "IS")) {
            Token is_tok;
            lex_next(&P->lx, &is_tok);
            if (!add_is(P, n, k, used, &is_tok))
                return false;
            continue;
        }
        if (used == ACC_EVENTIN || used == ACC_EVENTOUT) {
            lex_error_expected(&P->lx, used == ACC_EVENTIN ? "IS after an eventIn (an eventIn takes no value)"
                                                          : "IS after an eventOut (an eventOut takes no value)");
            return false;
        }
        const FieldDef *f = &n->type->fields[k];
        char *where = where_name(tname, f->name);
        bool ok = where && parse_field_value(P, f->type, &n->values[k], f->allowed_kinds, where);
        free(where);
        if (!where)
            return oom_at(P, t.line, t.col);
        if (!ok)
            return false;
        if (set)
            set[k] = true;
    }
}

/* def_name: the DEF name (malloc'd, taken), or NULL. */
static bool parse_node(Parser *P, const Token *type_tok, char *def_name, Node **out)
{
    if (P->nesting >= PARSE_MAX_NESTING) {
        parse_error(P, type_tok->line, type_tok->col, "nesting deeper than %d levels", PARSE_MAX_NESTING);
        free(def_name);
        return false;
    }
    int line = type_tok->line, col = type_tok->col;
    const NodeType *type = NULL;
    ProtoDef *p = find_proto(P, type_tok->text);
    if (p)
        type = p->type;
    else
        type = registry_find(P->reg, type_tok->text);
    if (!type) {
        parse_error(P, line, col, "unknown node type '%s'", type_tok->text);
        free(def_name);
        return false;
    }
    if (!p && strcmp(type->name, "Script") == 0 && !(type = script_type(P, type, line, col))) {
        free(def_name);
        return false;
    }
    Node *n = scene_new_node(P->scene, type);
    if (!n) {
        free(def_name);
        return oom_at(P, line, col);
    }
    n->line = line;
    n->col = col;
    n->is_template = P->template_depth > 0;
    if (def_name) {
        /* named before its body is read: the body may USE or ROUTE it */
        n->name = def_name;
        if (!name_map_put(P->defs, def_name, n))
            return oom_at(P, line, col);
    }
    if (!expect(P, TK_LBRACE, "'{' after the node type"))
        return false;
    bool *set = NULL;
    if (type->proto && P->template_depth == 0) {
        set = calloc((size_t)type->field_count + 1, sizeof *set);
        if (!set)
            return oom_at(P, line, col);
    }
    P->nesting++;
    bool ok = parse_node_body(P, n, set);
    P->nesting--;
    if (ok && set)
        ok = proto_instantiate(P->scene, n, set, P->diags, P->lx.file);
    free(set);
    *out = n;
    return ok;
}

bool parse_node_statement(Parser *P, const Token *t, Node **out)
{
    if (strcmp(t->text, "DEF") == 0) {
        Token nt, tt;
        if (!expect_id(P, &nt, "a node name after DEF"))
            return false;
        char *name = str_dup(nt.text); /* the node's, from here */
        if (!name)
            return oom_at(P, nt.line, nt.col);
        if (!expect_id(P, &tt, "a node type after the DEF name")) {
            free(name);
            return false;
        }
        return parse_node(P, &tt, name, out);
    }
    if (strcmp(t->text, "USE") == 0) {
        Token nt;
        if (!expect_id(P, &nt, "a node name after USE"))
            return false;
        Node *n = name_map_get(P->defs, nt.text);
        if (!n) {
            parse_error(P, nt.line, nt.col, "USE of unknown node name '%s' (no DEF before it in this scope)", nt.text);
            return false;
        }
        *out = n;
        return true;
    }
    if (strcmp(t->text, "PROTO") == 0 || strcmp(t->text, "EXTERNPROTO") == 0 ||
        strcmp(t->text, "ROUTE") == 0 || strcmp(t->text, "NULL") == 0 ||
        strcmp(t->text, "IS") == 0) {
        parse_error(P, t->line, t->col, "expected a node, found '%s'", t->text);
        return false;
    }
    return parse_node(P, t, NULL, out);
}

/* Statements of the file or of a PROTO body, up to end of input (file)
 * or a '}' (body, which this consumes). */
bool parse_statements(Parser *P, StatementList *out, bool in_body, const char *what)
{
    for (;;) {
        Token t;
        if (!lex_next(&P->lx, &t))
            return false;
        if (t.kind == TK_EOF) {
            if (in_body) {
                parse_error(P, t.line, t.col, "expected '}' to end the %s, found end of file", what);
                return false;
            }
            return true;
        }
        if (t.kind == TK_RBRACE && in_body)
            return true;
        if (t.kind != TK_ID) {
            char found[128];
            lex_describe(&t, found, sizeof found);
            parse_error(P, t.line, t.col, "expected a node, PROTO, EXTERNPROTO or ROUTE%s, found %s",
                        in_body ? " or '}'" : "", found);
            return false;
        }
        bool ok;
        if (strcmp(t.text, "PROTO") == 0) {
            ok = parse_proto(P, out, &t);
        } else if (strcmp(t.text, "EXTERNPROTO") == 0) {
            ok = parse_externproto(P, out, &t);
        } else if (strcmp(t.text, "ROUTE") == 0) {
            Route *r;
            ok = parse_route(P, &r) && (statements_append(out, ST_ROUTE, r) || oom_at(P, t.line, t.col));
        } else {
            Node *n = NULL;
            int line = t.line, col = t.col;
            ok = parse_node_statement(P, &t, &n);
            if (ok && !statements_append(out, ST_NODE, n))
                ok = oom_at(P, line, col);
            /* 4.4.2: the top level of a file holds children nodes */
            if (ok && !in_body && !(node_kinds(n) & NK_CHILD))
                parse_warning(P, line, col, "%s node at the top level of the file (expected a children node)", n->type->name);
        }
        if (!ok)
            return false;
    }
}

static Scene *parse_source(const Registry *reg, const Loader *loader, const char *name, Source *src,
                           DiagList *diags, const LoadChain *parent, int nesting, bool fragment, long long limit)
{
    Scene *scene = scene_new(reg, name);
    Parser P;
    memset(&P, 0, sizeof P);
    if (!scene || !lex_init(&P.lx, source_read, src, name, diags, limit)) {
        diag_add(diags, DIAG_ERROR, name, 1, 1, "out of memory");
        lex_free(&P.lx);
        scene_free(scene);
        return NULL;
    }
    LoadedFiles files = { scene, NULL, 0, 0 }; /* the world's, when this is it */
    LoadChain chain = { name, parent, parent ? parent->depth + 1 : 0, parent ? parent->files : &files };
    NameMap defs;
    ProtoScope protos = { .parent = NULL };
    name_map_init(&defs);
    name_map_init(&protos.names);
    P.scene = scene;
    P.reg = reg;
    P.diags = diags;
    P.defs = &defs;
    P.protos = &protos;
    P.chain = &chain;
    P.nesting = nesting;
    P.loader = loader;
    size_t errors_before = diags->errors;
    bool ok = (fragment || lex_header(&P.lx)) && parse_statements(&P, &scene->statements, false, "file");
    if (diags->errors > errors_before)
        ok = false;
    name_map_free(&defs);
    name_map_free(&protos.names);
    lex_free(&P.lx);
    for (size_t k = 0; k < files.count; k++) {
        free(files.items[k].url);
        free(files.items[k].why);
    }
    free(files.items);
    if (!ok) {
        scene_free(scene);
        return NULL;
    }
    return scene;
}

Scene *parse_resource_chained(const Registry *reg, const Loader *loader, const Resource *res, DiagList *diags,
                              const LoadChain *chain, int nesting)
{
    char err[512];
    Source *src = source_open_resource(res, err, sizeof err);
    if (!src) {
        diag_add(diags, DIAG_ERROR, res->url, 1, 1, "%s", err);
        return NULL;
    }
    /* a download's cap holds for what it inflates to (issue 11) */
    long long limit = res->max_size > 0 && res->max_size < PARSE_MAX_INPUT ? res->max_size : PARSE_MAX_INPUT;
    Scene *s = parse_source(reg, loader, res->url, src, diags, chain, nesting, false, limit);
    source_close(src);
    return s;
}

static const Loader *options_loader(const ParseOptions *opt)
{
    return opt && opt->loader ? opt->loader : &loader_local;
}

Scene *vrml_parse(const Registry *reg, const char *url, const ParseOptions *opt, DiagList *diags)
{
    const Loader *loader = options_loader(opt);
    Resource res;
    char why[600];
    if (!loader_load(loader, NULL, url, &res, why, sizeof why)) {
        diag_add(diags, DIAG_ERROR, url, 1, 1, "%s", why);
        return NULL;
    }
    Scene *s = parse_resource_chained(reg, loader, &res, diags, NULL, 0);
    resource_free(&res);
    return s;
}

Scene *vrml_parse_resource(const Registry *reg, const Resource *res, const ParseOptions *opt, DiagList *diags)
{
    return parse_resource_chained(reg, options_loader(opt), res, diags, NULL, 0);
}

Scene *vrml_parse_text(const Registry *reg, const char *name, const char *data, size_t size,
                       const ParseOptions *opt, DiagList *diags)
{
    Source *src = source_open_memory(data, size);
    if (!src) {
        diag_add(diags, DIAG_ERROR, name, 1, 1, "out of memory");
        return NULL;
    }
    Scene *s = parse_source(reg, options_loader(opt), name, src, diags, NULL, 0, opt && opt->fragment, PARSE_MAX_INPUT);
    source_close(src);
    return s;
}

/* The file at path as it is, its URLs through loader. */
static Scene *parse_path(const Registry *reg, const Loader *loader, const char *path, DiagList *diags)
{
    Resource res = { .url = str_dup(path), .path = str_dup(path) };
    Scene *s = NULL;
    if (res.url && res.path)
        s = parse_resource_chained(reg, loader, &res, diags, NULL, 0);
    else
        diag_add(diags, DIAG_ERROR, path, 1, 1, "out of memory");
    resource_free(&res);
    return s;
}

Scene *vrml_parse_file(const Registry *reg, const char *path, DiagList *diags)
{
    /* a path as given on a command line: '#' and ':' are part of the
     * name, not a fragment or a scheme */
    return parse_path(reg, &loader_local, path, diags);
}

Scene *vrml_parse_argument(const Registry *reg, const char *arg, const ParseOptions *opt, DiagList *diags)
{
    UrlKind kind = url_kind(arg);
    if (kind == URL_HTTP || kind == URL_FILE || kind == URL_DATA)
        return vrml_parse(reg, arg, opt, diags);
    return parse_path(reg, options_loader(opt), arg, diags);
}

Scene *vrml_parse_memory(const Registry *reg, const char *name, const char *data, size_t size, DiagList *diags)
{
    return vrml_parse_text(reg, name, data, size, NULL, diags);
}

bool vrml_parse_value_text(const char *text, ValueType type, Value *out,
                           DiagList *diags)
{
    Source *src = source_open_memory(text, strlen(text));
    Parser P;
    memset(&P, 0, sizeof P);
    value_init(out, type);
    if (!src || !lex_init(&P.lx, source_read, src, "(value)", diags, 0)) {
        lex_free(&P.lx);
        source_close(src);
        return false;
    }
    P.diags = diags;
    size_t errors_before = diags->errors;
    /* no scene: a node value other than NULL is an error (no node types) */
    Registry empty;
    registry_init(&empty);
    NameMap defs;
    ProtoScope protos = { .parent = NULL };
    name_map_init(&defs);
    name_map_init(&protos.names);
    Scene *scratch = scene_new(&empty, "(value)");
    P.scene = scratch;
    P.reg = &empty;
    P.defs = &defs;
    P.protos = &protos;
    bool ok = scratch && parse_field_value(&P, type, out, NK_ANY, "the value");
    Token t;
    if (ok && lex_next(&P.lx, &t) && t.kind != TK_EOF) {
        parse_error(&P, t.line, t.col, "unexpected text after the value");
        ok = false;
    }
    ok = ok && diags->errors == errors_before;
    if (!ok)
        value_free(out);
    scene_free(scratch);
    name_map_free(&defs);
    name_map_free(&protos.names);
    lex_free(&P.lx);
    source_close(src);
    return ok;
}
