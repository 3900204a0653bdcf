/* set_bind of Background, Fog, NavigationInfo and Viewpoint moves the
 * node on its binding stack (4.6.10; the stacks are the World's). */
#include "behaviours.h"

#include "../events/bindable.h"

static bool bindable_event_in(World *w, Node *n, int field, const Value *v)
{
    if (field != node_type_field(n->type, "set_bind"))
        return false;
    world_bind(w, n, v->u.b);
    return true;
}

const NodeBehaviour bindable_behaviour = { .event_in = bindable_event_in };
