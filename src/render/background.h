/* The bound Background's sky and ground, and its panorama over them
 * (6.5): a full-screen triangle drawn first, whose pixels take the
 * colour of their direction. */
#ifndef VRML_BACKGROUND_H
#define VRML_BACKGROUND_H

#include "programs.h"
#include "textures.h"
#include "../nodes/scene_walk.h"

#include <stdbool.h>
#include <stddef.h>

#define BACKGROUND_MAX_COLORS 16 /* sky and ground colours; past these, warned */

typedef struct {
    Program program;
    GLuint vao; /* empty: the triangle is made in the vertex shader */
} Background;

bool background_init(Background *b, char *err, size_t errn);
void background_free(Background *b);
/* Draws f's Background (none: nothing) with the frame's projection, its
 * panorama's images from ts (NULL: none); leaves the depth test on,
 * blending and face culling off. */
void background_draw(Background *b, const Frame *f, const Mat4 *projection, Textures *ts);
/* Whether Background bg has colours or angles past BACKGROUND_MAX_COLORS
 * (not drawn). */
bool background_colours_cut(const Node *bg);

#endif
