/* What each standard node type does beyond its fields, in one table
 * indexed by the type (StandardNode, catalog.h): its behaviour (events,
 * ticks, binding; src/events/world.h) and, for geometry, the builder of
 * its mesh. A type without either has NULL there. */
#ifndef VRML_NODE_TRAITS_H
#define VRML_NODE_TRAITS_H

#include "behaviours.h"
#include "mesh.h"

typedef bool (*MeshBuildFn)(const Node *n, Mesh *out);

typedef struct {
    const NodeBehaviour *behaviour;
    MeshBuildFn mesh;
} NodeTraits;

/* The traits of a standard type; the empty traits for -1 (PROTO types). */
const NodeTraits *node_traits(int standard);

#endif
