/* The image reader, opened on first use (image_library.h). */
#include "image_library.h"
#include "../core/plugin.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

void image_library_init(ImageLibrary *l, const char *name)
{
    memset(l, 0, sizeof *l);
    l->name = name;
}

void image_library_free(ImageLibrary *l)
{
    /* RTLD_NODELETE: OpenImageIO's threads and exit handlers may
     * outlive the handle, so its code stays mapped */
    if (l->handle)
        dlclose(l->handle);
    memset(l, 0, sizeof *l);
}

static bool open_library(ImageLibrary *l)
{
    if (l->read)
        return true;
    if (l->failed)
        return false;
    char why[400];
    l->handle = plugin_open(l->name, why, sizeof why);
    if (l->handle) {
        l->read = (ImageReadU8)plugin_function(l->handle, "image_read_u8");
        if (!l->read)
            snprintf(why, sizeof why, "no image_read_u8 in it");
    }
    if (!l->read) {
        snprintf(l->why, sizeof l->why, "cannot load the image reader %s: %s", l->name, why);
        l->failed = true;
        if (l->handle)
            dlclose(l->handle);
        l->handle = NULL;
    }
    return l->read != NULL;
}

bool image_library_read(ImageLibrary *l, const char *path, unsigned char **pixels, int *w, int *h, int *channels,
                        char *err, size_t errn)
{
    *pixels = NULL;
    *w = *h = *channels = 0;
    if (!open_library(l)) {
        if (err && errn)
            snprintf(err, errn, "%s", l->why);
        return false;
    }
    return l->read(path, pixels, w, h, channels, err, errn);
}
