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
} NodeRt;

typedef struct {
    Node *to;
    int field;
    const Route *route;      /* NULL for an injected event */
    Value value;             /* owned copy */
} Delivery;

typedef struct {
    Node *node;
    int field;
    double t;
    Value value;
} Pending;

typedef struct {
    Node **nodes;            /* bottom to top */
    size_t count, cap;
} BindStack;

struct World {
    BindStack bind[4];       /* by BindKind (bindable.h) */
    Scene *scene;
    const Clock *clock;
    NodeRt *rt;              /* by node id */
    size_t nrt;
    Node **timed;            /* time-dependent nodes, creation order */
    size_t ntimed, timed_cap;
    size_t adopted_nodes;    /* the scene's nodes and routes the world */
    size_t adopted_routes;   /* has taken in (world_adopt) */
    DiagList *diags;         /* world_report_to; NULL: none */
    Route **own_routes;      /* routes added while running */
    size_t nown, own_cap;
    Delivery *queue;         /* ring buffer */
    size_t qhead, qcount, qcap;
    bool in_cascade;
    uint32_t epoch;
    double now;
    bool started;
    FILE *trace;
    Node **again;            /* world_tick_again, in the order asked */
    size_t nagain, again_cap;
    bool in_tick;
    Pending *pending;        /* world_send, in time then arrival order */
    size_t npending, pending_cap;
    NameMap labels;          /* label -> node (built on first find) */
    bool labels_built;
    NameMap type_counts;     /* type name -> nodes numbered so far */
    unsigned long long delivered;
};

NodeRt *world_rt(World *w, const Node *n);
/* A warning (world_report_to); what: the message. */
void world_warn(World *w, const char *what);
/* Takes a node out of its binding stack without a word to it; the new
 * top of the stack, if it changed, is bound (bindable.c). */
void bindable_forget(World *w, Node *n);
FieldRt *world_field_rt(World *w, const Node *n, int field);

/* The event name of a route end: x_changed / set_x for exposedFields. */
void event_name(const FieldDef *f, bool as_out, char *buf, size_t n);
/* A value as the trace prints it. */
void trace_value(World *w, FILE *out, const Value *v);

#endif
