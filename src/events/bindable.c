/* Binding stacks (4.6.10). The top of a stack is the bound node; the
 * first node of each kind in the file is bound when the world starts
 * (rule 4, world_tick's first frame). */
#include "bindable.h"
#include "../core/alloc.h"

#include "world_internal.h"

#include <stdlib.h>
#include <string.h>

BindKind bind_kind_of(const Node *n)
{
    const NodeBehaviour *b = n->type->behaviour;
    return b && b->bind_stack ? (BindKind)(b->bind_stack - 1) : BIND_KINDS;
}

static void send_bound(World *w, Node *n, bool bound)
{
    const NodeBehaviour *b = n->type->behaviour;
    if (b->bound)
        b->bound(w, n, bound);
}

static int stack_index(const BindStack *s, const Node *n)
{
    for (size_t k = 0; k < s->count; k++)
        if (s->nodes[k] == n)
            return (int)k;
    return -1;
}

static void bind_now(World *w, Node *n, bool bind);

void world_bind(World *w, Node *n, bool on)
{
    world_enter(w); /* the nodes told stay until it is done */
    bind_now(w, n, on);
    world_leave(w);
}

static void bind_now(World *w, Node *n, bool bind)
{
    BindKind kind = bind_kind_of(n);
    if (kind == BIND_KINDS)
        return;
    BindStack *s = &w->bind[kind];
    int at = stack_index(s, n);
    Node *top = s->count ? s->nodes[s->count - 1] : NULL;
    /* a top not told yet that it is bound (bindable_forget) is told now
     * if it stays, and nothing if it goes */
    bool top_told = !s->tell_top;
    if (bind) {
        if (top == n) {
            if (!top_told) {
                s->tell_top = false;
                send_bound(w, n, true);
            }
            return; /* rule 5b: already bound */
        }
        if (at < 0 && !GROW(s->nodes, s->cap, s->count + 1, 4))
            return;
        if (at >= 0) {
            memmove(&s->nodes[at], &s->nodes[at + 1], (s->count - (size_t)at - 1) * sizeof *s->nodes);
            s->count--;
        }
        s->nodes[s->count++] = n;
        s->tell_top = false;
        /* rule 8: the old top's FALSE and the new top's TRUE, same time */
        if (top && top_told)
            send_bound(w, top, false);
        send_bound(w, n, true);
        return;
    }
    if (at < 0)
        return; /* rule 7: not in the stack, ignored */
    memmove(&s->nodes[at], &s->nodes[at + 1], (s->count - (size_t)at - 1) * sizeof *s->nodes);
    s->count--;
    if (top == n) {
        s->tell_top = false;
        if (top_told)
            send_bound(w, n, false);
        if (s->count)
            send_bound(w, s->nodes[s->count - 1], true);
    }
}

Node *world_bound(const World *w, BindKind kind)
{
    const BindStack *s = &w->bind[kind];
    return s->count ? s->nodes[s->count - 1] : NULL;
}

void bindable_forget(World *w, const bool *gone)
{
    for (int kind = 0; kind < BIND_KINDS; kind++) {
        BindStack *s = &w->bind[kind];
        Node *top = s->count ? s->nodes[s->count - 1] : NULL;
        size_t kept = 0;
        for (size_t k = 0; k < s->count; k++)
            if (!gone[s->nodes[k]->id])
                s->nodes[kept++] = s->nodes[k];
        s->count = kept;
        /* 4.6.10: the next node on the stack becomes bound. It is told at
         * the next tick, a timestamp of its own: at this one it may have
         * sent isBound FALSE already (4.10.4) */
        if (kept && s->nodes[kept - 1] != top) {
            s->tell_top = true;
            s->tell_after = w->epoch;
        }
    }
}

void bindable_tell_tops(World *w)
{
    for (int kind = 0; kind < BIND_KINDS; kind++) {
        BindStack *s = &w->bind[kind];
        if (!s->tell_top || w->epoch == s->tell_after)
            continue; /* at the release's own timestamp it may not send */
        s->tell_top = false;
        if (s->count)
            send_bound(w, s->nodes[s->count - 1], true);
    }
}

void world_skip_first_bind(World *w, BindKind kind)
{
    if (kind < BIND_KINDS)
        w->skip_first_bind[kind] = true;
}

void world_request_jump(World *w, const Node *viewpoint) { w->jump_to = viewpoint; }
const Node *world_jump_requested(const World *w) { return w->jump_to; }
void world_clear_jump(World *w) { w->jump_to = NULL; }
