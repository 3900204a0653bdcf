/* Helpers shared by the unit tests: parse text with the standard nodes. */
#ifndef VRML_TEST_UTIL_H
#define VRML_TEST_UTIL_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../src/core/parser.h"
#include "../src/nodes/catalog.h"

#include <stdio.h>
#include <string.h>

typedef struct {
    Registry reg;
    DiagList diags;
    Scene *scene;
} Parsed;

/* The standard catalogue, and no scene yet. */
static inline void parsed_init(Parsed *p)
{
    registry_init(&p->reg);
    diag_init(&p->diags);
    assert_true(catalog_register(&p->reg, &p->diags));
    p->scene = NULL;
}

/* size bytes in memory, named name (plain or gzip). */
static inline void parsed_bytes(Parsed *p, const char *name, const char *data, size_t size)
{
    parsed_init(p);
    p->scene = vrml_parse_memory(&p->reg, name, data, size, &p->diags);
}

/* Writes text to dir/name. */
static inline void write_file(const char *dir, const char *name, const char *text)
{
    char path[400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static inline void parsed_text(Parsed *p, const char *text) { parsed_bytes(p, "t.wrl", text, strlen(text)); }

/* The file at path. */
static inline void parsed_file(Parsed *p, const char *path)
{
    parsed_init(p);
    p->scene = vrml_parse_file(&p->reg, path, &p->diags);
}

static inline void parsed_free(Parsed *p)
{
    scene_free(p->scene);
    registry_free(&p->reg);
    diag_free(&p->diags);
}

/* The first diagnostic of the given severity, or NULL. */
static inline const Diag *first_diag(const Parsed *p, DiagSeverity sev)
{
    for (size_t k = 0; k < p->diags.count; k++)
        if (p->diags.items[k].severity == sev)
            return &p->diags.items[k];
    return NULL;
}

/* Asserts that parsing failed with an error at line whose message holds
 * the fragment. */
static inline void expect_error(const char *text, int line, const char *fragment)
{
    Parsed p;
    parsed_text(&p, text);
    const Diag *d = first_diag(&p, DIAG_ERROR);
    if (!d || d->line != line || !strstr(d->message, fragment)) {
        fprintf(stderr, "input:\n%s\nwanted error at line %d with '%s', got: %s:%d: %s\n", text, line,
                fragment, d ? "error" : "none", d ? d->line : 0, d ? d->message : "");
        diag_print(&p.diags, stderr);
    }
    assert_null(p.scene);
    assert_non_null(d);
    assert_int_equal(d->line, line);
    assert_non_null(strstr(d->message, fragment));
    parsed_free(&p);
}

/* The k-th top-level node statement. */
static inline Node *top_node(const Scene *s, size_t k)
{
    for (size_t i = 0; i < s->statements.count; i++)
        if (s->statements.items[i].kind == ST_NODE && k-- == 0)
            return s->statements.items[i].u.node;
    return NULL;
}

static inline const Value *field_of(const Node *n, const char *name)
{
    int k = node_type_field(n->type, name);
    assert_true(k >= 0);
    return &n->values[k];
}

#endif
