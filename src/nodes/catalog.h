/* The 54 standard node types (spec 6), from catalog.def. */
#ifndef VRML_CATALOG_H
#define VRML_CATALOG_H

#include "../core/diag.h"
#include "../core/registry.h"

/* Adds every standard type to r, parsing the defaults. Returns false (with
 * a diagnostic) if a default does not parse or memory runs out. */
bool catalog_register(Registry *r, DiagList *diags);

/* NodeType.standard of the standard types: STANDARD_Transform, ... */
typedef enum {
#define NODE(name, kinds) STANDARD_##name,
#define FIELD(access, type, name, def, allowed)
#define END_NODE(name)
#include "catalog.def"
#undef NODE
#undef FIELD
#undef END_NODE
    STANDARD_COUNT
} StandardNode;

#endif
