/* PROTO and EXTERNPROTO declarations (4.8, 4.9), interface declarations
 * (shared with Script), and IS inside PROTO bodies (4.8.2, Table 4.4). */
#include "parser_internal.h"

#include "alloc.h"

#include <stdlib.h>
#include <string.h>

ProtoDef *find_proto(const Parser *P, const char *name)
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
char *where_name(const char *owner, const char *field)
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

bool parse_access(const char *w, Access *a)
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
int parse_declaration(Parser *P, NodeType *t, Access acc, bool with_value,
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
    /* 4.8: node type names are unique; PROTOs nested in a PROTO body are
     * that body's own (4.8.3) */
    const ProtoDef *before = name_map_get(&P->protos->names, nt.text);
    if (before || registry_find(P->reg, nt.text)) {
        if (before)
            parse_error(P, nt.line, nt.col, "%s %s: a node type of that name is defined already, on line %d "
                        "(spec 4.8: node type names are unique)", what, nt.text, before->line);
        else
            parse_error(P, nt.line, nt.col, "%s %s: %s is a built-in node type (spec 4.8: node type names are "
                        "unique)", what, nt.text, nt.text);
        return NULL;
    }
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
            lex_describe(&w, found, sizeof found);
            parse_error(P, w.line, w.col, "expected eventIn, eventOut, field, exposedField or ']' in %s %s, found %s",
                        what, t->name, found);
            return NULL;
        }
        if (parse_declaration(P, t, acc, !external, t->name) < 0)
            return NULL;
    }
}

bool parse_proto(Parser *P, StatementList *out, const Token *kw)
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

bool parse_externproto(Parser *P, StatementList *out, const Token *kw)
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

bool add_is(Parser *P, Node *n, int field, Access used, const Token *is_tok)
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
