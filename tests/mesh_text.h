/* For the mesh tests (test_mesh.c, test_mesh_bvh.c): the mesh of a world
 * text's first node, a geometry node or a Shape holding one. Include
 * after test_util.h. */
#ifndef VRML_TESTS_MESH_TEXT_H
#define VRML_TESTS_MESH_TEXT_H

#include "../src/nodes/mesh.h"

#include <stdio.h>
#include <string.h>

/* body: the world without its header. The scene is freed before it
 * returns (a Mesh never points into it). */
static bool mesh_from_text(const char *body, Mesh *m)
{
    char text[8192];
    snprintf(text, sizeof text, "#VRML V2.0 utf8\n%s", body);
    Parsed p;
    parsed_text(&p, text);
    if (!p.scene)
        diag_print(&p.diags, stderr);
    assert_non_null(p.scene);
    const Node *n = top_node(p.scene, 0);
    assert_non_null(n);
    if (strcmp(n->type->name, "Shape") == 0)
        n = field_of(n, "geometry")->u.node;
    bool ok = mesh_build(n, m, NULL, NULL);
    parsed_free(&p);
    return ok;
}

#endif
