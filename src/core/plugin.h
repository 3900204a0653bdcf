/* Shared libraries of ours that a program opens only when a world needs
 * them (the image reader, image_library.h; the network fetcher,
 * url_loader.h), so that a run without textures or URLs never loads
 * OpenImageIO or libcurl. Looked for by the name (the run path of the
 * program or of libvrml.so: the build folder, or where they are
 * installed), then beside the program, in lib/ and lib/vrml/ beside the
 * program's folder, in vrml/ beside the library this code is in, in the
 * installed plugin folder (VRML_INSTALL_PLUGIN_DIR), and in a sanitizer
 * build the folder it was built in (VRML_PLUGIN_DIR: the sanitizers'
 * dlopen does not search the run path). */
#ifndef VRML_PLUGIN_H
#define VRML_PLUGIN_H

#include <stddef.h>

/* dlopen's handle for the library `name`, or NULL with why (dlerror's
 * words for the name). The library stays mapped after dlclose
 * (RTLD_NODELETE): its threads and exit handlers may outlive it. */
void *plugin_open(const char *name, char *why, size_t whyn);
/* The function `symbol` of an opened library, or NULL. */
void (*plugin_function(void *handle, const char *symbol))(void);

#endif
