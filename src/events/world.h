/* The running world: a parsed Scene plus the event model (spec 4.10,
 * 4.11). Routes, the cascade with loop breaking, time-dependent nodes and
 * the trace of delivered events.
 *
 * A frame (world_tick) runs these phases, as 4.10.3 describes them:
 *   1. read the clock: the frame's timestamp;
 *   2. deliver the events sent in from outside (world_send) for it;
 *   3. each time-dependent node, in creation order, generates its events;
 *   4. every event starts a cascade that runs breadth-first along the
 *      routes, in the order the routes were made (file order);
 *   then the time-dependent nodes started by a cascade after their own
 *   evaluation (world_tick_again) are evaluated again, as in 3-4;
 *   5. when a cascade's queue is empty, Scripts' eventsProcessed (the
 *      world's extension, cascade_end); what they send continues it.
 * Before the first tick the extension's start runs (Scripts'
 * initialize()), and world_end runs its end (shutdown()).
 * Each eventOut a node emits on its own starts a cascade of its own; all
 * carry the frame's timestamp. 4.10.4: within one timestamp no eventOut
 * sends twice and no eventIn receives twice; an event so blocked is not
 * delivered and not traced. Fan-in: the first event in delivery order
 * wins, the later ones are blocked by that rule. */
#ifndef VRML_WORLD_H
#define VRML_WORLD_H

#include "../core/loader.h"
#include "../core/scene.h"
#include "clock.h"

#include <stdbool.h>
#include <stdio.h>

typedef struct World World;

/* Behaviour of a node type, the vtable that NodeType.behaviour points to.
 * Every hook may be NULL. */
typedef struct NodeBehaviour {
    /* Set up per-node state when the world starts. */
    bool (*init)(World *w, Node *n);
    void (*destroy)(World *w, Node *n);
    /* An event arrived at eventIn or exposedField `field`. Return false to
     * get the generic behaviour (an exposedField takes the value and
     * emits field_changed; a plain eventIn does nothing). */
    bool (*event_in)(World *w, Node *n, int field, const Value *v);
    /* Time-dependent nodes: generate this frame's events. */
    void (*tick)(World *w, Node *n, double now);
    /* Bindable nodes (4.6.10): 1 + their BindKind (bindable.h), 0 for
     * others; bound() sends isBound (and whatever goes with it) when the
     * node becomes or stops being the bound one. */
    int bind_stack;
    void (*bound)(World *w, Node *n, bool bound);
} NodeBehaviour;

/* Takes the scene and clock (not owned; both outlive the world). NULL
 * when out of memory. */
World *world_new(Scene *scene, const Clock *clock);
void world_free(World *w);

/* The loader of the URLs behaviours read while the world runs (Inline,
 * Anchor; loader.h); NULL (the default): local files only. Not owned. */
void world_set_loader(World *w, const Loader *loader);
const Loader *world_loader(const World *w);

/* Where the world reports what it could not do (an event lost for want of
 * memory, nodes it could not take in): warnings; NULL (the default)
 * keeps none. */
void world_report_to(World *w, DiagList *diags);
/* A warning there (for behaviours: an Anchor URL that cannot be used),
 * at node n's statement when n is not NULL. */
void world_warn(World *w, const char *what);
void world_warn_at(World *w, const Node *n, const char *what);
/* A diagnostic of a file the world read while running (an Inline's), at
 * its own place, as a warning: such files never stop the world. */
void world_warn_diag(World *w, const Diag *d);

/* A world that grows and shrinks while it runs (Inline, Script):
 * world_adopt takes in every node and route the scene gained since the
 * world started or last adopted (scene_absorb, scene_new_node,
 * scene_new_route): their labels (the label map updates; a label already
 * known keeps its node), PROTO links, ticks, then behaviours' init, each
 * once; false with a warning when out of memory (call again to go on).
 * world_release lets go of the nodes given and of what they hold (node
 * fields, PROTO instances' copies), but for what a kept node, the file's
 * top level or an event in waiting still uses: their behaviour state,
 * routes from and to them, ticks, events sent in for them, labels, then
 * scene_release frees them. Asked inside a tick or cascade (by a
 * behaviour), it waits until the outermost one ends. A bound node let go
 * leaves the next one of its stack bound, told so (isBound TRUE) at the
 * next tick (4.6.10). */
bool world_adopt(World *w);
void world_release(World *w, Node *const *nodes, size_t n);
/* Whether n is to be let go when the tick ends (world_release asked
 * while busy): it takes no part in the rest of the tick. */
bool world_node_leaving(World *w, const Node *n);

/* Trace of delivered events, one line each (NULL: no trace). */
void world_set_trace(World *w, FILE *out);

/* Runs one frame at the clock's current time (phases above). */
void world_tick(World *w);

/* Queues an event into eventIn/exposedField `field` for the next frame at
 * time t (timeline, user input). It counts as the first event to its
 * eventIn, and is traced as "T - LABEL.FIELD VALUE". */
bool world_send(World *w, Node *n, int field, const Value *v, double t);

/* Queues input from outside (a pointer move, a key: the interaction
 * extension) for the frame at time t, in order with world_send's events:
 * call(w, arg) runs then, and each eventOut it emits (world_emit) starts
 * a cascade of its own, as a sensor's do. arg stays the caller's. */
bool world_send_call(World *w, double t, void (*call)(World *w, void *arg), void *arg);

/* The current timestamp (valid during a frame). */
double world_now(const World *w);

/* For behaviours: emit an eventOut (or exposedField's _changed) now. A
 * cascade runs it once the current delivery is done. */
void world_emit(World *w, Node *n, int field, const Value *v);
/* For behaviours: set an exposedField's value and emit field_changed. */
void world_set_field(World *w, Node *n, int field, const Value *v);
/* For behaviours: an eventOut keeps v as its last value and emits it. */
void world_send_out(World *w, Node *n, int field, const Value *v);
/* For behaviours: evaluate time-dependent node n (its tick hook) once
 * more at the end of this frame, with this frame's time: it was started
 * by a cascade after its own evaluation (4.6.9). Nodes asked for run in
 * the order asked, each once a frame; outside a frame it does nothing. */
void world_tick_again(World *w, Node *n);
/* Per-node state for behaviours (NULL until set). */
void *world_state(World *w, const Node *n);
void world_set_state(World *w, const Node *n, void *state);

/* Routes added and deleted while running (4.10.2: an identical route is
 * ignored). The ends must be an eventOut (or exposedField) and an eventIn
 * (or exposedField) of equal type; false otherwise. */
bool world_add_route(World *w, Node *from, int from_field, Node *to, int to_field);
bool world_delete_route(World *w, Node *from, int from_field, Node *to, int to_field);

/* A node's label: its DEF name; "INSTANCE/NAME" inside a PROTO instance;
 * "Type#N" when it has no name, N counting that type's nodes from 1 in
 * creation order. The string belongs to the world. */
const char *world_label(World *w, const Node *n);
/* The node with that label, or NULL. */
Node *world_find(World *w, const char *label);

/* A subsystem that lives with the world (the Scripts: src/script); each
 * hook may be NULL. */
typedef struct {
    /* The first tick, its time set, before anything else happens in it
     * (4.12.3: initialize). Its events have their own round of 4.10.4. */
    void (*start)(World *w, void *data);
    /* A cascade's queue ran empty: true when it queued more events
     * (4.12.4: eventsProcessed), which continue the same cascade. */
    bool (*cascade_end)(World *w, void *data);
    /* Each tick after the time-dependent nodes (phase 3): sensors that
     * watch the frame, not the clock (4.6.7.2 environment sensors). */
    void (*tick)(World *w, void *data, double now);
    /* world_end: the run ends (shutdown). */
    void (*end)(World *w, void *data);
    /* Nodes are about to leave (world_release; gone by node id, up to
     * count): events sent meanwhile to one of them are not delivered. */
    void (*leaving)(World *w, void *data, const bool *gone, size_t count);
    /* ... and these (the final set, after leaving) are about to be freed:
     * nothing may keep them. */
    void (*released)(World *w, void *data, const bool *gone, size_t count);
    /* world_adopt took in the scene's nodes from id first on (an Inline
     * reads the files of the Inlines among them). */
    void (*adopted)(World *w, void *data, size_t first);
    void (*free)(void *data);
} WorldExtension;

#define WORLD_MAX_EXTENSIONS 8
/* Installs an extension (up to WORLD_MAX_EXTENSIONS, each ops once: a
 * second call replaces the data; the world frees data with ops->free).
 * Hooks run in the order installed. False when there is no room.
 * world_extension gives the data installed with ops, or NULL. */
bool world_extend(World *w, const WorldExtension *ops, void *data);
void *world_extension(const World *w, const WorldExtension *ops);

/* The run ends, at the time of its last tick: the extension's end, in a
 * round of 4.10.4 of its own. */
void world_end(World *w);

/* For behaviours: runs start(w, arg), whose events are one cascade at
 * the current time (inside the cascade that runs, if one does). */
void world_cascade(World *w, void (*start)(World *w, void *arg), void *arg);
/* For behaviours: an event from node `from` straight to eventIn `field`
 * of `to`, not along a route (a Script's directOutput, 4.12.5); it joins
 * the cascade's queue and is traced with from's label alone. */
void world_post(World *w, const Node *from, Node *to, int field, const Value *v);
/* Counts the cascades: the number of the one running now. */
uint32_t world_cascade_number(const World *w);
/* The scene the world runs. */
Scene *world_scene(const World *w);

/* Counters for benchmarks. */
unsigned long long world_events_delivered(const World *w);

#endif
