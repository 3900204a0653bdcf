/* Our libraries opened on first use. See plugin.h. */
#define _GNU_SOURCE /* readlink, dladdr */
#include "plugin.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define OPEN_FLAGS (RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE)

void *plugin_open(const char *name, char *why, size_t whyn)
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
        snprintf(path, sizeof path, "%s/../lib/vrml/%s", program, name);
        if ((handle = dlopen(path, OPEN_FLAGS)))
            return handle;
    }
    /* beside the library this code is in (libvrml.so: its vrml/ folder) */
    Dl_info info;
    if (dladdr((void *)plugin_open, &info) && info.dli_fname && strrchr(info.dli_fname, '/')) {
        snprintf(program, sizeof program, "%s", info.dli_fname);
        *strrchr(program, '/') = '\0';
        snprintf(path, sizeof path, "%s/vrml/%s", program, name);
        if ((handle = dlopen(path, OPEN_FLAGS)))
            return handle;
    }
#ifdef VRML_INSTALL_PLUGIN_DIR
    snprintf(path, sizeof path, "%s/%s", VRML_INSTALL_PLUGIN_DIR, name);
    if ((handle = dlopen(path, OPEN_FLAGS)))
        return handle;
#endif
#ifdef VRML_PLUGIN_DIR
    snprintf(path, sizeof path, "%s/%s", VRML_PLUGIN_DIR, name);
    handle = dlopen(path, OPEN_FLAGS);
#endif
    return handle;
}

void (*plugin_function(void *handle, const char *symbol))(void)
{
    void *sym = dlsym(handle, symbol);
    void (*fn)(void) = NULL;
    /* POSIX: a function's address through a data pointer */
    memcpy(&fn, &sym, sizeof fn);
    return fn;
}
