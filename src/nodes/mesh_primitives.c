/* Box (6.7), Cone (6.11), Cylinder (6.14) and Sphere (6.43): solid, ccw,
 * with the texture mappings the spec describes. Sizes the spec requires
 * to be > 0 are taken by magnitude, so a bad sign cannot turn a shape
 * inside out.
 *
 * The round shapes share one angle: texture s runs from 0 at the back
 * (-Z), counter-clockwise seen from above (+Y), so s = 1/4 is at -X and
 * s = 1/2 at the front (+Z): the seam is in the X=0 plane at the back
 * (6.11, 6.14, 6.43). Seen from outside, s grows to the right and t
 * upwards, so quads (s0,t0) (s1,t0) (s1,t1) (s0,t1) are counter-clockwise. */
#include "mesh.h"

#include "catalog.h"

#include <math.h>

/* The horizontal unit direction at texture coordinate s. */
static void around(double s, double d[3])
{
    double theta = 2.0 * MESH_PI * s;
    d[0] = -sin(theta);
    d[1] = 0.0;
    d[2] = -cos(theta);
}

static void to_float(const double in[3], float out[3])
{
    for (int k = 0; k < 3; k++)
        out[k] = (float)in[k];
}

/* ---- Box ---- */

/* Each face as seen from outside the way 6.7 views it for texturing:
 * its outward normal, the image's right and up directions. */
static const struct {
    float normal[3], right[3], up[3];
} box_faces[6] = {
    { { 0, 0, 1 }, { 1, 0, 0 }, { 0, 1, 0 } },   /* front, +Y up */
    { { 0, 0, -1 }, { -1, 0, 0 }, { 0, 1, 0 } }, /* back, +Y up */
    { { 1, 0, 0 }, { 0, 0, -1 }, { 0, 1, 0 } },  /* right, +Y up */
    { { -1, 0, 0 }, { 0, 0, 1 }, { 0, 1, 0 } },  /* left, +Y up */
    { { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, -1 } },  /* top, -Z up */
    { { 0, -1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },  /* bottom, +Z up */
};

bool mesh_build_box(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    const float *size = n->values[F_Box_size].u.v;
    float half[3];
    for (int d = 0; d < 3; d++)
        half[d] = size ? fabsf(size[d]) / 2.0f : 1.0f;
    static const float corner_st[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    MeshBuilder b;
    mesh_builder_init(&b, true, false, true);
    for (int f = 0; f < 6; f++) {
        uint32_t base = b.vertex_count;
        for (int c = 0; c < 4; c++) {
            float p[3];
            float s = 2.0f * corner_st[c][0] - 1.0f, t = 2.0f * corner_st[c][1] - 1.0f;
            for (int d = 0; d < 3; d++)
                p[d] = half[d] * (box_faces[f].normal[d] + s * box_faces[f].right[d] +
                                  t * box_faces[f].up[d]);
            mesh_builder_vertex(&b, p, box_faces[f].normal, NULL, corner_st[c]);
        }
        mesh_builder_triangle(&b, base, base + 1, base + 2);
        mesh_builder_triangle(&b, base, base + 2, base + 3);
    }
    return mesh_builder_finish(&b, MESH_TRIANGLES, true, true, true, out);
}

/* ---- Caps ---- */

/* A disc of the given radius centred at height y, facing along normal,
 * textured as the circle cut out of the unit square (6.11, 6.14) with
 * the image's right and up along right/up (right x up = normal, so the
 * fan is counter-clockwise seen from outside). */
static void disc(MeshBuilder *b, float radius, float y, const float normal[3],
                 const float right[3], const float up[3])
{
    const float centre[3] = { 0, y, 0 }, centre_st[2] = { 0.5f, 0.5f };
    uint32_t c = mesh_builder_vertex(b, centre, normal, NULL, centre_st);
    for (int k = 0; k < MESH_CIRCLE_SEGMENTS; k++) {
        double phi = 2.0 * MESH_PI * k / MESH_CIRCLE_SEGMENTS;
        float cs = (float)cos(phi), sn = (float)sin(phi), p[3];
        for (int d = 0; d < 3; d++)
            p[d] = centre[d] + radius * (cs * right[d] + sn * up[d]);
        float st[2] = { 0.5f + 0.5f * cs, 0.5f + 0.5f * sn };
        mesh_builder_vertex(b, p, normal, NULL, st);
    }
    for (uint32_t k = 0; k < MESH_CIRCLE_SEGMENTS; k++)
        mesh_builder_triangle(b, c, c + 1 + k, c + 1 + (k + 1) % MESH_CIRCLE_SEGMENTS);
}

/* 6.14: the top appears right side up tilted toward +Z (image up = -Z),
 * the bottom tilted toward -Z (image up = +Z); 6.11's cone bottom too. */
static const float UP_Y[3] = { 0, 1, 0 }, DOWN_Y[3] = { 0, -1, 0 };
static const float PLUS_X[3] = { 1, 0, 0 }, PLUS_Z[3] = { 0, 0, 1 }, MINUS_Z[3] = { 0, 0, -1 };

/* ---- Cylinder ---- */

bool mesh_build_cylinder(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    float radius = fabsf(n->values[F_Cylinder_radius].u.f);
    float half = fabsf(n->values[F_Cylinder_height].u.f) / 2.0f;
    MeshBuilder b;
    mesh_builder_init(&b, true, false, true);
    if (n->values[F_Cylinder_side].u.b) {
        uint32_t base = b.vertex_count;
        for (int i = 0; i <= MESH_CIRCLE_SEGMENTS; i++) {
            double s = (double)i / MESH_CIRCLE_SEGMENTS, d[3];
            around(s, d);
            float normal[3], bottom[3], top[3];
            to_float(d, normal);
            for (int k = 0; k < 3; k += 2)
                bottom[k] = top[k] = radius * normal[k];
            bottom[1] = -half;
            top[1] = half;
            float st_bottom[2] = { (float)s, 0.0f }, st_top[2] = { (float)s, 1.0f };
            mesh_builder_vertex(&b, bottom, normal, NULL, st_bottom);
            mesh_builder_vertex(&b, top, normal, NULL, st_top);
        }
        for (uint32_t i = 0; i < MESH_CIRCLE_SEGMENTS; i++) {
            uint32_t b0 = base + 2 * i, t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
            mesh_builder_triangle(&b, b0, b1, t1);
            mesh_builder_triangle(&b, b0, t1, t0);
        }
    }
    if (n->values[F_Cylinder_top].u.b)
        disc(&b, radius, half, UP_Y, PLUS_X, MINUS_Z);
    if (n->values[F_Cylinder_bottom].u.b)
        disc(&b, radius, -half, DOWN_Y, PLUS_X, PLUS_Z);
    return mesh_builder_finish(&b, MESH_TRIANGLES, true, true, true, out);
}

/* ---- Cone ---- */

/* The side's outward normal at s: the slant line from (r, -h/2) to the
 * apex (0, h/2) in (radial, y) has normal (h, r). */
static void cone_normal(double s, float radius, float height, float out[3])
{
    double d[3];
    around(s, d);
    double v[3] = { height * d[0], radius, height * d[2] };
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; k++)
        out[k] = (float)(len > 0.0 ? v[k] / len : (k == 1));
}

bool mesh_build_cone(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    float radius = fabsf(n->values[F_Cone_bottomRadius].u.f);
    float height = fabsf(n->values[F_Cone_height].u.f), half = height / 2.0f;
    MeshBuilder b;
    mesh_builder_init(&b, true, false, true);
    if (n->values[F_Cone_side].u.b) {
        uint32_t rim = b.vertex_count;
        for (int i = 0; i <= MESH_CIRCLE_SEGMENTS; i++) {
            double s = (double)i / MESH_CIRCLE_SEGMENTS, d[3];
            around(s, d);
            float p[3] = { radius * (float)d[0], -half, radius * (float)d[2] }, normal[3];
            cone_normal(s, radius, height, normal);
            float st[2] = { (float)s, 0.0f };
            mesh_builder_vertex(&b, p, normal, NULL, st);
        }
        /* one apex vertex per segment, with the normal of the segment's
         * middle: a single shared apex normal would point straight up */
        uint32_t apex = b.vertex_count;
        const float top[3] = { 0, half, 0 };
        for (int i = 0; i < MESH_CIRCLE_SEGMENTS; i++) {
            double s = (i + 0.5) / MESH_CIRCLE_SEGMENTS;
            float normal[3], st[2] = { (float)s, 1.0f };
            cone_normal(s, radius, height, normal);
            mesh_builder_vertex(&b, top, normal, NULL, st);
        }
        for (uint32_t i = 0; i < MESH_CIRCLE_SEGMENTS; i++)
            mesh_builder_triangle(&b, rim + i, rim + i + 1, apex + i);
    }
    if (n->values[F_Cone_bottom].u.b)
        disc(&b, radius, -half, DOWN_Y, PLUS_X, PLUS_Z);
    return mesh_builder_finish(&b, MESH_TRIANGLES, true, true, true, out);
}

/* ---- Sphere ---- */

bool mesh_build_sphere(const Node *n, const MeshEnv *env, Mesh *out)
{
    (void)env;
    float radius = fabsf(n->values[F_Sphere_radius].u.f);
    const uint32_t columns = MESH_CIRCLE_SEGMENTS + 1;
    MeshBuilder b;
    mesh_builder_init(&b, true, false, true);
    /* rows from the south pole (t = 0) to the north pole (t = 1) */
    for (int j = 0; j <= MESH_SPHERE_STACKS; j++) {
        double t = (double)j / MESH_SPHERE_STACKS, latitude = MESH_PI * (t - 0.5);
        double ring = (j == 0 || j == MESH_SPHERE_STACKS) ? 0.0 : cos(latitude);
        double y = j == 0 ? -1.0 : j == MESH_SPHERE_STACKS ? 1.0 : sin(latitude);
        for (uint32_t i = 0; i < columns; i++) {
            double s = (double)i / MESH_CIRCLE_SEGMENTS, d[3];
            around(s, d);
            double unit[3] = { ring * d[0], y, ring * d[2] };
            float normal[3], p[3], st[2] = { (float)s, (float)t };
            to_float(unit, normal);
            for (int k = 0; k < 3; k++)
                p[k] = radius * normal[k];
            mesh_builder_vertex(&b, p, normal, NULL, st);
        }
    }
    for (uint32_t j = 0; j < MESH_SPHERE_STACKS; j++)
        for (uint32_t i = 0; i < MESH_CIRCLE_SEGMENTS; i++) {
            uint32_t a = j * columns + i, a1 = a + 1, c = a + columns, c1 = c + 1;
            if (j > 0) /* the south band's lower edge is the pole */
                mesh_builder_triangle(&b, a, a1, c1);
            if (j + 1 < MESH_SPHERE_STACKS) /* the north band's upper edge is the pole */
                mesh_builder_triangle(&b, a, c1, c);
        }
    return mesh_builder_finish(&b, MESH_TRIANGLES, true, true, true, out);
}
