/* fuzz_parser.c -- libFuzzer target for the VRML97 parser and the
 * canonical writer.
 *
 * For each input:
 *   1. parse it with vrml_parse_text (bad input must give diagnostics,
 *      never a crash, a leak, a hang or unbounded memory);
 *   2. when a scene results, print it with vrml_write (text A), parse A
 *      again and print that (text B). The writer promises
 *      print(parse(print(parse(x)))) == print(parse(x)), so A must parse
 *      without errors and B must equal A byte for byte; otherwise the
 *      harness reports the difference on stderr and abort()s, which
 *      libFuzzer records as a crash.
 * Everything is freed before returning, so LeakSanitizer sees any leak.
 *
 * Hermetic: EXTERNPROTO URLs would make the parser open local files, so
 * fuzz input could read /dev/zero, /dev/stdin or the fuzzer's own changing
 * corpus. The harness parses with loader_none (loader.h), which refuses
 * every URL; EXTERNPROTOs resolve only to "#Name" in the same input.
 *
 * Build: see CMakeLists.txt here (clang, -fsanitize=fuzzer,address,undefined).
 * Run:   run_fuzz.sh (the ctest fuzz_parser_60s does that).
 * A single input can be replayed with: fuzz_parser CRASH-FILE
 */
#define _POSIX_C_SOURCE 200809L

#include "../../src/core/parser.h"
#include "../../src/core/writer.h"
#include "../../src/nodes/catalog.h"
#include "fuzz_registry.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- printing to memory -------------------------------------------------- */

/* vrml_write into a malloc'd buffer. Returns NULL (and aborts the run)
 * only when the writer reports an error. */
static char *print_scene(const Scene *s, size_t *len)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    if (!f) {
        perror("fuzz_parser: open_memstream");
        abort();
    }
    bool ok = vrml_write(s, f);
    if (fclose(f) != 0 || !ok) {
        /* out of memory while writing is not a bug of the input; the
         * harness cannot tell it from an output error, so it says so */
        fputs("fuzz_parser: vrml_write reported an error\n", stderr);
        free(buf);
        abort();
    }
    *len = n;
    return buf;
}

static void show_text(const char *what, const char *text, size_t len)
{
    fprintf(stderr, "----- %s (%zu bytes) -----\n", what, len);
    fwrite(text, 1, len, stderr);
    fprintf(stderr, "\n----- end of %s -----\n", what);
}

/* Where two printed texts first differ, with a little context. */
static void show_difference(const char *a, size_t alen, const char *b, size_t blen)
{
    size_t k = 0, line = 1;
    while (k < alen && k < blen && a[k] == b[k]) {
        if (a[k] == '\n')
            line++;
        k++;
    }
    fprintf(stderr, "fuzz_parser: first difference at byte %zu (line %zu of the first print)\n",
            k, line);
    size_t from = k > 80 ? k - 80 : 0;
    size_t ae = alen - k > 80 ? k + 80 : alen;
    size_t be = blen - k > 80 ? k + 80 : blen;
    fprintf(stderr, "  first:  ...%.*s...\n", (int)(ae - from), a + from);
    fprintf(stderr, "  second: ...%.*s...\n", (int)(be - from), b + from);
}

/* ---- the target ---------------------------------------------------------- */

static const ParseOptions hermetic = { .loader = &loader_none };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const Registry *reg = standard_registry();

    DiagList d1;
    diag_init(&d1);
    Scene *s1 = vrml_parse_text(reg, "fuzz.wrl", (const char *)data, size, &hermetic, &d1);
    /* an error must come with a diagnostic */
    if (!s1 && d1.errors == 0) {
        fputs("fuzz_parser: the parse failed without an error diagnostic\n", stderr);
        abort();
    }
    if (!s1) {
        diag_free(&d1);
        return 0;
    }

    size_t alen = 0;
    char *a = print_scene(s1, &alen);
    scene_free(s1);

    DiagList d2;
    diag_init(&d2);
    Scene *s2 = vrml_parse_text(reg, "print1.wrl", a, alen, &hermetic, &d2);
    if (!s2 || d2.errors) {
        fputs("fuzz_parser: the canonical print of a valid world does not parse:\n", stderr);
        diag_print(&d2, stderr);
        show_text("first print", a, alen);
        abort();
    }
    size_t blen = 0;
    char *b = print_scene(s2, &blen);
    scene_free(s2);

    if (alen != blen || memcmp(a, b, alen) != 0) {
        fputs("fuzz_parser: round trip: print(parse(print(parse(x)))) != print(parse(x))\n", stderr);
        show_difference(a, alen, b, blen);
        show_text("first print", a, alen);
        show_text("second print", b, blen);
        abort();
    }

    free(a);
    free(b);
    diag_free(&d2);
    diag_free(&d1);
    return 0;
}
