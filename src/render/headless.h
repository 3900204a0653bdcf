/* The headless library (vrml_headless): the OSMesa context (context.h),
 * snapshots (snapshot.h) and image files through OpenImageIO (image_io.h),
 * beside the GL drawing library (vrml_gl), which links none of them. */
#ifndef VRML_HEADLESS_H
#define VRML_HEADLESS_H

#include "renderer.h"

/* ImageTexture files read through OpenImageIO. */
extern const ImageReader headless_image_reader;

/* A renderer (a GL context must be current) that reads ImageTexture
 * files with headless_image_reader. */
Renderer *headless_renderer_new(char *err, size_t errn);

#endif
