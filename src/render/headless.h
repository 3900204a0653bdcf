/* The headless library (vrml_headless): the OSMesa context (context.h),
 * snapshots (snapshot.h) and image files through OpenImageIO (image_io.h),
 * beside the GL drawing library (vrml_gl), which links none of them and
 * does no file work. A Headless is what draws: the renderer and the image
 * step before each draw (texture_images.h). */
#ifndef VRML_HEADLESS_H
#define VRML_HEADLESS_H

#include "renderer.h"

typedef struct {
    Renderer *renderer;
    TextureImages images;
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
