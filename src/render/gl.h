/* The GL 3.3 core entry points, from the loader glad generates at build
 * time (DESIGN 7: libepoxy aborts on OSMesa). */
#ifndef VRML_GL_H
#define VRML_GL_H

#include <glad/gl.h>

#endif
