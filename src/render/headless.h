/* What draws a world's frames, with any GL context: the renderer and the
 * image step before each draw (texture_images.h), which reads image files
 * through OpenImageIO, loaded on first use (image_library.h). It lives in vrml_snapshot, with the
 * snapshots (snapshot.h), beside the GL drawing library (vrml_gl), which
 * links no image library and does no file work. vrml_snapshot links no
 * context either: vrml_headless adds the OSMesa one (context.h) for snap
 * and the tests; the player (vrml-play) adds a GLFW window (window.h)
 * and never links OSMesa (DESIGN 7). */
#ifndef VRML_HEADLESS_H
#define VRML_HEADLESS_H

#include "image_library.h"
#include "renderer.h"

typedef struct {
    Renderer *renderer;
    TextureImages images;
    ImageLibrary library;
} Headless;

/* A renderer (a GL context must be current) and its image step, which
 * finds ImageTexture files through loader (NULL: local files) and reads
 * them through OpenImageIO. False with an error in diags. */
bool headless_init(Headless *h, const Loader *loader, DiagList *diags);
void headless_free(Headless *h);
/* The image step for frame f, then the frame drawn (renderer_draw);
 * warnings and errors to diags. */
bool headless_draw(Headless *h, const Frame *f, int width, int height, DiagList *diags);

#endif
