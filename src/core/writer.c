/* Canonical VRML97 writer. See writer.h. */
#include "writer.h"

#include "value_print.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Output with a pointer set of the nodes already written (for USE). */
typedef struct {
    FILE *out;
    const Node **seen;
    size_t cap, count;
    bool oom;
    const ProtoDef *proto; /* whose body is being written, for IS names */
} Writer;

static size_t seen_slot(const Writer *w, const Node *n)
{
    size_t k = (size_t)(((uintptr_t)n >> 4) * 0x9E3779B97F4A7C15ull) & (w->cap - 1);
    while (w->seen[k] && w->seen[k] != n)
        k = (k + 1) & (w->cap - 1);
    return k;
}

static bool seen_has(const Writer *w, const Node *n)
{
    return w->cap && w->seen[seen_slot(w, n)] == n;
}

static void seen_add(Writer *w, const Node *n)
{
    if ((w->count + 1) * 2 > w->cap) {
        size_t cap = w->cap ? w->cap * 2 : 64;
        const Node **s = calloc(cap, sizeof *s);
        if (!s) {
            w->oom = true;
            return;
        }
        Writer g = { w->out, s, cap, 0, false, NULL };
        for (size_t k = 0; k < w->cap; k++)
            if (w->seen[k])
                g.seen[seen_slot(&g, w->seen[k])] = w->seen[k];
        free(w->seen);
        w->seen = s;
        w->cap = cap;
    }
    w->seen[seen_slot(w, n)] = n;
    w->count++;
}

static void indent(Writer *w, int depth)
{
    for (int k = 0; k < depth; k++)
        fputs("  ", w->out);
}

static void write_node(Writer *w, const Node *n, int depth);

/* The value of a field, after "name ". */
static void write_value(Writer *w, const Value *v, int depth)
{
    FILE *out = w->out;
    switch (v->type) {
    case VT_SFNode:
        if (v->u.node)
            write_node(w, v->u.node, depth);
        else
            fputs("NULL", out);
        return;
    case VT_MFNode: {
        Node *const *ns = v->u.mf.data;
        if (v->u.mf.count == 0) {
            fputs("[]", out);
            return;
        }
        fputs("[\n", out);
        for (size_t k = 0; k < v->u.mf.count; k++) {
            indent(w, depth + 1);
            write_node(w, ns[k], depth + 1);
            fputc('\n', out);
        }
        indent(w, depth);
        fputc(']', out);
        return;
    }
    default:
        value_print(out, v, &(ValuePrinter){ VALUE_VRML, depth, NULL, NULL });
        return;
    }
}

static void write_statements(Writer *w, const StatementList *l, int depth);

static void write_interface(Writer *w, const NodeType *t, bool with_values, int depth)
{
    FILE *out = w->out;
    if (t->field_count == 0) {
        fputs("[ ]", out);
        return;
    }
    fputs("[\n", out);
    for (int k = 0; k < t->field_count; k++) {
        const FieldDef *f = &t->fields[k];
        indent(w, depth + 1);
        fprintf(out, "%s %s %s", access_name(f->access), value_type_name(f->type), f->name);
        if (with_values && (f->access == ACC_FIELD || f->access == ACC_EXPOSED)) {
            fputc(' ', out);
            write_value(w, &f->default_value, depth + 1);
        }
        fputc('\n', out);
    }
    indent(w, depth);
    fputc(']', out);
}

static void write_proto(Writer *w, const ProtoDef *p, int depth)
{
    FILE *out = w->out;
    fprintf(out, "%s %s ", p->external ? "EXTERNPROTO" : "PROTO", p->type->name);
    write_interface(w, p->type, !p->external, depth);
    if (p->external) {
        fputc(' ', out);
        write_value(w, &p->urls, depth);
        return;
    }
    fputs(" {\n", out);
    const ProtoDef *saved = w->proto;
    w->proto = p;
    write_statements(w, &p->body, depth + 1);
    w->proto = saved;
    indent(w, depth);
    fputc('}', out);
}

/* The name a route end is written with: the field's own name. */
static void write_route(Writer *w, const Route *r)
{
    fprintf(w->out, "ROUTE %s.%s TO %s.%s", r->from->name ? r->from->name : "?",
            r->from->type->fields[r->from_field].name, r->to->name ? r->to->name : "?",
            r->to->type->fields[r->to_field].name);
}

static void write_inner(Writer *w, const StatementList *l, StatementKind kind, int depth)
{
    for (size_t k = 0; l && k < l->count; k++) {
        const Statement *st = &l->items[k];
        if (st->kind != kind)
            continue;
        indent(w, depth);
        if (kind == ST_PROTO)
            write_proto(w, st->u.proto, depth);
        else
            write_route(w, st->u.route);
        fputc('\n', w->out);
    }
}

/* The name an IS'd member is used with: set_x / x_changed for events on
 * an exposedField. */
static void write_is_name(FILE *out, const FieldDef *f, Access used)
{
    if (f->access == ACC_EXPOSED && used == ACC_EVENTIN)
        fprintf(out, "set_%s", f->name);
    else if (f->access == ACC_EXPOSED && used == ACC_EVENTOUT)
        fprintf(out, "%s_changed", f->name);
    else
        fputs(f->name, out);
}

static bool field_has_is(const Node *n, int k, bool value_only)
{
    for (int j = 0; j < n->is_count; j++)
        if (n->is[j].field == k &&
            (!value_only || (n->is[j].access != ACC_EVENTIN && n->is[j].access != ACC_EVENTOUT)))
            return true;
    return false;
}

/* What a field contributes to the node's body. */
typedef enum { FIELD_NOTHING, FIELD_DECLARATION, FIELD_VALUE } FieldOutput;

static FieldOutput field_output(const Node *n, int k)
{
    const NodeType *t = n->type;
    const FieldDef *f = &t->fields[k];
    if (t->is_script && k >= t->standard_fields)
        return field_has_is(n, k, false) ? FIELD_NOTHING : FIELD_DECLARATION;
    if (f->access == ACC_EVENTIN || f->access == ACC_EVENTOUT || field_has_is(n, k, true) ||
        (n->defaulted && n->defaulted[k]) ||
        value_equal(&n->values[k], &f->default_value))
        return FIELD_NOTHING;
    return FIELD_VALUE;
}

static bool node_is_empty(const Node *n)
{
    if ((n->inner && n->inner->count) || n->is_count)
        return false;
    for (int k = 0; k < n->type->field_count; k++)
        if (field_output(n, k) != FIELD_NOTHING)
            return false;
    return true;
}

static void write_node(Writer *w, const Node *n, int depth)
{
    FILE *out = w->out;
    if (seen_has(w, n)) {
        fprintf(out, "USE %s", n->name ? n->name : "?");
        return;
    }
    if (n->name) {
        seen_add(w, n);
        fprintf(out, "DEF %s ", n->name);
    }
    const NodeType *t = n->type;
    if (node_is_empty(n)) {
        fprintf(out, "%s {}", t->name);
        return;
    }
    fprintf(out, "%s {\n", t->name);
    write_inner(w, n->inner, ST_PROTO, depth + 1);
    for (int k = 0; k < t->field_count; k++) {
        const FieldDef *f = &t->fields[k];
        bool declared = t->is_script && k >= t->standard_fields;
        for (int j = 0; j < n->is_count; j++) {
            const IsLink *l = &n->is[j];
            if (l->field != k)
                continue;
            indent(w, depth + 1);
            if (declared)
                fprintf(out, "%s %s ", access_name(f->access), value_type_name(f->type));
            write_is_name(out, f, declared ? f->access : l->access);
            const NodeType *iface = w->proto ? w->proto->type : NULL;
            fprintf(out, " IS %s\n", iface && l->iface_field < iface->field_count
                                          ? iface->fields[l->iface_field].name : "?");
        }
        FieldOutput fo = field_output(n, k);
        if (fo == FIELD_NOTHING)
            continue;
        indent(w, depth + 1);
        if (fo == FIELD_DECLARATION)
            fprintf(out, "%s %s ", access_name(f->access), value_type_name(f->type));
        fputs(f->name, out);
        if (fo == FIELD_VALUE || f->access == ACC_FIELD) {
            fputc(' ', out);
            write_value(w, &n->values[k], depth + 1);
        }
        fputc('\n', out);
    }
    write_inner(w, n->inner, ST_ROUTE, depth + 1);
    indent(w, depth);
    fputc('}', out);
}

static void write_statements(Writer *w, const StatementList *l, int depth)
{
    for (size_t k = 0; k < l->count; k++) {
        const Statement *st = &l->items[k];
        indent(w, depth);
        if (st->kind == ST_NODE)
            write_node(w, st->u.node, depth);
        else if (st->kind == ST_PROTO)
            write_proto(w, st->u.proto, depth);
        else
            write_route(w, st->u.route);
        fputc('\n', w->out);
    }
}

bool vrml_write(const Scene *s, FILE *out)
{
    Writer w = { out, NULL, 0, 0, false, NULL };
    fputs("#VRML V2.0 utf8\n", out);
    write_statements(&w, &s->statements, 0);
    free(w.seen);
    return !w.oom && !ferror(out);
}

bool vrml_write_node(const Node *n, FILE *out)
{
    Writer w = { out, NULL, 0, 0, false, NULL };
    if (n)
        write_node(&w, n, 0);
    else
        fputs("NULL", out);
    free(w.seen);
    return !w.oom && !ferror(out);
}
