#define _POSIX_C_SOURCE 200809L /* getline */
/* Timeline files. See timeline.h. */
#include "timeline.h"
#include "../core/alloc.h"

#include "../core/parser.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void timeline_free(Timeline *t)
{
    for (size_t k = 0; k < t->count; k++)
        value_free(&t->items[k].value);
    free(t->items);
    t->items = NULL;
    t->count = 0;
}

static char *skip_space(char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\r')
        p++;
    return p;
}

/* SFNode / MFNode values name nodes by label: NULL, A, or [ A B ]. */
static bool parse_nodes(World *w, char *text, ValueType type, Value *out, char *err, size_t n)
{
    value_init(out, type);
    char *p = text;
    bool list = *p == '[';
    if (list)
        p++;
    size_t count = 0, cap = 0;
    Node **nodes = NULL;
    for (;;) {
        p = skip_space(p);
        while (*p == ',')
            p = skip_space(p + 1);
        if (*p == '\0' || (list && *p == ']'))
            break;
        char *end = p;
        while (*end && *end != ' ' && *end != '\t' && *end != ',' && *end != ']' && *end != '\r')
            end++;
        char saved = *end;
        *end = '\0';
        Node *node = NULL;
        if (strcmp(p, "NULL") != 0 && !(node = world_find(w, p))) {
            snprintf(err, n, "unknown node '%s'", p);
            free(nodes);
            return false;
        }
        *end = saved;
        if (type == VT_SFNode) {
            out->u.node = node;
            p = skip_space(end);
            if (*p) {
                snprintf(err, n, "an SFNode value is one node name or NULL");
                return false;
            }
            return true;
        }
        if (!node) {
            snprintf(err, n, "NULL is not allowed in an MFNode value");
            free(nodes);
            return false;
        }
        if (!GROW(nodes, cap, count + 1, 4)) {
            free(nodes);
            snprintf(err, n, "out of memory");
            return false;
        }
        nodes[count++] = node;
        p = end;
    }
    if (list && *p != ']') {
        free(nodes);
        snprintf(err, n, "expected ']'");
        return false;
    }
    out->u.mf.count = count;
    out->u.mf.data = nodes;
    return true;
}

static bool parse_line(World *w, char *line, TimelineEntry *e, char *err, size_t n)
{
    char *p = skip_space(line), *end;
    errno = 0;
    e->t = strtod(p, &end);
    if (end == p || errno || !isfinite(e->t) || (*end != ' ' && *end != '\t')) {
        snprintf(err, n, "expected a time at the start of the line");
        return false;
    }
    p = skip_space(end);
    if (strncmp(p, "snap", 4) == 0 && *skip_space(p + 4) == '\0') {
        e->snap = true;
        return true;
    }
    if (strncmp(p, "set", 3) != 0 || (p[3] != ' ' && p[3] != '\t')) {
        e->input = true; /* pointer, press, ...: or an error that names them */
        return input_parse(p, &e->in, err, n);
    }
    p = skip_space(p + 3);
    char *end_name = p;
    while (*end_name && *end_name != ' ' && *end_name != '\t')
        end_name++;
    char saved = *end_name;
    *end_name = '\0';
    bool ok = timeline_event(w, p, skip_space(end_name + (saved ? 1 : 0)), &e->node, &e->field, &e->value, err, n);
    *end_name = saved;
    return ok;
}

bool timeline_event(World *w, const char *node_field, const char *value_text, Node **node_out, int *field_out,
                    Value *value, char *err, size_t n)
{
    value_init(value, VT_SFBool);
    const char *dot = strchr(node_field, '.');
    if (!dot || dot == node_field || !dot[1]) {
        snprintf(err, n, "expected NODE.FIELD, found '%s'", node_field);
        return false;
    }
    char label[512];
    if ((size_t)(dot - node_field) >= sizeof label) {
        snprintf(err, n, "unknown node '%.*s...'", 40, node_field);
        return false;
    }
    memcpy(label, node_field, (size_t)(dot - node_field));
    label[dot - node_field] = '\0';
    Node *node = world_find(w, label);
    if (!node) {
        snprintf(err, n, "unknown node '%s'", label);
        return false;
    }
    Access acc;
    int field = node_type_event(node->type, dot + 1, true, &acc);
    if (field < 0 || (acc != ACC_EVENTIN && acc != ACC_EXPOSED)) {
        snprintf(err, n, "%s (%s) has no eventIn '%s'", label, node->type->name, dot + 1);
        return false;
    }
    ValueType type = node->type->fields[field].type;
    *node_out = node;
    *field_out = field;
    char *text = str_dup(value_text);
    if (!text) {
        snprintf(err, n, "out of memory");
        return false;
    }
    bool ok;
    if (type == VT_SFNode || type == VT_MFNode) {
        ok = parse_nodes(w, skip_space(text), type, value, err, n);
    } else {
        DiagList d;
        diag_init(&d);
        ok = vrml_parse_value_text(text, type, value, &d);
        if (!ok)
            snprintf(err, n, "expected %s value for %s.%s: %s", value_type_name(type), label, dot + 1,
                     d.count ? d.items[0].message : "bad value");
        diag_free(&d);
    }
    free(text);
    return ok;
}

bool timeline_load(const char *path, World *w, Timeline *out, DiagList *diags)
{
    out->items = NULL;
    out->count = 0;
    FILE *f = fopen(path, "r");
    if (!f) {
        diag_add(diags, DIAG_ERROR, path, 0, 0, "cannot open the timeline: %s", strerror(errno));
        return false;
    }
    char *line = NULL;
    size_t cap = 0, items_cap = 0;
    ssize_t len;
    int lineno = 0;
    bool ok = true;
    while (ok && (len = getline(&line, &cap, f)) >= 0) {
        lineno++;
        /* '#' starts a comment at the start of a line or after white
         * space; inside a word it belongs to a label (Shape#3) */
        bool quoted = false;
        for (char *h = line; *h; h++) {
            if (*h == '\\' && quoted && h[1])
                h++; /* \" and \\ inside a string */
            else if (*h == '"')
                quoted = !quoted;
            else if (*h == '#' && !quoted && (h == line || h[-1] == ' ' || h[-1] == '\t')) {
                *h = '\0';
                break;
            }
        }
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = '\0';
        if (*skip_space(line) == '\0')
            continue;
        TimelineEntry e = { .line = lineno };
        value_init(&e.value, VT_SFBool);
        char err[512];
        if (!parse_line(w, line, &e, err, sizeof err)) {
            diag_add(diags, DIAG_ERROR, path, lineno, 0, "%s", err);
            value_free(&e.value);
            ok = false;
            break;
        }
        if (out->count && e.t < out->items[out->count - 1].t) {
            diag_add(diags, DIAG_ERROR, path, lineno, 0, "time %g goes backwards (the line before is at %g)",
                     e.t, out->items[out->count - 1].t);
            value_free(&e.value);
            ok = false;
            break;
        }
        if (!GROW(out->items, items_cap, out->count + 1, 16)) {
            value_free(&e.value);
            ok = false;
            break;
        }
        out->items[out->count++] = e;
    }
    free(line);
    fclose(f);
    if (!ok)
        timeline_free(out);
    return ok;
}
