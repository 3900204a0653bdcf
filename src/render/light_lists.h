/* The lights of the shapes of one scope of DirectionalLights (4.6.6):
 * the headlight, the DirectionalLights in scope, every PointLight and
 * SpotLight (their radius is tested per pixel), sorted by kind, in that
 * order within a kind (shaders.c), made again when the scope or the
 * frame changes. A few lists are kept: transparent shapes, drawn in depth
 * order, alternate between scopes; each list made anew gets a new serial
 * and is uploaded anew. */
#ifndef VRML_LIGHT_LISTS_H
#define VRML_LIGHT_LISTS_H

#include "lighting.h"
#include "../nodes/scene_walk.h"
#include "programs.h"
#include "shaders.h"

#include <stdint.h>

#define LIGHT_LISTS 8

typedef struct {
    uint64_t serial;       /* new for every list made; 0 is none */
    unsigned frame;
    const DrawItem *shape; /* one of the scope's, in that frame */
    Light lights[SHADER_MAX_LIGHTS];
    int count[3];          /* by LightKind */
} LightList;

typedef struct {
    LightList lists[LIGHT_LISTS];
    unsigned next;
    uint64_t serial;
    size_t dropped;        /* the most lights a list of this frame left out
                              (past SHADER_MAX_LIGHTS); the renderer clears it */
} LightLists;

/* The list of shape d of frame f (frame: the frame's number). */
const LightList *light_list_of(LightLists *ll, unsigned frame, const Frame *f, const DrawItem *d);
/* A program's light uniforms, unless it holds that list already. */
void light_list_upload(Program *p, const LightList *l);
/* An Affine as a column-major 4x4 matrix for glUniformMatrix4fv. */
void affine_to_float(const Affine *a, float m[16]);

#endif
