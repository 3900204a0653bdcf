#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* print(parse(print(parse(x)))) == print(parse(x)) byte for byte, for
 * every corpus world that parses (issue: canonical print), and
 * parse(print(parse(x))) is parse(x) field by field: the same statements,
 * node types, DEF names, values, USEs (the same node where the first
 * scene has the same node), PROTO interfaces and bodies, IS links and
 * ROUTEs. The second parse reads the printed text under the original
 * file's name, so relative EXTERNPROTO URLs resolve the same way. */
#include "test_util.h"

#include "../src/core/writer.h"

#include <stdlib.h>

static const char *corpus_dir;

static char *print_scene(const Scene *s, size_t *len)
{
    char *buf = NULL;
    FILE *f = open_memstream(&buf, len);
    assert_non_null(f);
    assert_true(vrml_write(s, f));
    fclose(f);
    return buf;
}

/* Nodes of the first scene matched to the second's, both ways, by id. */
typedef struct {
    const Scene *s1, *s2;
    const Node **to, **from;
    char why[512];
} Match;

static bool in_scene(const Scene *s, const Node *n) { return n->id < s->node_count && s->nodes[n->id] == n; }

static bool same_statements(Match *m, const StatementList *a, const StatementList *b);

static bool differ(Match *m, const char *what, const Node *n)
{
    if (!m->why[0])
        snprintf(m->why, sizeof m->why, "%s (node %s at %d:%d)", what, n ? n->type->name : "-", n ? n->line : 0,
                 n ? n->col : 0);
    return false;
}

static bool same_node(Match *m, const Node *a, const Node *b);

static bool same_value(Match *m, const Node *owner, const Value *a, const Value *b)
{
    if (a->type != b->type)
        return differ(m, "a value of another type", owner);
    if (a->type == VT_SFNode)
        return same_node(m, a->u.node, b->u.node);
    if (a->type == VT_MFNode) {
        if (a->u.mf.count != b->u.mf.count)
            return differ(m, "another number of nodes in a field", owner);
        Node *const *x = a->u.mf.data, *const *y = b->u.mf.data;
        for (size_t k = 0; k < a->u.mf.count; k++)
            if (!same_node(m, x[k], y[k]))
                return false;
        return true;
    }
    return value_equal(a, b) || differ(m, "another value", owner);
}

static bool same_node(Match *m, const Node *a, const Node *b)
{
    if (!a || !b)
        return a == b || differ(m, "NULL against a node", a ? a : b);
    if (in_scene(m->s1, a) != in_scene(m->s2, b))
        return differ(m, "a node of another scene", a);
    if (!in_scene(m->s1, a)) /* an EXTERNPROTO's default, from its file */
        return strcmp(a->type->name, b->type->name) == 0 || differ(m, "another node type", a);
    if (m->to[a->id] || m->from[b->id])
        return (m->to[a->id] == b && m->from[b->id] == a) || differ(m, "USE of another node", a);
    m->to[a->id] = b;
    m->from[b->id] = a;
    if (strcmp(a->type->name, b->type->name) != 0 || a->type->field_count != b->type->field_count)
        return differ(m, "another node type", a);
    if ((a->name == NULL) != (b->name == NULL) || (a->name && strcmp(a->name, b->name) != 0))
        return differ(m, "another DEF name", a);
    for (int k = 0; k < a->type->field_count; k++) {
        const FieldDef *fa = &a->type->fields[k], *fb = &b->type->fields[k];
        if (strcmp(fa->name, fb->name) != 0 || fa->access != fb->access || fa->type != fb->type)
            return differ(m, "another interface member", a);
        if (!same_value(m, a, &a->values[k], &b->values[k]))
            return false;
    }
    if (a->is_count != b->is_count)
        return differ(m, "another number of IS links", a);
    for (int k = 0; k < a->is_count; k++) { /* in any order */
        int j = 0;
        while (j < b->is_count && (a->is[k].field != b->is[j].field || a->is[k].iface_field != b->is[j].iface_field ||
                                   a->is[k].access != b->is[j].access))
            j++;
        if (j == b->is_count)
            return differ(m, "another IS link", a);
    }
    if ((a->inner == NULL) != (b->inner == NULL) && ((a->inner && a->inner->count) || (b->inner && b->inner->count)))
        return differ(m, "statements inside the node's body differ", a);
    return !a->inner || !b->inner || same_statements(m, a->inner, b->inner);
}

static bool same_proto(Match *m, const ProtoDef *a, const ProtoDef *b)
{
    const NodeType *ta = a->type, *tb = b->type;
    if (strcmp(ta->name, tb->name) != 0 || a->external != b->external || ta->field_count != tb->field_count)
        return differ(m, "another PROTO", NULL);
    for (int k = 0; k < ta->field_count; k++) {
        const FieldDef *fa = &ta->fields[k], *fb = &tb->fields[k];
        if (strcmp(fa->name, fb->name) != 0 || fa->access != fb->access || fa->type != fb->type ||
            !same_value(m, NULL, &fa->default_value, &fb->default_value))
            return differ(m, "another PROTO interface member", NULL);
    }
    if (a->external)
        return value_equal(&a->urls, &b->urls) || differ(m, "other EXTERNPROTO URLs", NULL);
    return same_statements(m, &a->body, &b->body);
}

static bool same_route(Match *m, const Route *a, const Route *b)
{
    if (a->from_field != b->from_field || a->to_field != b->to_field)
        return differ(m, "another ROUTE", a->from);
    return same_node(m, a->from, b->from) && same_node(m, a->to, b->to);
}

static bool same_statements(Match *m, const StatementList *a, const StatementList *b)
{
    if (a->count != b->count)
        return differ(m, "another number of statements", NULL);
    for (size_t k = 0; k < a->count; k++) {
        const Statement *x = &a->items[k], *y = &b->items[k];
        if (x->kind != y->kind)
            return differ(m, "another kind of statement", NULL);
        bool same = x->kind == ST_NODE    ? same_node(m, x->u.node, y->u.node)
                    : x->kind == ST_PROTO ? same_proto(m, x->u.proto, y->u.proto)
                                          : same_route(m, x->u.route, y->u.route);
        if (!same)
            return false;
    }
    return true;
}

/* Empty when the scenes are the same; else what differs first. */
static void compare_scenes(const Scene *a, const Scene *b, char *why, size_t n)
{
    Match m = { a, b, calloc(a->node_count + 1, sizeof(Node *)), calloc(b->node_count + 1, sizeof(Node *)), "" };
    assert_non_null(m.to);
    assert_non_null(m.from);
    same_statements(&m, &a->statements, &b->statements);
    snprintf(why, n, "%s", m.why);
    free(m.to);
    free(m.from);
}

/* A writer that drops a field, or writes USE for a copy, is caught. */
static void test_compare_catches_differences(void **state)
{
    (void)state;
    static const char *const pairs[][2] = {
        { "Transform { translation 1 2 3 }", "Transform { translation 1 2 4 }" },
        { "Transform { children Shape {} }", "Transform { }" },
        { "Group { children [ DEF A Shape {} USE A ] }", "Group { children [ DEF A Shape {} Shape {} ] }" },
        { "DEF T TimeSensor {} DEF U TimeSensor {} ROUTE T.time TO U.set_startTime",
          "DEF T TimeSensor {} DEF U TimeSensor {} ROUTE T.time TO U.set_stopTime" },
        { "PROTO P [ field SFFloat a 1 ] { Sphere { radius IS a } } P {}",
          "PROTO P [ field SFFloat a 2 ] { Sphere { radius IS a } } P {}" },
        { "DEF X Group {}", "DEF Y Group {}" },
        { "PROTO P [ field SFVec3f t 0 0 0 ] { Transform { translation IS t } } P {}",
          "PROTO P [ field SFVec3f t 0 0 0 ] { Transform { center IS t } } P {}" },
    };
    for (size_t k = 0; k < sizeof pairs / sizeof pairs[0]; k++) {
        Parsed a, b;
        char ta[512], tb[512], why[600];
        snprintf(ta, sizeof ta, "#VRML V2.0 utf8\n%s\n", pairs[k][0]);
        snprintf(tb, sizeof tb, "#VRML V2.0 utf8\n%s\n", pairs[k][1]);
        parsed_text(&a, ta);
        parsed_text(&b, tb);
        assert_non_null(a.scene);
        assert_non_null(b.scene);
        compare_scenes(a.scene, a.scene, why, sizeof why);
        assert_string_equal(why, "");
        compare_scenes(a.scene, b.scene, why, sizeof why);
        if (!why[0])
            fprintf(stderr, "not told apart: %s / %s\n", pairs[k][0], pairs[k][1]);
        assert_true(why[0] != '\0');
        parsed_free(&a);
        parsed_free(&b);
    }
}

static void test_corpus_roundtrip(void **state)
{
    (void)state;
    char path[8192 + 4096];
    snprintf(path, sizeof path, "%s/CATALOG.tsv", corpus_dir);
    FILE *cat = fopen(path, "r");
    assert_non_null(cat);
    char line[8192];
    int worlds = 0, printed = 0, mismatches = 0;
    Registry reg;
    registry_init(&reg);
    DiagList d;
    diag_init(&d);
    assert_true(catalog_register(&reg, &d));
    assert_non_null(fgets(line, sizeof line, cat)); /* header row */
    while (fgets(line, sizeof line, cat)) {
        char *tab = strchr(line, '\t');
        if (!tab)
            continue;
        *tab = '\0';
        snprintf(path, sizeof path, "%s/%s", corpus_dir, line);
        worlds++;
        diag_free(&d);
        Scene *s = vrml_parse_file(&reg, path, &d);
        if (!s)
            continue;
        size_t n1, n2;
        char *p1 = print_scene(s, &n1);
        diag_free(&d);
        Scene *s2 = vrml_parse_memory(&reg, path, p1, n1, &d);
        if (!s2) {
            fprintf(stderr, "%s: the printed world does not parse:\n", path);
            diag_print(&d, stderr);
            mismatches++;
            free(p1);
            scene_free(s);
            continue;
        }
        char why[600];
        compare_scenes(s, s2, why, sizeof why);
        if (why[0]) {
            fprintf(stderr, "%s: the printed world parses to another scene: %s\n", path, why);
            mismatches++;
        }
        scene_free(s);
        char *p2 = print_scene(s2, &n2);
        scene_free(s2);
        if (n1 != n2 || memcmp(p1, p2, n1) != 0) {
            fprintf(stderr, "%s: second print differs from the first\n", path);
            mismatches++;
        }
        printed++;
        free(p1);
        free(p2);
    }
    fclose(cat);
    diag_free(&d);
    registry_free(&reg);
    printf("round trip: %d worlds, %d printed, %d mismatches\n", worlds, printed, mismatches);
    assert_true(worlds > 400);
    assert_true(printed > 300);
    assert_int_equal(mismatches, 0);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_roundtrip CORPUS_DIR\n");
        return 2;
    }
    corpus_dir = argv[1];
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_compare_catches_differences),
        cmocka_unit_test(test_corpus_roundtrip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
