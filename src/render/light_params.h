/* A frame's lights as the lighting model's parameters (lighting.h), from
 * the light nodes' current fields and their transforms: what the renderer
 * uploads, the snapshot logs and the tests hold the shader against. */
#ifndef VRML_LIGHT_PARAMS_H
#define VRML_LIGHT_PARAMS_H

#include "../nodes/scene_walk.h"
#include "lighting.h"

void light_params(const LightItem *li, Light *out);
/* The headlight (4.6.6, 6.29): DirectionalLight at the viewer, intensity
 * 1, ambientIntensity 0, white, along the view direction. */
void headlight_params(const Frame *f, Light *out);
/* The bound Fog, or FOG_NONE. */
void fog_params(const Frame *f, Fog *out);

#endif
