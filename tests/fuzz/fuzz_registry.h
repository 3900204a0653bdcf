/* The fuzz targets' registry of the standard node types. */
#ifndef VRML_FUZZ_REGISTRY_H
#define VRML_FUZZ_REGISTRY_H

#include "../../src/core/registry.h"
#include "../../src/nodes/catalog.h"

#include <stdio.h>
#include <stdlib.h>

/* The standard node types are the same for every input and take a while to
 * build (catalog_register parses every default), so they are built once per
 * process, on the first call, and kept for the process's lifetime. This
 * static is a fuzz-harness convenience only: it is never written after
 * initialisation, the parser only reads it (const Registry *), and it stays
 * reachable until exit, so LeakSanitizer does not count it. */
static inline const Registry *standard_registry(void)
{
    static Registry reg;
    static int ready; /* 0: not yet, 1: built */
    if (!ready) {
        DiagList d;
        diag_init(&d);
        registry_init(&reg);
        if (!catalog_register(&reg, &d)) {
            diag_print(&d, stderr);
            fputs("fuzz: cannot build the node catalogue\n", stderr);
            abort();
        }
        diag_free(&d);
        ready = 1;
    }
    return &reg;
}

#endif
