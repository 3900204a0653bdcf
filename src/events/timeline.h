/* Timeline files for trace, snap and play: lines "AT set NODE.FIELD
 * VALUE" (an event into an eventIn or exposedField at time AT), "AT snap"
 * (a snapshot), the input lines of input.h ("AT pointer X Y", "AT press",
 * ...), and comments from a '#' at the start of a line or after
 * white space, outside quoted strings. NODE is a trace label
 * (world_label), so "Shape#3" works. */
#ifndef VRML_TIMELINE_H
#define VRML_TIMELINE_H

#include "../core/diag.h"
#include "input.h"
#include "world.h"

typedef struct {
    double t;
    bool snap;       /* "AT snap" */
    bool input;      /* an input line: in */
    Input in;
    Node *node;      /* "AT set": where the event goes */
    int field;
    Value value;
    int line;
} TimelineEntry;

typedef struct {
    TimelineEntry *items; /* in file order, times nondecreasing */
    size_t count;
} Timeline;

/* Reads and checks the whole file against the world: unknown node or
 * field, a value of the wrong type, a time going backwards are errors
 * "FILE:LINE: error: ..." (column 0), and nothing is returned. */
bool timeline_load(const char *path, World *w, Timeline *out, DiagList *diags);
void timeline_free(Timeline *t);

/* A `set` line's event: the eventIn or exposedField node_field
 * ("LABEL.FIELD") of the world, and value_text parsed for its type (node
 * labels for SFNode/MFNode). False with why in err (*value empty). */
bool timeline_event(World *w, const char *node_field, const char *value_text, Node **node, int *field,
                    Value *value, char *err, size_t n);

#endif
