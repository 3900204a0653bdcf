/* Anchor followed. See anchor.h. */
#include "anchor.h"

#include "../events/world_load.h"
#include "catalog.h"

#include <stdio.h>
#include <stdlib.h>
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

/* The Viewpoint DEF'd name among the nodes under roots, depth first. */
static Node *find_named(Node *n, const char *name, bool *seen, size_t count, int depth)
{
    if (!n || n->id >= count || seen[n->id] || depth > 1000)
        return NULL;
    seen[n->id] = true;
    if (n->name && strcmp(n->name, name) == 0 && n->type->standard == STANDARD_Viewpoint)
        return n;
    for (int f = 0; f < n->type->field_count; f++) {
        const Value *v = &n->values[f];
        Node *const *ns = v->type == VT_MFNode ? v->u.mf.data : v->type == VT_SFNode ? &v->u.node : NULL;
        size_t nn = v->type == VT_MFNode ? v->u.mf.count : v->type == VT_SFNode;
        for (size_t k = 0; ns && k < nn; k++) {
            Node *found = find_named(ns[k], name, seen, count, depth + 1);
            if (found)
                return found;
        }
    }
    return NULL;
}

static Node *named_viewpoint(const Scene *s, const Value *roots, const char *name)
{
    bool *seen = calloc(s->node_count + 1, sizeof *seen);
    Node *found = NULL;
    for (size_t k = 0; seen && !found && k < roots->u.mf.count; k++)
        found = find_named(((Node **)roots->u.mf.data)[k], name, seen, s->node_count, 0);
    free(seen);
    return found;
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
    size_t which = 0;
    int got = world_load_urls(w, world_loader(w), scene_node_url(s, anchor), urls, &roots, NULL, &which,
                              anchor_warning, &fw);
    if (got < 0)
        anchor_warning(&fw, u[0], "out of memory");
    if (got <= 0)
        return NULL;
    /* 6.2: "world.wrl#Name": that Viewpoint of the new world is bound
     * in place of its first */
    const char *hash = strchr(u[which], '#');
    Node *named = hash ? named_viewpoint(s, &roots, hash + 1) : NULL;
    if (hash && !named)
        anchor_warning(&fw, u[which], "no Viewpoint of that name in the world it names: its first is bound");
    Node *first[BIND_KINDS] = { NULL };
    if (!world_replace_roots(w, &roots, first)) {
        anchor_warning(&fw, u[0], "out of memory");
    } else {
        if (named) {
            first[BIND_VIEWPOINT] = named;
            world_request_jump(w, named);
        }
        for (int k = 0; k < BIND_KINDS; k++)
            if (first[k]) {
                Value on = { .type = VT_SFBool, .u.b = true };
                int field = node_type_field(first[k]->type, "set_bind");
                if (field >= 0)
                    world_send(w, first[k], field, &on, world_now(w));
            }
    }
    value_free(&roots);
    return first[BIND_VIEWPOINT];
}
