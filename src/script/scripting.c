/* The host of a world's Scripts: options, the engine they share, and the
 * three places the event model calls them (4.12.3, 4.12.4): initialize()
 * at the first tick, eventsProcessed() when a cascade's queue is empty,
 * shutdown() when the run ends or a Script leaves the world. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream, strncasecmp */
#include "script_internal.h"

#include "../core/alloc.h"
#include "../core/resource.h"
#include "../nodes/catalog.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>

void script_options_default(ScriptOptions *o)
{
    *o = (ScriptOptions){ .timeout = SCRIPT_DEFAULT_TIMEOUT,
                          .memory = (size_t)SCRIPT_DEFAULT_MEMORY_MB << 20,
                          .messages = stderr };
}

static double now_ms(void *user)
{
    ScriptHost *h = user;
    if (h->opt.real_time) {
        struct timeval tv;
        gettimeofday(&tv, NULL);
        return (double)tv.tv_sec * 1000.0 + tv.tv_usec / 1000.0;
    }
    return world_now(h->world) * 1000.0; /* the simulated clock */
}

/* 4.12.3: initialize() of every Script, in creation (file) order, each
 * its own cascade at the start time. */
static void host_start(World *w, void *data)
{
    (void)w;
    ScriptHost *h = data;
    h->started = true;
    size_t n = h->count; /* Scripts initialize() makes start after it */
    for (size_t k = 0; k < n; k++)
        script_load(h->scripts[k]);
    for (size_t k = 0; k < n && k < h->count; k++) {
        ScriptNode *sn = h->scripts[k];
        if (!sn->started) {
            sn->started = true;
            script_run(sn, "initialize", NULL);
        }
    }
}

/* 4.12.4: every Script that received an event in this cascade and has
 * not run eventsProcessed in it runs it, in the order they first
 * received one. */
static bool host_cascade_end(World *w, void *data)
{
    (void)w;
    ScriptHost *h = data;
    if (!h->nlisted)
        return false;
    size_t n = h->nlisted;
    ScriptNode **due = malloc(n * sizeof *due);
    if (!due)
        return false;
    memcpy(due, h->listed, n * sizeof *due);
    h->nlisted = 0;
    for (size_t k = 0; k < n; k++)
        if (!due[k]->shut_down)
            script_run(due[k], "eventsProcessed", NULL);
    free(due);
    return true;
}

static void shut_down(ScriptNode *sn)
{
    if (sn->shut_down)
        return;
    sn->shut_down = true;
    if (sn->started && sn->has_shutdown)
        script_run(sn, "shutdown", NULL);
}

/* The run ends: shutdown() of each Script, in creation order. */
static void host_end(World *w, void *data)
{
    (void)w;
    ScriptHost *h = data;
    for (size_t k = 0; k < h->count; k++)
        shut_down(h->scripts[k]);
}

static void host_leaving(World *w, void *data, const bool *gone, size_t count)
{
    (void)w;
    ScriptHost *h = data;
    for (size_t k = 0; k < h->count; k++) {
        ScriptNode *sn = h->scripts[k];
        if (sn->node->id < count && gone[sn->node->id])
            shut_down(sn);
    }
}

/* The scripts' cached SFNode objects of nodes that go (their numbers
 * are never reused: a script still holding one finds it gone). */
static void host_released(World *w, void *data, const bool *gone, size_t count)
{
    (void)w;
    ScriptHost *h = data;
    if (h->engine)
        js_engine_forget_nodes(h->engine, gone, count);
}

static void host_free(void *data)
{
    ScriptHost *h = data;
    /* the Scripts' own state went with their nodes (destroy) */
    js_engine_free(h->engine);
    free(h->scripts);
    free(h->listed);
    free(h->waiting);
    free(h->description);
    free(h->world_url);
    name_map_free(&h->reported);
    free(h);
}

static const WorldExtension host_ops = {
    .start = host_start,
    .cascade_end = host_cascade_end,
    .end = host_end,
    .leaving = host_leaving,
    .released = host_released,
    .free = host_free,
};

ScriptHost *script_host(World *w)
{
    ScriptHost *h = world_extension(w, &host_ops);
    if (h)
        return h;
    if (!(h = calloc(1, sizeof *h)))
        return NULL;
    h->world = w;
    script_options_default(&h->opt);
    h->hooks = script_hooks;
    name_map_init(&h->reported);
    world_extend(w, &host_ops, h);
    return h;
}

JsEngine *script_engine(ScriptHost *h)
{
    if (!h->engine) {
        JsLimits limits = { h->opt.timeout, h->opt.memory, now_ms, h };
        h->engine = js_engine_new(&limits);
    }
    return h->engine;
}

bool scripting_configure(World *w, const ScriptOptions *o)
{
    ScriptHost *h = script_host(w);
    if (!h)
        return false;
    h->opt = *o;
    if (!h->opt.messages)
        h->opt.messages = stderr;
    if (h->engine)
        js_engine_set_limits(h->engine, o->timeout, o->memory);
    return true;
}

size_t scripting_memory(const World *w)
{
    ScriptHost *h = world_extension(w, &host_ops);
    return h && h->engine ? js_engine_memory(h->engine) : 0;
}

/* Once per distinct line. */
static void say(ScriptHost *h, const char *line)
{
    if (name_map_get(&h->reported, line))
        return;
    name_map_put(&h->reported, line, (void *)1);
    fprintf(h->opt.messages, "%s\n", line);
    fflush(h->opt.messages);
}

void script_error(ScriptHost *h, ScriptNode *sn, const char *function, const char *message, int line)
{
    char text[1200], where[40] = "";
    if (line > 0)
        snprintf(where, sizeof where, " (script line %d)", line);
    snprintf(text, sizeof text, "%s:%d:%d: error: Script %s: %s: %s%s", sn->base_url ? sn->base_url : "-",
             sn->node->line, sn->node->col, world_label(h->world, sn->node), function, message, where);
    say(h, text);
}

void script_warning(ScriptHost *h, ScriptNode *sn, const char *fmt, ...)
{
    char msg[900], text[1200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    snprintf(text, sizeof text, "%s:%d:%d: warning: Script %s: %s", sn->base_url ? sn->base_url : "-",
             sn->node->line, sn->node->col, world_label(h->world, sn->node), msg);
    say(h, text);
}

typedef struct {
    const Scene *scene;
    const Node *node;
    DiagList *diags;
} CheckWarn;

static void warn_check(void *user, const char *msg)
{
    CheckWarn *c = user;
    const Node *n = c->node;
    diag_add(c->diags, DIAG_WARNING, scene_node_url(c->scene, n), n->line, n->col, "Script %s: %s",
             n->name ? n->name : "Script", msg);
}

void scripting_check(const Scene *s, const Loader *loader, DiagList *diags)
{
    JsEngine *e = NULL;
    for (size_t k = 0; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        if (!n || n->is_template || !n->type->is_script)
            continue;
        if (!e) {
            JsLimits limits = { SCRIPT_DEFAULT_TIMEOUT, (size_t)SCRIPT_DEFAULT_MEMORY_MB << 20, NULL, NULL };
            if (!(e = js_engine_new(&limits))) {
                diag_add(diags, DIAG_WARNING, s->url, 0, 0, "the script engine could not start: Scripts not checked");
                return;
            }
        }
        /* the code its run would use, compiled, not run */
        CheckWarn c = { s, n, diags };
        char *code = NULL;
        size_t size = 0;
        if (!script_find_code(&n->values[F_Script_url], scene_node_url(s, n), loader, warn_check, &c, &code, &size))
            continue;
        JsError err = { "", 0 };
        if (!js_engine_check(e, code, size, n->name ? n->name : "Script", &err)) {
            char msg[600];
            snprintf(msg, sizeof msg, "compile: %s", err.message);
            if (err.line > 0)
                snprintf(msg + strlen(msg), sizeof msg - strlen(msg), " (script line %d)", err.line);
            warn_check(&c, msg);
        }
        free(code);
    }
    js_engine_free(e);
}
