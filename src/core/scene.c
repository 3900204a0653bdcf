/* The scene: creation and destruction of what it owns. */
#include "scene.h"

#include <stdarg.h>
#include "alloc.h"

#include <stdlib.h>
#include <string.h>

/* Appends p to a growing pointer array. */
static bool push(void ***items, size_t *count, size_t *cap, void *p)
{
    if (!grow_to(items, cap, *count + 1, sizeof **items, 16))
        return false;
    (*items)[(*count)++] = p;
    return true;
}

Scene *scene_new(const Registry *registry, const char *url)
{
    Scene *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->registry = registry;
    /* the one process-wide counter: it names scenes apart in caches, so a
     * new scene at a freed one's address is not taken for it; its values
     * never reach output */
    static _Atomic uint32_t serials;
    s->serial = ++serials;
    s->url = str_dup(url ? url : "-");
    if (!s->url) {
        free(s);
        return NULL;
    }
    return s;
}

bool statements_append(StatementList *l, StatementKind kind, void *item)
{
    if (!GROW(l->items, l->cap, l->count + 1, 8))
        return false;
    Statement *st = &l->items[l->count++];
    st->kind = kind;
    if (kind == ST_NODE)
        st->u.node = item;
    else if (kind == ST_PROTO)
        st->u.proto = item;
    else
        st->u.route = item;
    return true;
}

void statements_free(StatementList *l)
{
    free(l->items);
    memset(l, 0, sizeof *l);
}

static void node_free(Node *n)
{
    if (n->values)
        for (int k = 0; k < n->type->field_count; k++)
            value_free(&n->values[k]);
    free(n->values);
    if (n->inlined) {
        value_free(n->inlined);
        free(n->inlined);
    }
    free(n->name);
    free(n->is);
    free(n->defaulted);
    if (n->inner) {
        statements_free(n->inner);
        free(n->inner);
    }
    if (n->instance) {
        free(n->instance->roots);
        free(n->instance->routes);
        free(n->instance->links);
        free(n->instance);
    }
    free(n);
}

void scene_free(Scene *s)
{
    if (!s)
        return;
    for (size_t k = 0; k < s->node_count; k++)
        if (s->nodes[k]) /* NULL: released */
            node_free(s->nodes[k]);
    for (size_t k = 0; k < s->proto_count; k++) {
        ProtoDef *p = s->protos[k];
        value_free(&p->urls);
        statements_free(&p->body);
        free(p->impl_to_extern);
        free(p);
    }
    for (size_t k = 0; k < s->type_count; k++)
        node_type_free(s->types[k]);
    for (size_t k = 0; k < s->route_count; k++)
        free(s->routes[k]);
    /* a file read for EXTERNPROTOs comes after the files it read itself,
     * whose types its nodes use: the last first */
    for (size_t k = s->external_count; k-- > 0;)
        scene_free(s->externals[k]);
    statements_free(&s->statements);
    free(s->nodes);
    free(s->types);
    free(s->protos);
    free(s->routes);
    free(s->externals);
    free(s->url);
    for (size_t k = 0; k < s->file_count; k++)
        free(s->files[k].url);
    free(s->files);
    free(s);
}

Node *scene_new_node(Scene *s, const NodeType *t)
{
    Node *n = calloc(1, sizeof *n);
    if (!n)
        return NULL;
    n->type = t;
    n->values = calloc((size_t)(t->field_count ? t->field_count : 1), sizeof *n->values);
    if (!n->values) {
        free(n);
        return NULL;
    }
    for (int k = 0; k < t->field_count; k++) {
        if (!value_copy(&n->values[k], &t->fields[k].default_value)) {
            for (int j = 0; j < k; j++)
                value_free(&n->values[j]);
            free(n->values);
            free(n);
            return NULL;
        }
    }
    n->id = (uint32_t)s->node_count;
    n->serial = s->serial;
    /* made after another file came in: the scene's own again */
    bool own_again = s->file_count && s->files[s->file_count - 1].url;
    if ((own_again && !GROW(s->files, s->file_cap, s->file_count + 1, 4)) ||
        !push((void ***)&s->nodes, &s->node_count, &s->node_cap, n)) {
        node_free(n);
        return NULL;
    }
    if (own_again)
        s->files[s->file_count++] = (SceneFile){ n->id, NULL, NULL };
    return n;
}

bool scene_adopt_type(Scene *s, NodeType *t)
{
    return push((void ***)&s->types, &s->type_count, &s->type_cap, t);
}

ProtoDef *scene_new_proto(Scene *s, NodeType *interface, bool external)
{
    ProtoDef *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    if (!push((void ***)&s->protos, &s->proto_count, &s->proto_cap, p)) {
        free(p);
        return NULL;
    }
    p->type = interface;
    p->external = external;
    value_init(&p->urls, VT_MFString);
    interface->proto = p;
    return p;
}

Route *scene_new_route(Scene *s)
{
    Route *r = calloc(1, sizeof *r);
    if (r && !push((void ***)&s->routes, &s->route_count, &s->route_cap, r)) {
        free(r);
        return NULL;
    }
    return r;
}

bool scene_adopt_external(Scene *s, Scene *ext)
{
    return push((void ***)&s->externals, &s->external_count, &s->external_cap, ext);
}

const NodeType *node_effective_type(const Node *n)
{
    for (int depth = 0; n && depth <= SCENE_MAX_PROTO_DEPTH; depth++) {
        if (!n->type->proto)
            return n->type;
        const struct ProtoDef *p = n->type->proto;
        if (p->external)
            p = p->impl;
        if (!p)
            return NULL;
        /* the first node statement of the body */
        const Node *first = NULL;
        for (size_t k = 0; k < p->body.count && !first; k++)
            if (p->body.items[k].kind == ST_NODE)
                first = p->body.items[k].u.node;
        n = first;
    }
    return NULL;
}

unsigned node_kinds(const Node *n)
{
    const NodeType *t = node_effective_type(n);
    return t ? t->kinds : NK_ANY;
}

bool node_set_value(Node *n, int field, const Value *v)
{
    Value copy;
    if (!value_copy(&copy, v))
        return false;
    node_take_value(n, field, &copy);
    return true;
}

void node_take_value(Node *n, int field, Value *v)
{
    value_free(&n->values[field]);
    n->values[field] = *v;
    value_init(v, v->type);
    n->changes++;
}

void scene_diag(DiagList *d, DiagSeverity sev, const char *file, const Node *n, const char *fmt, ...)
{
    const Node *at = n;
    while (at->owner)
        at = at->owner;
    va_list ap;
    va_start(ap, fmt);
    diag_addv(d, sev, file, at->line, at->col, fmt, ap);
    va_end(ap);
}

/* Room for n more in each of into's arrays, so that the move cannot fail
 * half way. */
static bool reserve(void ***items, size_t count, size_t *cap, size_t n)
{
    return grow_to(items, cap, count + n, sizeof **items, 16);
}

static void move_all(void ***to, size_t *count, void **from, size_t n)
{
    if (n == 0)
        return;
    memcpy(*to + *count, from, n * sizeof *from);
    *count += n;
}

bool scene_absorb(Scene *into, Scene *from, Value *roots)
{
    value_init(roots, VT_MFNode);
    if (from->registry != into->registry) { /* node types would not be one */
        scene_free(from);
        return false;
    }
    size_t nroots = 0;
    for (size_t k = 0; k < from->statements.count; k++)
        nroots += from->statements.items[k].kind == ST_NODE;
    Node **r = malloc((nroots ? nroots : 1) * sizeof *r);
    if (!r || !reserve((void ***)&into->nodes, into->node_count, &into->node_cap, from->node_count) ||
        !reserve((void ***)&into->routes, into->route_count, &into->route_cap, from->route_count) ||
        !reserve((void ***)&into->types, into->type_count, &into->type_cap, from->type_count) ||
        !reserve((void ***)&into->protos, into->proto_count, &into->proto_cap, from->proto_count) ||
        !reserve((void ***)&into->externals, into->external_count, &into->external_cap, from->external_count) ||
        !GROW(into->files, into->file_cap, into->file_count + 1 + from->file_count, 4)) {
        free(r);
        scene_free(from);
        return false;
    }
    uint32_t base = (uint32_t)into->node_count;
    into->files[into->file_count++] = (SceneFile){ base, from->url, NULL };
    from->url = NULL;
    for (size_t k = 0; k < from->file_count; k++) { /* what from had absorbed */
        char *url = from->files[k].url;
        if (!url && into->files[into->file_count - 1 - k].url) /* from's own again */
            url = str_dup(into->files[into->file_count - 1 - k].url);
        into->files[into->file_count++] = (SceneFile){ base + from->files[k].first_id, url, from->files[k].inliner };
    }
    from->file_count = 0;
    for (size_t k = 0; k < from->node_count; k++) {
        Node *n = from->nodes[k];
        if (n) {
            n->id = (uint32_t)into->node_count;
            n->serial = into->serial;
        }
        into->nodes[into->node_count++] = n;
    }
    move_all((void ***)&into->routes, &into->route_count, (void **)from->routes, from->route_count);
    move_all((void ***)&into->types, &into->type_count, (void **)from->types, from->type_count);
    move_all((void ***)&into->protos, &into->proto_count, (void **)from->protos, from->proto_count);
    move_all((void ***)&into->externals, &into->external_count, (void **)from->externals, from->external_count);
    into->expanded_nodes += from->expanded_nodes;
    nroots = 0;
    for (size_t k = 0; k < from->statements.count; k++)
        if (from->statements.items[k].kind == ST_NODE)
            r[nroots++] = from->statements.items[k].u.node;
    roots->u.mf.data = r;
    roots->u.mf.count = nroots;
    /* what is left of from: its arrays and statement list */
    from->node_count = from->route_count = from->type_count = from->proto_count = from->external_count = 0;
    scene_free(from);
    return true;
}

/* The routes of a list that stay, closed up; freed too when `free_gone`. */
static size_t routes_keep(Route **routes, size_t n, const bool *gone, bool free_gone)
{
    size_t kept = 0;
    for (size_t k = 0; k < n; k++) {
        if (!gone[routes[k]->from->id] && !gone[routes[k]->to->id])
            routes[kept++] = routes[k];
        else if (free_gone)
            free(routes[k]);
    }
    return kept;
}

const SceneFile *scene_node_file(const Scene *s, const Node *n)
{
    while (n->owner)
        n = n->owner;
    /* the last file from before n: files are in id order */
    size_t lo = 0, hi = s->file_count;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (s->files[mid].first_id <= n->id)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo && s->files[lo - 1].url ? &s->files[lo - 1] : NULL;
}

const char *scene_node_url(const Scene *s, const Node *n)
{
    const SceneFile *file = scene_node_file(s, n);
    return file ? file->url : s->url;
}

size_t route_list_drop(Route **routes, size_t n, const bool *gone) { return routes_keep(routes, n, gone, true); }
size_t route_list_keep(Route **routes, size_t n, const bool *gone) { return routes_keep(routes, n, gone, false); }

static bool route_gone(const Route *r, const bool *gone) { return gone[r->from->id] || gone[r->to->id]; }

/* ROUTE statements whose route goes, out of a statement list. */
static void drop_route_statements(StatementList *l, const bool *gone)
{
    size_t kept = 0;
    for (size_t k = 0; k < l->count; k++)
        if (l->items[k].kind != ST_ROUTE || !route_gone(l->items[k].u.route, gone))
            l->items[kept++] = l->items[k];
    l->count = kept;
}

void scene_release(Scene *s, const bool *gone)
{
    /* first what names the routes that go: the file's ROUTE statements,
     * those inside kept nodes, kept PROTO instances' copies */
    drop_route_statements(&s->statements, gone);
    for (size_t k = 0; k < s->node_count; k++) {
        Node *n = s->nodes[k];
        if (!n || gone[k])
            continue;
        if (n->inner)
            drop_route_statements(n->inner, gone);
        if (n->instance)
            n->instance->route_count = route_list_keep(n->instance->routes, n->instance->route_count, gone);
    }
    s->route_count = route_list_drop(s->routes, s->route_count, gone);
    for (size_t k = 0; k < s->file_count; k++)
        if (s->files[k].inliner && gone[s->files[k].inliner->id])
            s->files[k].inliner = NULL;
    for (size_t k = 0; k < s->node_count; k++)
        if (gone[k] && s->nodes[k] && !s->nodes[k]->is_template) {
            node_free(s->nodes[k]);
            s->nodes[k] = NULL;
        }
}
