/* Anchor followed. See anchor.h. */
#include "anchor.h"

#include "../events/world_load.h"
#include "catalog.h"

#include <stdio.h>
#include <string.h>

typedef struct {
    World *w;
    const Node *anchor;
} Followed;

static void anchor_warning(void *user, const char *url, const char *why)
{
    Followed *f = user;
    char what[900];
    snprintf(what, sizeof what, "Anchor: '%s': %s", url, why);
    world_warn_at(f->w, f->anchor, what);
}

Node *anchor_follow(World *w, Node *anchor)
{
    const Value *urls = &anchor->values[F_Anchor_url];
    char *const *u = urls->u.mf.data;
    Followed fw = { w, anchor };
    if (!urls->u.mf.count)
        return NULL;
    /* 6.2: "#Name" is a Viewpoint of this world */
    if (u[0][0] == '#') {
        Node *vp = world_find(w, u[0] + 1);
        if (!vp || vp->type->standard != STANDARD_Viewpoint) {
            anchor_warning(&fw, u[0], "no Viewpoint of that name");
            return NULL;
        }
        Value on = { .type = VT_SFBool, .u.b = true };
        world_send(w, vp, F_Viewpoint_set_bind, &on, world_now(w));
        return vp;
    }
    Value roots;
    Scene *s = world_scene(w);
    /* 4.5.3: relative to the file the Anchor is written in */
    int got = world_load_urls(w, world_loader(w), scene_node_url(s, anchor), urls, &roots, NULL, anchor_warning, &fw);
    if (got < 0)
        anchor_warning(&fw, u[0], "out of memory");
    if (got <= 0)
        return NULL;
    Node *first[BIND_KINDS] = { NULL };
    if (!world_replace_roots(w, &roots, first))
        anchor_warning(&fw, u[0], "out of memory");
    else
        for (int k = 0; k < BIND_KINDS; k++)
            if (first[k]) {
                Value on = { .type = VT_SFBool, .u.b = true };
                int field = node_type_field(first[k]->type, "set_bind");
                if (field >= 0)
                    world_send(w, first[k], field, &on, world_now(w));
            }
    value_free(&roots);
    return first[BIND_VIEWPOINT];
}
