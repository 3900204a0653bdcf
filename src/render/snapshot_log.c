/* The snapshot log's lines (snapshot_log.h). */
#define _POSIX_C_SOURCE 200809L /* strtok_r */
#include "snapshot_log.h"

#include "../core/alloc.h"
#include "../core/number_text.h"
#include "../core/value_print.h"
#include "light_params.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void snapshot_log_init(SnapshotLog *log, FILE *out) { *log = (SnapshotLog){ .out = out }; }

bool snapshot_log_set_fields(SnapshotLog *log, char *spec)
{
    size_t n = 1;
    for (const char *p = spec; *p; p++)
        n += *p == ',';
    char **names = calloc(n + 1, sizeof *names);
    if (!names)
        return false;
    size_t k = 0;
    char *save = NULL;
    for (char *tok = strtok_r(spec, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (strcmp(tok, "changed") == 0)
            log->changed_only = true;
        else
            names[k++] = tok;
    }
    free(log->fields);
    log->fields = NULL;
    if (k == 0 && log->changed_only) /* `changed` alone: every field */
        free(names);
    else
        log->fields = names;
    return true;
}

void snapshot_log_free(SnapshotLog *log)
{
    free(log->fields);
    text_free(&log->line);
    text_free(&log->value);
    for (int k = 0; k < 2; k++) {
        text_free(&log->texts[k]);
        free(log->logged[k]);
    }
    *log = (SnapshotLog){ 0 };
}

static void json_number(TextBuffer *out, double v)
{
    if (isfinite(v))
        text_g6(out, v);
    else
        text_puts(out, "null"); /* JSON has no inf or NaN */
}

static void json_vec3(TextBuffer *out, const double *v)
{
    text_putc(out, '[');
    for (int k = 0; k < 3; k++) {
        if (k)
            text_putc(out, ',');
        json_number(out, v[k]);
    }
    text_putc(out, ']');
}

/* One light as it lit the frame: world-space location and direction. */
static void json_light(TextBuffer *out, const char *label, const char *type, const Light *l)
{
    text_puts(out, "{\"label\":");
    value_format_string(out, label, VALUE_JSON);
    text_printf(out, ",\"type\":\"%s\",\"on\":%s,\"intensity\":", type, l->on ? "true" : "false");
    json_number(out, l->intensity);
    text_puts(out, ",\"ambientIntensity\":");
    json_number(out, l->ambient_intensity);
    text_puts(out, ",\"color\":");
    json_vec3(out, l->color);
    if (l->kind != LIGHT_DIRECTIONAL) {
        text_puts(out, ",\"location\":");
        json_vec3(out, l->location);
    }
    if (l->kind != LIGHT_POINT) {
        text_puts(out, ",\"direction\":");
        json_vec3(out, l->direction);
    }
    if (l->kind != LIGHT_DIRECTIONAL) {
        text_puts(out, ",\"radius\":");
        json_number(out, l->radius);
        text_puts(out, ",\"attenuation\":");
        json_vec3(out, l->attenuation);
    }
    if (l->kind == LIGHT_SPOT) {
        text_puts(out, ",\"beamWidth\":");
        json_number(out, l->beam_width);
        text_puts(out, ",\"cutOffAngle\":");
        json_number(out, l->cut_off_angle);
    }
    text_putc(out, '}');
}

/* Whether "label.name" is listed (name NULL: any field of label's). */
static bool wanted(char *const *fields, const char *label, size_t label_len, const char *name)
{
    if (!fields)
        return true;
    for (; *fields; fields++)
        if (strncmp(*fields, label, label_len) == 0 && (*fields)[label_len] == '.' &&
            (!name || strcmp(*fields + label_len + 1, name) == 0))
            return true;
    return false;
}

static const char *label_of(void *w, const Node *n) { return world_label(w, n); }

/* changed_only: whether the field's text (log->value) differs from the
 * previous line's, keeping it for the next; *cursor walks the previous
 * line's fields, which are in the same (node id, field) order. */
static bool text_changed(SnapshotLog *log, size_t node_id, int field, size_t *cursor)
{
    int prev = log->previous, cur = 1 - prev;
    const LoggedField *old = log->logged[prev];
    size_t nold = log->nlogged[prev];
    while (*cursor < nold && (old[*cursor].node_id < node_id ||
                              (old[*cursor].node_id == node_id && old[*cursor].field < field)))
        (*cursor)++;
    bool changed = true;
    if (*cursor < nold && old[*cursor].node_id == node_id && old[*cursor].field == field) {
        const LoggedField *o = &old[*cursor];
        changed = o->len != log->value.len || memcmp(log->texts[prev].data + o->at, log->value.data, o->len) != 0;
    }
    if (!GROW(log->logged[cur], log->cap[cur], log->nlogged[cur] + 1, 1024)) {
        log->line.failed = true;
        return true;
    }
    log->logged[cur][log->nlogged[cur]++] = (LoggedField){ node_id, field, log->texts[cur].len, log->value.len };
    text_put(&log->texts[cur], log->value.data, log->value.len);
    return changed;
}

static void put_fields(SnapshotLog *log, World *w, const Scene *s)
{
    TextBuffer *out = &log->line;
    ValuePrinter printer = { VALUE_JSON, 0, label_of, w };
    int cur = 1 - log->previous;
    if (log->changed_only) {
        if (log->scene_serial != s->serial) /* another world: nothing was logged of it */
            log->nlogged[log->previous] = 0;
        log->scene_serial = s->serial;
        log->nlogged[cur] = 0;
        text_clear(&log->texts[cur]);
    }
    size_t cursor = 0;
    bool first = true;
    for (size_t k = 0; k < s->node_count; k++) {
        const Node *n = s->nodes[k];
        if (!n || n->is_template || !n->name)
            continue;
        const char *label = world_label(w, n);
        size_t label_len = strlen(label);
        if (!wanted(log->fields, label, label_len, NULL)) /* one test a node, not one a field */
            continue;
        for (int j = 0; j < n->type->field_count; j++) {
            const FieldDef *fd = &n->type->fields[j];
            if (fd->access != ACC_EXPOSED || !wanted(log->fields, label, label_len, fd->name))
                continue;
            if (log->changed_only) {
                text_clear(&log->value);
                value_format(&log->value, &n->values[j], &printer);
                if (log->value.failed)
                    out->failed = true;
                if (!text_changed(log, k, j, &cursor))
                    continue;
            }
            if (!first)
                text_putc(out, ',');
            first = false;
            text_putc(out, '"');
            value_format_escaped(out, label, VALUE_JSON);
            text_putc(out, '.');
            value_format_escaped(out, fd->name, VALUE_JSON);
            text_put(out, "\":", 2);
            if (log->changed_only)
                text_put(out, log->value.data, log->value.len);
            else
                value_format(out, &n->values[j], &printer);
        }
    }
    if (log->changed_only) {
        if (log->texts[cur].failed || log->value.failed)
            out->failed = true;
        if (out->failed) /* texts may be missing: the next line lists every field */
            log->nlogged[cur] = 0;
        log->previous = cur;
    }
}

bool snapshot_log_write(SnapshotLog *log, int index, double t, const char *image, const char *pixels_sha256,
                        World *w, const Scene *s, const Frame *f, bool headlight)
{
    TextBuffer *out = &log->line;
    text_clear(out);
    text_puts(out, "{\"index\":");
    text_int(out, index);
    text_puts(out, ",\"t\":");
    json_number(out, t);
    text_printf(out, ",\"image\":\"%s\",\"pixels_sha256\":\"%s\",\"lights\":[", image, pixels_sha256);
    bool first = true;
    Light l;
    if (headlight) {
        headlight_params(f, &l);
        json_light(out, "headlight", "DirectionalLight", &l);
        first = false;
    }
    for (size_t k = 0; k < f->nlights; k++) {
        if (!first)
            text_putc(out, ',');
        light_params(&f->lights[k], &l);
        json_light(out, world_label(w, f->lights[k].node), f->lights[k].node->type->name, &l);
        first = false;
    }
    text_puts(out, "],\"fields\":{");
    put_fields(log, w, s);
    text_put(out, "}}\n", 3);
    if (out->failed)
        return false;
    return fwrite(out->data, 1, out->len, log->out) == out->len && !ferror(log->out);
}
