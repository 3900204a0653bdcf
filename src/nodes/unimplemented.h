/* Warnings for what a world uses that the runtime does not do yet (the
 * traits table's `missing`, node_traits.h), so that nothing is silently
 * nothing. One warning per type, at the first statement that makes one,
 * naming the type and what is missing. Since issue 12 no standard type
 * misses anything; what a node cannot play (a MIDI file) its behaviour
 * warns of. */
#ifndef VRML_UNIMPLEMENTED_H
#define VRML_UNIMPLEMENTED_H

#include "catalog.h"
#include "../core/scene.h"

#include <stdbool.h>

/* The parts of what the runtime does that a missing piece affects: a
 * command warns of those it uses (unimplemented.h). */
enum {
    MISSING_DRAW = 1,   /* what is drawn */
    MISSING_EVENTS = 2, /* the events sent */
    MISSING_SOUND = 4,  /* what is heard */
    MISSING_INPUT = 8,  /* what the user can do */
    MISSING_ANY = 15,
};

/* The types already warned of, so that nodes a running world gains
 * (Script, Inline) are warned of once as well. */
typedef struct {
    bool warned[STANDARD_COUNT];
} Unimplemented;

/* Warns in d of the types of s->nodes[first ..] (PROTO definitions
 * excepted: only what the world holds) with something missing in one of
 * the parts `uses` (MISSING_*) and not warned of yet, each at the first
 * statement that makes one (in the file it was read from: s's own, or
 * one it absorbed), in file order. */
void unimplemented_warn(Unimplemented *u, const Scene *s, size_t first, unsigned uses, DiagList *d);

#endif
