/* mesh_build's dispatch (by the traits table) and the field access the
 * builders share, which follows PROTO instances. The rest the builders
 * share has a file each: index runs and attributes (mesh_indices.c), the
 * growing mesh (mesh_builder.c), the polygon list (mesh_faces.c) and its
 * crease-angle normals (mesh_creases.c). */
#include "mesh.h"

#include "node_traits.h"

#include <stdlib.h>
#include <string.h>

/* ---- Dispatch ---- */

bool mesh_build(const Node *geometry, Fonts *fonts, Mesh *out, DiagList *diags, const char *file)
{
    memset(out, 0, sizeof *out);
    const Node *n = mesh_resolve(geometry);
    if (!n)
        return false; /* an EXTERNPROTO without a body: warned of when read */
    const NodeTraits *traits = node_traits(n->type->standard);
    if (!traits->mesh)
        return false; /* not geometry: warned of when read */
    MeshEnv env = { fonts, diags, file, geometry };
    if (traits->mesh(n, &env, out)) {
        if (!traits->mesh_unique)
            mesh_weld(out);
        return true;
    }
    mesh_free(out);
    if (diags)
        scene_diag(diags, DIAG_WARNING, file, geometry,
                   "%s: its mesh would have more than %u vertices, or memory ran out; not drawn", n->type->name,
                   (unsigned)MESH_MAX_VERTICES);
    return false;
}

void mesh_free(Mesh *m)
{
    free(m->positions);
    free(m->normals);
    free(m->colors);
    free(m->texcoords);
    free(m->indices);
    memset(m, 0, sizeof *m);
}

/* ---- Field access ---- */

const Node *mesh_resolve(const Node *n)
{
    /* 4.8.2: an instance is its first body node; the depth bound of
     * instantiation bounds this walk too */
    for (int depth = 0; n && depth <= SCENE_MAX_PROTO_DEPTH; depth++) {
        if (!n->type->proto)
            return n;
        if (!n->instance || n->instance->root_count == 0)
            return NULL;
        n = n->instance->roots[0];
    }
    return NULL;
}

const float *mesh_floats(const Node *n, int field, size_t *count)
{
    const Value *v = &n->values[field];
    *count = v->u.mf.count;
    return *count ? v->u.mf.data : NULL;
}

const int32_t *mesh_ints(const Node *n, int field, size_t *count)
{
    const Value *v = &n->values[field];
    *count = v->u.mf.count;
    return *count ? v->u.mf.data : NULL;
}

const float *mesh_property(const Node *n, int field, int type, int values, size_t *count)
{
    *count = 0;
    const Node *p = mesh_resolve(n->values[field].u.node);
    /* a node of another kind there is a warning when read: as if NULL */
    if (!p || p->type->standard != type)
        return NULL;
    return mesh_floats(p, values, count);
}

uint32_t mesh_signature(const Node *n)
{
    uint32_t s = n->changes * 2654435761u;
    static const WellKnownField parts[] = { WF_coord, WF_normal, WF_color, WF_texCoord };
    for (int k = 0; k < 4; k++) {
        const Value *v = n->type->well_known[parts[k]] >= 0 ? &n->values[n->type->well_known[parts[k]]] : NULL;
        const Node *p = v && v->type == VT_SFNode ? mesh_resolve(v->u.node) : NULL;
        if (p)
            s += (p->changes + 1u) * (uint32_t)(k + 3) * 40503u + (uint32_t)p->id;
    }
    return s;
}
