/* The renderer: the passes of a frame, in order (renderer.h). What each
 * pass draws with lives beside it: the plan (plan.h), programs
 * (programs.h), geometry and textures on the GPU (gpu_geometry.h,
 * textures.h), light lists (light_lists.h), appearance, background,
 * camera, framebuffers and depth peeling (peel.h). */
#include "renderer.h"

#include "../core/alloc.h"
#include "../nodes/catalog.h"
#include "appearance.h"
#include "background.h"
#include "camera.h"
#include "framebuffers.h"
#include "gl.h"
#include "gpu_geometry.h"
#include "light_lists.h"
#include "light_params.h"
#include "peel.h"
#include "plan.h"
#include "programs.h"
#include "shaders.h"
#include "textures.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(RENDER_PROGRAMS_MAX == PROGRAMS_MAX, "one bound on programs");

struct Renderer {
    Programs programs;
    LightLists light_lists;
    GpuGeometry geometry;
    Textures textures;
    Background background;
    Framebuffers framebuffers;
    Peel peel;
    GLuint empty_vao;        /* for full-screen passes */
    RenderLighting lighting;
    RenderCulling culling;
    int peel_layers;         /* renderer_set_peel_layers */
    RenderStats stats;       /* of the last frame */
    unsigned frame;
    Fog fog;                 /* this frame's */
    uint64_t *warned;        /* node keys warned of, for "once each"; a
                                scene's key (scene_key) for its lights */
    size_t nwarned, warned_cap;
};

/* A key no node has, for what is warned of once a scene. */
static uint64_t scene_key(const Node *any) { return (uint64_t)any->serial << 32 | UINT32_MAX; }

/* Whether this is the first warning about the node with key k. */
static bool first_warning(Renderer *r, uint64_t k)
{
    for (size_t j = 0; j < r->nwarned; j++)
        if (r->warned[j] == k)
            return false;
    if (GROW(r->warned, r->warned_cap, r->nwarned + 1, 8))
        r->warned[r->nwarned++] = k;
    return true;
}

Renderer *renderer_new(DiagList *diags)
{
    char err[1024] = "out of memory";
    size_t errn = sizeof err;
    Renderer *r = calloc(1, sizeof *r);
    if (!r) {
        diag_add(diags, DIAG_ERROR, "(renderer)", 0, 0, "%s", err);
        return NULL;
    }
    programs_init(&r->programs);
    gpu_geometry_init(&r->geometry);
    textures_init(&r->textures);
    r->peel_layers = RENDER_PEEL_LAYERS;
    /* the background and the commonest variant (lit, the headlight) at
     * once: a broken GL shows here */
    char defines[512];
    static const int headlight[3] = { 1, 0, 0 };
    shader_variant_defines(SHADER_LIT, headlight, defines, sizeof defines);
    GLuint lit = program_link(defines, shape_vertex_shader, shape_fragment_shader, true, err, errn);
    if (!lit || !programs_add(&r->programs, SHADER_LIT, headlight, lit) ||
        !background_init(&r->background, err, errn)) {
        if (lit && r->programs.count == 0) {
            glDeleteProgram(lit);
            snprintf(err, errn, "out of memory");
        }
        diag_add(diags, DIAG_ERROR, "(renderer)", 0, 0, "%s", err);
        renderer_free(r);
        return NULL;
    }
    glGenVertexArrays(1, &r->empty_vao);
    return r;
}

void renderer_reset(Renderer *r)
{
    gpu_geometry_reset(&r->geometry);
    textures_reset(&r->textures);
    r->nwarned = 0; /* as a new renderer, it warns again */
}

void renderer_free(Renderer *r)
{
    if (!r)
        return;
    gpu_geometry_free(&r->geometry);
    textures_free(&r->textures);
    programs_free(&r->programs);
    framebuffers_release(&r->framebuffers);
    peel_release(&r->peel);
    if (r->peel.composite)
        glDeleteProgram(r->peel.composite);
    if (r->peel.resolve)
        glDeleteProgram(r->peel.resolve);
    background_free(&r->background);
    if (r->empty_vao)
        glDeleteVertexArrays(1, &r->empty_vao);
    free(r->warned);
    free(r);
}

static void set_fog(Program *p, const Fog *fog)
{
    float c[3] = { (float)fog->color[0], (float)fog->color[1], (float)fog->color[2] }, m[16];
    program_set_vec3(p, "u_fog_color", c);
    glUniform1f(program_loc(p, "u_fog_range"), (float)fog->visibility_range);
    affine_to_float(&fog->to_local, m);
    glUniformMatrix4fv(program_loc(p, "u_fog_to_local"), 1, GL_FALSE, m);
}

/* The program of a shape variant or of the light pass for shapes with
 * these lights (lights[kind]: how many), in use, with this frame's
 * uniforms set. */
static Program *use_program(Renderer *r, unsigned key, bool light_pass, const int lights[3], const Frame *f,
                            const Camera *cam, char *err, size_t errn)
{
    size_t linked = r->programs.linked;
    Program *p = programs_use(&r->programs, key, light_pass, lights, err, errn);
    r->stats.programs_linked += r->programs.linked - linked;
    if (p && p->frame != r->frame) {
        p->frame = r->frame;
        glUniformMatrix4fv(program_loc(p, "u_view_projection"), 1, GL_FALSE, cam->view_projection16);
        float eye[3] = { (float)f->eye[0], (float)f->eye[1], (float)f->eye[2] };
        program_set_vec3(p, "u_eye", eye);
        if (key >> SHADER_FOG_SHIFT)
            set_fog(p, &r->fog);
    }
    return p;
}

/* How a shape is drawn (peel.h): as usual (opaque, sorted, or a layer's
 * colour pass); the depth pass of the first layer or of a later one (only
 * what lies behind the layer before); behind the last layer. */
typedef enum { PEEL_NONE, PEEL_DEPTH_FIRST, PEEL_DEPTH_NEXT, PEEL_BEHIND } PeelPass;

/* Whether a mesh or batch of count indices is culled on the CPU. */
static bool culls(const Renderer *r, GLsizei count)
{
    return r->culling == RENDER_CULLING_ALL ||
           (r->culling == RENDER_CULLING_AUTO && count / 3 >= RENDER_CULLING_MIN_TRIANGLES);
}

/* Draws one Drawable, forward or into the G-buffer, with the blending and
 * depth writes the caller set. */
static bool draw_drawable(Renderer *r, const Frame *f, const Draw *draws, const Drawable *dr, const Camera *cam,
                          int width, int height, PeelPass peel, char *err, size_t errn)
{
    const DrawItem *d = draws[dr->first].item;
    const MeshFacts *m = draws[dr->first].mesh;
    GpuMesh *gm = (GpuMesh *)m; /* a Draw's mesh is a GpuMesh's facts */
    GpuBatch *batch = dr->batch != NO_INDEX ? &r->geometry.batches[dr->batch] : NULL;
    /* the G-buffer holds colours before fog: the light pass fogs */
    unsigned key = dr->light_set ? (dr->key & ((1u << SHADER_FOG_SHIFT) - 1)) | SHADER_GBUFFER : dr->key;
    if (peel == PEEL_DEPTH_FIRST || peel == PEEL_DEPTH_NEXT)
        key = (key & (SHADER_BATCHED | SHADER_TEXTURED)) | SHADER_PEEL_DEPTH; /* alpha, no colour */
    else if (peel == PEEL_BEHIND)
        key |= SHADER_PEEL;
    static const int no_lights[3] = { 0, 0, 0 };
    const LightList *lights =
        (key & SHADER_LIT) && !(key & SHADER_GBUFFER) ? light_list_of(&r->light_lists, r->frame, f, d) : NULL;
    Program *p = use_program(r, key, false, lights ? lights->count : no_lights, f, cam, err, errn);
    if (!p)
        return false;
    if (!batch)
        appearance_set(p, d, m, dr->texture != NO_INDEX ? &r->textures.items[dr->texture] : NULL);
    if (peel != PEEL_NONE) {
        glUniform1i(program_loc(p, "u_peel_test"), peel == PEEL_DEPTH_NEXT);
        glUniform1i(program_loc(p, "u_peel_z"), PEEL_Z_UNIT);
        glUniform1i(program_loc(p, "u_opaque_z"), PEEL_OPAQUE_UNIT);
    }
    if (!batch) {
        float m16[16];
        mat4_to_float(&d->model, m16);
        glUniformMatrix4fv(program_loc(p, "u_model"), 1, GL_FALSE, m16);
        Mat4 nm;
        mat4_normal_matrix(&d->model, &nm);
        float n9[9] = { (float)nm.m[0], (float)nm.m[1], (float)nm.m[2], (float)nm.m[4], (float)nm.m[5],
                        (float)nm.m[6], (float)nm.m[8], (float)nm.m[9], (float)nm.m[10] };
        glUniformMatrix3fv(program_loc(p, "u_normal_matrix"), 1, GL_FALSE, n9);
    }
    if (lights)
        light_list_upload(p, lights);
    /* 4.6.3.4: solid shapes cull back faces; others are lit on both
     * sides. A mirroring transform turns the winding around. */
    bool mirrored = mat4_det3(&d->model) < 0.0;
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    if (m->solid && m->primitive == MESH_TRIANGLES) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glUniform1i(program_loc(p, "u_two_sided"), !m->solid);
    CullView view = { d->model, cam->view_projection, width, height, m->solid && m->primitive == MESH_TRIANGLES,
                      mirrored };
    if (batch) {
        mat4_identity(&view.model); /* world-space vertices */
        GLuint ebo;
        GLsizei count;
        gpu_culled_batch_indices(batch, culls(r, batch->index_count), &view, &ebo, &count,
                                 &r->stats.triangles_culled);
        glBindVertexArray(batch->vao);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
        if (count)
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, NULL);
        r->stats.triangles_drawn += (size_t)count / 3;
        return true;
    }
    gpu_mesh_on_gpu(gm);
    GLuint ebo = gm->buffers[4];
    GLsizei count = (GLsizei)m->index_count;
    if (m->primitive == MESH_TRIANGLES)
        gpu_culled_indices(&gm->culled, culls(r, count), &view, m->cpu_positions, m->cpu_vertices, m->cpu_indices,
                           count, &ebo, &count, &r->stats.triangles_culled);
    glBindVertexArray(gm->vao);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
    if (!gm->has_normals)
        glVertexAttrib3f(1, 0, 0, 1);
    GLenum prim = m->primitive == MESH_TRIANGLES ? GL_TRIANGLES : m->primitive == MESH_LINES ? GL_LINES : GL_POINTS;
    if (count)
        glDrawElements(prim, count, GL_UNSIGNED_INT, NULL);
    if (prim == GL_TRIANGLES)
        r->stats.triangles_drawn += (size_t)count / 3;
    return true;
}

/* The deferred light pass: per set of lights, the pixels of that set
 * (stencil) lit from the G-buffer, into the colour buffer bound. */
static bool light_pass(Renderer *r, const Frame *f, const DrawItem *const *sets, int nsets, const Camera *cam,
                       char *err, size_t errn)
{
    static const char *const samplers[GBUFFER_TARGETS] = { "u_g_position", "u_g_normal", "u_g_diffuse",
                                                            "u_g_specular", "u_g_emissive" };
    for (int k = 0; k < GBUFFER_TARGETS; k++) {
        glActiveTexture(GL_TEXTURE1 + (GLenum)k);
        glBindTexture(GL_TEXTURE_2D, r->framebuffers.targets[k]);
    }
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBindVertexArray(r->empty_vao);
    bool ok = true;
    for (int k = 0; k < nsets && ok; k++) {
        const LightList *lights = light_list_of(&r->light_lists, r->frame, f, sets[k]);
        Program *p = use_program(r, (unsigned)r->fog.kind << SHADER_FOG_SHIFT, true, lights->count, f, cam, err,
                                 errn);
        ok = p != NULL;
        if (ok) {
            for (int t = 0; t < GBUFFER_TARGETS; t++)
                glUniform1i(program_loc(p, samplers[t]), 1 + t);
            light_list_upload(p, lights);
            glStencilFunc(GL_EQUAL, k + 1, 0xFF);
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
    for (int k = 0; k < GBUFFER_TARGETS; k++) {
        glActiveTexture(GL_TEXTURE1 + (GLenum)k);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    return ok;
}

/* The two full-screen programs of depth peeling, linked when first
 * needed. */
static bool peel_programs(Renderer *r, DiagList *diags)
{
    Peel *p = &r->peel;
    if (p->programs_failed)
        return false; /* not tried every frame */
    char err[512] = "";
    if (!p->composite && (p->composite = program_link("", full_screen_vertex_shader, peel_composite_fragment_shader,
                                                      false, err, sizeof err)))
        r->stats.programs_linked++;
    if (p->composite && !p->resolve &&
        (p->resolve = program_link("", full_screen_vertex_shader, peel_resolve_fragment_shader, false, err,
                                   sizeof err)))
        r->stats.programs_linked++;
    p->programs_failed = !p->composite || !p->resolve;
    if (p->programs_failed) /* the frames go on, blending in shape order */
        diag_add(diags, DIAG_WARNING, "(renderer)", 0, 0,
                 "transparent shapes are blended in shape order, not depth-peeled: %s", err);
    return !p->programs_failed;
}

/* The transparent drawables, after the opaque ones: peeled (peel.h) in
 * the renderer's own colour framebuffer when the peeling buffers can be
 * had; behind the last layer, or without the buffers, blended farthest
 * box centre first. */
static bool draw_transparent(Renderer *r, const Frame *f, const Draw *draws, const Drawable *drs, size_t n,
                             const Camera *cam, int width, int height, bool own, DiagList *diags, char *err,
                             size_t errn)
{
    Peel *pl = &r->peel;
    GLuint colour_fbo = own ? r->framebuffers.colour_fbo : 0;
    bool peel = own && r->peel_layers > 0 && peel_programs(r, diags) && peel_size(pl, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, colour_fbo); /* peel_size may have bound another */
    bool ok = true;
    int layer = 0;
    if (peel) {
        peel_begin(pl, colour_fbo);
        for (; layer < r->peel_layers && ok; layer++) {
            peel_layer_depth(pl, layer);
            PeelPass pass = layer ? PEEL_DEPTH_NEXT : PEEL_DEPTH_FIRST;
            for (size_t k = 0; k < n && ok; k++)
                ok = draw_drawable(r, f, draws, &drs[k], cam, width, height, pass, err, errn);
            if (!peel_layer_colour(pl, layer))
                break;
            for (size_t k = 0; k < n && ok; k++)
                ok = draw_drawable(r, f, draws, &drs[k], cam, width, height, PEEL_NONE, err, errn);
            peel_layer_end(pl, layer);
        }
        r->stats.peel_layers = layer;
        if (layer == r->peel_layers)
            peel_behind(pl, r->framebuffers.colour);
        else
            glBindFramebuffer(GL_FRAMEBUFFER, colour_fbo);
    }
    if (ok && (!peel || layer == r->peel_layers)) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glEnable(GL_DEPTH_TEST);
        if (!peel)
            glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        for (size_t k = 0; k < n && ok; k++)
            ok = draw_drawable(r, f, draws, &drs[k], cam, width, height, peel ? PEEL_BEHIND : PEEL_NONE, err, errn);
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    if (peel)
        peel_resolve(pl, colour_fbo);
    return ok;
}

void renderer_set_peel_layers(Renderer *r, int n) { r->peel_layers = n < 0 ? 0 : n; }
void renderer_set_lighting(Renderer *r, RenderLighting how) { r->lighting = how; }
void renderer_set_culling(Renderer *r, RenderCulling how) { r->culling = how; }
void renderer_set_images(Renderer *r, TextureImages *images)
{
    r->textures.images = images;
    if (images) {
        GLint max = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
        images->max_size = max;
    }
}
void renderer_keep_programs(Renderer *r, size_t n) { programs_keep(&r->programs, n); }
RenderStats renderer_stats(const Renderer *r) { return r->stats; }

/* The frame's draws: a mesh for each shape that has one, whether it
 * blends, and its texture; in plan order. n: how many. */
static Draw *plan_draws(Renderer *r, const Frame *f, size_t *n, DiagList *diags)
{
    Draw *draws = calloc(f->count ? f->count : 1, sizeof *draws);
    size_t *slots = malloc((f->count ? f->count : 1) * sizeof *slots);
    if (!draws || !slots) {
        free(draws);
        free(slots);
        return NULL;
    }
    /* the cache may grow (and move) while meshes are made: keep slots
     * until every mesh is there */
    *n = 0;
    for (size_t k = 0; k < f->count; k++) {
        size_t s = gpu_mesh_for(&r->geometry, f->items[k].geometry, diags, f->base_url);
        if (s != NO_INDEX && r->geometry.meshes[s].facts.index_count > 0) {
            slots[*n] = s;
            draws[(*n)++] = (Draw){ &f->items[k], NULL, 0.0, 0, false, NO_INDEX };
        }
    }
    for (size_t k = 0; k < *n; k++)
        draws[k].mesh = &r->geometry.meshes[slots[k]].facts;
    free(slots);
    return draws;
}

/* The draw calls: a run of batchable draws becomes one. *deferrable: the
 * triangles of the opaque lit ones. */
static size_t plan_drawables(Renderer *r, const Frame *f, const Draw *draws, size_t n, Drawable *drs,
                             size_t *deferrable)
{
    size_t nd = 0;
    *deferrable = 0;
    for (size_t k = 0; k < n; k++) {
        const MeshFacts *m = draws[k].mesh;
        size_t run = plan_batch_run(f, draws, n, k);
        Drawable *dr = &drs[nd++];
        memset(dr, 0, sizeof *dr);
        dr->first = k;
        dr->batch = run >= 2 ? gpu_batch_for(&r->geometry, draws + k, run) : NO_INDEX;
        dr->count = dr->batch != NO_INDEX ? run : 1;
        dr->texture = draws[k].texture;
        dr->key = dr->batch != NO_INDEX ? SHADER_LIT | SHADER_BATCHED | (unsigned)r->fog.kind << SHADER_FOG_SHIFT
                                        : appearance_key(r->fog.kind, draws[k].item, m, &dr->texture);
        dr->transparent = draws[k].transparent;
        if ((dr->key & SHADER_LIT) && !dr->transparent)
            *deferrable += dr->batch != NO_INDEX ? (size_t)r->geometry.batches[dr->batch].index_count / 3
                                                 : (size_t)m->index_count / 3;
        k += dr->count - 1;
    }
    return nd;
}

/* What the frame drew as the world does not say: each once. */
static void frame_warnings(Renderer *r, const Frame *f, DiagList *diags)
{
    const char *file = f->base_url ? f->base_url : "(world)";
    if (r->light_lists.dropped && f->nlights && first_warning(r, scene_key(f->lights[0].node))) {
        diag_add(diags, DIAG_WARNING, file, 0, 0,
                 "%zu light%s more than the %d the shaders take shine on a shape; the last ones in the file do "
                 "not light it",
                 r->light_lists.dropped, r->light_lists.dropped == 1 ? "" : "s", SHADER_MAX_LIGHTS);
    }
    const Node *bg = f->background;
    if (bg && background_colours_cut(bg) && first_warning(r, node_key(bg)))
        scene_diag(diags, DIAG_WARNING, file, bg, "Background: more than %d sky or ground colours or angles; "
                   "the ones past %d are not drawn", BACKGROUND_MAX_COLORS, BACKGROUND_MAX_COLORS);
}

bool renderer_draw(Renderer *r, const Frame *f, int width, int height, DiagList *diags)
{
    char err[1024] = "out of memory";
    size_t errn = sizeof err;
    const char *file = f->base_url ? f->base_url : "(world)";
    gpu_geometry_begin_frame(&r->geometry);
    textures_begin_frame(&r->textures);
    r->light_lists.dropped = 0;
    size_t n = 0;
    Draw *draws = plan_draws(r, f, &n, diags);
    Drawable *drs = draws ? malloc((n ? n : 1) * sizeof *drs) : NULL;
    if (!drs) {
        free(draws);
        diag_add(diags, DIAG_ERROR, file, 0, 0, "out of memory");
        return false;
    }
    Camera cam;
    camera_setup(&cam, f, draws, n, width, height);
    r->frame++;
    fog_params(f, &r->fog);
    if (!(r->fog.visibility_range > 0.0))
        r->fog.kind = FOG_NONE; /* Table 4.8: no fog */
    for (size_t k = 0; k < n; k++)
        draws[k].transparent = appearance_blends(&r->textures, draws[k].item, draws[k].mesh, &draws[k].texture);
    plan_order(f, draws, n);
    size_t deferrable;
    size_t nd = plan_drawables(r, f, draws, n, drs, &deferrable);
    bool deferred = r->lighting == RENDER_LIGHTING_DEFERRED ? deferrable > 0
                  : r->lighting == RENDER_LIGHTING_AUTO &&
                        deferrable > DEFERRED_TRIANGLES_PER_PIXEL * (double)width * height;
    /* without memory for our buffers, straight into the context's, and
     * without memory for the G-buffer, all forward */
    Framebuffers *fb = &r->framebuffers;
    bool own = framebuffers_size(fb, width, height);
    const DrawItem *sets[GBUFFER_MAX_SETS];
    int nsets = deferred && own && framebuffers_gbuffer(fb)
                    ? plan_light_sets(f, draws, drs, nd, sets, GBUFFER_MAX_SETS)
                    : 0;
    memset(&r->stats, 0, sizeof r->stats);
    r->stats.light_sets = nsets;
    glBindFramebuffer(GL_FRAMEBUFFER, own ? fb->colour_fbo : 0);
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    background_draw(&r->background, f, &cam.projection, &r->textures);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    bool ok = true;
    size_t k = 0;
    if (nsets) {
        /* the opaque shapes in scene order, as forward: the deferred ones
         * into the G-buffer, the others into the colour; each pixel's
         * stencil names its set of lights, 0 for none */
        glBindFramebuffer(GL_FRAMEBUFFER, fb->gbuffer_fbo);
        glEnable(GL_STENCIL_TEST);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        for (; k < nd && ok && !drs[k].transparent; k++) {
            for (GLuint b = 0; b <= GBUFFER_TARGETS; b++) {
                GLboolean on = (b > 0) == (drs[k].light_set > 0);
                glColorMaski(b, on, on, on, on);
            }
            glStencilFunc(GL_ALWAYS, drs[k].light_set, 0xFF);
            ok = draw_drawable(r, f, draws, &drs[k], &cam, width, height, PEEL_NONE, err, errn);
        }
        for (GLuint b = 0; b <= GBUFFER_TARGETS; b++)
            glColorMaski(b, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glBindFramebuffer(GL_FRAMEBUFFER, fb->colour_fbo);
        ok = ok && light_pass(r, f, sets, nsets, &cam, err, errn);
        glDisable(GL_STENCIL_TEST);
        glEnable(GL_DEPTH_TEST);
    }
    for (; k < nd && ok && !drs[k].transparent; k++)
        ok = draw_drawable(r, f, draws, &drs[k], &cam, width, height, PEEL_NONE, err, errn);
    if (ok && k < nd)
        ok = draw_transparent(r, f, draws, drs + k, nd - k, &cam, width, height, own, diags, err, errn);
    if (own) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fb->colour_fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    free(drs);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    free(draws);
    textures_end_frame(&r->textures);
    frame_warnings(r, f, diags);
    if (!gpu_geometry_end_frame(&r->geometry) && ok) {
        snprintf(err, errn, "out of memory");
        ok = false;
    }
    GLenum e = ok ? glGetError() : GL_NO_ERROR;
    if (e != GL_NO_ERROR) {
        snprintf(err, errn, "GL error 0x%x", (unsigned)e);
        ok = false;
    }
    if (!ok)
        diag_add(diags, DIAG_ERROR, file, 0, 0, "the frame could not be drawn: %s", err);
    return ok;
}
