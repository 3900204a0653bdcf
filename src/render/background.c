/* The Background (background.h). */
#include "background.h"

#include "../nodes/catalog.h"
#include "plan.h"
#include "shaders.h"

#include <string.h>

bool background_init(Background *b, char *err, size_t errn)
{
    memset(b, 0, sizeof *b);
    name_map_init(&b->program.locations);
    b->program.id = program_link("", background_vertex_shader, background_fragment_shader, false, err, errn);
    if (!b->program.id)
        return false;
    glGenVertexArrays(1, &b->vao);
    return true;
}

void background_free(Background *b)
{
    if (b->program.id)
        glDeleteProgram(b->program.id);
    name_map_free(&b->program.locations);
    if (b->vao)
        glDeleteVertexArrays(1, &b->vao);
    memset(b, 0, sizeof *b);
}

static int capped(const Value *v)
{
    return (int)(v->u.mf.count < BACKGROUND_MAX_COLORS ? v->u.mf.count : BACKGROUND_MAX_COLORS);
}

bool background_colours_cut(const Node *bg)
{
    static const int fields[4] = { F_Background_skyColor, F_Background_groundColor, F_Background_skyAngle,
                                   F_Background_groundAngle };
    for (int k = 0; k < 4; k++)
        if (bg->values[fields[k]].u.mf.count > BACKGROUND_MAX_COLORS)
            return true;
    return false;
}

/* The panorama's faces that have images, bound to texture units 1 to 6
 * (BackgroundFace order); the mask of them. */
static int bind_faces(Program *p, const Node *bg, Textures *ts)
{
    static const char *const names[BACKGROUND_FACES] = { "u_back", "u_bottom", "u_front",
                                                         "u_left", "u_right", "u_top" };
    int mask = 0;
    size_t slots[BACKGROUND_FACES];
    /* all made first: making one binds it to the active unit */
    for (int face = 0; face < BACKGROUND_FACES; face++)
        slots[face] = ts ? textures_for_face(ts, bg, face) : NO_INDEX;
    for (int face = 0; face < BACKGROUND_FACES; face++) {
        glUniform1i(program_loc(p, names[face]), 1 + face);
        glActiveTexture(GL_TEXTURE1 + (GLenum)face);
        /* none: nothing a later pass renders into stays bound for it */
        glBindTexture(GL_TEXTURE_2D, slots[face] == NO_INDEX ? 0 : ts->items[slots[face]].id);
        mask |= (slots[face] != NO_INDEX) << face;
    }
    glActiveTexture(GL_TEXTURE0);
    return mask;
}

void background_draw(Background *b, const Frame *f, const Mat4 *projection, Textures *ts)
{
    const Node *bg = f->background;
    if (!bg)
        return;
    Program *p = &b->program;
    glUseProgram(p->id);
    const Value *sky = &bg->values[F_Background_skyColor], *ground = &bg->values[F_Background_groundColor];
    const Value *sa = &bg->values[F_Background_skyAngle], *ga = &bg->values[F_Background_groundAngle];
    int ns = capped(sky), ng = capped(ground), nsa = capped(sa), nga = capped(ga);
    glUniform1i(program_loc(p, "u_sky_count"), ns);
    glUniform1i(program_loc(p, "u_ground_count"), ng);
    if (ns)
        glUniform3fv(program_loc(p, "u_sky"), ns, sky->u.mf.data);
    if (ng)
        glUniform3fv(program_loc(p, "u_ground"), ng, ground->u.mf.data);
    if (nsa)
        glUniform1fv(program_loc(p, "u_sky_angle"), nsa, sa->u.mf.data);
    if (nga)
        glUniform1fv(program_loc(p, "u_ground_angle"), nga, ga->u.mf.data);
    /* directions: clip -> eye -> world (rotation only) -> background */
    Mat4 rot = f->view, bgrot = f->background_model, vp, inv;
    rot.m[12] = rot.m[13] = rot.m[14] = 0.0;
    bgrot.m[12] = bgrot.m[13] = bgrot.m[14] = 0.0;
    mat4_mul(projection, &rot, &vp);
    mat4_mul(&vp, &bgrot, &vp);
    if (!mat4_invert(&vp, &inv))
        return;
    float m[16];
    mat4_to_float(&inv, m);
    glUniformMatrix4fv(program_loc(p, "u_inverse_rotation"), 1, GL_FALSE, m);
    glUniform1i(program_loc(p, "u_faces"), bind_faces(p, bg, ts));
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE); /* a mirrored shape of the last frame left GL_CW */
    glBindVertexArray(b->vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
}
