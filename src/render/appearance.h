/* What a shape's Appearance makes of its drawing (4.14, Tables 4.5 and
 * 4.6): whether it blends, which shader variant draws it, and the
 * Material, texture and TextureTransform uniforms. */
#ifndef VRML_APPEARANCE_H
#define VRML_APPEARANCE_H

#include "lighting.h"
#include "plan.h"
#include "programs.h"
#include "textures.h"

#include <stdbool.h>

/* Whether a shape blends, and its texture (an index in ts, or NO_INDEX).
 * The alpha is a 2- or 4-component texture's, else 1 - the Material's
 * transparency (1 without a Material). A shape blends when some alpha is
 * below 1 once stored in 8 bits: a transparency under 0.5 / 255 is
 * opaque, and so is a texture whose alpha is 255 everywhere. Lines and
 * points are not textured (6.24, 6.36). */
bool appearance_blends(Textures *ts, const DrawItem *d, const MeshFacts *m, size_t *texture);
/* The variant a shape is drawn with (shaders.h), in a frame with fog of
 * that kind; *texture becomes NO_INDEX for lines and points. */
unsigned appearance_key(FogKind fog, const DrawItem *d, const MeshFacts *m, size_t *texture);
/* The Material and texture uniforms of program p for the shape (gt: its
 * texture, or NULL). */
void appearance_set(Program *p, const DrawItem *d, const MeshFacts *m, const GpuTexture *gt);

#endif
