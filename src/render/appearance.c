/* Appearance (appearance.h). */
#include "appearance.h"

#include "../nodes/catalog.h"
#include "shaders.h"

#include <math.h>

bool appearance_blends(Textures *ts, const DrawItem *d, const MeshFacts *m, size_t *texture)
{
    *texture = NO_INDEX;
    if (!d->appearance)
        return false;
    const Node *mat = node_typed_in_field(d->appearance, WF_material, STANDARD_Material);
    const Node *tex = node_in_field(d->appearance, WF_texture);
    *texture = tex ? textures_for(ts, tex) : NO_INDEX;
    const GpuTexture *gt = *texture != NO_INDEX ? &ts->items[*texture] : NULL;
    if (gt && m->primitive == MESH_TRIANGLES && (gt->components == 2 || gt->components == 4))
        return gt->translucent;
    return mat && node_known(mat, WF_transparency)->u.f * 255.0f >= 0.5f;
}

unsigned appearance_key(FogKind fog, const DrawItem *d, const MeshFacts *m, size_t *texture)
{
    bool lines = m->primitive != MESH_TRIANGLES;
    const Node *material = d->appearance ? node_typed_in_field(d->appearance, WF_material, STANDARD_Material) : NULL;
    if (lines)
        *texture = NO_INDEX; /* 6.24, 6.36: lines and points are not textured */
    unsigned key = (unsigned)fog << SHADER_FOG_SHIFT;
    if (material && !lines)
        key |= SHADER_LIT;
    if (m->has_colors)
        key |= SHADER_VERTEX_COLOR;
    if (*texture != NO_INDEX)
        key |= SHADER_TEXTURED;
    return key;
}

/* 6.49 TextureTransform: Tc' = -C S R C T Tc, as a 3x3 matrix. */
static void texture_matrix(const Node *tt, float out[9])
{
    double m[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    if (tt) {
        const float *c = node_known(tt, WF_center)->u.v, *s = node_known(tt, WF_scale)->u.v;
        const float *t = node_known(tt, WF_translation)->u.v;
        double a = node_known(tt, WF_rotation)->u.f, ca = cos(a), sa = sin(a);
        /* applied to Tc in order: T, C, R, S, -C */
        double tx = t[0] + c[0], ty = t[1] + c[1];
        double r00 = ca * s[0], r01 = -sa * s[0], r10 = sa * s[1], r11 = ca * s[1];
        m[0] = r00, m[3] = r01, m[6] = r00 * tx + r01 * ty - c[0];
        m[1] = r10, m[4] = r11, m[7] = r10 * tx + r11 * ty - c[1];
    }
    for (int k = 0; k < 9; k++)
        out[k] = (float)m[k];
}

void appearance_set(Program *p, const DrawItem *d, const MeshFacts *m, const GpuTexture *gt)
{
    const Node *app = d->appearance;
    const Node *material = app ? node_typed_in_field(app, WF_material, STANDARD_Material) : NULL;
    const Node *tt = app ? node_typed_in_field(app, WF_textureTransform, STANDARD_TextureTransform) : NULL;
    bool lines = m->primitive != MESH_TRIANGLES;
    static const float white[3] = { 1, 1, 1 };
    if (material) {
        /* 6.24, 6.36: lines and points are unlit; without colours they take
         * the emissiveColor */
        program_set_vec3(p, "u_diffuse", node_known(material, lines ? WF_emissiveColor : WF_diffuseColor)->u.v);
        program_set_vec3(p, "u_specular", node_known(material, WF_specularColor)->u.v);
        program_set_vec3(p, "u_emissive", node_known(material, WF_emissiveColor)->u.v);
        glUniform1f(program_loc(p, "u_ambient_intensity"), node_known(material, WF_ambientIntensity)->u.f);
        glUniform1f(program_loc(p, "u_shininess"), node_known(material, WF_shininess)->u.f);
        glUniform1f(program_loc(p, "u_transparency"), node_known(material, WF_transparency)->u.f);
    } else {
        program_set_vec3(p, "u_diffuse", white); /* Table 4.5: unlit white */
        glUniform1f(program_loc(p, "u_transparency"), 0.0f);
    }
    if (gt) {
        glUniform1i(program_loc(p, "u_tex_components"), gt->components);
        float tm[9];
        texture_matrix(tt, tm);
        glUniformMatrix3fv(program_loc(p, "u_texture_matrix3"), 1, GL_FALSE, tm);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, gt->id);
        glUniform1i(program_loc(p, "u_texture"), 0);
    }
}
