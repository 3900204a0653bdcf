#define _POSIX_C_SOURCE 200809L /* mkdtemp */
/* The parser and PROTO expansion fit a small stack (parser.h): the
 * deepest input the bounds allow parses on a thread with a 512 KB stack,
 * as a worker thread or an embedding host has, and input past the bounds
 * is an error there, not a crash:
 *   - nodes and values nested PARSE_MAX_NESTING deep (each node and each
 *     field value is a level: 100 Groups, each in the children of the
 *     last, with an empty children at the bottom, make 200);
 *   - PROTO bodies nested inside each other up to SCENE_MAX_COPY_DEPTH;
 *   - EXTERNPROTO files loading each other from deep inside their nodes:
 *     the nesting bound counts through them all.
 * Sanitizer builds have frames several times larger: they get 8 times
 * the stack. */
#include "test_util.h"

#include <pthread.h>
#include <stdlib.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define STACK (8 * 512 * 1024)
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define STACK (8 * 512 * 1024)
#endif
#endif
#ifndef STACK
#define STACK (512 * 1024)
#endif

typedef struct {
    const char *text, *path; /* text, or else the file at path */
    Parsed p;
} Job;

static void *parse_job(void *arg)
{
    Job *j = arg;
    if (j->text) {
        parsed_text(&j->p, j->text);
    } else {
        registry_init(&j->p.reg);
        diag_init(&j->p.diags);
        if (catalog_register(&j->p.reg, &j->p.diags))
            j->p.scene = vrml_parse_file(&j->p.reg, j->path, &j->p.diags);
    }
    return NULL;
}

/* Parses text (or the file at path) on a thread with the small stack. */
static void parse_small(Job *j, const char *text, const char *path)
{
    j->text = text;
    j->path = path;
    memset(&j->p, 0, sizeof j->p);
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    assert_int_equal(pthread_attr_setstacksize(&attr, STACK), 0);
    pthread_t th;
    assert_int_equal(pthread_create(&th, &attr, parse_job, j), 0);
    assert_int_equal(pthread_join(th, NULL), 0);
    pthread_attr_destroy(&attr);
}

static bool has_error(const Parsed *p, const char *fragment)
{
    for (size_t k = 0; k < p->diags.count; k++)
        if (p->diags.items[k].severity == DIAG_ERROR && strstr(p->diags.items[k].message, fragment))
            return true;
    return false;
}

/* n Groups, each in the last one's children (with a long DEF name and a
 * field of the longest allowed name would not change the depth). */
static char *nested_groups(int n, const char *inner)
{
    size_t cap = (size_t)n * 64 + strlen(inner) + 64;
    char *s = malloc(cap), *p = s;
    assert_non_null(s);
    p += sprintf(p, "#VRML V2.0 utf8\n");
    for (int k = 0; k < n; k++)
        p += sprintf(p, "Group { children [\n");
    p += sprintf(p, "%s", inner);
    for (int k = 0; k < n; k++)
        p += sprintf(p, "] }\n");
    return s;
}

static void test_deepest_nesting(void **state)
{
    (void)state;
    Job j;
    char *text = nested_groups(PARSE_MAX_NESTING / 2, "");
    parse_small(&j, text, NULL);
    if (!j.p.scene)
        diag_print(&j.p.diags, stderr);
    assert_non_null(j.p.scene);
    parsed_free(&j.p);
    free(text);
    text = nested_groups(PARSE_MAX_NESTING / 2 + 1, "");
    parse_small(&j, text, NULL);
    assert_null(j.p.scene);
    assert_true(has_error(&j.p, "nesting deeper than"));
    parsed_free(&j.p);
    free(text);
}

/* PROTOs whose bodies nest `per` Groups around an instance of the PROTO
 * before: `count` of them copy nodes about count * (per + 1) deep. */
static char *nested_protos(int count, int per)
{
    size_t cap = (size_t)count * (size_t)per * 40 + 4096;
    char *s = malloc(cap), *p = s;
    assert_non_null(s);
    p += sprintf(p, "#VRML V2.0 utf8\nPROTO P0 [] { Group {} }\n");
    for (int k = 1; k <= count; k++) {
        p += sprintf(p, "PROTO P%d [] {\n", k);
        for (int j = 0; j < per; j++)
            p += sprintf(p, "Group { children [\n");
        p += sprintf(p, "P%d {}\n", k - 1);
        for (int j = 0; j < per; j++)
            p += sprintf(p, "] }\n");
        p += sprintf(p, "}\n");
    }
    p += sprintf(p, "P%d {}\n", count);
    return s;
}

static void test_deepest_proto_copies(void **state)
{
    (void)state;
    Job j;
    int per = 90; /* 180 levels of nesting in each body */
    int fit = SCENE_MAX_COPY_DEPTH / (per + 1) - 1;
    char *text = nested_protos(fit, per);
    parse_small(&j, text, NULL);
    if (!j.p.scene)
        diag_print(&j.p.diags, stderr);
    assert_non_null(j.p.scene);
    parsed_free(&j.p);
    free(text);
    text = nested_protos(fit + 2, per);
    parse_small(&j, text, NULL);
    assert_null(j.p.scene);
    assert_true(has_error(&j.p, "nests nodes more than"));
    parsed_free(&j.p);
    free(text);
}

/* 16 files, each nesting 95 Groups around an EXTERNPROTO of the next:
 * without one bound through them all, 16 x 190 levels. */
static void test_externproto_files_share_the_bound(void **state)
{
    (void)state;
    char dir[] = "/tmp/vrml-stack-XXXXXX";
    assert_non_null(mkdtemp(dir));
    char path[PARSE_MAX_FILE_DEPTH][300];
    for (int k = 0; k < PARSE_MAX_FILE_DEPTH; k++)
        snprintf(path[k], sizeof path[k], "%s/f%d.wrl", dir, k);
    for (int k = 0; k < PARSE_MAX_FILE_DEPTH; k++) {
        char inner[400];
        if (k + 1 < PARSE_MAX_FILE_DEPTH)
            snprintf(inner, sizeof inner, "Group { EXTERNPROTO E%d [] \"f%d.wrl\" }\n", k + 1, k + 1);
        else
            snprintf(inner, sizeof inner, "Group {}\n");
        char *text = nested_groups(95, inner);
        /* each file's first PROTO is what the one before asks for */
        FILE *f = fopen(path[k], "w");
        assert_non_null(f);
        fprintf(f, "%s", text);
        fprintf(f, "PROTO E%d [] { Group {} }\n", k);
        fclose(f);
        free(text);
    }
    Job j;
    parse_small(&j, NULL, path[0]);
    if (!j.p.scene)
        diag_print(&j.p.diags, stderr);
    assert_non_null(j.p.scene); /* f1 is too deep: a warning, no crash */
    assert_non_null(first_diag(&j.p, DIAG_WARNING));
    parsed_free(&j.p);
    for (int k = 0; k < PARSE_MAX_FILE_DEPTH; k++)
        unlink(path[k]);
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deepest_nesting),
        cmocka_unit_test(test_deepest_proto_copies),
        cmocka_unit_test(test_externproto_files_share_the_bound),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
