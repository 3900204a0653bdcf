/* The VRML97 lighting model (spec 4.14, the equations of 4.14.4), the CPU
 * reference in double precision. The fragment shader evaluates the same
 * equations per pixel; render tests hold its pixels against these.
 *
 * All positions and vectors are in one space (world space). Distances
 * that the spec measures in a light's or the fog's own coordinate system
 * (dL, radius, dV) are measured after mapping the points through that
 * node's world-to-local transform. */
#ifndef VRML_LIGHTING_H
#define VRML_LIGHTING_H

#include <stdbool.h>

typedef enum { LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT } LightKind;

/* A 3x4 affine map: out = M[0..2][0..2] * p + M[0..2][3]. */
typedef struct { double m[3][4]; } Affine;

void affine_identity(Affine *a);
void affine_apply(const Affine *a, const double p[3], double out[3]);

typedef struct {
    LightKind kind;
    bool on;
    double intensity, ambient_intensity;
    double color[3];
    double location[3];    /* Point/Spot, world space */
    double direction[3];   /* Directional/Spot, world space */
    double attenuation[3]; /* Point/Spot: c1 c2 c3 */
    double radius;         /* Point/Spot, in the light's own system */
    double beam_width, cut_off_angle; /* Spot */
    Affine to_local;       /* world -> the light's coordinate system */
    double local_location[3]; /* location in that system */
} Light;

typedef enum { FOG_NONE, FOG_LINEAR, FOG_EXPONENTIAL } FogKind;

typedef struct {
    FogKind kind;
    double color[3];
    double visibility_range;
    Affine to_local;       /* world -> the fog's coordinate system */
} Fog;

/* What colours a point: Material (NULL for unlit, Table 4.5), the Color
 * node's colour there (has_color), the texture's components there (0-4:
 * tex[0] intensity or RGB, tex[1] alpha of a 2-component texture, tex[3]
 * alpha of a 4-component one, all in [0,1]). */
typedef struct {
    bool lit;
    double diffuse[3], specular[3], emissive[3];
    double ambient_intensity, shininess, transparency;
    bool has_color;
    double color[3];
    int texture_components;
    double tex[4];
} Surface;

/* 2.14.4: the colour and alpha at point p with unit normal n seen from
 * eye, lit by lights[0..count) (the lights in scope of this shape), under
 * fog (NULL: none). rgba in [0,1]. */
void lighting_evaluate(const Surface *s, const Light *lights, int count,
                       const Fog *fog, const double p[3], const double n[3],
                       const double eye[3], double rgba[4]);

/* The pieces, for tests and the shader's documentation. */
double lighting_attenuation(const double c[3], double d);
double lighting_spot_factor(double spot_angle, double beam_width, double cut_off);
double lighting_fog_interpolant(FogKind kind, double visibility, double dv);

#endif
