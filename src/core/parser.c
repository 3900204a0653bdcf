/* The VRML97 parser: statements, nodes, PROTO, EXTERNPROTO, ROUTE, IS and
 * Script interfaces (spec A.2-A.3, 4.6-4.9). Values are in
 * parse_values.c, EXTERNPROTO resolution in externproto.c, instance
 * expansion in proto.c. */
#include "parser_internal.h"
#include "alloc.h"

#include "proto.h"
#include "resource.h"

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

static bool oom_at(Parser *P, int line, int col)
{
    parse_error(P, line, col, "out of memory");
    return false;
}

static void describe(const Token *t, char *buf, size_t n) { lex_describe(t, buf, n); }

static bool expect(Parser *P, TokenKind kind, const char *what)
{
    Token t;
    if (!lex_next(&P->lx, &t))
        return false;
    if (t.kind == kind)
        return true;
    char found[128];
    describe(&t, found, sizeof found);
    parse_error(P, t.line, t.col, "expected %s, found %s", what, found);
    return false;
}

static bool expect_id(Parser *P, Token *t, const char *what)
{
    if (!lex_next(&P->lx, t))
        return false;
    if (t->kind == TK_ID)
        return true;
    char found[128];
    describe(t, found, sizeof found);
    parse_error(P, t->line, t->col, "expected %s, found %s", what, found);
    return false;
}

static ProtoDef *find_proto(const Parser *P, const char *name)
{
    for (const ProtoScope *s = P->protos; s; s = s->parent) {
        ProtoDef *p = name_map_get(&s->names, name);
        if (p)
            return p;
    }
    return NULL;
}

/* 4.8.1: a PROTO's interface may not declare a name twice, and an
 * exposedField x also claims set_x and x_changed. */
static bool interface_conflicts(const NodeType *t, const char *name, Access acc)
{
    Access a;
    if (node_type_field(t, name) >= 0)
        return true;
    if (acc != ACC_EVENTOUT && node_type_event(t, name, true, &a) >= 0 && a == ACC_EVENTIN)
        return true;
    if (acc != ACC_EVENTIN && node_type_event(t, name, false, &a) >= 0 && a == ACC_EVENTOUT)
        return true;
    if (acc == ACC_EXPOSED) {
        /* an eventIn set_NAME or an eventOut NAME_changed */
        size_t n = strlen(name);
        for (int k = 0; k < t->field_count; k++) {
            const FieldDef *f = &t->fields[k];
            size_t fl = strlen(f->name);
            if (f->access == ACC_EVENTIN && fl == n + 4 && strncmp(f->name, "set_", 4) == 0 &&
                strcmp(f->name + 4, name) == 0)
                return true;
            if (f->access == ACC_EVENTOUT && fl == n + 8 && strncmp(f->name, name, n) == 0 &&
                strcmp(f->name + n, "_changed") == 0)
                return true;
        }
    }
    return false;
}

/* "OWNER.FIELD" for messages, on the heap (names may be 4 KB long and the
 * parser's frames recurse; DESIGN: the parser fits a small stack). */
static char *where_name(const char *owner, const char *field)
{
    size_t a = strlen(owner), b = strlen(field);
    char *w = malloc(a + b + 2);
    if (w) {
        memcpy(w, owner, a);
        w[a] = '.';
        memcpy(w + a + 1, field, b + 1);
    }
    return w;
}

static bool parse_access(const char *w, Access *a)
{
    if (strcmp(w, "field") == 0) *a = ACC_FIELD;
    else if (strcmp(w, "exposedField") == 0) *a = ACC_EXPOSED;
    else if (strcmp(w, "eventIn") == 0) *a = ACC_EVENTIN;
    else if (strcmp(w, "eventOut") == 0) *a = ACC_EVENTOUT;
    else return false;
    return true;
}

/* Reads "TYPE name" after an interface keyword; adds the member to t.
 * with_value: read a value for field/exposedField (into the default). */
static int parse_declaration(Parser *P, NodeType *t, Access acc, bool with_value,
                             const char *owner)
{
    Token tt, nt;
    if (!expect_id(P, &tt, "a field type"))
        return -1;
    ValueType type = value_type_from_name(tt.text, tt.len);
    if (type == VT_COUNT) {
        parse_error(P, tt.line, tt.col, "expected a field type, found '%s'", tt.text);
        return -1;
    }
    if (!expect_id(P, &nt, "a field name"))
        return -1;
    if (interface_conflicts(t, nt.text, acc)) {
        parse_error(P, nt.line, nt.col, "'%s' conflicts with a previous declaration in %s", nt.text, owner);
        return -1;
    }
    int k = node_type_add_field(t, nt.text, acc, type, NK_ANY, NULL);
    if (k < 0)
        return oom_at(P, nt.line, nt.col), -1;
    if (with_value && (acc == ACC_FIELD || acc == ACC_EXPOSED)) {
        /* defaults are templates in a DEF and PROTO scope of their own */
        char *where = where_name(owner, t->fields[k].name);
        if (!where)
            return oom_at(P, nt.line, nt.col), -1;
        NameMap defs, *saved_defs = P->defs;
        ProtoScope scope = { .parent = P->protos }, *saved_protos = P->protos;
        name_map_init(&defs);
        name_map_init(&scope.names);
        P->defs = &defs;
        P->protos = &scope;
        P->template_depth++;
        bool ok = parse_field_value(P, type, &t->fields[k].default_value, NK_ANY, where);
        free(where);
        P->template_depth--;
        P->defs = saved_defs;
        P->protos = saved_protos;
        name_map_free(&defs);
        name_map_free(&scope.names);
        if (!ok)
            return -1;
    }
    return k;
}

static bool parse_statements(Parser *P, StatementList *out, bool in_body, const char *what);

/* "PROTO Name [ interface ]" or "EXTERNPROTO Name [ interface ]", up to
 * and with the ']': the declaration's type and ProtoDef. Declarations of
 * a PROTO have values (4.8.1), of an EXTERNPROTO not (4.9.1). */
static ProtoDef *parse_proto_head(Parser *P, const Token *kw, bool external)
{
    const char *what = external ? "EXTERNPROTO" : "PROTO";
    char expected[64];
    Token nt;
    snprintf(expected, sizeof expected, "a%s %s name", external ? "n" : "", what);
    if (!expect_id(P, &nt, expected))
        return NULL;
    NodeType *t = node_type_new(nt.text, NK_ANY);
    if (!t || !scene_adopt_type(P->scene, t)) {
        node_type_free(t);
        oom_at(P, nt.line, nt.col);
        return NULL;
    }
    ProtoDef *p = scene_new_proto(P->scene, t, external);
    if (!p) {
        oom_at(P, nt.line, nt.col);
        return NULL;
    }
    p->line = kw->line;
    p->col = kw->col;
    snprintf(expected, sizeof expected, "'[' to start the %s interface", what);
    if (!expect(P, TK_LBRACKET, expected))
        return NULL;
    for (;;) {
        Token w;
        if (!lex_next(&P->lx, &w))
            return NULL;
        if (w.kind == TK_RBRACKET)
            return p;
        Access acc;
        if (w.kind != TK_ID || !parse_access(w.text, &acc)) {
            char found[128];
            describe(&w, found, sizeof found);
            parse_error(P, w.line, w.col, "expected eventIn, eventOut, field, exposedField or ']' in %s %s, found %s",
                        what, t->name, found);
            return NULL;
        }
        if (parse_declaration(P, t, acc, !external, t->name) < 0)
            return NULL;
    }
}

static bool parse_proto(Parser *P, StatementList *out, const Token *kw)
{
    if (P->nesting >= PARSE_MAX_NESTING) {
        parse_error(P, kw->line, kw->col, "nesting deeper than %d levels", PARSE_MAX_NESTING);
        return false;
    }
    ProtoDef *p = parse_proto_head(P, kw, false);
    if (!p)
        return false;
    NodeType *t = p->type;
    /* the name is visible in its own body, so a PROTO that instantiates
     * itself is caught by the expansion bound, with a diagnostic */
    if (!name_map_put(&P->protos->names, t->name, p))
        return oom_at(P, kw->line, kw->col);
    if (!expect(P, TK_LBRACE, "'{' to start the PROTO body"))
        return false;
    NameMap defs, *saved_defs = P->defs;
    ProtoScope scope = { .parent = P->protos }, *saved_protos = P->protos;
    ProtoDef *saved_proto = P->proto;
    name_map_init(&defs);
    name_map_init(&scope.names);
    P->defs = &defs;
    P->protos = &scope;
    P->proto = p;
    P->template_depth++;
    P->nesting++;
    bool ok = parse_statements(P, &p->body, true, "PROTO body");
    P->nesting--;
    P->template_depth--;
    P->defs = saved_defs;
    P->protos = saved_protos;
    P->proto = saved_proto;
    name_map_free(&defs);
    name_map_free(&scope.names);
    if (!ok)
        return false;
    const Node *first = NULL;
    for (size_t k = 0; k < p->body.count && !first; k++)
        if (p->body.items[k].kind == ST_NODE)
            first = p->body.items[k].u.node;
    if (!first) {
        parse_error(P, kw->line, kw->col, "PROTO %s has no node in its body (spec 4.8.2)", t->name);
        return false;
    }
    t->kinds = node_kinds(first);
    return statements_append(out, ST_PROTO, p) || oom_at(P, kw->line, kw->col);
}

static bool parse_externproto(Parser *P, StatementList *out, const Token *kw)
{
    ProtoDef *p = parse_proto_head(P, kw, true);
    if (!p)
        return false;
    NodeType *t = p->type;
    char where[256];
    snprintf(where, sizeof where, "the URL list of EXTERNPROTO %s", t->name);
    if (!parse_field_value(P, VT_MFString, &p->urls, 0, where))
        return false;
    if (!externproto_resolve(P, p, kw->line, kw->col))
        return false;
    if (!name_map_put(&P->protos->names, t->name, p))
        return oom_at(P, kw->line, kw->col);
    return statements_append(out, ST_PROTO, p) || oom_at(P, kw->line, kw->col);
}

/* ROUTE a.eventOut TO b.eventIn (4.10.2): both ends exist, an eventOut or
 * exposedField to an eventIn or exposedField, and the types are equal. */
static bool route_ends(Parser *P, Route **out, char *names[3]);

static bool parse_route(Parser *P, Route **out)
{
    /* token text lives until the next token: the three names are copied,
     * to the heap (4 KB each, in a recursive parser) */
    char *names[3] = { NULL, NULL, NULL };
    bool ok = route_ends(P, out, names);
    for (int k = 0; k < 3; k++)
        free(names[k]);
    return ok;
}

/* names[0..2]: the from node, its eventOut, the to node, as read. */
static bool route_ends(Parser *P, Route **out, char *names[3])
{
    Token from, fo, to_kw, to, ti;
    if (!expect_id(P, &from, "a node name after ROUTE"))
        return false;
    if (!(names[0] = str_dup(from.text)))
        return oom_at(P, from.line, from.col);
    if (!expect(P, TK_PERIOD, "'.' after the node name") ||
        !expect_id(P, &fo, "an eventOut name"))
        return false;
    if (!(names[1] = str_dup(fo.text)))
        return oom_at(P, fo.line, fo.col);
    const char *from_name = names[0], *fo_name = names[1];
    if (!expect_id(P, &to_kw, "TO"))
        return false;
    if (strcmp(to_kw.text, "TO") != 0) {
        parse_error(P, to_kw.line, to_kw.col, "expected TO, found '%s'", to_kw.text);
        return false;
    }
    Node *a = name_map_get(P->defs, from_name);
    if (!a) {
        parse_error(P, from.line, from.col, "ROUTE from unknown node name '%s' (a ROUTE must follow the DEF of both nodes)", from_name);
        return false;
    }
    Access acc;
    int ka = node_type_event(a->type, fo_name, false, &acc);
    if (ka < 0 || (acc != ACC_EVENTOUT && acc != ACC_EXPOSED)) {
        if (ka >= 0)
            parse_error(P, fo.line, fo.col, "expected an eventOut of %s (%s), found %s '%s'", from_name, a->type->name, access_name(acc), fo_name);
        else
            parse_error(P, fo.line, fo.col, "%s (%s) has no eventOut '%s'", from_name, a->type->name, fo_name);
        return false;
    }
    if (!expect_id(P, &to, "a node name after TO"))
        return false;
    if (!(names[2] = str_dup(to.text)))
        return oom_at(P, to.line, to.col);
    const char *to_name = names[2];
    if (!expect(P, TK_PERIOD, "'.' after the node name") ||
        !expect_id(P, &ti, "an eventIn name"))
        return false;
    Node *b = name_map_get(P->defs, to_name);
    if (!b) {
        parse_error(P, to.line, to.col, "ROUTE to unknown node name '%s' (a ROUTE must follow the DEF of both nodes)", to_name);
        return false;
    }
    int kb = node_type_event(b->type, ti.text, true, &acc);
    if (kb < 0 || (acc != ACC_EVENTIN && acc != ACC_EXPOSED)) {
        if (kb >= 0)
            parse_error(P, ti.line, ti.col, "expected an eventIn of %s (%s), found %s '%s'", to_name, b->type->name, access_name(acc), ti.text);
        else
            parse_error(P, ti.line, ti.col, "%s (%s) has no eventIn '%s'", to_name, b->type->name, ti.text);
        return false;
    }
    ValueType ta = a->type->fields[ka].type, tb = b->type->fields[kb].type;
    if (ta != tb) {
        parse_error(P, ti.line, ti.col, "ROUTE type mismatch: %s.%s is %s, %s.%s is %s",
                    from_name, fo_name, value_type_name(ta), to_name, ti.text, value_type_name(tb));
        return false;
    }
    Route *r = scene_new_route(P->scene);
    if (!r)
        return oom_at(P, from.line, from.col);
    r->from = a;
    r->from_field = ka;
    r->to = b;
    r->to_field = kb;
    r->line = from.line;
    r->col = from.col;
    *out = r;
    return true;
}

/* 4.8.2 Table 4.4: which interface member an inner member may be IS'd to.
 * inner is the access the inner name is used with (set_x is an eventIn). */
static bool is_compatible(Access inner, Access iface)
{
    switch (inner) {
    case ACC_EXPOSED: return true;
    case ACC_FIELD: return iface == ACC_FIELD;
    case ACC_EVENTIN: return iface == ACC_EVENTIN;
    default: return iface == ACC_EVENTOUT;
    }
}

static bool add_is(Parser *P, Node *n, int field, Access used, const Token *is_tok)
{
    Token it;
    if (!P->proto) {
        parse_error(P, is_tok->line, is_tok->col, "IS is only allowed inside a PROTO body (spec 4.8.2)");
        return false;
    }
    if (!expect_id(P, &it, "an interface name after IS"))
        return false;
    const NodeType *iface = P->proto->type;
    int j = node_type_field(iface, it.text);
    if (j < 0) {
        parse_error(P, it.line, it.col, "PROTO %s has no interface member '%s'", iface->name, it.text);
        return false;
    }
    const FieldDef *fi = &iface->fields[j], *fn = &n->type->fields[field];
    if (fi->type != fn->type || !is_compatible(used, fi->access)) {
        parse_error(P, it.line, it.col, "incompatible PROTO interface: %s %s %s IS %s %s %s (spec 4.8.2)",
                    access_name(used), value_type_name(fn->type), fn->name,
                    access_name(fi->access), value_type_name(fi->type), fi->name);
        return false;
    }
    IsLink *l = realloc(n->is, (size_t)(n->is_count + 1) * sizeof *l);
    if (!l)
        return oom_at(P, it.line, it.col);
    n->is = l;
    l[n->is_count].field = field;
    l[n->is_count].iface_field = j;
    l[n->is_count].access = used;
    n->is_count++;
    return true;
}

/* Grows a Script node's values after a new declaration in its type. */
static bool script_add_value(Node *n)
{
    NodeType *t = (NodeType *)n->type;
    Value *v = realloc(n->values, (size_t)t->field_count * sizeof *v);
    if (!v)
        return false;
    n->values = v;
    return value_copy(&v[t->field_count - 1], &t->fields[t->field_count - 1].default_value);
}

/* 6.40: a Script body adds eventIn, eventOut and field declarations;
 * a field has a value, or IS inside a PROTO body. */
static bool parse_script_declaration(Parser *P, Node *n, const Token *kw, Access acc)
{
    NodeType *t = (NodeType *)n->type;
    int k = parse_declaration(P, t, acc, false, "Script");
    if (k < 0 || !script_add_value(n))
        return k < 0 ? false : oom_at(P, kw->line, kw->col);
    if (lex_peek_word(&P->lx, "IS")) {
        Token is_tok;
        lex_next(&P->lx, &is_tok);
        return add_is(P, n, k, acc, &is_tok);
    }
    if (acc == ACC_FIELD) {
        char *where = where_name("Script", t->fields[k].name);
        bool ok = where && parse_field_value(P, t->fields[k].type, &n->values[k], NK_ANY, where);
        free(where);
        if (!where)
            return oom_at(P, kw->line, kw->col);
        if (!ok)
            return false;
        /* the declared value is this Script's own default, for printing */
        value_free(&t->fields[k].default_value);
        if (!value_copy(&t->fields[k].default_value, &n->values[k]))
            return oom_at(P, kw->line, kw->col);
    }
    return true;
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
            describe(&t, found, sizeof found);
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

/* A Script node gets a type of its own, holding its declarations. */
static const NodeType *script_type(Parser *P, const NodeType *base, int line, int col)
{
    NodeType *t = node_type_new(base->name, base->kinds);
    if (!t || !scene_adopt_type(P->scene, t)) {
        node_type_free(t);
        oom_at(P, line, col);
        return NULL;
    }
    t->is_script = true;
    t->behaviour = base->behaviour;
    t->standard = base->standard; /* a Script with its own fields */
    for (int k = 0; k < base->field_count; k++) {
        Value v;
        const FieldDef *f = &base->fields[k];
        if (!value_copy(&v, &f->default_value) ||
            node_type_add_field(t, f->name, f->access, f->type, f->allowed_kinds, &v) < 0) {
            oom_at(P, line, col);
            return NULL;
        }
    }
    t->standard_fields = base->field_count;
    return t;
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
static bool parse_statements(Parser *P, StatementList *out, bool in_body, const char *what)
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
            describe(&t, found, sizeof found);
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

static Scene *parse_source(const Registry *reg, const char *name, Source *src,
                           DiagList *diags, const LoadChain *parent, int nesting)
{
    Scene *scene = scene_new(reg, name);
    Parser P;
    memset(&P, 0, sizeof P);
    if (!scene || !lex_init(&P.lx, source_read, src, name, diags, PARSE_MAX_INPUT)) {
        diag_add(diags, DIAG_ERROR, name, 1, 1, "out of memory");
        lex_free(&P.lx);
        scene_free(scene);
        return NULL;
    }
    LoadChain chain = { name, parent, parent ? parent->depth + 1 : 0 };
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
    size_t errors_before = diags->errors;
    bool ok = lex_header(&P.lx) && parse_statements(&P, &scene->statements, false, "file");
    if (diags->errors > errors_before)
        ok = false;
    name_map_free(&defs);
    name_map_free(&protos.names);
    lex_free(&P.lx);
    if (!ok) {
        scene_free(scene);
        return NULL;
    }
    return scene;
}

Scene *parse_file_chained(const Registry *reg, const char *path,
                          DiagList *diags, const LoadChain *chain, int nesting)
{
    char err[512];
    Source *src = source_open_file(path, err, sizeof err);
    if (!src) {
        diag_add(diags, DIAG_ERROR, path, 1, 1, "%s", err);
        return NULL;
    }
    Scene *s = parse_source(reg, path, src, diags, chain, nesting);
    source_close(src);
    return s;
}

Scene *vrml_parse_file(const Registry *reg, const char *path, DiagList *diags)
{
    return parse_file_chained(reg, path, diags, NULL, 0);
}

Scene *vrml_parse_memory(const Registry *reg, const char *name,
                         const char *data, size_t size, DiagList *diags)
{
    Source *src = source_open_memory(data, size);
    if (!src) {
        diag_add(diags, DIAG_ERROR, name, 1, 1, "out of memory");
        return NULL;
    }
    Scene *s = parse_source(reg, name, src, diags, NULL, 0);
    source_close(src);
    return s;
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
