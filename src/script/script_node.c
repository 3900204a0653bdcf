/* The Script node's behaviour (6.40, 4.12, Annex C), with the rules the
 * spec leaves open fixed so that every run agrees (issue 9):
 *   - each eventIn calls the function of its name with (value, time);
 *   - an eventOut assigned (or changed in place) during a call is sent
 *     when it returns, once, with its last value, eventOuts in their
 *     declaration order, then the events sent straight to other nodes
 *     (directOutput) in the order they were assigned, all joining the
 *     cascade's queue;
 *   - an uncaught exception ends the call and nothing it assigned is sent;
 *   - initialize() at the first tick (scripting.c), or after the call that
 *     made the Script; shutdown() when it leaves or the run ends. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream, strncasecmp */
#include "script_internal.h"

#include "../core/alloc.h"
#include "../core/resource.h"
#include "../nodes/behaviours.h"
#include "../nodes/catalog.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#define SCRIPT_MAX_SOURCE (64u << 20) /* bytes of one .js file */

static bool push_listed(ScriptNode ***list, size_t *n, size_t *cap, ScriptNode *sn)
{
    if (!GROW(*list, *cap, *n + 1, 8))
        return false;
    (*list)[(*n)++] = sn;
    return true;
}

static void drop_listed(ScriptNode **list, size_t *n, const ScriptNode *sn)
{
    size_t kept = 0;
    for (size_t k = 0; k < *n; k++)
        if (list[k] != sn)
            list[kept++] = list[k];
    *n = kept;
}

/* ---- Loading: the url field (C.3, 4.5.5) ---- */

/* The code after "javascript:", "ecmascript:" or "vrmlscript:", or NULL. */

const char *script_inline_code(const char *url)
{
    static const char *const schemes[] = { "javascript:", "ecmascript:", "vrmlscript:" };
    while (isspace((unsigned char)*url))
        url++;
    for (size_t k = 0; k < sizeof schemes / sizeof *schemes; k++)
        if (strncasecmp(url, schemes[k], strlen(schemes[k])) == 0)
            return url + strlen(schemes[k]);
    return NULL;
}

/* A URL as a message quotes it: its first line, at most 60 bytes. */
static const char *quoted(const char *url, char *buf, size_t n)
{
    size_t len = strcspn(url, "\r\n");
    bool cut = url[len] != '\0' || len > 60;
    if (len > 60)
        len = 60;
    snprintf(buf, n, "%.*s%s", (int)len, url, cut ? "..." : "");
    return buf;
}

/* A "name:" protocol that is no way to fetch a file (4.5.5: a script
 * language's, such as castlescript:). */
bool script_other_language(const char *url)
{
    static const char *const fetched[] = { "file:", "http:", "https:", "ftp:", "data:" };
    size_t n = strspn(url, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789+-.");
    if (n < 2 || url[n] != ':')
        return false; /* a path (and "C:" stays one) */
    for (size_t k = 0; k < sizeof fetched / sizeof *fetched; k++)
        if (strncasecmp(url, fetched[k], n + 1) == 0)
            return false;
    return true;
}

/* A Java class URL (Annex B), which is skipped. */
bool script_is_java(const char *url)
{
    size_t n = strlen(url);
    return strncasecmp(url, "java:", 5) == 0 || (n >= 6 && strcasecmp(url + n - 6, ".class") == 0);
}

/* A loaded file's bytes (gzip'd ones inflated), NUL-terminated. */
char *script_read_resource(const Resource *r, size_t *size, char *why, size_t whyn)
{
    Source *src = source_open_resource(r, why, whyn);
    if (!src)
        return NULL;
    size_t n = 0, cap = 0;
    char *buf = NULL;
    bool failed = false;
    for (;;) {
        if (!GROW(buf, cap, n + 65536 + 1, 65536)) {
            snprintf(why, whyn, "out of memory");
            failed = true;
            break;
        }
        size_t got = source_read(src, buf + n, 65536, &failed);
        n += got;
        if (failed || got == 0)
            break;
        if (n > SCRIPT_MAX_SOURCE) {
            snprintf(why, whyn, "larger than %u MB", SCRIPT_MAX_SOURCE >> 20);
            failed = true;
            break;
        }
    }
    source_close(src);
    if (failed) {
        if (!*why)
            snprintf(why, whyn, "read error");
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    *size = n;
    return buf;
}

bool script_find_code(const Value *urls, const char *base, const Loader *loader, ScriptWarn warn, void *user,
                      char **code, size_t *size)
{
    char *const *u = urls->u.mf.data;
    char q[80], why[600];
    if (urls->u.mf.count == 0) {
        warn(user, "it has no url, so it does nothing");
        return false;
    }
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        const char *text = script_inline_code(u[k]);
        if (text) {
            *size = strlen(text);
            *code = str_dup(text);
            return *code != NULL;
        }
        char msg[800];
        if (script_is_java(u[k])) {
            snprintf(msg, sizeof msg, "Java is not supported: '%s' skipped", quoted(u[k], q, sizeof q));
            warn(user, msg);
            continue;
        }
        if (script_other_language(u[k])) {
            snprintf(msg, sizeof msg, "'%s': not a language this runtime runs (ECMAScript); skipped",
                     quoted(u[k], q, sizeof q));
            warn(user, msg);
            continue;
        }
        Resource r;
        *why = '\0';
        *code = NULL;
        if (loader_load(loader, base, u[k], &r, why, sizeof why)) {
            *code = script_read_resource(&r, size, why, sizeof why);
            resource_free(&r);
        }
        if (*code)
            return true;
        snprintf(msg, sizeof msg, "'%s': %s", quoted(u[k], q, sizeof q), why);
        warn(user, msg);
    }
    warn(user, "none of its URLs gave a script, so it does nothing");
    return false;
}

static void warn_script(void *user, const char *msg)
{
    ScriptNode *sn = user;
    script_warning(sn->host, sn, "%s", msg);
}

static uint64_t splitmix(uint64_t x)
{
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

static bool is_scalar(ValueType t)
{
    return t == VT_SFBool || t == VT_SFInt32 || t == VT_SFFloat || t == VT_SFTime || t == VT_SFString;
}

static void drop_writes(ScriptNode *sn)
{
    for (size_t k = 0; k < sn->nwrites; k++)
        value_free(&sn->writes[k].value);
    sn->nwrites = 0;
}

/* Runs the code's top level as a call of sn's own: Scripts it makes
 * (createVrmlFromString) wait for it to end. */
static bool compile(ScriptNode *sn, const char *code, size_t size, const char *name, JsError *err)
{
    ScriptHost *h = sn->host;
    ScriptNode *outer = h->calling;
    h->calling = sn;
    bool ok = js_script_compile(sn->js, code, size, name, err);
    js_script_clear_assigned(sn->js); /* its top level sends nothing */
    drop_writes(sn);
    h->calling = outer;
    return ok;
}

/* Its global environment, fields and eventOuts, then its code. */
void script_load(ScriptNode *sn)
{
    ScriptHost *h = sn->host;
    Node *n = sn->node;
    const NodeType *t = n->type;
    char *code = NULL;
    size_t size = 0;
    if (!script_find_code(&n->values[F_Script_url], sn->base_url, h->opt.loader, warn_script, sn, &code, &size))
        return;
    JsError err = { "", 0 };
    JsEngine *e = script_engine(h);
    if (!e) {
        script_error(h, sn, "load", "the script engine could not start (out of memory)", 0);
        free(code);
        return;
    }
    if (!(sn->js = js_script_new(e, &h->hooks, sn, &err))) {
        script_error(h, sn, "load", err.message, 0);
        free(code);
        return;
    }
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    js_script_seed(sn->js, splitmix(h->opt.real_time ? (uint64_t)ts.tv_nsec ^ (uint64_t)ts.tv_sec : sn->ordinal));
    bool ok = true;
    for (int k = t->standard_fields; ok && k < t->field_count; k++) {
        const FieldDef *f = &t->fields[k];
        /* what send_outputs reads unassigned: eventOuts changed in place,
         * node fields (the world must know what the Script holds) */
        bool watch = f->access == ACC_EVENTOUT ? !is_scalar(f->type) : f->type == VT_SFNode || f->type == VT_MFNode;
        if (f->access == ACC_FIELD || f->access == ACC_EVENTOUT)
            ok = (sn->slot[k] = js_script_declare(sn->js, f->name, f->type, &n->values[k], watch)) >= 0;
    }
    char name[300];
    snprintf(name, sizeof name, "Script %s", world_label(h->world, n));
    if (!ok) {
        script_error(h, sn, "load", "out of memory", 0);
    } else if (!compile(sn, code, size, name, &err)) {
        script_error(h, sn, "compile", err.message, err.line);
        ok = false;
    }
    free(code);
    if (!ok) {
        js_script_free(sn->js);
        sn->js = NULL;
        return;
    }
    sn->has_events_processed = js_script_has_function(sn->js, "eventsProcessed");
    sn->has_shutdown = js_script_has_function(sn->js, "shutdown");
}

/* ---- Calls ---- */



/* What the call assigned goes out: eventOuts in declaration order, then
 * the direct writes in assignment order (issue 9). Node fields are kept
 * on the node too, so the world knows what the Script holds. */
static void send_outputs(ScriptNode *sn)
{
    World *w = sn->host->world;
    Node *n = sn->node;
    const NodeType *t = n->type;
    for (int k = t->standard_fields; k < t->field_count; k++) {
        int slot = sn->slot[k];
        const FieldDef *f = &t->fields[k];
        if (slot < 0)
            continue;
        bool assigned = js_script_assigned(sn->js, slot);
        bool holds_nodes = f->type == VT_SFNode || f->type == VT_MFNode;
        if (f->access == ACC_EVENTOUT ? !assigned && is_scalar(f->type) : !assigned && !holds_nodes)
            continue;
        Value v;
        if (!js_script_slot(sn->js, slot, &v)) {
            script_error(sn->host, sn, f->name, "its value no longer converts to its type", 0);
            continue;
        }
        if (f->access == ACC_EVENTOUT && (assigned || !value_equal(&v, &n->values[k])))
            world_send_out(w, n, k, &v);
        else if (f->access == ACC_FIELD && !value_equal(&v, &n->values[k]))
            node_take_value(n, k, &v);
        value_free(&v);
    }
    for (size_t k = 0; k < sn->nwrites; k++)
        world_post(w, n, sn->writes[k].to, sn->writes[k].field, &sn->writes[k].value);
    drop_writes(sn);
}

/* An exception: the eventOuts it assigned or changed in place keep
 * their last sent value (else the next call would send the change). */
static void undo_outputs(ScriptNode *sn)
{
    const NodeType *t = sn->node->type;
    for (int k = t->standard_fields; k < t->field_count; k++) {
        const FieldDef *f = &t->fields[k];
        if (sn->slot[k] >= 0 && f->access == ACC_EVENTOUT &&
            (js_script_assigned(sn->js, sn->slot[k]) || !is_scalar(f->type)))
            js_script_set_slot(sn->js, sn->slot[k], &sn->node->values[k]);
    }
    drop_writes(sn);
}

typedef struct {
    ScriptNode *sn;
    const char *name;
    const Value *value;
} Call;

static void run_call(World *w, void *arg)
{
    Call *c = arg;
    ScriptNode *sn = c->sn;
    ScriptHost *h = sn->host;
    if (!sn->js)
        return;
    ScriptNode *outer = h->calling;
    h->calling = sn;
    js_script_clear_assigned(sn->js);
    JsError err = { "", 0 };
    JsStatus st = js_script_call(sn->js, c->name, c->value, world_now(w), &err);
    h->calling = outer;
    if (st == JS_FAILED) {
        script_error(h, sn, c->name, err.message, err.line);
        undo_outputs(sn);
    } else {
        send_outputs(sn);
    }
    if (!outer && !h->starting)
        script_start_waiting(h);
}

void script_run(ScriptNode *sn, const char *name, const Value *value)
{
    Call c = { sn, name, value };
    world_cascade(sn->host->world, run_call, &c);
}

/* One loop, not a recursion: a Script whose initialize() makes another
 * adds to the list this loop goes through. Bounded per timestamp, so a
 * Script that makes itself again stops with an error. */
void script_start_waiting(ScriptHost *h)
{
    h->starting = true;
    double now = world_now(h->world);
    if (now != h->made_at) {
        h->made_at = now;
        h->made_now = 0;
    }
    while (h->nwaiting) {
        ScriptNode *sn = h->waiting[0];
        memmove(h->waiting, h->waiting + 1, --h->nwaiting * sizeof *h->waiting);
        if (++h->made_now > SCRIPT_MAX_MADE) {
            if (h->made_now == SCRIPT_MAX_MADE + 1)
                script_error(h, sn, "load", "more than " SCRIPT_MAX_MADE_TEXT " Scripts made by Scripts in one "
                             "timestamp: the others do nothing", 0);
            continue;
        }
        script_load(sn);
        if (h->started) {
            sn->started = true;
            script_run(sn, "initialize", NULL);
        }
    }
    h->starting = false;
}

/* ---- The behaviour ---- */

static bool script_init(World *w, Node *n)
{
    ScriptHost *h = script_host(w);
    ScriptNode *sn = h ? calloc(1, sizeof *sn) : NULL;
    if (!sn)
        return false;
    sn->host = h;
    sn->node = n;
    sn->ordinal = ++h->created;
    sn->slot = malloc((size_t)(n->type->field_count ? n->type->field_count : 1) * sizeof *sn->slot);
    const char *url = scene_node_url(world_scene(w), n);
    sn->base_url = url ? str_dup(url) : NULL;
    if (!sn->slot || (url && !sn->base_url) || !push_listed(&h->scripts, &h->count, &h->cap, sn)) {
        free(sn->slot);
        free(sn->base_url);
        free(sn);
        return false;
    }
    for (int k = 0; k < n->type->field_count; k++)
        sn->slot[k] = -1;
    world_set_state(w, n, sn);
    if (h->calling) { /* made by a call: it starts when the call is over */
        if (!push_listed(&h->waiting, &h->nwaiting, &h->waiting_cap, sn))
            script_error(h, sn, "load", "out of memory", 0);
        return true;
    }
    if (h->started) { /* made while the world runs; else at its start */
        script_load(sn);
        sn->started = true;
        script_run(sn, "initialize", NULL);
    }
    return true;
}

static bool script_event_in(World *w, Node *n, int field, const Value *v)
{
    ScriptNode *sn = world_state(w, n);
    if (!sn || field < n->type->standard_fields)
        return false; /* url: the generic exposedField */
    if (sn->shut_down || !sn->js)
        return true;
    uint32_t cascade = world_cascade_number(w);
    if (sn->has_events_processed && sn->ep_cascade != cascade) {
        sn->ep_cascade = cascade;
        push_listed(&sn->host->listed, &sn->host->nlisted, &sn->host->listed_cap, sn);
    }
    script_run(sn, n->type->fields[field].name, v);
    return true;
}

static void script_destroy(World *w, Node *n)
{
    ScriptNode *sn = world_state(w, n);
    if (!sn)
        return;
    ScriptHost *h = sn->host;
    drop_listed(h->scripts, &h->count, sn);
    drop_listed(h->listed, &h->nlisted, sn);
    drop_listed(h->waiting, &h->nwaiting, sn);
    js_script_free(sn->js);
    drop_writes(sn);
    free(sn->writes);
    free(sn->slot);
    free(sn->base_url);
    free(sn);
    world_set_state(w, n, NULL);
}

const NodeBehaviour script_behaviour = {
    .init = script_init,
    .destroy = script_destroy,
    .event_in = script_event_in,
};
