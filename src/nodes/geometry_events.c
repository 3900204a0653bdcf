/* The eventIns of geometry nodes that set a plain field: ElevationGrid
 * set_height (6.17), Extrusion set_crossSection, set_orientation,
 * set_scale, set_spine (6.18), IndexedFaceSet set_colorIndex,
 * set_coordIndex, set_normalIndex, set_texCoordIndex (6.23) and
 * IndexedLineSet set_colorIndex, set_coordIndex (6.24). The event
 * replaces the field's value; a field has no _changed eventOut, so nothing
 * is sent, and the node's change count tells the renderer to mesh it
 * again. */
#include "behaviours.h"

#include "catalog.h"

static const struct {
    int type, event, field;
} setters[] = {
    { STANDARD_ElevationGrid, F_ElevationGrid_set_height, F_ElevationGrid_height },
    { STANDARD_Extrusion, F_Extrusion_set_crossSection, F_Extrusion_crossSection },
    { STANDARD_Extrusion, F_Extrusion_set_orientation, F_Extrusion_orientation },
    { STANDARD_Extrusion, F_Extrusion_set_scale, F_Extrusion_scale },
    { STANDARD_Extrusion, F_Extrusion_set_spine, F_Extrusion_spine },
    { STANDARD_IndexedFaceSet, F_IndexedFaceSet_set_colorIndex, F_IndexedFaceSet_colorIndex },
    { STANDARD_IndexedFaceSet, F_IndexedFaceSet_set_coordIndex, F_IndexedFaceSet_coordIndex },
    { STANDARD_IndexedFaceSet, F_IndexedFaceSet_set_normalIndex, F_IndexedFaceSet_normalIndex },
    { STANDARD_IndexedFaceSet, F_IndexedFaceSet_set_texCoordIndex, F_IndexedFaceSet_texCoordIndex },
    { STANDARD_IndexedLineSet, F_IndexedLineSet_set_colorIndex, F_IndexedLineSet_colorIndex },
    { STANDARD_IndexedLineSet, F_IndexedLineSet_set_coordIndex, F_IndexedLineSet_coordIndex },
};

static bool set_field_event_in(World *w, Node *n, int field, const Value *v)
{
    (void)w;
    for (size_t k = 0; k < sizeof setters / sizeof setters[0]; k++)
        if (setters[k].type == n->type->standard && setters[k].event == field) {
            node_set_value(n, setters[k].field, v); /* out of memory: the event is lost */
            return true;
        }
    return false;
}

const NodeBehaviour geometry_events_behaviour = { .event_in = set_field_event_in };
