/* The GL 3.3 core renderer, one for the OSMesa context and the GLFW
 * window alike. It reads the scene (never changes it): per frame the
 * lights and materials come from the current field values, and meshes
 * are rebuilt only when their geometry changed (Node.changes). */
#ifndef VRML_RENDERER_H
#define VRML_RENDERER_H

#include "../nodes/scene_walk.h"
#include "../core/diag.h"
#include "texture_images.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct Renderer Renderer;

/* A GL context must be current. NULL with an error in diags when GL
 * cannot compile the shaders or memory runs out. */
Renderer *renderer_new(DiagList *diags);
void renderer_free(Renderer *r);
/* Forgets every mesh, batch and texture, to free their memory at once,
 * and what it warned of (it warns again, as a new renderer would). The
 * caches are keyed by node_key, so a new scene need not call it: no node
 * of it is taken for one of a scene drawn before. */
void renderer_reset(Renderer *r);

/* How opaque lit shapes are lit (framebuffers.h): AUTO defers when they have
 * more than DEFERRED_TRIANGLES_PER_PIXEL triangles a pixel (measured: the
 * 1M-triangle mesh, 3.3 a pixel, takes 40% of the forward time deferred;
 * 10,000 boxes, 0.4 a pixel, take 25% more); the others force one way,
 * for tests and benchmarks. Both give the same pixels. */
typedef enum { RENDER_LIGHTING_AUTO, RENDER_LIGHTING_FORWARD, RENDER_LIGHTING_DEFERRED } RenderLighting;
#define DEFERRED_TRIANGLES_PER_PIXEL 1.0
void renderer_set_lighting(Renderer *r, RenderLighting how);

/* Which triangle meshes and batches are culled on the CPU (cull.h): AUTO
 * those of RENDER_CULLING_MIN_TRIANGLES or more; the others for tests and
 * benchmarks. The pixels are the same either way. */
typedef enum { RENDER_CULLING_AUTO, RENDER_CULLING_OFF, RENDER_CULLING_ALL } RenderCulling;
#define RENDER_CULLING_MIN_TRIANGLES 4096
void renderer_set_culling(Renderer *r, RenderCulling how);

/* The pixels of the frames' textures, made before each frame is drawn by
 * the image step (texture_images.h), which the host owns and which
 * feeds this renderer only (it frees uploaded pixels and learns the
 * GPU's largest texture); NULL (the default): every texture is drawn as
 * none. */
void renderer_set_images(Renderer *r, TextureImages *images);

/* Shader programs are linked per variant and per number of lights of
 * each kind, when first needed, and kept; past n of them (at most and by
 * default RENDER_PROGRAMS_MAX) the least recently used one goes. */
#define RENDER_PROGRAMS_MAX 64
void renderer_keep_programs(Renderer *r, size_t n);

/* Transparent shapes are blended per pixel in depth order by depth
 * peeling (peel.h), up to n layers (RENDER_PEEL_LAYERS by default); what
 * lies behind the last is blended in shape order, farthest box centre
 * first. 0 blends every transparent shape in that order, for tests. */
#define RENDER_PEEL_LAYERS 8
void renderer_set_peel_layers(Renderer *r, int n);

/* What the last frame did: sets of lights of its deferred pass (0: all
 * forward), layers of transparent fragments peeled, triangles given to GL
 * and triangles culled before, programs it had to link. */
typedef struct {
    int light_sets;
    int peel_layers;
    size_t triangles_drawn, triangles_culled;
    size_t programs_linked;
} RenderStats;
RenderStats renderer_stats(const Renderer *r);

/* Draws the frame, width x height, through the renderer's own
 * framebuffer into framebuffer 0 (the context's), which it leaves bound.
 * What it cannot draw as the world says goes to diags as a warning, once
 * each, at the node's statement in f->base_url: a geometry node it cannot
 * mesh (what it does not implement, Text, is unimplemented_warn's), more lights on at a shape than the
 * shaders take (SHADER_MAX_LIGHTS), Background colours past 16. False
 * with an error (out of memory, a GL error) when the frame failed. */
bool renderer_draw(Renderer *r, const Frame *f, int width, int height, DiagList *diags);

#endif
