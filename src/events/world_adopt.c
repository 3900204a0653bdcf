/* A World that grows and shrinks while it runs (world.h: world_adopt,
 * world_release): nodes an Inline or a Script brings join it, and nodes
 * nothing uses any more leave it, so that nothing the world keeps points
 * at a freed node. */
#include "world_internal.h"
#include "../core/alloc.h"

#include <stdlib.h>
#include <string.h>

/* One node joins: its Type#N serial, PROTO links, ticks and label, once
 * (a call after running out of memory goes on where it stopped). */
static bool adopt_node(World *w, Node *n)
{
    NodeRt *r = world_rt(w, n);
    if (!r)
        return false;
    if (r->adopted)
        return true;
    if (!r->serial)
        r->serial = world_next_serial(w, n->type->name);
    if (n->instance && !world_attach_instance(w, n))
        return false; /* attaching again skips what is there */
    const NodeBehaviour *b = n->type->behaviour;
    if (b && b->tick && !GROW(w->timed, w->timed_cap, w->ntimed + 1, 64))
        return false;
    /* a label the world knows already keeps its node: an Inline's DEF A
     * does not hide the file's */
    const char *label = world_label(w, n);
    if (w->labels_built && !name_map_get(&w->labels, label) && !name_map_put(&w->labels, label, n))
        return false;
    if (b && b->tick)
        w->timed[w->ntimed++] = n;
    r->adopted = true;
    return true;
}

bool world_adopt_new(World *w)
{
    Scene *scene = w->scene;
    size_t first = w->adopted_nodes;
    for (size_t k = first; k < scene->node_count; k++) {
        Node *n = scene->nodes[k];
        if (n && !n->is_template && !adopt_node(w, n))
            return false;
    }
    for (size_t k = w->adopted_routes; k < scene->route_count; k++) {
        Route *r = scene->routes[k];
        if (!r->from->is_template && !r->to->is_template && !world_attach_route(w, r))
            return false; /* attaching again ignores what is there */
    }
    w->adopted_routes = scene->route_count;
    /* behaviours start once every node and route is in: an init may
     * send events (a release it asks for waits) */
    world_enter(w);
    bool ok = true;
    for (size_t k = first; ok && k < scene->node_count; k++) {
        Node *n = scene->nodes[k];
        if (!n || n->is_template || w->rt[k].inited)
            continue;
        const NodeBehaviour *b = n->type->behaviour;
        ok = !b || !b->init || b->init(w, n);
        w->rt[k].inited = ok;
    }
    if (ok)
        w->adopted_nodes = scene->node_count;
    world_leave(w);
    return ok;
}

bool world_adopt(World *w)
{
    size_t first = w->adopted_nodes;
    if (world_adopt_new(w)) {
        for (int k = 0; k < w->next && first < w->scene->node_count; k++)
            if (w->ext[k].ops->adopted)
                w->ext[k].ops->adopted(w, w->ext[k].data, first);
        return true;
    }
    world_report(w, "out of memory: nodes made while the world runs could not join it yet");
    return false;
}

/* ---- Release ---- */

/* A list of nodes to visit. */
typedef struct {
    Node **items;
    size_t count, cap;
} Work;

static bool push(Work *wk, bool *mark, Node *n)
{
    if (!n || n->is_template || mark[n->id])
        return true; /* PROTO definitions are never let go */
    if (!GROW(wk->items, wk->cap, wk->count + 1, 64))
        return false;
    mark[n->id] = true;
    wk->items[wk->count++] = n;
    return true;
}

/* The nodes value v names (SFNode, MFNode), into the work list. */
static bool push_value(Work *wk, bool *mark, const Value *v)
{
    if (v->type == VT_SFNode)
        return push(wk, mark, v->u.node);
    if (v->type != VT_MFNode)
        return true;
    Node **ns = v->u.mf.data;
    for (size_t k = 0; k < v->u.mf.count; k++)
        if (!push(wk, mark, ns[k]))
            return false;
    return true;
}

/* What n holds: its node fields, for a PROTO instance the copies of its
 * body (4.8.2), for an Inline what it read (6.25). */
static bool push_held(Work *wk, bool *mark, const Node *n)
{
    for (int f = 0; f < n->type->field_count; f++)
        if (!push_value(wk, mark, &n->values[f]))
            return false;
    for (size_t k = 0; n->instance && k < n->instance->root_count; k++)
        if (!push(wk, mark, n->instance->roots[k]))
            return false;
    return !n->inlined || push_value(wk, mark, n->inlined); /* an Inline's children */
}

/* Everything held from the work list on, marked (transitively). */
static bool hold_all(Work *wk, bool *mark)
{
    while (wk->count) {
        Node *n = wk->items[--wk->count];
        if (!push_held(wk, mark, n) || (n->owner && !push(wk, mark, n->owner)))
            return false;
    }
    return true;
}

/* The nodes to let go for a request: `gone` (by id) gets the requested
 * nodes and what they hold, but for what something kept still uses: a
 * kept node's fields or PROTO body, the file's top level, an event
 * waiting for a kept node, and the instance of a kept copy (its label and
 * place in the file go through it). No tick or cascade runs, so no event
 * is queued (the queue is empty). */
static bool release_set(World *w, Node *const *nodes, size_t n, bool *gone)
{
    Scene *s = w->scene;
    size_t count = s->node_count;
    bool *kept = calloc(count + 1, sizeof *kept);
    Work wk = { 0 };
    bool ok = kept != NULL;
    for (size_t k = 0; ok && k < n; k++)
        if (nodes[k] && nodes[k]->id < count && s->nodes[nodes[k]->id] == nodes[k])
            ok = push(&wk, gone, nodes[k]);
    while (ok && wk.count) { /* an instance holds its body's copies */
        Node *g = wk.items[--wk.count];
        ok = push_held(&wk, gone, g);
    }
    /* what the rest of the world holds stays */
    for (size_t k = 0; ok && k < s->statements.count; k++)
        if (s->statements.items[k].kind == ST_NODE)
            ok = push(&wk, kept, s->statements.items[k].u.node);
    for (size_t k = 0; ok && k < count; k++) {
        Node *m = s->nodes[k];
        if (m && !m->is_template && !gone[k])
            ok = push_held(&wk, kept, m) && (!m->owner || push(&wk, kept, m->owner));
    }
    ok = ok && hold_all(&wk, kept);
    /* an event waiting for a node that stays holds what its value names;
     * one for a node that goes is dropped with it */
    for (bool more = ok; more && ok;) {
        more = false;
        for (size_t k = 0; ok && k < w->npending; k++) {
            const Pending *p = &w->pending[k];
            size_t before = wk.count;
            if (p->node && (!gone[p->node->id] || kept[p->node->id]))
                ok = push_value(&wk, kept, &p->value);
            more = more || wk.count > before;
        }
        ok = ok && hold_all(&wk, kept);
    }
    for (size_t k = 0; ok && k < count; k++)
        gone[k] = gone[k] && !kept[k];
    free(wk.items);
    free(kept);
    return ok;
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

static size_t keep_nodes(Node **list, size_t n, const bool *gone)
{
    size_t kept = 0;
    for (size_t k = 0; k < n; k++)
        if (!gone[list[k]->id])
            list[kept++] = list[k];
    return kept;
}

/* Lets the nodes marked in gone go (no tick or cascade is running). */
static void release_now(World *w, bool *gone)
{
    Scene *s = w->scene;
    size_t count = s->node_count;
    bindable_forget(w, gone);
    for (size_t k = 0; k < count && k < w->nrt; k++) {
        Node *g = s->nodes[k];
        const NodeBehaviour *b = gone[k] ? g->type->behaviour : NULL;
        if (b && b->destroy && w->rt[k].state)
            b->destroy(w, g);
    }
    w->ntimed = keep_nodes(w->timed, w->ntimed, gone);
    w->nagain = keep_nodes(w->again, w->nagain, gone);
    for (size_t k = 0; k < w->nrt && k < count; k++) {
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
    /* outside a cascade the queue is empty; events sent in for later to
     * a node that goes are dropped */
    size_t kept = 0;
    for (size_t k = 0; k < w->npending; k++) {
        if (w->pending[k].node && gone[w->pending[k].node->id])
            value_free(&w->pending[k].value);
        else
            w->pending[kept++] = w->pending[k];
    }
    w->npending = kept;
    for (size_t k = 0; k < w->nrt && k < count; k++) {
        if (!gone[k])
            continue;
        NodeRt *r = &w->rt[k];
        if (r->label && w->labels_built && name_map_get(&w->labels, r->label) == s->nodes[k])
            name_map_put(&w->labels, r->label, NULL); /* in place: it cannot fail */
        node_rt_free(r);
        memset(r, 0, sizeof *r);
    }
    /* the scene's routes close up: those the world took in stay counted */
    size_t adopted = 0;
    for (size_t k = 0; k < w->adopted_routes && k < s->route_count; k++)
        adopted += !gone[s->routes[k]->from->id] && !gone[s->routes[k]->to->id];
    w->adopted_routes = adopted;
    scene_release(s, gone);
}

/* Lets go of the nodes world_release was asked for meanwhile. */
/* What was to go and was taken up meanwhile stays, and runs again. */
static void clear_leaving(World *w)
{
    if (!w->any_leaving)
        return;
    for (size_t k = 0; k < w->nrt; k++)
        w->rt[k].leaving = false;
    w->any_leaving = false;
}

static void release_requested(World *w)
{
    Node **nodes = w->releasing;
    size_t n = w->nreleasing;
    w->releasing = NULL;
    w->nreleasing = w->releasing_cap = 0;
    world_release(w, nodes, n);
    free(nodes);
}

void world_release(World *w, Node *const *nodes, size_t n)
{
    if (n == 0)
        return;
    if (w->busy) {
        /* a behaviour asked, inside a tick or cascade that still uses the
         * nodes: they go when it ends */
        if (!GROW(w->releasing, w->releasing_cap, w->nreleasing + n, 16)) {
            world_report(w, "out of memory: %zu node%s could not be let go; they are kept", n, n == 1 ? "" : "s");
            return;
        }
        memcpy(w->releasing + w->nreleasing, nodes, n * sizeof *nodes);
        w->nreleasing += n;
        /* what would go with them, as things stand, is out of the world
         * already for the time-dependent nodes' phase (an Inline's old
         * TimeSensor does not run once set_url replaced it, 6.25) */
        bool *gone = calloc(w->scene->node_count + 1, sizeof *gone);
        if (gone && release_set(w, nodes, n, gone))
            for (size_t k = 0; k < w->scene->node_count; k++)
                if (gone[k] && k < w->nrt)
                    w->rt[k].leaving = w->any_leaving = true;
        free(gone);
        return;
    }
    size_t count = w->scene->node_count;
    bool *gone = calloc(count + 1, sizeof *gone);
    if (!gone || !release_set(w, nodes, n, gone)) {
        world_report(w, "out of memory: %zu node%s could not be let go; they are kept", n, n == 1 ? "" : "s");
        free(gone);
        return;
    }
    bool any_leaving = false;
    for (int k = 0; k < w->next; k++)
        any_leaving |= w->ext[k].ops->leaving != NULL;
    if (any_leaving) {
        /* 4.12.3: Scripts that go run shutdown() first; what it sends to
         * the nodes that go with them is not delivered */
        w->busy++;
        w->gone = gone;
        w->ngone = count;
        for (int k = 0; k < w->next; k++)
            if (w->ext[k].ops->leaving)
                w->ext[k].ops->leaving(w, w->ext[k].data, gone, count);
        w->gone = NULL;
        w->busy--;
        /* what shutdown() did (nodes made, references given to nodes that
         * stay, a replaceWorld) may keep some: the set is made again */
        free(gone);
        gone = calloc(w->scene->node_count + 1, sizeof *gone);
        if (!gone || !release_set(w, nodes, n, gone)) {
            world_report(w, "out of memory: %zu node%s could not be let go; they are kept", n, n == 1 ? "" : "s");
            free(gone);
            return;
        }
        /* a release asked meanwhile must not name a node freed now */
        size_t keep = 0;
        for (size_t k = 0; k < w->nreleasing; k++)
            if (!gone[w->releasing[k]->id])
                w->releasing[keep++] = w->releasing[k];
        w->nreleasing = keep;
    }
    for (int k = 0; k < w->next; k++)
        if (w->ext[k].ops->released)
            w->ext[k].ops->released(w, w->ext[k].data, gone, w->scene->node_count);
    if (w->jump_to && gone[w->jump_to->id])
        w->jump_to = NULL;
    release_now(w, gone);
    free(gone);
    if (w->nreleasing && !w->busy)
        release_requested(w);
    if (!w->busy) /* what shutdown() asked to let go and was kept */
        clear_leaving(w);
}

void world_enter(World *w) { w->busy++; }

void world_leave(World *w)
{
    if (--w->busy)
        return;
    if (w->nreleasing)
        release_requested(w);
    clear_leaving(w);
}

bool world_node_leaving(World *w, const Node *n)
{
    const NodeRt *r = n->id < w->nrt ? &w->rt[n->id] : NULL;
    return r && r->leaving;
}
