/* What each standard node type does beyond its fields, in one table
 * indexed by the type (StandardNode, catalog.h): its behaviour (events,
 * ticks, binding; src/events/world.h), for geometry the builder of its
 * mesh, and what the runtime does not do yet for it (unimplemented.h).
 * A type without one has NULL there. */
#ifndef VRML_NODE_TRAITS_H
#define VRML_NODE_TRAITS_H

#include "behaviours.h"
#include "mesh.h"

typedef bool (*MeshBuildFn)(const Node *n, const MeshEnv *env, Mesh *out);

typedef struct {
    const NodeBehaviour *behaviour;
    MeshBuildFn mesh;
    bool mesh_unique;             /* its builder's vertices are distinct
                                     but for a rare few: mesh_weld, which
                                     would find little to merge, is
                                     skipped (Text) */
    const char *missing;          /* what is not implemented yet, a phrase
                                     after the type's name; NULL: none */
    unsigned missing_in;          /* MISSING_* (unimplemented.h) it affects */
    bool (*missing_here)(const Node *n); /* only nodes where it is true
                                            (NULL: every node) */
} NodeTraits;

/* The traits of a standard type; the empty traits for -1 (PROTO types). */
const NodeTraits *node_traits(int standard);

#endif
