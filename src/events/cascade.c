/* The event cascade and the frame phases (4.10.3-4.10.5, 4.11). */
#include "world_internal.h"
#include "../core/alloc.h"

#include "bindable.h"

#include <stdlib.h>
#include <string.h>

static bool enqueue(World *w, Node *to, int field, const Route *route, const Node *from, const Value *v)
{
    if (w->qcount == w->qcap) {
        size_t cap = w->qcap ? w->qcap * 2 : 64;
        Delivery *q = malloc(cap * sizeof *q);
        if (!q)
            return false;
        for (size_t k = 0; k < w->qcount; k++)
            q[k] = w->queue[(w->qhead + k) % w->qcap];
        free(w->queue);
        w->queue = q;
        w->qcap = cap;
        w->qhead = 0;
    }
    Delivery *d = &w->queue[(w->qhead + w->qcount) % w->qcap];
    if (!value_copy(&d->value, v))
        return false;
    d->to = to;
    d->field = field;
    d->route = route;
    d->from = from;
    w->qcount++;
    return true;
}

static void trace_delivery(World *w, const Delivery *d)
{
    char from[300], to[300];
    const Route *r = d->route;
    event_name(&d->to->type->fields[d->field], false, to, sizeof to);
    fprintf(w->trace, "%.6f ", w->now);
    if (r) {
        event_name(&r->from->type->fields[r->from_field], true, from, sizeof from);
        fprintf(w->trace, "%s.%s ", world_label(w, r->from), from);
    } else if (d->from) {
        fprintf(w->trace, "%s ", world_label(w, d->from));
    } else {
        fputs("- ", w->trace);
    }
    fprintf(w->trace, "%s.%s ", world_label(w, d->to), to);
    trace_value(w, w->trace, &d->value);
    fputc('\n', w->trace);
}

static void run_cascade(World *w);

/* An event reaches eventIn `field` of n: the node's behaviour, or the
 * generic one; into a PROTO instance, on to the inner members. */
static void deliver(World *w, Node *n, int field, const Value *v)
{
    const FieldDef *f = &n->type->fields[field];
    FieldRt *fr = world_field_rt(w, n, field);
    if (fr && fr->ndown) {
        for (uint32_t k = 0; k < fr->ndown; k++) {
            Target t = fr->down[k];
            FieldRt *inner = world_field_rt(w, t.node, t.field);
            if (!inner || inner->in_epoch == w->epoch)
                continue; /* 4.10.4 holds inside instances too */
            inner->in_epoch = w->epoch;
            deliver(w, t.node, t.field, v);
        }
        /* an interface exposedField takes the value the inner members
         * accept, when it comes back through IS (world_emit), not this one:
         * an inner TimeSensor may ignore it (6.50) */
        return;
    }
    const NodeBehaviour *b = n->type->behaviour;
    if (b && b->event_in && b->event_in(w, n, field, v))
        return;
    if (f->access == ACC_EXPOSED)
        world_set_field(w, n, field, v); /* 4.7: set_x sets x, emits x_changed */
}

void world_emit(World *w, Node *n, int field, const Value *v)
{
    FieldRt *f = world_field_rt(w, n, field);
    if (!f || f->out_epoch == w->epoch)
        return; /* 4.10.4: one event per eventOut per timestamp */
    world_enter(w); /* a release the cascade asks for waits: f is used below */
    f->out_epoch = w->epoch;
    for (size_t k = 0; k < f->nroutes; k++) {
        const Route *r = f->routes[k];
        if (!enqueue(w, r->to, r->to_field, r, NULL, v)) {
            char what[600];
            snprintf(what, sizeof what, "out of memory: an event to %s was lost", world_label(w, r->to));
            world_warn(w, what);
        }
    }
    /* an inner eventOut IS'd to the interface leaves the instance now; an
     * interface exposedField keeps it as its value */
    for (uint32_t k = 0; k < f->nup; k++) {
        Node *inst = f->up[k].node;
        int iface = f->up[k].field;
        if (inst->type->fields[iface].access == ACC_EXPOSED)
            node_set_value(inst, iface, v);
        world_emit(w, inst, iface, v);
    }
    if (!w->in_cascade) {
        w->cascade++;
        run_cascade(w); /* a sensor's eventOut starts a cascade of its own */
    }
    world_leave(w);
}

void world_post(World *w, const Node *from, Node *to, int field, const Value *v)
{
    if (!enqueue(w, to, field, NULL, from, v)) {
        char what[600];
        snprintf(what, sizeof what, "out of memory: an event to %s was lost", world_label(w, to));
        world_warn(w, what);
    }
}

void world_cascade(World *w, void (*start)(World *w, void *arg), void *arg)
{
    world_enter(w);
    bool nested = w->in_cascade;
    if (!nested) {
        w->cascade++;
        w->in_cascade = true;
    }
    start(w, arg);
    if (!nested)
        run_cascade(w);
    world_leave(w);
}

void world_set_field(World *w, Node *n, int field, const Value *v)
{
    if (node_set_value(n, field, v))
        world_emit(w, n, field, &n->values[field]);
}

void world_send_out(World *w, Node *n, int field, const Value *v)
{
    node_set_value(n, field, v); /* its last value, for the state log */
    world_emit(w, n, field, v);
}

/* Breadth-first: deliveries in the order they were queued; when the
 * queue is empty, the extension's cascade_end (eventsProcessed) may queue
 * more. Its callers hold the world busy (world_enter), so no node goes
 * while it runs. */
static void run_cascade(World *w)
{
    w->in_cascade = true;
    for (;;) {
        if (!w->qcount) {
            bool more = false;
            for (int k = 0; k < w->next; k++)
                if (w->ext[k].ops->cascade_end && w->ext[k].ops->cascade_end(w, w->ext[k].data))
                    more = true;
            if (more && w->qcount)
                continue;
            break;
        }
        Delivery d = w->queue[w->qhead];
        w->qhead = (w->qhead + 1) % w->qcap;
        w->qcount--;
        FieldRt *f = world_field_rt(w, d.to, d.field);
        bool leaving = w->gone && d.to->id < w->ngone && w->gone[d.to->id];
        if (f && f->in_epoch != w->epoch && !leaving) {
            f->in_epoch = w->epoch; /* 4.10.4: one event per eventIn */
            w->delivered++;
            if (w->trace)
                trace_delivery(w, &d);
            deliver(w, d.to, d.field, &d.value);
        }
        value_free(&d.value);
    }
    w->in_cascade = false;
}

bool world_send(World *w, Node *n, int field, const Value *v, double t)
{
    if (!GROW(w->pending, w->pending_cap, w->npending + 1, 16))
        return false;
    /* keep time order; equal times stay in arrival order; never before
     * the events a tick has taken already (pending_done) */
    size_t k = w->npending;
    while (k > w->pending_done && w->pending[k - 1].t > t)
        k--;
    memmove(&w->pending[k + 1], &w->pending[k], (w->npending - k) * sizeof *w->pending);
    Pending *p = &w->pending[k];
    if (!value_copy(&p->value, v)) {
        memmove(&w->pending[k], &w->pending[k + 1], (w->npending - k) * sizeof *w->pending);
        return false;
    }
    p->node = n;
    p->field = field;
    p->t = t;
    p->call = NULL;
    p->arg = NULL;
    w->npending++;
    return true;
}

bool world_send_call(World *w, double t, void (*call)(World *w, void *arg), void *arg)
{
    Value none;
    value_init(&none, VT_SFBool);
    if (!world_send(w, NULL, 0, &none, t))
        return false;
    for (size_t k = w->pending_done; k < w->npending; k++)
        if (!w->pending[k].node && !w->pending[k].call) {
            w->pending[k].call = call;
            w->pending[k].arg = arg;
            break;
        }
    return true;
}

void world_tick(World *w)
{
    /* 1. the frame's timestamp; a new one starts a new round of 4.10.4 */
    double now = clock_now(w->clock);
    world_enter(w);
    bool first = !w->started;
    if (first || now != w->now)
        w->epoch++;
    w->started = true;
    w->now = now;
    if (first) {
        /* 4.12.3: Scripts' initialize() before any other event; their
         * events come before (a round of 4.10.4 of their own) */
        bool any = false;
        for (int k = 0; k < w->next; k++)
            if (w->ext[k].ops->start) {
                w->ext[k].ops->start(w, w->ext[k].data);
                any = true;
            }
        if (any)
            w->epoch++;
    }
    if (first) {
        /* 4.6.10 rule 4: the first node of each bindable kind in the
         * file is bound, and sends isBound TRUE */
        bool done[BIND_KINDS] = { false };
        for (size_t k = 0; k < w->file_nodes; k++) {
            Node *n = w->scene->nodes[k];
            BindKind kind = n ? bind_kind_of(n) : BIND_KINDS;
            if (kind != BIND_KINDS && !n->is_template && !done[kind] && !w->skip_first_bind[kind]) {
                done[kind] = true;
                world_bind(w, n, true);
            }
        }
    }
    /* a stack whose bound node was let go tells the next one now */
    bindable_tell_tops(w);
    /* 2. events sent in from outside, each its own cascade, first to
     *    their eventIns */
    size_t done = 0;
    while (done < w->npending && w->pending[done].t <= now) {
        /* a copy: a cascade may send more in (world_send), which goes
         * after this one and may move the array */
        Pending p = w->pending[done++];
        w->pending_done = done;
        if (!p.node) {
            /* input (world_send_call): each eventOut the sensors emit
             * starts a cascade of its own (4.10.3) */
            p.call(w, p.arg);
            value_free(&p.value);
            continue;
        }
        FieldRt *f = world_field_rt(w, p.node, p.field);
        if (f && f->in_epoch != w->epoch) {
            Delivery d = { p.node, p.field, NULL, NULL, p.value };
            f->in_epoch = w->epoch;
            w->delivered++;
            if (w->trace)
                trace_delivery(w, &d);
            w->in_cascade = true;
            w->cascade++;
            deliver(w, p.node, p.field, &p.value);
            run_cascade(w);
        }
        value_free(&p.value);
    }
    w->pending_done = 0;
    if (done) {
        memmove(w->pending, w->pending + done, (w->npending - done) * sizeof *w->pending);
        w->npending -= done;
    }
    /* 3-4. time-dependent nodes in creation order; each eventOut they
     *      emit runs its cascade before the next */
    w->in_tick = true;
    for (size_t k = 0; k < w->ntimed; k++)
        if (!world_node_leaving(w, w->timed[k]))
            w->timed[k]->type->behaviour->tick(w, w->timed[k], now);
    /* the extensions' sensors (the environment sensors), which see the
     * frame as the time-dependent nodes left it */
    for (int k = 0; k < w->next; k++)
        if (w->ext[k].ops->tick)
            w->ext[k].ops->tick(w, w->ext[k].data, now);
    /* then those a later cascade started (4.6.9), in the order asked;
     * their events may start more */
    for (size_t k = 0; k < w->nagain; k++)
        if (!world_node_leaving(w, w->again[k]))
            w->again[k]->type->behaviour->tick(w, w->again[k], now);
    w->nagain = 0;
    w->in_tick = false;
    world_leave(w);
}

void world_tick_again(World *w, Node *n)
{
    const NodeBehaviour *b = n->type->behaviour;
    if (!w->in_tick || !b || !b->tick)
        return;
    for (size_t k = 0; k < w->nagain; k++)
        if (w->again[k] == n)
            return;
    if (!GROW(w->again, w->again_cap, w->nagain + 1, 8))
        return;
    w->again[w->nagain++] = n;
}

void world_end(World *w)
{
    bool any = false;
    for (int k = 0; k < w->next; k++)
        any |= w->ext[k].ops->end != NULL;
    if (!w->started || !any)
        return;
    world_enter(w);
    w->epoch++;
    for (int k = 0; k < w->next; k++)
        if (w->ext[k].ops->end)
            w->ext[k].ops->end(w, w->ext[k].data);
    world_leave(w);
}
