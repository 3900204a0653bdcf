/* A glyph's outline as triangles (6.47: Text is flat geometry in Z=0):
 * FreeType's contours, their curves flattened into lines by a rule on
 * the font-unit control points, tessellated by GLU's tessellator with the
 * nonzero winding rule, so holes (the inside of an "o") and contours
 * that overlap (accents, composite glyphs) come out right whichever way
 * the font winds them. */
#ifndef VRML_GLYPH_SHAPE_H
#define VRML_GLYPH_SHAPE_H

#include <ft2build.h>
#include FT_OUTLINE_H

#include <stdbool.h>
#include <stdint.h>

typedef struct {
    float *points;           /* 2 floats per point, em units */
    uint32_t point_count;
    uint32_t *triangles;     /* 3 point numbers per triangle,
                                counter-clockwise seen from +Z */
    uint32_t index_count;
} GlyphShape;

/* The triangles of outline (font units) scaled by 1/units_per_em, into
 * malloc'd arrays. An empty outline gives none. False when out of memory
 * or when the tessellator reports an error (*out empty). */
bool glyph_shape(const FT_Outline *outline, double units_per_em, GlyphShape *out);

#endif
