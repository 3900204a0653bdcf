#define _POSIX_C_SOURCE 200809L /* open_memstream */
/* print(parse(print(parse(x)))) == print(parse(x)) byte for byte, for
 * every corpus world that parses (issue: canonical print). The second
 * parse reads the printed text under the original file's name, so
 * relative EXTERNPROTO URLs resolve the same way. */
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
        scene_free(s);
        diag_free(&d);
        Scene *s2 = vrml_parse_memory(&reg, path, p1, n1, &d);
        if (!s2) {
            fprintf(stderr, "%s: the printed world does not parse:\n", path);
            diag_print(&d, stderr);
            mismatches++;
            free(p1);
            continue;
        }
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
    const struct CMUnitTest tests[] = { cmocka_unit_test(test_corpus_roundtrip) };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
