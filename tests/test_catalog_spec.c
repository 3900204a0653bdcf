/* test_catalog_spec.c -- check src/nodes/catalog.def against the spec text.
 *
 * Usage: test_catalog_spec PATH/TO/nodesRef.md
 *
 * The catalog is expanded here with local NODE/FIELD/END_NODE macros into a
 * table of strings; the interface boxes are read from nodesRef.md with a
 * small parser of their own, so the two are compared independently:
 * every node's box exists, has the same number of members, and each
 * member's access, type, name and default agree, in order.
 *
 * Spec quirks the parser allows for:
 *  - Shape's box header is outside the code block, as "**Shape {**".
 *  - Background.groundColor is written "exposedfield"; access words are
 *    compared without regard to case.
 *  - Extrusion.crossSection's default runs over two lines; a default with
 *    an unclosed '[' is continued on the following lines.
 *  - Script's box ends its fixed members with a comment line
 *    ("# And any number of:") followed by templates for user
 *    declarations; a comment-only line ends a box's member list.
 *  - Defaults are compared as token sequences: whitespace is collapsed,
 *    '[', ']' and ',' are tokens of their own, a quoted string is one
 *    token, and the "# ..." range comment is dropped.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/core/node_kind.h"

/* ---- the catalog, as strings ------------------------------------------ */

enum { E_NODE, E_FIELD, E_END };

typedef struct {
    int kind;            /* E_NODE, E_FIELD or E_END */
    const char *a;       /* node name, or field access */
    const char *type;    /* field type */
    const char *name;    /* field name */
    const char *dflt;    /* field default text, or NULL */
    long mask;           /* node kinds (NODE) or allowed kinds (FIELD) */
} cat_entry;

#define NODE(n, k)                   { E_NODE, #n, NULL, NULL, NULL, (long)(k) },
#define FIELD(nd, acc, ty, nm, def, al)  { E_FIELD, #acc, #ty, #nm, def, (long)(al) },
#define END_NODE(n)                  { E_END, #n, NULL, NULL, NULL, 0 },
static const cat_entry catalog[] = {
#include "../src/nodes/catalog.def"
};
#undef NODE
#undef FIELD
#undef END_NODE

#define CATALOG_LEN (sizeof catalog / sizeof catalog[0])
#define EXPECTED_NODES 54

static const char *spec_path; /* argv[1], set in main */

/* ---- the spec file ------------------------------------------------------ */

typedef struct {
    char *buf;
    char **line;
    size_t nlines;
} spec_text;

static int spec_setup(void **state)
{
    FILE *f = fopen(spec_path, "rb");
    if (f == NULL) {
        print_error("cannot open spec file '%s'\n", spec_path);
        return -1;
    }
    spec_text *sp = calloc(1, sizeof *sp);
    size_t cap = 1 << 16, len = 0, n;
    sp->buf = malloc(cap);
    while (sp->buf != NULL && (n = fread(sp->buf + len, 1, cap - len - 1, f)) > 0) {
        len += n;
        if (cap - len < 2) {
            char *nb = realloc(sp->buf, cap * 2);
            if (nb == NULL) { free(sp->buf); sp->buf = NULL; break; }
            sp->buf = nb;
            cap *= 2;
        }
    }
    fclose(f);
    if (sp->buf == NULL) { free(sp); return -1; }
    sp->buf[len] = '\0';

    size_t lines = 1;
    for (size_t i = 0; i < len; i++)
        if (sp->buf[i] == '\n') lines++;
    sp->line = malloc(lines * sizeof *sp->line);
    if (sp->line == NULL) { free(sp->buf); free(sp); return -1; }
    char *p = sp->buf;
    for (;;) {
        sp->line[sp->nlines++] = p;
        char *nl = strchr(p, '\n');
        if (nl == NULL) break;
        *nl = '\0';
        if (nl > p && nl[-1] == '\r') nl[-1] = '\0';
        p = nl + 1;
    }
    *state = sp;
    return 0;
}

static int spec_teardown(void **state)
{
    spec_text *sp = *state;
    if (sp != NULL) {
        free(sp->line);
        free(sp->buf);
        free(sp);
    }
    return 0;
}

/* ---- small text helpers ------------------------------------------------- */

static const char *skip_ws(const char *s)
{
    while (*s == ' ' || *s == '\t') s++;
    return s;
}

/* Is s, less trailing blanks, equal to the n bytes at t? */
static int eq_trimmed(const char *s, const char *t, size_t n)
{
    size_t len = strlen(s);
    while (len > 0 && (s[len - 1] == ' ' || s[len - 1] == '\t')) len--;
    return len == n && memcmp(s, t, n) == 0;
}

/* ASCII case-insensitive comparison of n bytes (a NUL ends both). */
static int ieq_n(const char *a, const char *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (tolower((unsigned char)a[i]) != tolower((unsigned char)b[i]))
            return 0;
        if (a[i] == '\0')
            return 1;
    }
    return 1;
}

static int is_access_word(const char *w, size_t n)
{
    static const char *const words[] = { "eventIn", "eventOut", "exposedField", "field" };
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (strlen(words[i]) == n && ieq_n(w, words[i], n))
            return 1;
    return 0;
}

/* Append src to dst (cap bytes), dropping a "# ..." comment outside quotes. */
static void append_uncommented(char *dst, size_t cap, const char *src)
{
    size_t len = strlen(dst);
    int inq = 0;
    if (len > 0 && len + 1 < cap) dst[len++] = ' ';
    for (const char *s = src; *s != '\0' && len + 1 < cap; s++) {
        if (inq && *s == '\\' && s[1] != '\0') {
            dst[len++] = *s++;
            if (len + 1 >= cap) break;
        } else if (*s == '"') {
            inq = !inq;
        } else if (*s == '#' && !inq) {
            break;
        }
        dst[len++] = *s;
    }
    dst[len] = '\0';
}

static int bracket_balance(const char *s)
{
    int depth = 0, inq = 0;
    for (; *s != '\0'; s++) {
        if (inq && *s == '\\' && s[1] != '\0') s++;
        else if (*s == '"') inq = !inq;
        else if (!inq && *s == '[') depth++;
        else if (!inq && *s == ']') depth--;
    }
    return depth;
}

/* Token sequence of VRML text, tokens joined by single spaces. */
static void normalize(const char *s, char *out, size_t cap)
{
    size_t len = 0;
    out[0] = '\0';
    for (;;) {
        while (*s != '\0' && isspace((unsigned char)*s)) s++;
        if (*s == '\0' || *s == '#') break;
        const char *start = s;
        if (*s == '[' || *s == ']' || *s == ',') {
            s++;
        } else if (*s == '"') {
            s++;
            while (*s != '\0' && *s != '"') {
                if (*s == '\\' && s[1] != '\0') s++;
                s++;
            }
            if (*s == '"') s++;
        } else {
            while (*s != '\0' && !isspace((unsigned char)*s) &&
                   *s != '[' && *s != ']' && *s != ',' && *s != '"' && *s != '#')
                s++;
        }
        size_t n = (size_t)(s - start);
        if (len + n + 2 >= cap) break;
        if (len > 0) out[len++] = ' ';
        memcpy(out + len, start, n);
        len += n;
        out[len] = '\0';
    }
}

/* ---- interface boxes ---------------------------------------------------- */

typedef struct {
    char access[32];
    char type[32];
    char name[64];
    char dflt[256];   /* default text, comment removed; "" for events */
} spec_field;

#define MAX_FIELDS 32

typedef struct {
    size_t header_line;   /* 0-based line of "Name {" */
    size_t nfields;
    spec_field field[MAX_FIELDS];
} spec_box;

/* Index of the first content line after line i (skips blank and ``` lines). */
static size_t next_content(const spec_text *sp, size_t i)
{
    for (i++; i < sp->nlines; i++) {
        const char *s = skip_ws(sp->line[i]);
        if (*s != '\0' && strncmp(s, "```", 3) != 0)
            return i;
    }
    return sp->nlines;
}

/* Find node's interface box: a line "Name {" (or "**Name {**") whose next
 * content line starts with an access word.  Returns 0 if found. */
static int find_box(const spec_text *sp, const char *node, spec_box *box)
{
    char plain[80], bold[84];
    snprintf(plain, sizeof plain, "%s {", node);
    snprintf(bold, sizeof bold, "**%s {**", node);
    for (size_t i = 0; i < sp->nlines; i++) {
        const char *l = sp->line[i];
        if (!eq_trimmed(l, plain, strlen(plain)) && !eq_trimmed(l, bold, strlen(bold)))
            continue;
        size_t j = next_content(sp, i);
        if (j >= sp->nlines) continue;
        const char *w = skip_ws(sp->line[j]);
        size_t wn = strcspn(w, " \t");
        if (!is_access_word(w, wn)) continue;
        box->header_line = i;
        return 0;
    }
    return -1;
}

/* Parse the member lines of a box found by find_box.  Returns 0 on success,
 * else prints the problem and returns -1. */
static int parse_box(const spec_text *sp, const char *node, spec_box *box)
{
    box->nfields = 0;
    size_t i = next_content(sp, box->header_line);
    for (; i < sp->nlines; i = next_content(sp, i)) {
        const char *s = skip_ws(sp->line[i]);
        if (eq_trimmed(s, "}", 1))
            return 0;
        if (*s == '#')       /* Script: "# And any number of:" */
            return 0;
        char text[512] = "";
        append_uncommented(text, sizeof text, s);
        while (bracket_balance(text) > 0 && i + 1 < sp->nlines) {
            i++;
            append_uncommented(text, sizeof text, skip_ws(sp->line[i]));
        }
        if (box->nfields == MAX_FIELDS) {
            print_error("%s: more than %d members in spec box\n", node, MAX_FIELDS);
            return -1;
        }
        spec_field *f = &box->field[box->nfields];
        const char *p = skip_ws(text);
        char *dst[3] = { f->access, f->type, f->name };
        size_t cap[3] = { sizeof f->access, sizeof f->type, sizeof f->name };
        for (int k = 0; k < 3; k++) {
            size_t n = strcspn(p, " \t");
            if (n == 0 || n >= cap[k]) {
                print_error("%s: cannot parse spec line %zu: '%s'\n",
                            node, i + 1, sp->line[i]);
                return -1;
            }
            memcpy(dst[k], p, n);
            dst[k][n] = '\0';
            p = skip_ws(p + n);
        }
        if (!is_access_word(f->access, strlen(f->access))) {
            print_error("%s: spec line %zu does not start with an access word: '%s'\n",
                        node, i + 1, sp->line[i]);
            return -1;
        }
        snprintf(f->dflt, sizeof f->dflt, "%s", p);
        box->nfields++;
    }
    print_error("%s: spec box not closed by '}'\n", node);
    return -1;
}

/* ---- catalog helpers ---------------------------------------------------- */

/* Index in catalog[] of each NODE entry, in order; returns the count. */
static size_t catalog_nodes(size_t *idx, size_t cap)
{
    size_t n = 0;
    for (size_t i = 0; i < CATALOG_LEN; i++)
        if (catalog[i].kind == E_NODE) {
            if (n < cap) idx[n] = i;
            n++;
        }
    return n;
}

static size_t catalog_field_count(size_t node_idx)
{
    size_t n = 0;
    for (size_t i = node_idx + 1; i < CATALOG_LEN && catalog[i].kind == E_FIELD; i++)
        n++;
    return n;
}

/* ---- tests -------------------------------------------------------------- */

/* 54 nodes, each NODE ... FIELD* ... END_NODE with matching names, no
 * duplicate node names, no duplicate member names within a node. */
static void test_table_structure(void **state)
{
    (void)state;
    int errors = 0;
    size_t idx[2 * EXPECTED_NODES];
    size_t n = catalog_nodes(idx, sizeof idx / sizeof idx[0]);
    if (n != EXPECTED_NODES) {
        print_error("catalog holds %zu nodes, expected %d\n", n, EXPECTED_NODES);
        errors++;
    }
    if (n > sizeof idx / sizeof idx[0]) n = sizeof idx / sizeof idx[0];

    int open = 0;
    const char *cur = NULL;
    for (size_t i = 0; i < CATALOG_LEN; i++) {
        const cat_entry *e = &catalog[i];
        if (e->kind == E_NODE) {
            if (open) { print_error("NODE(%s) inside NODE(%s)\n", e->a, cur); errors++; }
            open = 1;
            cur = e->a;
        } else if (e->kind == E_FIELD) {
            if (!open) { print_error("FIELD %s outside any NODE\n", e->name); errors++; }
        } else {
            if (!open || strcmp(e->a, cur) != 0) {
                print_error("END_NODE(%s) does not close NODE(%s)\n", e->a, cur ? cur : "-");
                errors++;
            }
            open = 0;
        }
    }
    if (open) { print_error("NODE(%s) not closed\n", cur); errors++; }

    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++)
            if (strcmp(catalog[idx[i]].a, catalog[idx[j]].a) == 0) {
                print_error("node %s listed twice\n", catalog[idx[i]].a);
                errors++;
            }

    for (size_t k = 0; k < n; k++) {
        size_t base = idx[k], nf = catalog_field_count(base);
        for (size_t i = 1; i <= nf; i++)
            for (size_t j = i + 1; j <= nf; j++)
                if (strcmp(catalog[base + i].name, catalog[base + j].name) == 0) {
                    print_error("%s: member %s listed twice\n",
                                catalog[base].a, catalog[base + i].name);
                    errors++;
                }
    }
    assert_int_equal(errors, 0);
}

/* Node kind masks are non-empty and use only NK_ bits; a member's allowed
 * mask is non-zero exactly for SFNode/MFNode; defaults are NULL exactly for
 * eventIn/eventOut. */
static void test_table_masks(void **state)
{
    (void)state;
    int errors = 0;
    const long all = NK_CHILD | NK_GEOMETRY | NK_APPEARANCE | NK_MATERIAL |
                     NK_TEXTURE | NK_TEXTURE_TRANSFORM | NK_COORDINATE |
                     NK_COLOR | NK_NORMAL | NK_TEXCOORD | NK_FONTSTYLE |
                     NK_SOUND_SOURCE;
    const char *node = "-";
    for (size_t i = 0; i < CATALOG_LEN; i++) {
        const cat_entry *e = &catalog[i];
        if (e->kind == E_NODE) {
            node = e->a;
            if (e->mask == 0 || (e->mask & ~all) != 0) {
                print_error("%s: bad node kind mask 0x%lx\n", node, e->mask);
                errors++;
            }
        } else if (e->kind == E_FIELD) {
            int is_node = strcmp(e->type, "SFNode") == 0 || strcmp(e->type, "MFNode") == 0;
            if (is_node != (e->mask != 0) || (e->mask & ~all) != 0) {
                print_error("%s.%s (%s): bad allowed mask 0x%lx\n",
                            node, e->name, e->type, e->mask);
                errors++;
            }
            int is_event = strcmp(e->a, "eventIn") == 0 || strcmp(e->a, "eventOut") == 0;
            if (is_event != (e->dflt == NULL)) {
                print_error("%s.%s: %s must %shave a default\n", node, e->name,
                            e->a, is_event ? "not " : "");
                errors++;
            }
        }
    }
    assert_int_equal(errors, 0);
}

/* Every catalog node has an interface box in the spec, and the catalog
 * lists the nodes in the order their boxes appear there. */
static void test_boxes_exist_in_order(void **state)
{
    const spec_text *sp = *state;
    int errors = 0;
    size_t idx[2 * EXPECTED_NODES];
    size_t n = catalog_nodes(idx, sizeof idx / sizeof idx[0]);
    if (n > sizeof idx / sizeof idx[0]) n = sizeof idx / sizeof idx[0];
    size_t prev_line = 0;
    const char *prev = NULL;
    for (size_t k = 0; k < n; k++) {
        const char *node = catalog[idx[k]].a;
        spec_box box;
        if (find_box(sp, node, &box) != 0) {
            print_error("%s: no interface box in %s\n", node, spec_path);
            errors++;
            continue;
        }
        if (prev != NULL && box.header_line < prev_line) {
            print_error("%s (spec line %zu) is listed after %s (spec line %zu)\n",
                        node, box.header_line + 1, prev, prev_line + 1);
            errors++;
        }
        prev = node;
        prev_line = box.header_line;
    }
    assert_int_equal(errors, 0);
}

/* Every member of every node agrees with the spec box, in order. */
static void test_fields_match_spec(void **state)
{
    const spec_text *sp = *state;
    int errors = 0;
    size_t checked = 0;
    size_t idx[2 * EXPECTED_NODES];
    size_t n = catalog_nodes(idx, sizeof idx / sizeof idx[0]);
    if (n > sizeof idx / sizeof idx[0]) n = sizeof idx / sizeof idx[0];
    for (size_t k = 0; k < n; k++) {
        size_t base = idx[k];
        const char *node = catalog[base].a;
        spec_box box;
        if (find_box(sp, node, &box) != 0) {
            print_error("%s: no interface box in spec\n", node);
            errors++;
            continue;
        }
        if (parse_box(sp, node, &box) != 0) {
            errors++;
            continue;
        }
        size_t nf = catalog_field_count(base);
        if (nf != box.nfields) {
            print_error("%s: catalog has %zu members, spec box (line %zu) has %zu\n",
                        node, nf, box.header_line + 1, box.nfields);
            errors++;
        }
        size_t m = nf < box.nfields ? nf : box.nfields;
        for (size_t i = 0; i < m; i++) {
            const cat_entry *c = &catalog[base + 1 + i];
            const spec_field *s = &box.field[i];
            char cn[512], sn[512];
            if (strlen(c->a) != strlen(s->access) || !ieq_n(c->a, s->access, strlen(c->a))) {
                print_error("%s member %zu (%s): access '%s', spec '%s'\n",
                            node, i + 1, s->name, c->a, s->access);
                errors++;
            }
            if (strcmp(c->type, s->type) != 0) {
                print_error("%s member %zu (%s): type '%s', spec '%s'\n",
                            node, i + 1, s->name, c->type, s->type);
                errors++;
            }
            if (strcmp(c->name, s->name) != 0) {
                print_error("%s member %zu: name '%s', spec '%s'\n",
                            node, i + 1, c->name, s->name);
                errors++;
            }
            normalize(c->dflt != NULL ? c->dflt : "", cn, sizeof cn);
            normalize(s->dflt, sn, sizeof sn);
            if (strcmp(cn, sn) != 0) {
                print_error("%s.%s: default '%s', spec '%s'\n",
                            node, c->name, c->dflt != NULL ? c->dflt : "(NULL)", sn);
                errors++;
            }
            checked++;
        }
    }
    print_message("checked %zu members of %zu nodes\n", checked, n);
    assert_int_equal(errors, 0);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s PATH/TO/nodesRef.md\n", argv[0]);
        return 2;
    }
    spec_path = argv[1];
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_structure),
        cmocka_unit_test(test_table_masks),
        cmocka_unit_test_setup_teardown(test_boxes_exist_in_order, spec_setup, spec_teardown),
        cmocka_unit_test_setup_teardown(test_fields_match_spec, spec_setup, spec_teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
