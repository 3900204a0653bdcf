/* addChildren / removeChildren of the grouping nodes (4.6.5): nodes
 * already among the children are not added again, nodes not among them
 * are not removed; children_changed follows either. */
#include "behaviours.h"

#include "catalog.h"

#include <stdlib.h>
#include <string.h>

static bool contains(const Value *list, const Node *n)
{
    Node *const *a = list->u.mf.data;
    for (size_t k = 0; k < list->u.mf.count; k++)
        if (a[k] == n)
            return true;
    return false;
}

/* addChildren and removeChildren come first in every grouping node */
#define GROUPING(node)                                                                                   \
    _Static_assert((int)F_##node##_addChildren == (int)F_Group_addChildren &&                                    \
                       (int)F_##node##_removeChildren == (int)F_Group_removeChildren,                             \
                   #node ": addChildren, removeChildren first");
GROUPING(Anchor)
GROUPING(Billboard)
GROUPING(Collision)
GROUPING(Transform)

static bool grouping_event_in(World *w, Node *n, int field, const Value *v)
{
    int add = F_Group_addChildren, remove = F_Group_removeChildren;
    if (field != add && field != remove)
        return false;
    int children = n->type->well_known[WF_children];
    const Value *old = &n->values[children];
    Value next;
    value_init(&next, VT_MFNode);
    size_t cap = old->u.mf.count + (field == add ? v->u.mf.count : 0);
    Node **out = malloc((cap ? cap : 1) * sizeof *out);
    if (!out)
        return true;
    size_t count = 0;
    Node *const *cur = old->u.mf.data, *const *in = v->u.mf.data;
    for (size_t k = 0; k < old->u.mf.count; k++)
        if (field == add || !contains(v, cur[k]))
            out[count++] = cur[k];
    if (field == add)
        for (size_t k = 0; k < v->u.mf.count; k++) {
            next.u.mf.data = out;
            next.u.mf.count = count;
            if (in[k] && !contains(&next, in[k]))
                out[count++] = in[k];
        }
    next.u.mf.data = out;
    next.u.mf.count = count;
    world_set_field(w, n, children, &next);
    value_free(&next);
    return true;
}

const NodeBehaviour grouping_behaviour = { .event_in = grouping_event_in };
