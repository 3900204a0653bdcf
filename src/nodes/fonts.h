/* Fonts for Text (6.20, 6.47): FontStyle's family list and style mapped
 * to an installed outline font through fontconfig, and each glyph's
 * outline as triangles (glyph_shape.h), made once per font and glyph.
 *
 * Families (6.20.2): "SERIF", "SANS" and "TYPEWRITER" are DejaVu Serif,
 * DejaVu Sans and DejaVu Sans Mono (fonts-dejavu-core), or where those
 * are missing what fontconfig gives for serif, sans-serif and monospace;
 * any other name is supported when fontconfig has a font of exactly that
 * family (case aside). The first supported name is used; names that are
 * not are warned of once, and when none is, SERIF is used. Style BOLD and
 * ITALIC ask fontconfig for the weight and slant (and take the synthetic
 * emboldening or slant it prescribes where a family lacks them).
 * language (RFC 1766, "zh_TW") is passed on as fontconfig's language.
 *
 * Determinism: outlines are read unhinted in font units and flattened by
 * rules on those integers, so a font file gives the same triangles on
 * every run.
 *
 * Ownership: a Fonts owns its fonts and their glyphs; the pointers it
 * returns live as long as it. Not thread-safe: one user at a time. */
#ifndef VRML_FONTS_H
#define VRML_FONTS_H

#include "../core/diag.h"
#include "../core/scene.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef struct Fonts Fonts;
typedef struct Font Font;

/* One glyph, in em units (1 is the font's em square, which Text's size
 * scales to size), from its horizontal origin on the baseline, y up. */
typedef struct {
    float *points;           /* 2 floats per point */
    uint32_t point_count;
    uint32_t *triangles;     /* 3 point numbers per triangle,
                                counter-clockwise seen from +Z */
    uint32_t index_count;
    float ink[4];            /* min x, min y, max x, max y of the points;
                                all 0 when there are none */
    float advance;           /* horizontal advance */
    float vadvance;          /* vertical advance (6.20.3 "natural advance
                                height"; FreeType's, made up from the
                                font's height where it has none) */
    float vorigin[2];        /* from the vertical origin (the middle of the
                                top of its cell) to the horizontal one */
} Glyph;

/* Cheap: fontconfig and FreeType start at the first fonts_find. NULL
 * when out of memory. */
Fonts *fonts_new(void);
void fonts_free(Fonts *f);

/* The font for a FontStyle's family list, style and language (see the
 * top). Warnings (an unknown family or style) go to diags when not NULL,
 * at statement's place in file, once per distinct request. NULL, with a
 * warning, when no outline font can be found or opened. */
Font *fonts_find(Fonts *f, const char *const *family, size_t family_count, const char *style,
                 const char *language, DiagList *diags, const char *file, const Node *statement);

/* True the first time it is asked about node n (node_key): for
 * warnings about a FontStyle that many Text nodes share, or that a Text
 * rebuilt as its string changes would repeat. */
bool fonts_first_warning(Fonts *f, const Node *n);

/* The glyph for a Unicode code point: the font's missing-glyph shape
 * when it has none. NULL when out of memory. */
const Glyph *font_glyph(Font *font, uint32_t codepoint);
/* The font's family name (for messages and the state of tests). */
const char *font_family(const Font *font);

#endif
