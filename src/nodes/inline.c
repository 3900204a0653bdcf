/* Inline read. See inline.h. */
#include "inline.h"

#include "../core/alloc.h"
#include "../core/parser.h"
#include "../core/url.h"
#include "behaviours.h"
#include "catalog.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void warn(World *w, const Node *n, const char *url, const char *why)
{
    char what[900];
    snprintf(what, sizeof what, "Inline: '%s': %s", url, why);
    world_warn_at(w, n, what);
}

/* Whether a and b name one file: "./w.wrl" is "w.wrl" (the world's own
 * name is as the command line gave it). */
static bool same_file(const char *a, const char *b)
{
    char *fa = NULL, *fb = NULL, *na = url_resolve(NULL, a, &fa), *nb = url_resolve(NULL, b, &fb);
    bool same = na && nb ? strcmp(na, nb) == 0 : strcmp(a, b) == 0;
    free(na);
    free(nb);
    free(fa);
    free(fb);
    return same;
}

/* How many Inlines hold n's file, and whether url is one of the files on
 * the way up (n's own included): a cycle. */
static int depth_of(const Scene *s, const Node *n, const char *url, bool *cycle)
{
    int depth = 0;
    *cycle = false;
    for (const Node *at = n; at; depth++) {
        *cycle = *cycle || (url && same_file(scene_node_url(s, at), url));
        const SceneFile *file = scene_node_file(s, at);
        at = file ? file->inliner : NULL;
        if (depth > INLINE_MAX_DEPTH)
            break;
    }
    return depth - 1;
}

/* The first of n's URLs that reads as a VRML97 file, absorbed into the
 * scene: its top-level nodes into *kids. */
static void read_inline(World *w, Node *n, Value *kids)
{
    Scene *s = world_scene(w);
    const Value *urls = &n->values[F_Inline_url];
    char *const *u = urls->u.mf.data;
    const char *base = scene_node_url(s, n);
    bool cycle;
    if (urls->u.mf.count && depth_of(s, n, NULL, &cycle) >= INLINE_MAX_DEPTH) {
        char why[100];
        snprintf(why, sizeof why, "not read: Inlines nested more than %d deep", INLINE_MAX_DEPTH);
        warn(w, n, u[0], why);
        return;
    }
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        Resource r;
        char why[600];
        if (!loader_load(world_loader(w), base, u[k], &r, why, sizeof why)) {
            warn(w, n, u[k], why);
            continue;
        }
        depth_of(s, n, r.url, &cycle);
        if (cycle) {
            warn(w, n, u[k], "not read: the Inline is inside that file (a file that inlines itself)");
            resource_free(&r);
            return;
        }
        ParseOptions po = { .loader = world_loader(w) };
        DiagList d;
        diag_init(&d);
        Scene *from = vrml_parse_resource(s->registry, &r, &po, &d);
        resource_free(&r);
        /* its diagnostics where they are, but for the one that says it
         * could not be read at all (cannot open, not a VRML97 file):
         * that is the Inline's warning */
        for (size_t j = 0; j < d.count && (from || d.count > 1); j++)
            world_warn_diag(w, &d.items[j]);
        if (!from) {
            snprintf(why, sizeof why, "not read: %s", d.count ? d.items[0].message : "no reason given");
            diag_free(&d);
            warn(w, n, u[k], why);
            continue;
        }
        diag_free(&d);
        size_t file = s->file_count;
        if (!scene_absorb(s, from, kids)) {
            warn(w, n, u[k], "out of memory");
            return;
        }
        s->files[file].inliner = n;
        return;
    }
}

/* Fields that name files a node reads (textures, sounds, movies,
 * Background's panorama, Script's code): fetched ahead with the
 * level's Inlines. Anchors are followed only when clicked. */
static bool reads_url(const Node *n, int field)
{
    const FieldDef *f = &n->type->fields[field];
    size_t len = strlen(f->name);
    return f->type == VT_MFString && f->access != ACC_EVENTIN && f->access != ACC_EVENTOUT &&
           (strcmp(f->name, "url") == 0 || (len > 3 && strcmp(f->name + len - 3, "Url") == 0)) &&
           n->type->standard != STANDARD_Anchor;
}

/* The first URL of each Inline in todo and of each file-reading field
 * of the nodes from id first on, fetched together. */
static void prefetch(World *w, Node **todo, size_t ntodo, size_t first)
{
    Scene *s = world_scene(w);
    const char **bases = NULL, **refs = NULL;
    size_t n = 0, cap = 0, refs_cap = 0;
    for (size_t k = 0; k < ntodo; k++) {
        const Value *urls = &todo[k]->values[F_Inline_url];
        if (urls->u.mf.count && GROW(bases, cap, n + 1, 64) && GROW(refs, refs_cap, n + 1, 64)) {
            bases[n] = scene_node_url(s, todo[k]);
            refs[n++] = ((char **)urls->u.mf.data)[0];
        }
    }
    for (size_t id = first; id < s->node_count; id++) {
        const Node *m = s->nodes[id];
        if (!m || m->is_template || m->type->standard < 0 || m->type->standard == STANDARD_Inline)
            continue;
        for (int f = 0; f < m->type->field_count; f++)
            if (reads_url(m, f) && m->values[f].u.mf.count && GROW(bases, cap, n + 1, 64) &&
                GROW(refs, refs_cap, n + 1, 64)) {
                bases[n] = scene_node_url(s, m);
                refs[n++] = ((char **)m->values[f].u.mf.data)[0];
            }
    }
    loader_prefetch(world_loader(w), bases, refs, n);
    free(bases);
    free(refs);
}

/* ---- Inlines that come while the world runs ---- */

typedef struct {
    bool reading; /* inline_load_all runs: what it adopts is its own */
} Reader;

static void adopted(World *w, void *data, size_t first)
{
    Reader *r = data;
    Scene *s = world_scene(w);
    if (r->reading)
        return;
    for (size_t id = first; id < s->node_count; id++) {
        const Node *n = s->nodes[id];
        if (n && !n->is_template && n->type->standard == STANDARD_Inline && !n->inlined) {
            inline_load_all(w);
            return;
        }
    }
}

static const WorldExtension reader_ops = { .adopted = adopted, .free = free };

bool inline_attach(World *w)
{
    if (world_extension(w, &reader_ops))
        return true;
    Reader *r = calloc(1, sizeof *r);
    if (!r || !world_extend(w, &reader_ops, r)) {
        free(r);
        return false;
    }
    return true;
}

/* An Inline whose file is still to be read: not one of a world being
 * left (an Anchor's), and not one read already (its box aside). */
static bool waiting(World *w, const Node *n)
{
    return !n->is_template && n->type->standard == STANDARD_Inline && (!n->inlined || n->inlined_bounds) &&
           !world_node_leaving(w, n);
}

void inline_show_bounds(World *w)
{
    Scene *s = world_scene(w);
    size_t count = s->node_count;
    for (size_t id = 0; id < count; id++) {
        Node *n = s->nodes[id];
        if (!n || !waiting(w, n) || n->inlined)
            continue;
        const float *c = n->values[F_Inline_bboxCenter].u.v, *z = n->values[F_Inline_bboxSize].u.v;
        if (!(z[0] >= 0 && z[1] >= 0 && z[2] >= 0)) /* -1 -1 -1: not given */
            continue;
        char text[400];
        snprintf(text, sizeof text,
                 "Transform { translation %.9g %.9g %.9g children Shape {"
                 " appearance Appearance { material Material { diffuseColor 0.6 0.6 0.6 transparency 0.7 } }"
                 " geometry Box { size %.9g %.9g %.9g } } }",
                 c[0], c[1], c[2], z[0], z[1], z[2]);
        ParseOptions po = { .loader = &loader_none, .fragment = true };
        DiagList d;
        diag_init(&d);
        Scene *box = vrml_parse_text(s->registry, scene_node_url(s, n), text, strlen(text), &po, &d);
        diag_free(&d);
        Value *kids = box ? malloc(sizeof *kids) : NULL;
        if (!kids) {
            scene_free(box);
            continue;
        }
        if (!scene_absorb(s, box, kids)) {
            free(kids);
            continue;
        }
        n->inlined = kids;
        n->inlined_bounds = true;
    }
    world_adopt(w);
}

size_t inline_prefetch_level(World *w, size_t *media_from)
{
    Scene *s = world_scene(w);
    Node **todo = NULL;
    size_t ntodo = 0, cap = 0;
    for (size_t id = 0; id < s->node_count; id++) {
        Node *n = s->nodes[id];
        if (n && waiting(w, n) && GROW(todo, cap, ntodo + 1, 16))
            todo[ntodo++] = n;
    }
    prefetch(w, todo, ntodo, *media_from);
    *media_from = s->node_count;
    free(todo);
    return ntodo ? s->node_count : 0;
}

size_t inline_read_level(World *w, size_t level_end)
{
    Scene *s = world_scene(w);
    size_t done = 0;
    bool full = false;
    for (size_t id = 0; id < level_end && id < s->node_count; id++) {
        Node *n = s->nodes[id];
        if (!n || !waiting(w, n))
            continue;
        Value *kids = malloc(sizeof *kids), *bounds = n->inlined_bounds ? n->inlined : NULL;
        if (!kids)
            break;
        value_init(kids, VT_MFNode);
        if (s->node_count <= INLINE_MAX_NODES && s->file_count <= INLINE_MAX_FILES) {
            read_inline(w, n, kids);
        } else if (!full) { /* said once, for the level */
            full = true;
            char why[200];
            snprintf(why, sizeof why,
                     "not read, nor the other Inlines waiting: the world holds more than %d nodes or %d files",
                     INLINE_MAX_NODES, INLINE_MAX_FILES);
            const Value *urls = &n->values[F_Inline_url];
            warn(w, n, urls->u.mf.count ? ((char **)urls->u.mf.data)[0] : "", why);
        }
        /* read or not, it is done: an empty group (6.25: "an Inline with
         * an empty URL does nothing") */
        n->inlined = kids;
        n->inlined_bounds = false;
        if (bounds) { /* the box it showed meanwhile */
            world_release(w, (Node *const *)bounds->u.mf.data, bounds->u.mf.count);
            value_free(bounds);
            free(bounds);
        }
        done++;
    }
    if (done)
        world_adopt(w);
    return done;
}

size_t inline_load_level(World *w, size_t *media_from)
{
    size_t end = inline_prefetch_level(w, media_from);
    return end ? inline_read_level(w, end) : 0;
}

void inline_load_all(World *w)
{
    Reader *r = world_extension(w, &reader_ops);
    bool was = r && r->reading;
    if (r)
        r->reading = true; /* level by level, not as each file comes */
    size_t media_from = 0;
    while (inline_load_level(w, &media_from))
        ;
    if (r)
        r->reading = was;
}

/* 6.25 set_url: the new file replaces the children. */
static bool inline_event_in(World *w, Node *n, int field, const Value *v)
{
    if (field != F_Inline_url)
        return false;
    world_set_field(w, n, field, v);
    Value *old = n->inlined, *kids = malloc(sizeof *kids);
    n->inlined = NULL;
    n->inlined_bounds = false;
    if (kids) {
        /* this Inline's file; the Inlines in it as inline_attach says
         * (at once), or as the player's levels come */
        value_init(kids, VT_MFNode);
        read_inline(w, n, kids);
        n->inlined = kids;
        world_adopt(w);
    }
    if (old) {
        world_release(w, (Node *const *)old->u.mf.data, old->u.mf.count);
        value_free(old);
        free(old);
    }
    return true;
}

const NodeBehaviour inline_behaviour = { .event_in = inline_event_in };
