#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* The public API's worlds (include/vrml/vrml.h): a world read and run as
 * `vrml trace` reads and runs it (src/app/trace_cmd.c), its trace lines
 * handed to a callback. */
#include "vrml_internal.h"

#include "../core/alloc.h"
#include "../core/parser.h"
#include "../core/value_print.h"
#include "../events/timeline.h"
#include "../nodes/catalog.h"
#include "../nodes/inline.h"
#include "../nodes/interaction.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *vrml_version(void) { return VRML_VERSION_STRING; }

void vrml_free(void *p) { free(p); }

/* A malloc'd message for *error (when error is not NULL). */
static void set_error(char **error, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void set_error(char **error, const char *fmt, ...)
{
    if (!error)
        return;
    va_list ap;
    va_start(ap, fmt);
    char buf[2048];
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    *error = str_dup(buf);
}

/* The diagnostics of d as text, a line each ("" when none); malloc'd. */
static char *diags_text(const DiagList *d, DiagSeverity at_least)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    for (size_t k = 0; k < d->count; k++)
        if (d->items[k].severity >= at_least)
            diag_print_one(&d->items[k], f);
    fclose(f);
    if (buf && size && buf[size - 1] == '\n')
        buf[size - 1] = '\0';
    return buf;
}

static void world_free_parts(vrml_world *w)
{
    world_free(w->w);
    scene_free(w->scene);
    if (w->trace)
        fclose(w->trace);
    free(w->trace_text);
    if (w->messages)
        fclose(w->messages);
    free(w->messages_text);
    if (w->have_loader)
        url_loader_free(&w->loader);
    registry_free(&w->reg);
    diag_free(&w->warnings);
}

vrml_world *vrml_world_open(const char *file_or_url, char **error)
{
    if (error)
        *error = NULL;
    if (!file_or_url) {
        set_error(error, "(world): error: no file or URL given");
        return NULL;
    }
    vrml_world *w = calloc(1, sizeof *w);
    if (!w) {
        set_error(error, "%s: error: out of memory", file_or_url);
        return NULL;
    }
    registry_init(&w->reg);
    diag_init(&w->warnings);
    w->last = -1;
    w->width = VRML_VIEW_DEFAULT_WIDTH;
    w->height = VRML_VIEW_DEFAULT_HEIGHT;
    DiagList d;
    diag_init(&d);
    UrlOptions net;
    url_options_default(&net);
    bool ok = catalog_register(&w->reg, &d) && (w->have_loader = url_loader_init(&w->loader, &net));
    ParseOptions po = { .loader = &w->loader.loader };
    if (ok)
        w->scene = vrml_parse_argument(&w->reg, file_or_url, &po, &d);
    if (!w->scene) {
        char *text = diags_text(&d, DIAG_ERROR);
        if (error)
            *error = text && text[0] ? text : str_dup("out of memory");
        if (!error || (text && !text[0]))
            free(text);
        diag_free(&d);
        world_free_parts(w);
        free(w);
        return NULL;
    }
    for (size_t k = 0; k < d.count; k++) /* the parse's warnings */
        diag_add(&w->warnings, d.items[k].severity, d.items[k].file, d.items[k].line, d.items[k].col, "%s",
                 d.items[k].message);
    diag_free(&d);
    sim_clock_init(&w->clock, 0.0);
    w->w = world_new(w->scene, &w->clock.base);
    ScriptOptions script;
    script_options_default(&script);
    script.loader = &w->loader.loader;
    /* what Scripts say (print, their errors) is the world's to give */
    w->messages = open_memstream(&w->messages_text, &w->messages_size);
    script.messages = w->messages;
    w->trace = open_memstream(&w->trace_text, &w->trace_size);
    if (!w->w || !w->trace || !w->messages || !scripting_configure(w->w, &script) ||
        !interaction_attach(w->w, VRML_VIEW_DEFAULT_WIDTH, VRML_VIEW_DEFAULT_HEIGHT)) {
        set_error(error, "%s: error: out of memory", file_or_url);
        world_free_parts(w);
        free(w);
        return NULL;
    }
    world_report_to(w->w, &w->warnings);
    world_set_loader(w->w, &w->loader.loader);
    inline_load_all(w->w);
    if (!inline_attach(w->w))
        diag_add(&w->warnings, DIAG_WARNING, w->scene->url, 0, 0,
                 "out of memory: Inlines made while the world runs are not read");
    world_set_trace(w->w, w->trace);
    return w;
}

static void deliver(vrml_world *w);

void vrml_world_close(vrml_world *w)
{
    if (!w)
        return;
    if (w->last >= 0) {
        world_end(w->w); /* Scripts' shutdown(), at the last tick's time */
        deliver(w);      /* its events, as trace prints them */
    }
    world_free_parts(w);
    free(w);
}

/* The trace lines written since the last call, to the callback. */
static void deliver(vrml_world *w)
{
    if (fflush(w->trace) != 0 || !w->trace_size)
        return;
    char *line = w->trace_text;
    char *end = w->trace_text + w->trace_size;
    /* the callback may stop the calls (vrml_world_on_event NULL) */
    while (line < end && w->on_event) {
        char *nl = memchr(line, '\n', (size_t)(end - line));
        if (nl)
            *nl = '\0';
        w->on_event(w->user, line);
        line = nl ? nl + 1 : end;
    }
    rewind(w->trace); /* the stream's next lines overwrite these */
    fflush(w->trace);
}

int vrml_world_advance(vrml_world *w, double t)
{
    if (!w || !isfinite(t) || (w->last >= 0 && !(t > w->last)) || (w->last < 0 && t < 0))
        return -1;
    w->last = t;
    sim_clock_set(&w->clock, t);
    world_tick(w->w);
    deliver(w);
    return 0;
}

double vrml_world_time(const vrml_world *w) { return w ? w->last : -1; }

int vrml_world_send(vrml_world *w, const char *node_field, const char *value, char **error)
{
    if (error)
        *error = NULL;
    if (!w || !node_field || !value) {
        set_error(error, "(world): error: no world, field or value given");
        return -1;
    }
    Node *node;
    int field;
    Value v;
    char why[1024];
    if (!timeline_event(w->w, node_field, value, &node, &field, &v, why, sizeof why)) {
        set_error(error, "%s: error: %s", w->scene->url, why);
        value_free(&v);
        return -1;
    }
    /* for the next tick: its time is not known yet, so the last one's */
    bool ok = world_send(w->w, node, field, &v, w->last >= 0 ? w->last : 0);
    value_free(&v);
    if (!ok) {
        set_error(error, "%s: error: out of memory", w->scene->url);
        return -1;
    }
    return 0;
}

static const char *label_of(void *w, const Node *n) { return world_label(w, n); }

char *vrml_world_get(vrml_world *w, const char *node_field)
{
    const char *dot = w && node_field ? strchr(node_field, '.') : NULL;
    if (!dot || dot == node_field || (size_t)(dot - node_field) >= 512)
        return NULL;
    char label[512];
    memcpy(label, node_field, (size_t)(dot - node_field));
    label[dot - node_field] = '\0';
    Node *n = world_find(w->w, label);
    if (!n)
        return NULL;
    /* a field by its name, an exposedField by its _changed name too */
    int field = node_type_field(n->type, dot + 1);
    Access acc;
    if (field < 0)
        field = node_type_event(n->type, dot + 1, false, &acc);
    if (field < 0 || n->type->fields[field].access == ACC_EVENTIN)
        return NULL;
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    value_print(f, &n->values[field], &(ValuePrinter){ VALUE_TRACE, 0, label_of, w->w });
    fclose(f);
    return buf;
}

void vrml_world_on_event(vrml_world *w, void (*fn)(void *user, const char *line), void *user)
{
    if (!w)
        return;
    w->on_event = fn;
    w->user = user;
}

char *vrml_world_warnings(vrml_world *w)
{
    if (!w)
        return NULL;
    fflush(w->messages);
    size_t said = w->messages_size;
    if (w->warnings.count == 0 && said == 0)
        return NULL;
    char *text = diags_text(&w->warnings, DIAG_WARNING);
    diag_free(&w->warnings);
    diag_init(&w->warnings);
    if (said) { /* then the Scripts' lines */
        size_t have = text ? strlen(text) : 0;
        char *all = realloc(text, have + said + 2);
        if (!all)
            return text;
        text = all;
        if (have)
            text[have++] = '\n';
        memcpy(text + have, w->messages_text, said);
        have += said;
        if (text[have - 1] == '\n')
            have--;
        text[have] = '\0';
        rewind(w->messages);
        fflush(w->messages);
    }
    return text;
}

int vrml_world_set_size(vrml_world *w, int width, int height)
{
    if (!w || width < 1 || height < 1 || width > 8192 || height > 8192)
        return -1;
    interaction_resize(w->w, width, height);
    w->width = width;
    w->height = height;
    return 0;
}
