/* The World's insides, shared by world.c (tables, routes, labels),
 * cascade.c (delivery) and trace.c; not part of the events API. */
#ifndef VRML_WORLD_INTERNAL_H
#define VRML_WORLD_INTERNAL_H

#include "world.h"

#include "../core/name_map.h"

#include <stdint.h>

typedef struct { Node *node; int field; } Target;

/* Per field of a node, once it takes part in events. */
typedef struct {
    Route **routes;          /* outgoing, in the order they were made */
    size_t nroutes, cap;
    Target *down;            /* PROTO interface -> inner eventIns (IS) */
    uint32_t ndown;
    Target *up;              /* inner eventOut -> PROTO interface eventOut */
    uint32_t nup;
    uint32_t out_epoch;      /* timestamp number of the last event sent */
    uint32_t in_epoch;       /* ... and received (4.10.4) */
} FieldRt;

typedef struct {
    FieldRt *fields;         /* NULL until needed */
    int nfields;
    void *state;             /* behaviour state */
    char *label;             /* made when first asked for */
    uint32_t serial;         /* N of Type#N */
    bool adopted;            /* labels, links and ticks set up */
    bool inited;             /* its behaviour's init ran */
    bool leaving;            /* to be let go when the tick ends: it
                                ticks no more (world_release) */
} NodeRt;

typedef struct {
    Node *to;
    int field;
    const Route *route;      /* NULL for an injected event */
    const Node *from;        /* world_post's sender, else NULL */
    Value value;             /* owned copy */
} Delivery;

typedef struct {
    Node *node;              /* NULL: a call (world_send_call) */
    int field;
    double t;
    Value value;
    void (*call)(World *w, void *arg);
    void *arg;
} Pending;

typedef struct {
    const WorldExtension *ops;
    void *data;
} Extension;

typedef struct {
    Node **nodes;            /* bottom to top */
    size_t count, cap;
    bool tell_top;           /* the top came there by a release: it is
                                told isBound TRUE at the next tick */
    uint32_t tell_after;     /* ... of a timestamp after this one */
} BindStack;

struct World {
    BindStack bind[4];       /* by BindKind (bindable.h) */
    bool skip_first_bind[4]; /* world_skip_first_bind */
    const Node *jump_to;     /* world_request_jump */
    Scene *scene;
    const Clock *clock;
    NodeRt *rt;              /* by node id */
    size_t nrt;
    Node **timed;            /* time-dependent nodes, creation order */
    size_t ntimed, timed_cap;
    size_t file_nodes;       /* the nodes of the file (4.6.10 rule 4) */
    size_t adopted_nodes;    /* the scene's nodes and routes the world */
    size_t adopted_routes;   /* has taken in (world_adopt) */
    Node **releasing;        /* world_release asked while busy */
    size_t nreleasing, releasing_cap;
    int busy;                /* ticks and cascades running (world_enter) */
    DiagList *diags;         /* world_report_to; NULL: none */
    bool any_leaving;        /* some NodeRt.leaving is set */
    const Loader *loader;    /* world_set_loader */
    Route **own_routes;      /* routes added while running */
    size_t nown, own_cap;
    Delivery *queue;         /* ring buffer */
    size_t qhead, qcount, qcap;
    bool in_cascade;
    uint32_t cascade;        /* world_cascade_number */
    const bool *gone;        /* nodes leaving (by id, up to ngone): */
    size_t ngone;            /* no event reaches them */
    Extension ext[WORLD_MAX_EXTENSIONS]; /* in the order installed */
    int next;
    uint32_t epoch;
    double now;
    bool started;
    FILE *trace;
    Node **again;            /* world_tick_again, in the order asked */
    size_t nagain, again_cap;
    bool in_tick;
    Pending *pending;        /* world_send, in time then arrival order */
    size_t npending, pending_cap;
    size_t pending_done;     /* those a tick has taken, while it runs */
    NameMap labels;          /* label -> node (built on first find) */
    bool labels_built;
    NameMap type_counts;     /* type name -> nodes numbered so far */
    unsigned long long delivered;
};

NodeRt *world_rt(World *w, const Node *n);
void node_rt_free(NodeRt *r);
void world_report(World *w, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
FieldRt *world_field_rt(World *w, const Node *n, int field);
bool world_attach_route(World *w, Route *r);
bool world_attach_instance(World *w, Node *inst);
uint32_t world_next_serial(World *w, const char *type);

/* Adoption (world_adopt.c): the scene's nodes and routes the world has
 * not taken in yet join it; false when out of memory (a later call goes
 * on where it stopped). */
bool world_adopt_new(World *w);
/* A tick or cascade begins / ends; when the outermost ends, the nodes
 * world_release was asked to let go meanwhile go. */
void world_enter(World *w);
void world_leave(World *w);

/* Takes nodes out of their binding stacks without a word to them; a
 * stack whose top changed tells the new top at the next tick
 * (bindable.c). gone: by node id. */
void bindable_forget(World *w, const bool *gone);
/* The tops that stacks are to tell (tell_top): isBound TRUE now, unless
 * this is still the timestamp of the release (4.10.4). */
void bindable_tell_tops(World *w);

/* The event name of a route end: x_changed / set_x for exposedFields. */
void event_name(const FieldDef *f, bool as_out, char *buf, size_t n);
/* A value as the trace prints it. */
void trace_value(World *w, FILE *out, const Value *v);

#endif
