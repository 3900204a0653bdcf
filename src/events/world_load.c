/* Worlds loaded and replaced while running. See world_load.h. */
#include "world_load.h"

#include "../core/alloc.h"
#include "../core/parser.h"
#include "../core/resource.h"

#include <stdio.h>
#include <stdlib.h>

int world_load_urls(World *w, const Loader *loader, const char *base, const Value *urls, Value *roots, char **url,
                    size_t *which, void (*warn)(void *user, const char *url, const char *why), void *user)
{
    char *const *u = urls->u.mf.data;
    Scene *scene = world_scene(w);
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        Resource r;
        char fail[600] = "";
        if (!loader_load(loader, base, u[k], &r, fail, sizeof fail)) {
            warn(user, u[k], fail);
            continue;
        }
        /* the whole file, header and all, as the world it is */
        ParseOptions po = { .loader = loader };
        DiagList d;
        diag_init(&d);
        Scene *from = vrml_parse_resource(scene->registry, &r, &po, &d);
        if (from && url)
            *url = str_dup(r.url);
        resource_free(&r);
        if (!from && d.count && d.items[0].line > 1)
            snprintf(fail, sizeof fail, "line %d: %s", d.items[0].line, d.items[0].message);
        else if (!from && d.count) /* it could not be read */
            snprintf(fail, sizeof fail, "%s", d.items[0].message);
        diag_free(&d);
        if (!from) {
            warn(user, u[k], fail);
            continue;
        }
        if (!scene_absorb(scene, from, roots))
            return -1;
        if (which)
            *which = k;
        world_adopt(w);
        return 1;
    }
    return 0;
}

/* The first node of each bindable kind under n, depth first in field
 * order (file order for a parsed world), into first[]. */
static void find_bindables(Node *n, Node **first, bool *seen, size_t count)
{
    if (!n || n->id >= count || seen[n->id])
        return;
    seen[n->id] = true;
    BindKind kind = bind_kind_of(n);
    if (kind != BIND_KINDS && !first[kind])
        first[kind] = n;
    for (int f = 0; f < n->type->field_count; f++) {
        const Value *v = &n->values[f];
        if (v->type == VT_SFNode)
            find_bindables(v->u.node, first, seen, count);
        for (size_t k = 0; v->type == VT_MFNode && k < v->u.mf.count; k++)
            find_bindables(((Node **)v->u.mf.data)[k], first, seen, count);
    }
}

bool world_replace_roots(World *w, const Value *nodes, Node *first[BIND_KINDS])
{
    Scene *s = world_scene(w);
    Node **old = malloc((s->statements.count + 1) * sizeof *old);
    bool *seen = calloc(s->node_count + 1, sizeof *seen);
    StatementList kept = { 0 };
    size_t nold = 0;
    bool ok = old && seen;
    for (size_t k = 0; ok && k < s->statements.count; k++) {
        Statement *st = &s->statements.items[k];
        if (st->kind == ST_NODE)
            old[nold++] = st->u.node;
        else
            ok = statements_append(&kept, st->kind, st->u.node);
    }
    Node *const *ns = nodes->u.mf.data;
    for (size_t k = 0; ok && k < nodes->u.mf.count; k++)
        if (ns[k])
            ok = statements_append(&kept, ST_NODE, ns[k]);
    if (!ok) {
        free(old);
        free(seen);
        free(kept.items);
        return false;
    }
    for (int k = 0; k < BIND_KINDS; k++)
        first[k] = NULL;
    for (size_t k = 0; k < nodes->u.mf.count; k++)
        find_bindables(ns[k], first, seen, s->node_count);
    free(seen);
    free(s->statements.items);
    s->statements = kept;
    /* 6.53: the new world's first Viewpoint is jumped to whatever its
     * jump field says (as loadURL's, replaceWorld's and an Anchor's) */
    if (first[BIND_VIEWPOINT])
        world_request_jump(w, first[BIND_VIEWPOINT]);
    world_release(w, old, nold);
    free(old);
    return true;
}
