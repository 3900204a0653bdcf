/* The eventIns of geometry nodes that set a plain field: ElevationGrid
 * set_height (6.17), Extrusion set_crossSection, set_orientation,
 * set_scale, set_spine (6.18), IndexedFaceSet set_colorIndex,
 * set_coordIndex, set_normalIndex, set_texCoordIndex (6.23) and
 * IndexedLineSet set_colorIndex, set_coordIndex (6.24). The event
 * replaces the field's value; a field has no _changed eventOut, so nothing
 * is sent, and the node's change count tells the renderer to mesh it
 * again. */
#include "behaviours.h"

#include <string.h>

static bool set_field_event_in(World *w, Node *n, int field, const Value *v)
{
    (void)w;
    const FieldDef *in = &n->type->fields[field];
    if (in->access != ACC_EVENTIN || strncmp(in->name, "set_", 4) != 0)
        return false;
    int target = node_type_field(n->type, in->name + 4);
    if (target < 0 || n->type->fields[target].access != ACC_FIELD || n->type->fields[target].type != v->type)
        return false;
    Value copy;
    if (!value_copy(&copy, v))
        return true; /* out of memory: the event is lost, the field kept */
    value_free(&n->values[target]);
    n->values[target] = copy;
    n->changes++;
    return true;
}

const NodeBehaviour geometry_events_behaviour = { .event_in = set_field_event_in };
