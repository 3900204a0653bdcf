/* set_bind of Background, Fog, NavigationInfo and Viewpoint moves the
 * node on its binding stack (4.6.10; the stacks are the World's), which
 * sends isBound (and a Viewpoint's bindTime) back through bound(). */
#include "behaviours.h"

#include "../events/bindable.h"
#include "catalog.h"

static int set_bind_field(const Node *n)
{
    switch (n->type->standard) {
    case STANDARD_Background: return F_Background_set_bind;
    case STANDARD_Fog: return F_Fog_set_bind;
    case STANDARD_NavigationInfo: return F_NavigationInfo_set_bind;
    default: return F_Viewpoint_set_bind;
    }
}

static bool bindable_event_in(World *w, Node *n, int field, const Value *v)
{
    if (field != set_bind_field(n))
        return false;
    world_bind(w, n, v->u.b);
    return true;
}

static void send_is_bound(World *w, Node *n, int field, bool bound)
{
    Value v;
    value_init(&v, VT_SFBool);
    v.u.b = bound;
    world_send_out(w, n, field, &v);
}

static void background_bound(World *w, Node *n, bool b) { send_is_bound(w, n, F_Background_isBound, b); }
static void fog_bound(World *w, Node *n, bool b) { send_is_bound(w, n, F_Fog_isBound, b); }
static void navigation_bound(World *w, Node *n, bool b) { send_is_bound(w, n, F_NavigationInfo_isBound, b); }

/* 6.53: bindTime goes with isBound, both ways */
static void viewpoint_bound(World *w, Node *n, bool b)
{
    send_is_bound(w, n, F_Viewpoint_isBound, b);
    Value t;
    value_init(&t, VT_SFTime);
    t.u.t = world_now(w);
    world_send_out(w, n, F_Viewpoint_bindTime, &t);
}

const NodeBehaviour background_behaviour = { .event_in = bindable_event_in,
                                             .bind_stack = 1 + BIND_BACKGROUND,
                                             .bound = background_bound };
const NodeBehaviour fog_behaviour = { .event_in = bindable_event_in, .bind_stack = 1 + BIND_FOG, .bound = fog_bound };
const NodeBehaviour navigation_info_behaviour = { .event_in = bindable_event_in,
                                                  .bind_stack = 1 + BIND_NAVIGATION,
                                                  .bound = navigation_bound };
const NodeBehaviour viewpoint_behaviour = { .event_in = bindable_event_in,
                                            .bind_stack = 1 + BIND_VIEWPOINT,
                                            .bound = viewpoint_bound };
