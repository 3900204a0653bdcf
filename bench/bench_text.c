#define _POSIX_C_SOURCE 200809L /* clock_gettime, open_memstream */
/* bench_text: a page of 2,000 characters of Text (40 lines of 50), built
 * and drawn at 640x480 (issue 12; aim: build under 50 ms).
 *
 *   bench_text [RUNS]   (default 9)
 *
 * It prints the medians of RUNS runs of: the page's mesh built with a
 * new Fonts (cold: fontconfig's start, the font opened, every glyph's
 * outline tessellated); built again with the same Fonts (warm: the
 * glyphs cached per font, as when a Script changes the string); and a
 * frame drawn (frame_collect + draw + glFinish, the mesh already on the
 * GPU), with the page's triangle count. */
#include "../src/core/parser.h"
#include "../src/nodes/catalog.h"
#include "../src/nodes/fonts.h"
#include "../src/nodes/mesh.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/headless.h"
#include "bench_clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 640
#define H 480
#define LINES 40
#define COLUMNS 50

static double seconds(void) { return clock_seconds(CLOCK_MONOTONIC); }

/* Words from a fixed list, so every run builds the same page. */
static char *page_world(size_t *len)
{
    static const char *const words[] = { "the", "runtime", "reads", "every", "VRML97", "world", "and", "draws",
                                         "its", "Text", "with", "glyphs", "from", "FreeType;", "holes,", "curves",
                                         "(and", "accents:", "\xc3\xa9t\xc3\xa9)", "all", "0123456789" };
    /* characters, not bytes: a two-byte one counts once */
    char *buf;
    FILE *f = open_memstream(&buf, len);
    fputs("#VRML V2.0 utf8\nViewpoint { position 0 0 12 }\n"
          "Shape { appearance Appearance { material Material { diffuseColor 1 1 1 } }\n"
          "  geometry Text { fontStyle FontStyle { size 0.24 justify [\"MIDDLE\" \"MIDDLE\"] }\n    string [\n",
          f);
    unsigned word = 0;
    for (int l = 0; l < LINES; l++) {
        char line[4 * COLUMNS + 1];
        int n = 0, bytes = 0;
        while (n < COLUMNS) {
            const char *w = words[word++ % (sizeof words / sizeof *words)];
            for (const char *c = w; *c && n < COLUMNS; c++) {
                if ((*c & 0xc0) != 0x80)
                    n++;
                line[bytes++] = *c;
            }
            if (n < COLUMNS) {
                line[bytes++] = ' ';
                n++;
            }
        }
        line[bytes] = 0;
        fprintf(f, "      \"%s\"\n", line);
    }
    fputs("    ] } }\n", f);
    fclose(f);
    return buf;
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 9;
    if (runs < 1)
        runs = 1;
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    catalog_register(&reg, &d);
    size_t len;
    char *text = page_world(&len);
    Scene *s = vrml_parse_memory(&reg, "page.wrl", text, len, &d);
    if (!s) {
        diag_print(&d, stderr);
        return 1;
    }
    const Node *page = NULL;
    for (size_t k = 0; k < s->node_count && !page; k++)
        if (s->nodes[k] && s->nodes[k]->type->standard == STANDARD_Text)
            page = s->nodes[k];
    double *cold = malloc(sizeof(double) * (size_t)runs), *warm = malloc(sizeof(double) * (size_t)runs),
           *draw = malloc(sizeof(double) * (size_t)runs);
    uint32_t triangles = 0;
    for (int k = 0; k < runs; k++) {
        Fonts *fonts = fonts_new();
        Mesh m;
        double t0 = seconds();
        bool ok = mesh_build(page, fonts, &m, &d, "page.wrl");
        double t1 = seconds();
        triangles = m.index_count / 3;
        mesh_free(&m);
        ok = ok && mesh_build(page, fonts, &m, &d, "page.wrl");
        double t2 = seconds();
        mesh_free(&m);
        fonts_free(fonts);
        if (!ok || triangles == 0) {
            fprintf(stderr, "bench_text: the page did not build\n");
            diag_print(&d, stderr);
            return 1;
        }
        cold[k] = t1 - t0;
        warm[k] = t2 - t1;
    }
    OffscreenContext *ctx = offscreen_new(W, H, &d);
    Headless h;
    if (!ctx || !headless_init(&h, NULL, &d)) {
        diag_print(&d, stderr);
        return 1;
    }
    for (int k = -1; k < runs; k++) {
        double t0 = seconds();
        Frame f;
        frame_collect(s, NULL, &f);
        headless_draw(&h, &f, W, H, &d);
        glFinish();
        frame_free(&f);
        if (k >= 0)
            draw[k] = seconds() - t0;
    }
    printf("a page of %d characters (%d lines of %d), %u triangles: median of %d runs\n", LINES * COLUMNS, LINES,
           COLUMNS, triangles, runs);
    printf("  built cold (new Fonts: fontconfig, the font, every glyph): %.1f ms\n", median_of(cold, runs) * 1e3);
    printf("  built again (glyphs cached): %.1f ms\n", median_of(warm, runs) * 1e3);
    printf("  a frame drawn at %dx%d: %.1f ms\n", W, H, median_of(draw, runs) * 1e3);
    diag_print(&d, stderr);
    headless_free(&h);
    offscreen_free(ctx);
    free(cold);
    free(warm);
    free(draw);
    scene_free(s);
    free(text);
    registry_free(&reg);
    diag_free(&d);
    return 0;
}
