/* A headless GL 3.3 core context: a standalone OSMesa context (not GLFW's
 * OSMesa mode, which needs X) rendering into memory we own. */
#ifndef VRML_CONTEXT_H
#define VRML_CONTEXT_H

#include "../core/diag.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct OffscreenContext OffscreenContext;

/* Creates the context, makes it current and loads the GL functions; NULL
 * with an error in diags. */
OffscreenContext *offscreen_new(int width, int height, DiagList *diags);
void offscreen_free(OffscreenContext *c);
/* Makes c the current context again (another was made current since:
 * a second view); false when OSMesa refuses. */
bool offscreen_make_current(OffscreenContext *c);
/* After glFinish: the RGBA pixels, rows bottom to top (GL's order). */
const unsigned char *offscreen_pixels(const OffscreenContext *c);

#endif
