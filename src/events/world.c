/* The World: per-node event tables, routes, labels. */
#include "world_internal.h"
#include "../core/alloc.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

NodeRt *world_rt(World *w, const Node *n)
{
    if (n->id >= w->nrt) {
        /* nodes made after the world started (Scripts, later issues) */
        size_t cap = w->nrt ? w->nrt : 64;
        while (cap <= n->id)
            cap *= 2;
        NodeRt *rt = realloc(w->rt, cap * sizeof *rt);
        if (!rt)
            return NULL;
        memset(rt + w->nrt, 0, (cap - w->nrt) * sizeof *rt);
        w->rt = rt;
        w->nrt = cap;
    }
    return &w->rt[n->id];
}

FieldRt *world_field_rt(World *w, const Node *n, int field)
{
    NodeRt *r = world_rt(w, n);
    if (!r)
        return NULL;
    if (!r->fields || r->nfields < n->type->field_count) {
        /* Script types grow while parsing only, so this is set once */
        int nf = n->type->field_count;
        FieldRt *f = realloc(r->fields, (size_t)(nf ? nf : 1) * sizeof *f);
        if (!f)
            return NULL;
        memset(f + r->nfields, 0, (size_t)(nf - r->nfields) * sizeof *f);
        r->fields = f;
        r->nfields = nf;
    }
    return &r->fields[field];
}

static bool push_target(Target **a, uint32_t *n, Node *node, int field)
{
    Target *t = realloc(*a, (*n + 1) * sizeof *t);
    if (!t)
        return false;
    t[*n] = (Target){ node, field };
    *a = t;
    (*n)++;
    return true;
}

static bool same_route(const Route *r, const Node *from, int ff, const Node *to, int tf)
{
    return r->from == from && r->from_field == ff && r->to == to && r->to_field == tf;
}

/* Adds r to its source's list unless an identical one is there (4.10.2). */
static bool attach_route(World *w, Route *r)
{
    FieldRt *f = world_field_rt(w, r->from, r->from_field);
    if (!f || !world_field_rt(w, r->to, r->to_field))
        return false;
    for (uint32_t k = 0; k < f->nroutes; k++)
        if (same_route(f->routes[k], r->from, r->from_field, r->to, r->to_field))
            return true; /* redundant: ignored */
    if (!GROW(f->routes, f->cap, f->nroutes + 1, 2))
        return false;
    f->routes[f->nroutes++] = r;
    return true;
}

/* 4.8.2: events into an instance's interface reach the inner members
 * IS'd to it; events out of inner members leave through the interface. */
static bool attach_instance(World *w, Node *inst)
{
    const ProtoInstance *pi = inst->instance;
    for (size_t k = 0; k < pi->link_count; k++) {
        const InstanceLink *l = &pi->links[k];
        Access a = inst->type->fields[l->iface].access;
        if (a == ACC_EVENTIN || a == ACC_EXPOSED) {
            FieldRt *f = world_field_rt(w, inst, l->iface);
            if (!f || !push_target(&f->down, &f->ndown, l->node, l->field))
                return false;
        }
        if (a == ACC_EVENTOUT || a == ACC_EXPOSED) {
            FieldRt *f = world_field_rt(w, l->node, l->field);
            if (!f || !push_target(&f->up, &f->nup, inst, l->iface))
                return false;
        }
    }
    return true;
}

/* A warning about what the world could not do (no place in a file). */
static void report(World *w, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void report(World *w, const char *fmt, ...)
{
    if (!w->diags)
        return;
    va_list ap;
    va_start(ap, fmt);
    diag_addv(w->diags, DIAG_WARNING, w->scene->url, 0, 0, fmt, ap);
    va_end(ap);
}

void world_report_to(World *w, DiagList *diags) { w->diags = diags; }

void world_warn(World *w, const char *what) { report(w, "%s", what); }

static uint32_t next_serial(World *w, const char *type)
{
    uintptr_t n = (uintptr_t)name_map_get(&w->type_counts, type) + 1;
    name_map_put(&w->type_counts, type, (void *)n);
    return (uint32_t)n;
}

/* Nodes [w->adopted_nodes, node_count) and routes [w->adopted_routes,
 * route_count) of the scene join the world: labels' serials, PROTO
 * links, ticks, routes, then each behaviour's init. */
static bool adopt_new(World *w)
{
    Scene *scene = w->scene;
    size_t first = w->adopted_nodes;
    for (size_t k = first; k < scene->node_count; k++) {
        Node *n = scene->nodes[k];
        if (!n || n->is_template)
            continue;
        if (!world_rt(w, n))
            return false;
        w->rt[n->id].serial = next_serial(w, n->type->name);
        if (n->instance && !attach_instance(w, n))
            return false;
        const NodeBehaviour *b = n->type->behaviour;
        if (b && b->tick) {
            if (!GROW(w->timed, w->timed_cap, w->ntimed + 1, 64))
                return false;
            w->timed[w->ntimed++] = n;
        }
        if (w->labels_built && !name_map_put(&w->labels, world_label(w, n), n))
            return false;
    }
    for (size_t k = w->adopted_routes; k < scene->route_count; k++) {
        Route *r = scene->routes[k];
        if (!r->from->is_template && !r->to->is_template && !attach_route(w, r))
            return false;
    }
    w->adopted_nodes = scene->node_count;
    w->adopted_routes = scene->route_count;
    for (size_t k = first; k < scene->node_count; k++) {
        Node *n = scene->nodes[k];
        const NodeBehaviour *b = n ? n->type->behaviour : NULL;
        if (n && !n->is_template && b && b->init && !b->init(w, n))
            return false;
    }
    return true;
}

World *world_new(Scene *scene, const Clock *clock)
{
    World *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->scene = scene;
    w->clock = clock;
    name_map_init(&w->labels);
    name_map_init(&w->type_counts);
    w->nrt = scene->node_count;
    w->rt = calloc(w->nrt ? w->nrt : 1, sizeof *w->rt);
    if (!w->rt || !adopt_new(w)) {
        world_free(w);
        return NULL;
    }
    return w;
}

bool world_adopt(World *w)
{
    if (adopt_new(w))
        return true;
    report(w, "out of memory: nodes made while the world runs could not join it");
    return false;
}

static void node_rt_free(NodeRt *r)
{
    for (int j = 0; j < r->nfields; j++) {
        free(r->fields[j].routes);
        free(r->fields[j].down);
        free(r->fields[j].up);
    }
    free(r->fields);
    free(r->label);
}

void world_free(World *w)
{
    if (!w)
        return;
    for (size_t k = 0; k < w->scene->node_count && k < w->nrt; k++) {
        Node *n = w->scene->nodes[k];
        const NodeBehaviour *b = n ? n->type->behaviour : NULL;
        if (n && !n->is_template && b && b->destroy && w->rt[k].state)
            b->destroy(w, n);
    }
    for (size_t k = 0; k < w->nrt; k++)
        node_rt_free(&w->rt[k]);
    for (size_t k = 0; k < w->qcount; k++)
        value_free(&w->queue[(w->qhead + k) % w->qcap].value);
    for (size_t k = 0; k < w->npending; k++)
        value_free(&w->pending[k].value);
    for (size_t k = 0; k < w->nown; k++)
        free(w->own_routes[k]);
    free(w->own_routes);
    for (int k = 0; k < 4; k++)
        free(w->bind[k].nodes);
    free(w->queue);
    free(w->again);
    free(w->pending);
    free(w->rt);
    free(w->timed);
    name_map_free(&w->labels);
    name_map_free(&w->type_counts);
    free(w);
}

void world_set_trace(World *w, FILE *out) { w->trace = out; }
double world_now(const World *w) { return w->now; }
unsigned long long world_events_delivered(const World *w) { return w->delivered; }

void *world_state(World *w, const Node *n)
{
    NodeRt *r = world_rt(w, n);
    return r ? r->state : NULL;
}

void world_set_state(World *w, const Node *n, void *state)
{
    NodeRt *r = world_rt(w, n);
    if (r)
        r->state = state;
}

static bool can_route(const Node *from, int ff, const Node *to, int tf)
{
    if (ff < 0 || ff >= from->type->field_count || tf < 0 || tf >= to->type->field_count)
        return false;
    const FieldDef *a = &from->type->fields[ff], *b = &to->type->fields[tf];
    return (a->access == ACC_EVENTOUT || a->access == ACC_EXPOSED) &&
           (b->access == ACC_EVENTIN || b->access == ACC_EXPOSED) && a->type == b->type;
}

bool world_add_route(World *w, Node *from, int from_field, Node *to, int to_field)
{
    if (!can_route(from, from_field, to, to_field))
        return false;
    FieldRt *f = world_field_rt(w, from, from_field);
    if (!f)
        return false;
    for (uint32_t k = 0; k < f->nroutes; k++)
        if (same_route(f->routes[k], from, from_field, to, to_field))
            return true;
    Route *r = calloc(1, sizeof *r);
    if (!r)
        return false;
    *r = (Route){ from, from_field, to, to_field, 0, 0 };
    if (!GROW(w->own_routes, w->own_cap, w->nown + 1, 8)) {
        free(r);
        return false;
    }
    w->own_routes[w->nown++] = r;
    return attach_route(w, r);
}

bool world_delete_route(World *w, Node *from, int from_field, Node *to, int to_field)
{
    if (from_field < 0 || from_field >= from->type->field_count)
        return false;
    FieldRt *f = world_field_rt(w, from, from_field);
    for (uint32_t k = 0; f && k < f->nroutes; k++) {
        if (same_route(f->routes[k], from, from_field, to, to_field)) {
            /* keep the others in order; the Route itself stays allocated
             * (scene or world owned) for deliveries already queued */
            memmove(&f->routes[k], &f->routes[k + 1], (f->nroutes - k - 1) * sizeof *f->routes);
            f->nroutes--;
            return true;
        }
    }
    return false;
}

const char *world_label(World *w, const Node *n)
{
    NodeRt *r = world_rt(w, n);
    if (!r)
        return "?";
    if (r->label)
        return r->label;
    char buf[512];
    if (n->name && n->owner)
        snprintf(buf, sizeof buf, "%s/%s", world_label(w, n->owner), n->name);
    else if (n->name)
        snprintf(buf, sizeof buf, "%s", n->name);
    else {
        if (!r->serial)
            r->serial = next_serial(w, n->type->name);
        snprintf(buf, sizeof buf, "%s#%u", n->type->name, r->serial);
    }
    r->label = str_dup(buf);
    if (!r->label)
        return "?";
    return r->label;
}

Node *world_find(World *w, const char *label)
{
    if (!w->labels_built) {
        for (size_t k = 0; k < w->scene->node_count; k++) {
            Node *n = w->scene->nodes[k];
            if (n && !n->is_template)
                name_map_put(&w->labels, world_label(w, n), n);
        }
        w->labels_built = true;
    }
    return name_map_get(&w->labels, label);
}

void event_name(const FieldDef *f, bool as_out, char *buf, size_t n)
{
    if (f->access == ACC_EXPOSED)
        snprintf(buf, n, as_out ? "%s_changed" : "set_%s", f->name);
    else
        snprintf(buf, n, "%s", f->name);
}

/* Keeps the targets of a PROTO link list that are not gone. */
static void keep_targets(Target *t, uint32_t *n, const bool *gone)
{
    uint32_t kept = 0;
    for (uint32_t k = 0; k < *n; k++)
        if (!gone[t[k].node->id])
            t[kept++] = t[k];
    *n = kept;
}

void world_release(World *w, Node *const *nodes, size_t n)
{
    Scene *s = w->scene;
    bool *gone = calloc(s->node_count + 1, sizeof *gone);
    if (!gone) {
        report(w, "out of memory: %zu node%s could not be let go; they are kept", n, n == 1 ? "" : "s");
        return;
    }
    for (size_t k = 0; k < n; k++)
        if (nodes[k] && nodes[k]->id < s->node_count && s->nodes[nodes[k]->id] == nodes[k])
            gone[nodes[k]->id] = true;
    for (size_t k = 0; k < s->node_count; k++) {
        Node *g = s->nodes[k];
        if (!gone[k] || g->is_template || k >= w->nrt)
            continue;
        const NodeBehaviour *b = g->type->behaviour;
        if (b && b->destroy && w->rt[k].state)
            b->destroy(w, g);
        bindable_forget(w, g); /* 4.6.10: the stack goes on without it */
    }
    /* nothing of the world points at them any more */
    size_t kept = 0;
    for (size_t k = 0; k < w->ntimed; k++)
        if (!gone[w->timed[k]->id])
            w->timed[kept++] = w->timed[k];
    w->ntimed = kept;
    kept = 0;
    for (size_t k = 0; k < w->nagain; k++)
        if (!gone[w->again[k]->id])
            w->again[kept++] = w->again[k];
    w->nagain = kept;
    for (size_t k = 0; k < w->nrt && k < s->node_count; k++) {
        NodeRt *r = &w->rt[k];
        for (int j = 0; j < r->nfields && !gone[k]; j++) {
            FieldRt *f = &r->fields[j];
            size_t keep = 0;
            for (size_t i = 0; i < f->nroutes; i++)
                if (!gone[f->routes[i]->to->id])
                    f->routes[keep++] = f->routes[i];
            f->nroutes = keep;
            keep_targets(f->down, &f->ndown, gone);
            keep_targets(f->up, &f->nup, gone);
        }
    }
    w->nown = route_list_drop(w->own_routes, w->nown, gone);
    for (size_t k = 0; k < w->qcount; k++) {
        Delivery *d = &w->queue[(w->qhead + k) % w->qcap];
        if (d->to && gone[d->to->id]) {
            value_free(&d->value);
            value_init(&d->value, VT_SFBool);
            d->to = NULL; /* run_cascade skips it */
        }
    }
    kept = 0;
    for (size_t k = 0; k < w->npending; k++) {
        if (gone[w->pending[k].node->id])
            value_free(&w->pending[k].value);
        else
            w->pending[kept++] = w->pending[k];
    }
    w->npending = kept;
    for (size_t k = 0; k < w->nrt && k < s->node_count; k++) {
        if (!gone[k])
            continue;
        NodeRt *r = &w->rt[k];
        if (r->label && w->labels_built && name_map_get(&w->labels, r->label) == s->nodes[k])
            name_map_put(&w->labels, r->label, NULL);
        node_rt_free(r);
        memset(r, 0, sizeof *r);
    }
    free(gone);
    scene_release(s, nodes, n);
}
