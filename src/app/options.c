/* Argument helpers. */
#include "options.h"

#include "../nodes/catalog.h"
#include "../nodes/inline.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int command_main(int (*cmd)(const Registry *reg, int argc, char **argv), int argc, char **argv)
{
    DiagList diags;
    diag_init(&diags);
    Registry reg;
    registry_init(&reg);
    if (!catalog_register(&reg, &diags)) {
        diag_print(&diags, stderr);
        return 2;
    }
    int rc = cmd(&reg, argc - 1, argv + 1);
    registry_free(&reg);
    diag_free(&diags);
    return rc;
}

bool option_number(const char *s, double *out)
{
    char *end;
    errno = 0;
    *out = strtod(s, &end);
    return end != s && *end == '\0' && !errno && isfinite(*out);
}

bool option_size(const char *s, int *width, int *height)
{
    int w, h;
    char tail;
    if (sscanf(s, "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > 8192 || h > 8192)
        return false;
    *width = w;
    *height = h;
    return true;
}

int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int option_script(const char *cmd, int argc, char **argv, int *k, ScriptOptions *o)
{
    const char *a = argv[*k];
    bool timeout = strcmp(a, "--script-timeout") == 0;
    if (!timeout && strcmp(a, "--script-memory") != 0)
        return 0;
    double v;
    if (*k + 1 >= argc) {
        fprintf(stderr, "vrml %s: %s needs a value\n", cmd, a);
        return -1;
    }
    const char *arg = argv[++*k];
    if (!option_number(arg, &v) || (timeout ? !(v > 0.0) : !(v >= 1.0 && v <= 1048576.0))) {
        fprintf(stderr, "vrml %s: %s wants %s, found '%s'\n", cmd, a,
                timeout ? "seconds > 0" : "megabytes (1-1048576)", arg);
        return -1;
    }
    if (timeout)
        o->timeout = v;
    else
        o->memory = (size_t)v << 20;
    return 1;
}

int option_net(const char *cmd, int argc, char **argv, int *k, UrlOptions *o)
{
    const char *a = argv[*k];
    if (strcmp(a, "--no-cache") == 0 || strcmp(a, "--offline") == 0) {
        *(a[2] == 'n' ? &o->net.no_cache : &o->net.offline) = true;
        return 1;
    }
    bool bytes = strcmp(a, "--max-fetch") == 0;
    if (!bytes && strcmp(a, "--net-timeout") != 0)
        return 0;
    if (*k + 1 >= argc) {
        fprintf(stderr, "vrml %s: %s needs a value\n", cmd, a);
        return -1;
    }
    const char *arg = argv[++*k];
    double v;
    if (!option_number(arg, &v) || (bytes ? !(v >= 1 && v <= 9e18 && v == floor(v)) : !(v > 0 && v <= 86400))) {
        fprintf(stderr, "vrml %s: %s wants %s, found '%s'\n", cmd, a,
                bytes ? "a whole number of bytes >= 1" : "seconds > 0 (at most 86400)", arg);
        return -1;
    }
    if (bytes)
        o->net.max_bytes = (long long)v;
    else
        o->net.timeout = v;
    return 1;
}

void load_world_parts(World *w, const Loader *loader, Unimplemented *missing, unsigned uses, DiagList *diags)
{
    Scene *s = world_scene(w);
    size_t before = s->node_count;
    world_set_loader(w, loader);
    inline_load_all(w);
    if (!inline_attach(w))
        diag_add(diags, DIAG_WARNING, s->url, 0, 0, "out of memory: Inlines made while the world runs are not read");
    unimplemented_warn(missing, s, before, uses, diags);
}
