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
    for (uint32_t k = 0; k < *n; k++)
        if ((*a)[k].node == node && (*a)[k].field == field)
            return true; /* already there: adopting again after a failure */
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
bool world_attach_route(World *w, Route *r)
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
bool world_attach_instance(World *w, Node *inst)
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

void world_report(World *w, const char *fmt, ...)
{
    if (!w->diags)
        return;
    va_list ap;
    va_start(ap, fmt);
    diag_addv(w->diags, DIAG_WARNING, w->scene->url, 0, 0, fmt, ap);
    va_end(ap);
}

void world_report_to(World *w, DiagList *diags) { w->diags = diags; }

void world_warn(World *w, const char *what) { world_report(w, "%s", what); }

void world_warn_at(World *w, const Node *n, const char *what)
{
    if (w->diags)
        diag_add(w->diags, DIAG_WARNING, n ? scene_node_url(w->scene, n) : w->scene->url, n ? n->line : 0,
                 n ? n->col : 0, "%s", what);
}

void world_warn_diag(World *w, const Diag *d)
{
    if (w->diags)
        diag_add(w->diags, DIAG_WARNING, d->file, d->line, d->col, "%s", d->message);
}

void world_set_loader(World *w, const Loader *loader) { w->loader = loader; }
const Loader *world_loader(const World *w) { return w->loader; }

uint32_t world_next_serial(World *w, const char *type)
{
    uintptr_t n = (uintptr_t)name_map_get(&w->type_counts, type) + 1;
    name_map_put(&w->type_counts, type, (void *)n);
    return (uint32_t)n;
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
    w->file_nodes = scene->node_count;
    if (!w->rt || !world_adopt_new(w)) {
        world_free(w);
        return NULL;
    }
    return w;
}

void node_rt_free(NodeRt *r)
{
    for (int j = 0; j < r->nfields; j++) {
        free(r->fields[j].routes);
        free(r->fields[j].down);
        free(r->fields[j].up);
    }
    free(r->fields);
    free(r->label);
}

bool world_extend(World *w, const WorldExtension *ops, void *data)
{
    for (int k = 0; k < w->next; k++)
        if (w->ext[k].ops == ops) {
            if (ops->free && w->ext[k].data != data)
                ops->free(w->ext[k].data);
            w->ext[k].data = data;
            return true;
        }
    if (w->next == WORLD_MAX_EXTENSIONS)
        return false;
    w->ext[w->next++] = (Extension){ ops, data };
    return true;
}

void *world_extension(const World *w, const WorldExtension *ops)
{
    for (int k = 0; k < w->next; k++)
        if (w->ext[k].ops == ops)
            return w->ext[k].data;
    return NULL;
}

uint32_t world_cascade_number(const World *w) { return w->cascade; }
Scene *world_scene(const World *w) { return w->scene; }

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
    for (int k = w->next - 1; k >= 0; k--)
        if (w->ext[k].ops->free)
            w->ext[k].ops->free(w->ext[k].data);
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
    free(w->releasing);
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
    return world_attach_route(w, r);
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
    const SceneFile *file = n->name && !n->owner ? scene_node_file(w->scene, n) : NULL;
    if (n->name && n->owner)
        snprintf(buf, sizeof buf, "%s/%s", world_label(w, n->owner), n->name);
    else if (file && file->inliner) /* 6.25: the Inline's names are its own */
        snprintf(buf, sizeof buf, "%s/%s", world_label(w, file->inliner), n->name);
    else if (n->name)
        snprintf(buf, sizeof buf, "%s", n->name);
    else {
        if (!r->serial)
            r->serial = world_next_serial(w, n->type->name);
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
