/* What a script reaches beyond itself (the hooks of js_engine.h): other
 * nodes' fields (4.12.9.2, C.5.2), the Browser object (4.12.10, Table
 * C.1), print and alert. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream, strncasecmp */
#include "script_internal.h"

#include "../core/alloc.h"
#include "../core/parser.h"
#include "../core/resource.h"
#include "../core/writer.h"
#include "../events/world_load.h"
#include "../nodes/catalog.h"

#include <stdlib.h>
#include <string.h>

#define BROWSER_NAME "vrml"
#define BROWSER_VERSION "0.9"

static World *world_of(const ScriptNode *sn) { return sn->host->world; }

/* 4.12.9.2: a name finds the eventIn or eventOut as a ROUTE would, with
 * or without set_ / _changed; failing that, an eventIn named set_NAME or
 * an eventOut named NAME_changed. Reading a plain field is allowed too
 * (a Script's own fields, read by another). */
static int node_field(void *user, Node *n, const char *name, bool writing, ValueType *type)
{
    (void)user;
    const NodeType *t = n->type;
    Access acc;
    char alt[300];
    int k = node_type_event(t, name, writing, &acc);
    if (k < 0) {
        snprintf(alt, sizeof alt, writing ? "set_%s" : "%s_changed", name);
        k = node_type_event(t, alt, writing, &acc);
    }
    if (k < 0 && !writing) {
        k = node_type_field(t, name);
        if (k >= 0 && t->fields[k].access == ACC_EVENTIN)
            k = -1;
    }
    if (k >= 0)
        *type = t->fields[k].type;
    return k;
}

static const Value *node_read(void *user, Node *n, int field)
{
    (void)user;
    return &n->values[field];
}

static void warn_direct(ScriptNode *sn, const char *what)
{
    if (sn->warned_direct || sn->node->values[F_Script_directOutput].u.b)
        return;
    sn->warned_direct = true;
    script_warning(sn->host, sn, "%s with directOutput FALSE (4.12.10.10 says it must not); obeyed", what);
}

/* An event the call sends when it returns (value moved in). C.5.2: an
 * eventIn assigned again in the same call sends one event, the last
 * value, in the place of the first. */
static void add_write(ScriptNode *sn, Node *to, int field, Value *v)
{
    for (size_t k = 0; k < sn->nwrites; k++) {
        DirectWrite *d = &sn->writes[k];
        if (d->to == to && d->field == field) {
            value_free(&d->value);
            d->value = *v;
            value_init(v, v->type);
            return;
        }
    }
    if (!GROW(sn->writes, sn->writes_cap, sn->nwrites + 1, 4)) {
        script_error(sn->host, sn, "directOutput", "out of memory: an event was lost", 0);
        value_free(v);
        return;
    }
    sn->writes[sn->nwrites++] = (DirectWrite){ to, field, *v };
    value_init(v, v->type);
}

static void node_write(void *user, Node *n, int field, Value *v)
{
    ScriptNode *sn = user;
    warn_direct(sn, "it sends events to other nodes");
    add_write(sn, n, field, v);
}

static Node *node_of(void *user, uint32_t handle)
{
    Scene *s = world_scene(world_of(user));
    Node *n = handle < s->node_count ? s->nodes[handle] : NULL;
    return n && !n->is_template ? n : NULL;
}

static uint32_t handle_of(void *user, const Node *n)
{
    (void)user;
    return n->id;
}

static char *node_text(void *user, Node *n)
{
    (void)user;
    char *text = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&text, &size);
    if (!f)
        return NULL;
    bool ok = vrml_write_node(n, f);
    if (fclose(f) != 0 || !ok) {
        free(text);
        return NULL;
    }
    return text;
}

static void print_line(void *user, const char *text)
{
    ScriptNode *sn = user;
    fprintf(sn->host->opt.messages, "%s\n", text);
    fflush(sn->host->opt.messages);
}

static bool set_string(Value *v, const char *s)
{
    free(v->u.s);
    return (v->u.s = str_dup(s)) != NULL;
}

bool script_create_vrml(ScriptNode *sn, const char *name, const char *text, size_t size, Value *roots,
                        char *why, size_t whyn)
{
    World *w = world_of(sn);
    Scene *scene = world_scene(w);
    ParseOptions po = { .loader = sn->host->opt.loader, .fragment = true };
    DiagList d;
    diag_init(&d);
    Scene *from = vrml_parse_text(scene->registry, sn->base_url ? sn->base_url : "-", text, size, &po, &d);
    for (size_t k = 0; k < d.count; k++) {
        const Diag *g = &d.items[k];
        if (g->severity == DIAG_ERROR && !from) {
            snprintf(why, whyn, "%s: line %d: %s", name, g->line, g->message);
            break;
        }
    }
    diag_free(&d);
    if (!from) {
        if (!*why)
            snprintf(why, whyn, "%s: the text does not parse", name);
        return false;
    }
    if (!scene_absorb(scene, from, roots)) {
        snprintf(why, whyn, "out of memory");
        return false;
    }
    world_adopt(w);
    return true;
}

/* The field a route end names on n (4.12.10.10), of the given kind. */
static int route_end(Node *n, const char *name, bool to, char *why, size_t whyn)
{
    Access acc;
    int k = node_type_event(n->type, name, to, &acc);
    if (k < 0)
        snprintf(why, whyn, "%s has no %s '%s'", n->type->name, to ? "eventIn" : "eventOut", name);
    return k;
}

static bool routes(ScriptNode *sn, bool add, Value *args, char *why, size_t whyn)
{
    Node *from = args[0].u.node, *to = args[2].u.node;
    if (!from || !to) {
        snprintf(why, whyn, "a NULL node");
        return false;
    }
    int ff = route_end(from, args[1].u.s, false, why, whyn);
    int tf = ff < 0 ? -1 : route_end(to, args[3].u.s, true, why, whyn);
    if (tf < 0)
        return false;
    warn_direct(sn, add ? "it calls addRoute" : "it calls deleteRoute");
    World *w = world_of(sn);
    if (add && !world_add_route(w, from, ff, to, tf)) {
        snprintf(why, whyn, "%s (%s) and %s (%s) do not make a route", args[1].u.s,
                 value_type_name(from->type->fields[ff].type), args[3].u.s,
                 value_type_name(to->type->fields[tf].type));
        return false;
    }
    if (!add)
        world_delete_route(w, from, ff, to, tf); /* none there: nothing to do */
    return true;
}

/* 4.12.10.5: the world's top-level nodes become these; the old ones
 * leave (their Scripts shut down) once the cascade is over; 4.6.10 rule
 * 4 for the new world: its first Background, Fog, NavigationInfo and
 * Viewpoint get set_bind TRUE from the Script, when the call returns. */
static bool replace_world(ScriptNode *sn, const Value *nodes, char *why, size_t whyn)
{
    Node *first[BIND_KINDS] = { NULL };
    if (!world_replace_roots(world_of(sn), nodes, first)) {
        snprintf(why, whyn, "out of memory");
        return false;
    }
    for (int k = 0; k < BIND_KINDS; k++) {
        int field = first[k] ? node_type_field(first[k]->type, "set_bind") : -1;
        Value on = { .type = VT_SFBool, .u.b = true };
        if (field >= 0)
            add_write(sn, first[k], field, &on);
    }
    return true;
}

typedef struct {
    ScriptNode *sn;
    const char *what;
} LoadWarn;

static void load_warning(void *user, const char *url, const char *why)
{
    LoadWarn *lw = user;
    script_warning(lw->sn->host, lw->sn, "%s: '%s': %s", lw->what, url, why);
}

/* The first of urls that reads as a world (4.5.2), its nodes joining
 * this one, their roots to *roots; 1 when one did, 0 when none did (a
 * warning for each, from `what`), -1 when out of memory. */
static int load_world(ScriptNode *sn, const char *what, const Value *urls, Value *roots, char **url)
{
    LoadWarn lw = { sn, what };
    return world_load_urls(world_of(sn), sn->host->opt.loader, sn->base_url, urls, roots, url, NULL, load_warning, &lw);
}

/* 4.12.10.9: the nodes go to the named MFNode eventIn when the call
 * returns; nothing loaded, no event (the warnings say why). */
static bool create_from_url(ScriptNode *sn, Value *args, char *why, size_t whyn)
{
    Node *to = args[1].u.node;
    ValueType type;
    int field = to ? node_field(sn, to, args[2].u.s, true, &type) : -1;
    if (field < 0 || type != VT_MFNode) {
        snprintf(why, whyn, "%s has no MFNode eventIn '%s'", to ? to->type->name : "NULL", args[2].u.s);
        return false;
    }
    Value roots;
    int got = load_world(sn, "createVrmlFromURL", &args[0], &roots, NULL);
    if (got < 0) {
        snprintf(why, whyn, "out of memory");
        return false;
    }
    if (got) {
        add_write(sn, to, field, &roots);
        value_free(&roots);
    }
    return true;
}

/* 4.12.10.6: "#Name" binds that Viewpoint (as an Anchor does); another
 * URL's world replaces this one (as replaceWorld does). */
static bool load_url(ScriptNode *sn, Value *args, char *why, size_t whyn)
{
    World *w = world_of(sn);
    char *const *urls = args[0].u.mf.data;
    for (size_t k = 0; k < args[0].u.mf.count; k++) {
        if (urls[k][0] != '#')
            continue;
        Node *vp = world_find(w, urls[k] + 1);
        if (vp && vp->type->standard == STANDARD_Viewpoint) {
            Value t = { .type = VT_SFBool, .u.b = true };
            add_write(sn, vp, F_Viewpoint_set_bind, &t);
            world_request_jump(w, vp); /* 6.53: as if its jump were TRUE */
            return true;
        }
    }
    Value roots;
    char *url = NULL;
    int got = load_world(sn, "loadURL", &args[0], &roots, &url);
    if (got < 0) {
        snprintf(why, whyn, "out of memory");
        return false;
    }
    bool ok = !got || replace_world(sn, &roots, why, whyn);
    if (got) {
        value_free(&roots);
        free(sn->host->world_url); /* getWorldURL() from now on */
        sn->host->world_url = url;
    }
    return ok;
}

static bool browser(void *user, JsBrowserCall call, Value *args, Value *result, char *why, size_t whyn)
{
    ScriptNode *sn = user;
    ScriptHost *h = sn->host;
    World *w = h->world;
    switch (call) {
    case JS_GET_NAME: return set_string(result, BROWSER_NAME);
    case JS_GET_VERSION: return set_string(result, BROWSER_VERSION);
    case JS_GET_CURRENT_SPEED: {
        /* 4.12.10.2: the bound NavigationInfo's speed (1, its default,
         * when none is bound) */
        Node *nav = world_bound(w, BIND_NAVIGATION);
        result->u.f = nav ? nav->values[F_NavigationInfo_speed].u.f : 1.0f;
        return true;
    }
    case JS_GET_CURRENT_FRAME_RATE: result->u.f = (float)h->opt.frame_rate; return true;
    case JS_GET_WORLD_URL:
        return set_string(result, h->world_url ? h->world_url : world_scene(w)->url ? world_scene(w)->url : "");
    case JS_REPLACE_WORLD: return replace_world(sn, &args[0], why, whyn);
    case JS_CREATE_VRML_FROM_STRING:
        value_free(result);
        return script_create_vrml(sn, "createVrmlFromString", args[0].u.s, strlen(args[0].u.s), result, why,
                                  whyn);
    case JS_CREATE_VRML_FROM_URL: return create_from_url(sn, args, why, whyn);
    case JS_ADD_ROUTE: return routes(sn, true, args, why, whyn);
    case JS_DELETE_ROUTE: return routes(sn, false, args, why, whyn);
    case JS_LOAD_URL: return load_url(sn, args, why, whyn);
    case JS_SET_DESCRIPTION:
        free(h->description);
        h->description = str_dup(args[0].u.s);
        return true;
    case JS_CREATE_NODE: {
        Value roots;
        if (!script_create_vrml(sn, "new SFNode", args[0].u.s, strlen(args[0].u.s), &roots, why, whyn))
            return false;
        bool one = roots.u.mf.count == 1;
        if (one)
            result->u.node = ((Node **)roots.u.mf.data)[0];
        else
            snprintf(why, whyn, "new SFNode: the text has %zu nodes, not one", roots.u.mf.count);
        value_free(&roots);
        return one;
    }
    default: return false;
    }
}

const JsHooks script_hooks = {
    .node_field = node_field,
    .node_read = node_read,
    .node_write = node_write,
    .node_of = node_of,
    .handle_of = handle_of,
    .node_text = node_text,
    .browser = browser,
    .print = print_line,
};
