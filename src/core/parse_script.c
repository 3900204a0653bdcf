/* Script nodes (6.40): each gets a node type of its own, holding the
 * eventIn, eventOut and field declarations of its body. */
#include "parser_internal.h"

#include <stdlib.h>
#include <string.h>

/* Grows a Script node's values after a new declaration in its type. */
static bool script_add_value(Node *n)
{
    NodeType *t = (NodeType *)n->type;
    const FieldDef *f = &t->fields[t->field_count - 1];
    Value *v = realloc(n->values, (size_t)t->field_count * sizeof *v);
    if (!v) {
        /* the field goes again, so that the node's values and its type's
         * fields stay one for one */
        t->field_count--;
        free(t->fields[t->field_count].name);
        value_free(&t->fields[t->field_count].default_value);
        for (int k = 0; k < WF_COUNT; k++)
            if (t->well_known[k] == t->field_count)
                t->well_known[k] = -1;
        return false;
    }
    n->values = v;
    return value_copy(&v[t->field_count - 1], &f->default_value); /* empty when it fails */
}

/* 6.40: a Script body adds eventIn, eventOut and field declarations;
 * a field has a value, or IS inside a PROTO body. */
bool parse_script_declaration(Parser *P, Node *n, const Token *kw, Access acc)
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

/* A Script node gets a type of its own, holding its declarations. */
const NodeType *script_type(Parser *P, const NodeType *base, int line, int col)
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
