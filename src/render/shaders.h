/* GLSL 330 sources. The fragment shader evaluates the lighting equations
 * of 4.14 per pixel, term by term as lighting.c does. */
#ifndef VRML_SHADERS_H
#define VRML_SHADERS_H

#define SHADER_MAX_LIGHTS 32 /* per shape; the issue asks for no limit below 8 */

extern const char shape_vertex_shader[];
extern const char shape_fragment_shader[];
extern const char background_vertex_shader[];
extern const char background_fragment_shader[];

#endif
