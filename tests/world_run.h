/* A world run for the event tests: a parsed text, a simulated clock, the
 * trace into memory. */
#ifndef VRML_WORLD_RUN_H
#define VRML_WORLD_RUN_H

#include "test_util.h"

#include "../src/events/world.h"

#include <stdlib.h>
#include <string.h>

typedef struct {
    Parsed p;
    SimClock clock;
    World *w;
    char *out;
    size_t len;
    FILE *trace;
} Run;

/* The world of text, the node DEF'd `name` given behaviour b (its own
 * type's: a Script's) before the world starts, when name is not NULL. */
static inline void start_with(Run *r, const char *text, const char *name, const NodeBehaviour *b)
{
    parsed_text(&r->p, text);
    assert_non_null(r->p.scene);
    for (size_t k = 0; name && k < r->p.scene->node_count; k++) {
        Node *n = r->p.scene->nodes[k];
        if (n && n->name && strcmp(n->name, name) == 0)
            ((NodeType *)n->type)->behaviour = b;
    }
    sim_clock_init(&r->clock, 0.0);
    r->w = world_new(r->p.scene, &r->clock.base);
    assert_non_null(r->w);
    r->trace = open_memstream(&r->out, &r->len);
    world_set_trace(r->w, r->trace);
}

static inline void start(Run *r, const char *text) { start_with(r, text, NULL, NULL); }

static inline const char *trace_text(Run *r)
{
    fflush(r->trace);
    return r->out;
}

static inline void stop(Run *r)
{
    world_free(r->w);
    fclose(r->trace);
    free(r->out);
    parsed_free(&r->p);
}

static inline Value sffloat(float f)
{
    Value v;
    value_init(&v, VT_SFFloat);
    v.u.f = f;
    return v;
}

#endif
