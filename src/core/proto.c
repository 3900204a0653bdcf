/* PROTO instance expansion: copy the body, wiring IS (4.8.2). */
#include "proto.h"
#include "alloc.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* template node -> copy, for this one copy (DEF/USE inside a body stays
 * shared in the copy). Never iterated, so its order reaches nothing. */
typedef struct {
    const Node **keys;
    Node **values;
    size_t cap, count;
} CopyMap;

typedef struct {
    Scene *scene;
    DiagList *diags;
    const char *file;
    Node *instance;             /* whose interface IS refers to; may be NULL */
    const int *impl_to_extern;  /* EXTERNPROTO: interface index mapping */
    const NodeType *impl_type;  /* the PROTO's own interface */
    ProtoInstance *pi;
    CopyMap map;
    int depth;
    const Node *site;           /* where to report errors */
    Node *owner;                /* set as the copies' owner */
} CopyCtx;

static size_t map_slot(const CopyMap *m, const Node *key)
{
    size_t k = (size_t)(((uintptr_t)key >> 4) * 0x9E3779B97F4A7C15ull) & (m->cap - 1);
    while (m->keys[k] && m->keys[k] != key)
        k = (k + 1) & (m->cap - 1);
    return k;
}

static Node *map_get(const CopyMap *m, const Node *key)
{
    if (!m->cap)
        return NULL;
    size_t k = map_slot(m, key);
    return m->keys[k] ? m->values[k] : NULL;
}

static bool map_put(CopyMap *m, const Node *key, Node *value)
{
    if ((m->count + 1) * 2 > m->cap) {
        size_t cap = m->cap ? m->cap * 2 : 32;
        CopyMap g = { calloc(cap, sizeof *g.keys), calloc(cap, sizeof *g.values), cap, m->count };
        if (!g.keys || !g.values) {
            free(g.keys);
            free(g.values);
            return false;
        }
        for (size_t k = 0; k < m->cap; k++)
            if (m->keys[k]) {
                size_t j = map_slot(&g, m->keys[k]);
                g.keys[j] = m->keys[k];
                g.values[j] = m->values[k];
            }
        free(m->keys);
        free(m->values);
        *m = g;
    }
    size_t k = map_slot(m, key);
    if (!m->keys[k])
        m->count++;
    m->keys[k] = key;
    m->values[k] = value;
    return true;
}

static void map_free(CopyMap *m)
{
    free(m->keys);
    free(m->values);
}

/* The message is formatted here, not in the recursive frames that fail:
 * their stack stays small (SCENE_MAX_COPY_DEPTH of them nest). */
static bool fail(CopyCtx *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static bool fail(CopyCtx *c, const char *fmt, ...)
{
    const Node *at = c->site;
    va_list ap;
    va_start(ap, fmt);
    diag_addv(c->diags, DIAG_ERROR, c->file, at ? at->line : 1, at ? at->col : 1, fmt, ap);
    va_end(ap);
    return false;
}

static bool expand(Scene *s, Node *inst, int depth, DiagList *diags, const char *file);
static Node *copy_node(CopyCtx *c, const Node *t);

/* Copies a value; the nodes in it are copied too (through the map). */
static bool copy_value(CopyCtx *c, Value *dst, const Value *src)
{
    if (!value_copy(dst, src))
        return fail(c, "out of memory");
    if (src->type == VT_SFNode) {
        if (src->u.node && !(dst->u.node = copy_node(c, src->u.node)))
            return false;
    } else if (src->type == VT_MFNode) {
        Node **d = dst->u.mf.data;
        for (size_t k = 0; k < src->u.mf.count; k++)
            if (!(d[k] = copy_node(c, d[k]))) {
                dst->u.mf.count = 0;
                value_free(dst);
                return false;
            }
    }
    return true;
}

static bool add_link(ProtoInstance *pi, int iface, Node *n, int field)
{
    InstanceLink *l = realloc(pi->links, (pi->link_count + 1) * sizeof *l);
    if (!l)
        return false;
    pi->links = l;
    l[pi->link_count++] = (InstanceLink){ iface, n, field };
    return true;
}

/* The instance's interface index for the PROTO's index j, or -1. */
static int iface_index(const CopyCtx *c, int j)
{
    return c->impl_to_extern ? c->impl_to_extern[j] : j;
}

static Node *copy_node_inner(CopyCtx *c, const Node *t);

/* The recursion (values in nodes in instances...) is bounded so that a
 * deep nest of instances cannot overflow the stack. */
static Node *copy_node(CopyCtx *c, const Node *t)
{
    Node *n = map_get(&c->map, t);
    if (n)
        return n;
    if (c->scene->copy_depth >= SCENE_MAX_COPY_DEPTH) {
        fail(c, "PROTO expansion nests nodes more than %d deep", SCENE_MAX_COPY_DEPTH);
        return NULL;
    }
    c->scene->copy_depth++;
    n = copy_node_inner(c, t);
    c->scene->copy_depth--;
    return n;
}

static Node *copy_node_inner(CopyCtx *c, const Node *t)
{
    Node *n;
    if (++c->scene->expanded_nodes > SCENE_MAX_EXPANDED_NODES) {
        fail(c, "PROTO expansion makes more than %d nodes", SCENE_MAX_EXPANDED_NODES);
        return NULL;
    }
    n = scene_new_node(c->scene, t->type);
    if (!n || !map_put(&c->map, t, n) || (t->name && !(n->name = str_dup(t->name)))) {
        fail(c, "out of memory");
        return NULL;
    }
    n->line = t->line;
    n->col = t->col;
    n->owner = c->owner;
    for (int k = 0; k < t->type->field_count; k++) {
        value_free(&n->values[k]);
        const IsLink *value_link = NULL;
        for (int j = 0; j < t->is_count; j++) {
            const IsLink *l = &t->is[j];
            if (l->field != k || !c->pi)
                continue;
            Access ia = c->impl_type->fields[l->iface_field].access;
            if (ia == ACC_FIELD || ia == ACC_EXPOSED)
                value_link = l;
            int e = iface_index(c, l->iface_field);
            if (e >= 0 && !add_link(c->pi, e, n, k)) {
                fail(c, "out of memory");
                return NULL;
            }
        }
        bool ok;
        if (value_link) {
            int e = iface_index(c, value_link->iface_field);
            /* the instance's own value; its nodes are the instance's */
            ok = e >= 0 ? value_copy(&n->values[k], &c->instance->values[e])
                        : copy_value(c, &n->values[k], &c->impl_type->fields[value_link->iface_field].default_value);
            if (!ok && e >= 0)
                fail(c, "out of memory");
        } else {
            ok = copy_value(c, &n->values[k], &t->values[k]);
        }
        if (!ok)
            return NULL;
    }
    if (n->type->proto && !expand(c->scene, n, c->depth + 1, c->diags, c->file))
        return NULL;
    return n;
}

static bool expand(Scene *s, Node *inst, int depth, DiagList *diags, const char *file)
{
    const ProtoDef *p = inst->type->proto;
    CopyCtx c = { .scene = s, .diags = diags, .file = file, .instance = inst,
                  .depth = depth, .site = inst, .owner = inst };
    if (depth > SCENE_MAX_PROTO_DEPTH)
        return fail(&c, "PROTO %s expands more than %d levels deep (does it instantiate itself?)", inst->type->name,
                    SCENE_MAX_PROTO_DEPTH);
    if (p->external) {
        c.impl_to_extern = p->impl_to_extern;
        p = p->impl;
        if (!p)
            return true; /* no definition found: an instance without body */
    }
    c.impl_type = p->type;
    ProtoInstance *pi = calloc(1, sizeof *pi);
    if (!pi)
        return fail(&c, "out of memory");
    inst->instance = pi;
    c.pi = pi;
    bool ok = true;
    for (size_t k = 0; k < p->body.count && ok; k++) {
        const Statement *st = &p->body.items[k];
        if (st->kind == ST_NODE) {
            Node *n = copy_node(&c, st->u.node);
            Node **roots = n ? realloc(pi->roots, (pi->root_count + 1) * sizeof *roots) : NULL;
            if (!roots) {
                ok = n ? fail(&c, "out of memory") : false;
                break;
            }
            pi->roots = roots;
            roots[pi->root_count++] = n;
        } else if (st->kind == ST_ROUTE) {
            const Route *r = st->u.route;
            Node *a = copy_node(&c, r->from), *b = a ? copy_node(&c, r->to) : NULL;
            Route *nr = b ? scene_new_route(s) : NULL;
            Route **rs = nr ? realloc(pi->routes, (pi->route_count + 1) * sizeof *rs) : NULL;
            if (!rs) {
                ok = b ? fail(&c, "out of memory") : false;
                break;
            }
            *nr = *r;
            nr->from = a;
            nr->to = b;
            pi->routes = rs;
            rs[pi->route_count++] = nr;
        }
    }
    map_free(&c.map);
    return ok;
}

bool proto_instantiate(Scene *s, Node *instance, const bool *set,
                       DiagList *diags, const char *file)
{
    CopyCtx c = { .scene = s, .diags = diags, .file = file, .site = instance, .owner = instance };
    const NodeType *t = instance->type;
    instance->defaulted = calloc((size_t)t->field_count + 1, sizeof *instance->defaulted);
    if (!instance->defaulted)
        return fail(&c, "out of memory");
    for (int k = 0; k < t->field_count; k++) {
        ValueType vt = t->fields[k].type;
        if (set[k] || (vt != VT_SFNode && vt != VT_MFNode))
            continue;
        /* 4.8.2: each instance has its own copy of a node default */
        Value v;
        bool ok = copy_value(&c, &v, &t->fields[k].default_value);
        if (!ok) {
            map_free(&c.map);
            return false;
        }
        value_free(&instance->values[k]);
        instance->values[k] = v;
        instance->defaulted[k] = true;
    }
    map_free(&c.map);
    return expand(s, instance, 0, diags, file);
}
