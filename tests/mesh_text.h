/* For the mesh tests (test_mesh.c, test_mesh_bvh.c): the mesh of a world
 * text's first node, a geometry node or a Shape holding one. Include
 * after test_util.h. */
#ifndef VRML_TESTS_MESH_TEXT_H
#define VRML_TESTS_MESH_TEXT_H

#include "../src/nodes/fonts.h"
#include "../src/nodes/mesh.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* body: the world without its header. Text's glyphs come from fonts,
 * warnings go to diags (NULL: none kept). The scene is freed before it
 * returns (a Mesh never points into it). The text may be long. */
static inline bool mesh_from_text_with(const char *body, Fonts *fonts, DiagList *diags, Mesh *m)
{
    size_t size = strlen(body) + 32;
    char *text = malloc(size);
    assert_non_null(text);
    snprintf(text, size, "#VRML V2.0 utf8\n%s", body);
    Parsed p;
    parsed_text(&p, text);
    free(text);
    if (!p.scene)
        diag_print(&p.diags, stderr);
    assert_non_null(p.scene);
    const Node *n = top_node(p.scene, 0);
    assert_non_null(n);
    if (strcmp(n->type->name, "Shape") == 0)
        n = field_of(n, "geometry")->u.node;
    bool ok = mesh_build(n, fonts, m, diags, "t.wrl");
    parsed_free(&p);
    return ok;
}

static inline bool mesh_from_text(const char *body, Mesh *m)
{
    Fonts *fonts = fonts_new();
    bool ok = mesh_from_text_with(body, fonts, NULL, m);
    fonts_free(fonts);
    return ok;
}

#endif
