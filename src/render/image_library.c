/* The image reader, opened on first use (image_library.h). */
#define _POSIX_C_SOURCE 200809L /* readlink */
#include "image_library.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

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

#define OPEN_FLAGS (RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE)

/* The library by its name, else in the folders image_library.h lists;
 * why: the reason the name gave. */
static void *open_by_name(const char *name, char *why, size_t whyn)
{
    void *handle = dlopen(name, OPEN_FLAGS);
    if (handle)
        return handle;
    const char *e = dlerror();
    snprintf(why, whyn, "%s", e ? e : "dlopen failed");
    if (strchr(name, '/'))
        return NULL;
    char program[2048], path[4096];
    ssize_t n = readlink("/proc/self/exe", program, sizeof program - 1);
    char *slash = n > 0 ? (program[n] = '\0', strrchr(program, '/')) : NULL;
    if (slash) {
        *slash = '\0';
        snprintf(path, sizeof path, "%s/%s", program, name);
        if ((handle = dlopen(path, OPEN_FLAGS)))
            return handle;
        snprintf(path, sizeof path, "%s/../lib/%s", program, name);
        if ((handle = dlopen(path, OPEN_FLAGS)))
            return handle;
    }
#ifdef VRML_IMAGE_LIBRARY_DIR
    snprintf(path, sizeof path, "%s/%s", VRML_IMAGE_LIBRARY_DIR, name);
    handle = dlopen(path, OPEN_FLAGS);
#endif
    return handle;
}

static bool open_library(ImageLibrary *l)
{
    if (l->read)
        return true;
    if (l->failed)
        return false;
    char why[400];
    l->handle = open_by_name(l->name, why, sizeof why);
    if (l->handle) {
        /* POSIX: a function's address through a data pointer */
        void *sym = dlsym(l->handle, "image_read_u8");
        memcpy(&l->read, &sym, sizeof l->read);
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
