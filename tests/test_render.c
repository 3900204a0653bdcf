/* Rendered pixels against the CPU reference of the lighting model (issue
 * 4, test b). Each scene is one big quad in the plane z = 0 facing a
 * camera at (0, 0, 5), so every pixel's inputs are known: the point is
 * where the ray through the pixel's centre meets the plane, the normal is
 * +Z. The lights the reference uses are written out by hand here from the
 * scene text (so scoping and transforms are checked too, not copied from
 * the renderer). A pixel may differ by at most 2/255 in each channel,
 * except in a thin band where the reference itself jumps (beam and
 * radius edges: it jumps within a twentieth of a pixel), which must stay
 * under 4% of the image. */
#include "test_util.h"

#include "../src/events/world.h"
#include "../src/nodes/scene_walk.h"
#include "../src/render/context.h"
#include "../src/render/gl.h"
#include "../src/render/lighting.h"
#include "../src/render/renderer.h"

#include <math.h>
#include <stdlib.h>

#define W 160
#define H 120
#define FOV 0.785398 /* the default fieldOfView: the vertical angle here */

#include "render_fixture.h"

/* The quad's world, with the material and the lights given as VRML. */
static char *world_text(const char *material, const char *extra)
{
    static char buf[8192];
    snprintf(buf, sizeof buf,
             "#VRML V2.0 utf8\n"
             "Viewpoint { position 0 0 5 }\n"
             "%s\n"
             "Shape {\n"
             "  appearance Appearance { material Material { %s } }\n"
             "  geometry IndexedFaceSet { coord Coordinate { point [ -40 -40 0, 40 -40 0, 40 40 0, -40 40 0 ] }\n"
             "                            coordIndex [ 0 1 2 3 ] }\n"
             "}\n",
             extra, material);
    return buf;
}

/* Scenes of several quads pick the surface by the point's quadrant. */
static const Surface *quadrant_surfaces;

static void reference_at(const Surface *s, const Light *lights, int n, const Fog *fog,
                         double px, double py, double rgba[4])
{
    double th = tan(FOV / 2.0), tw = th * (double)W / H;
    double nx = px / W * 2.0 - 1.0, ny = 1.0 - py / H * 2.0;
    double dir[3] = { nx * tw, ny * th, -1.0 };
    double eye[3] = { 0, 0, 5 }, p[3] = { eye[0] + 5 * dir[0], eye[1] + 5 * dir[1], 0 };
    double normal[3] = { 0, 0, 1 };
    if (quadrant_surfaces)
        s = &quadrant_surfaces[(p[0] >= 0 ? 1 : 0) + (p[1] >= 0 ? 2 : 0)];
    lighting_evaluate(s, lights, n, fog, p, normal, eye, rgba);
}

static void compare(Gpu *g, const char *text, const Surface *s, const Light *lights, int n, const Fog *fog)
{
    Parsed p;
    parse_scene(g, &p, text);
    const unsigned char *px = draw_scene(g, p.scene);
    /* the group's lighting was the one used */
    if (n > 0)
        assert_int_equal(renderer_stats(g->r).light_sets > 0, g->lighting == RENDER_LIGHTING_DEFERRED);
    int bad = 0, band = 0;
    double worst = 0.0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double want[4], probe[4];
            reference_at(s, lights, n, fog, x + 0.5, y + 0.5, want);
            /* a discontinuity at the pixel: the reference jumps within a
             * twentieth of a pixel (a steep but continuous ramp does not) */
            bool jumps = false;
            static const double off[4][2] = { { 0.45, 0.5 }, { 0.55, 0.5 }, { 0.5, 0.45 }, { 0.5, 0.55 } };
            for (int k = 0; k < 4 && !jumps; k++) {
                reference_at(s, lights, n, fog, x + off[k][0], y + off[k][1], probe);
                for (int c = 0; c < 3; c++)
                    jumps |= fabs(probe[c] - want[c]) > 2.0 / 255.0;
            }
            const unsigned char *got = px + ((size_t)(H - 1 - y) * W + (size_t)x) * 4;
            for (int c = 0; c < 3; c++) {
                double d = fabs(got[c] / 255.0 - want[c]);
                if (jumps)
                    continue;
                if (d > worst)
                    worst = d;
                if (d > 2.0 / 255.0 + 1e-9) {
                    if (bad < 5)
                        fprintf(stderr, "pixel %d,%d channel %d: %u, reference %.2f\n", x, y, c, got[c], want[c] * 255.0);
                    bad++;
                }
            }
            band += jumps;
        }
    printf("  worst difference %.2f/255, %d pixels in discontinuity bands\n", worst * 255.0, band);
    parsed_free(&p);
    assert_int_equal(bad, 0);
    assert_true(band < W * H / 25);
}

static Surface surface(double r, double g, double b)
{
    Surface s;
    memset(&s, 0, sizeof s);
    s.lit = true;
    s.diffuse[0] = r, s.diffuse[1] = g, s.diffuse[2] = b;
    s.ambient_intensity = 0.2; /* the Material default */
    return s;
}

static Light light(LightKind kind, double intensity, double ambient)
{
    Light l;
    memset(&l, 0, sizeof l);
    l.kind = kind;
    l.on = true;
    l.intensity = intensity;
    l.ambient_intensity = ambient;
    l.color[0] = l.color[1] = l.color[2] = 1;
    l.attenuation[0] = 1;
    l.radius = 100;
    affine_identity(&l.to_local);
    return l;
}

static void unit(double *v)
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; k++)
        v[k] /= len;
}

static void test_directional_with_specular(void **state)
{
    Surface s = surface(0.8, 0.6, 0.4);
    s.specular[0] = s.specular[1] = s.specular[2] = 0.5;
    s.shininess = 0.3;
    s.emissive[0] = 0.05;
    s.ambient_intensity = 0.4;
    Light l = light(LIGHT_DIRECTIONAL, 0.8, 0.2);
    double d[3] = { 0.3, -0.4, -1 };
    unit(d);
    memcpy(l.direction, d, sizeof d);
    compare(*state,
            world_text("diffuseColor 0.8 0.6 0.4 specularColor 0.5 0.5 0.5 shininess 0.3 "
                       "emissiveColor 0.05 0 0 ambientIntensity 0.4",
                       "NavigationInfo { headlight FALSE }\n"
                       "DirectionalLight { direction 0.3 -0.4 -1 intensity 0.8 ambientIntensity 0.2 }"),
            &s, &l, 1, NULL);
}

static void test_point_light_attenuation_radius(void **state)
{
    Surface s = surface(0.9, 0.9, 0.9);
    s.specular[0] = s.specular[1] = s.specular[2] = 0.3;
    s.shininess = 0.1;
    Light l = light(LIGHT_POINT, 1.0, 0.3);
    l.location[0] = l.local_location[0] = 0.5;
    l.location[1] = l.local_location[1] = 0.5;
    l.location[2] = l.local_location[2] = 1.0;
    l.attenuation[0] = 0.2, l.attenuation[1] = 0.5, l.attenuation[2] = 0.3;
    l.radius = 2.5; /* the edge of the lit disc is in view */
    l.color[2] = 0.5;
    compare(*state,
            world_text("diffuseColor 0.9 0.9 0.9 specularColor 0.3 0.3 0.3 shininess 0.1",
                       "NavigationInfo { headlight FALSE }\n"
                       "PointLight { location 0.5 0.5 1 attenuation 0.2 0.5 0.3 radius 2.5 "
                       "ambientIntensity 0.3 color 1 1 0.5 }"),
            &s, &l, 1, NULL);
}

static void test_spot_light_beam_edges(void **state)
{
    Surface s = surface(1, 1, 1);
    Light l = light(LIGHT_SPOT, 1.0, 0.0);
    l.location[2] = l.local_location[2] = 2.0;
    l.direction[2] = -1;
    l.beam_width = 0.3;
    l.cut_off_angle = 0.6;
    compare(*state,
            world_text("diffuseColor 1 1 1",
                       "NavigationInfo { headlight FALSE }\n"
                       "SpotLight { location 0 0 2 direction 0 0 -1 beamWidth 0.3 cutOffAngle 0.6 }"),
            &s, &l, 1, NULL);
}

/* A PointLight under Transform { scale 2 }: its location is (0,0,1) in
 * its own system, (0,0,2) in the world, and dL and radius are measured
 * in its own (halved) units: 4.6.6. */
static void test_light_in_scaled_system(void **state)
{
    Surface s = surface(1, 1, 1);
    Light l = light(LIGHT_POINT, 1.0, 0.0);
    l.location[2] = 2.0;
    l.local_location[2] = 1.0;
    l.attenuation[0] = 0, l.attenuation[2] = 1;
    l.radius = 1.5;
    memset(&l.to_local, 0, sizeof l.to_local);
    l.to_local.m[0][0] = l.to_local.m[1][1] = l.to_local.m[2][2] = 0.5;
    compare(*state,
            world_text("diffuseColor 1 1 1",
                       "NavigationInfo { headlight FALSE }\n"
                       "Transform { scale 2 2 2 children PointLight { location 0 0 1 attenuation 0 0 1 radius 1.5 } }"),
            &s, &l, 1, NULL);
}

/* 4.6.6: a DirectionalLight lights only its parent group's subtree: the
 * one inside the other Group must not reach the quad. */
static void test_directional_scope_and_headlight(void **state)
{
    Surface s = surface(0.5, 0.7, 0.9);
    Light ls[2];
    ls[0] = light(LIGHT_DIRECTIONAL, 1.0, 0.0); /* the headlight: along -Z */
    ls[0].direction[2] = -1;
    ls[1] = light(LIGHT_DIRECTIONAL, 0.5, 0.5);
    double d[3] = { -1, 0, -1 };
    unit(d);
    memcpy(ls[1].direction, d, sizeof d);
    compare(*state,
            world_text("diffuseColor 0.5 0.7 0.9",
                       "DirectionalLight { direction -1 0 -1 intensity 0.5 ambientIntensity 0.5 }\n"
                       "Group { children [ DirectionalLight { direction 1 0 -1 color 1 0 0 } ] }"),
            &s, ls, 2, NULL);
}

static void test_fog_linear_and_exponential(void **state)
{
    Surface s = surface(0.2, 0.8, 0.4);
    Light l = light(LIGHT_DIRECTIONAL, 1.0, 0.0);
    l.direction[2] = -1;
    Fog fog = { FOG_LINEAR, { 0.6, 0.6, 0.7 }, 8.0, { { { 0 } } } };
    affine_identity(&fog.to_local);
    compare(*state,
            world_text("diffuseColor 0.2 0.8 0.4",
                       "NavigationInfo { headlight FALSE }\n"
                       "DirectionalLight { direction 0 0 -1 }\n"
                       "Fog { color 0.6 0.6 0.7 visibilityRange 8 }"),
            &s, &l, 1, &fog);
    fog.kind = FOG_EXPONENTIAL;
    compare(*state,
            world_text("diffuseColor 0.2 0.8 0.4",
                       "NavigationInfo { headlight FALSE }\n"
                       "DirectionalLight { direction 0 0 -1 }\n"
                       "Fog { color 0.6 0.6 0.7 visibilityRange 8 fogType \"EXPONENTIAL\" }"),
            &s, &l, 1, &fog);
}

/* Eight lights on one shape, each a different colour and place. */
static void test_eight_lights(void **state)
{
    Surface s = surface(1, 1, 1);
    Light ls[8];
    char extra[4096] = "NavigationInfo { headlight FALSE }\n";
    for (int k = 0; k < 8; k++) {
        double a = k * 0.785398;
        ls[k] = light(LIGHT_POINT, 0.3, 0.0);
        ls[k].location[0] = ls[k].local_location[0] = (float)(1.5 * cos(a));
        ls[k].location[1] = ls[k].local_location[1] = (float)(1.5 * sin(a));
        ls[k].location[2] = ls[k].local_location[2] = 0.5;
        ls[k].color[0] = (k & 1) ? 1 : 0.2, ls[k].color[1] = (k & 2) ? 1 : 0.2, ls[k].color[2] = (k & 4) ? 1 : 0.2;
        ls[k].attenuation[0] = 0, ls[k].attenuation[1] = 1;
        char line[256];
        snprintf(line, sizeof line, "PointLight { location %.9g %.9g 0.5 intensity 0.3 attenuation 0 1 0 color %g %g %g }\n",
                 ls[k].location[0], ls[k].location[1], ls[k].color[0], ls[k].color[1], ls[k].color[2]);
        strcat(extra, line);
        /* the reference reads the float the file holds */
        for (int j = 0; j < 2; j++)
            ls[k].location[j] = ls[k].local_location[j] = (float)ls[k].location[j];
    }
    compare(*state, world_text("diffuseColor 1 1 1", extra), &s, ls, 8, NULL);
}

/* Table 4.5: no Material, so unlit: white, or the Color node's colour. */
static void test_unlit(void **state)
{
    Surface s;
    memset(&s, 0, sizeof s);
    compare(*state,
            "#VRML V2.0 utf8\nViewpoint { position 0 0 5 }\n"
            "Shape { geometry IndexedFaceSet { coord Coordinate { point [ -40 -40 0, 40 -40 0, 40 40 0, -40 40 0 ] }"
            " coordIndex [ 0 1 2 3 ] } }\n",
            &s, NULL, 0, NULL);
}

/* The bound Viewpoint sets the eye, in its own coordinate system. */
static void test_bound_viewpoint(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, "#VRML V2.0 utf8\nDEF V1 Viewpoint { position 0 0 10 }\n"
                    "Transform { translation 1 2 3 children DEF V2 Viewpoint { position 0 5 10 } }\n"
                    "Switch { choice DEF V3 Viewpoint { position 7 0 0 } }\n");
    assert_non_null(p.scene);
    Frame f;
    assert_true(frame_collect(p.scene, NULL, &f)); /* no World: the first */
    assert_true(f.eye[0] == 0 && f.eye[1] == 0 && f.eye[2] == 10);
    frame_free(&f);
    Bound b = { ((Node **)field_of(top_node(p.scene, 1), "children")->u.mf.data)[0], NULL, NULL, NULL, NULL, NULL, false };
    assert_true(frame_collect(p.scene, &b, &f));
    assert_true(f.eye[0] == 1 && f.eye[1] == 7 && f.eye[2] == 13); /* (0,5,10) + (1,2,3) */
    frame_free(&f);
    b.viewpoint = ((Node **)field_of(top_node(p.scene, 2), "choice")->u.mf.data)[0];
    assert_true(frame_collect(p.scene, &b, &f)); /* bound inside an unchosen Switch child */
    assert_true(f.eye[0] == 7 && f.eye[1] == 0 && f.eye[2] == 0);
    frame_free(&f);
    parsed_free(&p);
}

/* Four quads with four Materials, one per quadrant: the renderer draws
 * them as one batch (world-space vertices carrying their Material); the
 * pixels must still match the reference. */
static void test_batched_shapes(void **state)
{
    static Surface q[4];
    const double colours[4][3] = { { 0.9, 0.2, 0.2 }, { 0.2, 0.9, 0.2 }, { 0.2, 0.2, 0.9 }, { 0.8, 0.8, 0.2 } };
    char text[4096] = "#VRML V2.0 utf8\nViewpoint { position 0 0 5 }\nNavigationInfo { headlight FALSE }\n"
                      "PointLight { location 0.5 -0.5 1.5 ambientIntensity 0.2 }\n";
    for (int k = 0; k < 4; k++) {
        q[k] = surface(colours[k][0], colours[k][1], colours[k][2]);
        q[k].specular[0] = q[k].specular[1] = q[k].specular[2] = k * 0.25;
        q[k].shininess = 0.1 + 0.2 * k;
        double x0 = (k & 1) ? 0 : -40, y0 = (k & 2) ? 0 : -40;
        char shape[600];
        snprintf(shape, sizeof shape,
                 "Transform { translation %g %g 0 children Shape { appearance Appearance { material Material {"
                 " diffuseColor %g %g %g specularColor %g %g %g shininess %g } } geometry IndexedFaceSet {"
                 " coord Coordinate { point [ 0 0 0, 40 0 0, 40 40 0, 0 40 0 ] } coordIndex [ 0 1 2 3 ] } } }\n",
                 x0, y0, colours[k][0], colours[k][1], colours[k][2], k * 0.25, k * 0.25, k * 0.25, 0.1 + 0.2 * k);
        strcat(text, shape);
    }
    Light l = light(LIGHT_POINT, 1.0, 0.2);
    l.location[0] = l.local_location[0] = 0.5;
    l.location[1] = l.local_location[1] = -0.5;
    l.location[2] = l.local_location[2] = 1.5;
    quadrant_surfaces = q;
    compare(*state, text, &q[0], &l, 1, NULL);
    quadrant_surfaces = NULL;
}

/* shininess 0: the specular factor is (N.H)^0 = 1 wherever the light
 * is, even behind the surface (N.H <= 0), as the equation is written;
 * GLSL's pow(0, 0) is undefined and must not leak out. */
static void test_shininess_zero(void **state)
{
    Surface s = surface(0.5, 0.5, 0.5);
    s.specular[0] = s.specular[1] = s.specular[2] = 0.4;
    s.shininess = 0.0;
    Light l = light(LIGHT_DIRECTIONAL, 0.5, 0.0);
    l.direction[2] = 1; /* from behind the quad */
    compare(*state,
            world_text("diffuseColor 0.5 0.5 0.5 specularColor 0.4 0.4 0.4 shininess 0",
                       "NavigationInfo { headlight FALSE }\n"
                       "DirectionalLight { direction 0 0 1 intensity 0.5 }"),
            &s, &l, 1, NULL);
}

static void render_into(Gpu *g, const Scene *scene, RenderLighting how, unsigned char *out)
{
    renderer_set_lighting(g->r, how);
    memcpy(out, draw_scene(g, scene), (size_t)W * H * 4);
}

/* Deferred lighting lights the same values as the forward shader: the
 * same image, on a scene with every input the G-buffer carries (Color
 * nodes, 1- and 3-component textures, two-sided and mirrored shapes, two
 * sets of DirectionalLights, point and spot lights, fog), with a
 * transparent and an unlit shape drawn forward over the deferred ones. */
static void test_deferred_equals_forward(void **state)
{
    Gpu *g = *state;
    Parsed p;
    parse_scene(g, &p, "#VRML V2.0 utf8\nViewpoint { position 0 0 6 }\n"
                    "Fog { color 0.3 0.3 0.4 visibilityRange 14 }\n"
                    "PointLight { location 1 1 2 attenuation 0.5 0.3 0 color 1 0.8 0.6 }\n"
                    "SpotLight { location -1 0 3 direction 0.2 0 -1 beamWidth 0.2 cutOffAngle 0.5 }\n"
                    "Group { children [ DirectionalLight { direction 1 0 -1 color 0.5 1 0.5 }\n"
                    "  Transform { translation -1.5 0.8 0 children Shape { appearance Appearance {\n"
                    "    material Material { diffuseColor 1 1 1 specularColor 0.5 0.5 0.5 shininess 0.2 }\n"
                    "    texture PixelTexture { image 2 2 3 0xff0000 0x00ff00 0x0000ff 0xffff00 } }\n"
                    "    geometry Sphere { radius 0.8 } } } ] }\n"
                    "Transform { translation 1.5 0.8 0 rotation 0 1 0 3.14159 children Shape {\n"
                    "  appearance Appearance { material Material { emissiveColor 0.1 0 0 ambientIntensity 0.5 } }\n"
                    "  geometry IndexedFaceSet { solid FALSE coord Coordinate { point [ -1 -1 0, 1 -1 0, 1 1 0, -1 1 0 ] }\n"
                    "    coordIndex [ 0 1 2 3 ] color Color { color [ 1 0 0, 0 1 0, 0 0 1, 1 1 1 ] } } } }\n"
                    "Transform { translation -1.5 -1.2 0 scale -1 1 1 rotation 1 1 0 0.5 children Shape {\n"
                    "  appearance Appearance { material Material { diffuseColor 0.2 0.6 0.9 } } geometry Box { } } }\n"
                    "Transform { translation 1.5 -1.2 0 children Shape { appearance Appearance {\n"
                    "  material Material { diffuseColor 0.9 0.7 0.2 }\n"
                    "  texture PixelTexture { image 2 1 1 0x40 0xff } } geometry Cylinder { } } }\n"
                    "Transform { translation 0 0 2 children Shape { appearance Appearance {\n"
                    "  material Material { diffuseColor 0.9 0.9 0.9 transparency 0.5 } } geometry Sphere { radius 0.5 } } }\n"
                    "Shape { appearance Appearance { material Material { emissiveColor 1 1 0 } }\n"
                    "  geometry IndexedLineSet { coord Coordinate { point [ -3 0 1, 3 0 1 ] } coordIndex [ 0 1 ] } }\n");
    static unsigned char forward[W * H * 4], deferred[W * H * 4];
    render_into(g, p.scene, RENDER_LIGHTING_FORWARD, forward);
    assert_int_equal(renderer_stats(g->r).light_sets, 0);
    render_into(g, p.scene, RENDER_LIGHTING_DEFERRED, deferred);
    /* the Group's DirectionalLight makes a second set */
    assert_int_equal(renderer_stats(g->r).light_sets, 2);
    renderer_set_lighting(g->r, g->lighting);
    int worst = 0, differ = 0, lit = 0;
    for (size_t k = 0; k < (size_t)W * H * 4; k++) {
        int d = abs(forward[k] - deferred[k]);
        worst = d > worst ? d : worst;
        differ += d > 0;
        lit += k % 4 == 1 && forward[k] > 90; /* more than the fog's 0.3 */
    }
    printf("  deferred against forward: worst %d/255, %d channels differ, %d bright pixels\n", worst, differ, lit);
    parsed_free(&p);
    assert_true(worst <= 1);
    assert_true(lit > W * H / 10);
}

/* The culling test's world: sub-pixel triangles (a 300 x 200 quad grid
 * 0.6 pixels a quad, waved so some face away), solid, mirrored and
 * two-sided shapes, and a floor that runs behind the eye, all moved by
 * `offset` in x with the viewer (a large offset costs the shader's floats
 * precision). */
static char *culling_world(double offset)
{
    size_t cap = 8u << 20, len = 0; /* about 4 MB are written */
    char *text = malloc(cap);
    assert_non_null(text);
    len += (size_t)snprintf(text + len, cap - len,
                            "#VRML V2.0 utf8\nViewpoint { position %.1f 0 5 }\n"
                            "Transform { translation %.1f 0 0 children [\n"
                            "PointLight { location 1 2 3 }\n"
                            "Shape { appearance Appearance { material Material { diffuseColor 0.8 0.5 0.3 } }\n"
                            "  geometry IndexedFaceSet { coord Coordinate { point [\n",
                            offset, offset);
    const int nx = 300, ny = 200;
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++)
            len += (size_t)snprintf(text + len, cap - len, "%.4f %.4f %.4f,\n", i * 6.0 / nx - 3.0, j * 4.0 / ny - 2.0,
                                    0.15 * sin(i * 0.37) * cos(j * 0.23));
    len += (size_t)snprintf(text + len, cap - len, "] } coordIndex [\n");
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int a = j * (nx + 1) + i;
            len += (size_t)snprintf(text + len, cap - len, "%d %d %d -1 %d %d %d -1\n", a, a + 1, a + nx + 2, a,
                                    a + nx + 2, a + nx + 1);
        }
    len += (size_t)snprintf(text + len, cap - len,
             "] } }\n"
             "Transform { translation 1.5 1 1 rotation 1 1 0 0.7 children Shape {\n"
             "  appearance Appearance { material Material { diffuseColor 0.2 0.7 0.3 } } geometry Box { } } }\n"
             "Transform { translation -1.5 -0.5 1 scale -1 1 1 children Shape {\n"
             "  appearance Appearance { material Material { diffuseColor 0.3 0.3 0.9 } } geometry Cone { } } }\n"
             "Transform { translation 0 -0.5 2 children Shape {\n"
             "  appearance Appearance { material Material { diffuseColor 0.9 0.9 0.2 } }\n"
             "  geometry IndexedFaceSet { solid FALSE coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 -1 ] }\n"
             "    coordIndex [ 0 2 1 ] } } }\n"
             "Shape { appearance Appearance { material Material { diffuseColor 0.5 0.5 0.5 } }\n"
             "  geometry IndexedFaceSet { coord Coordinate { point [ -5 -1.5 10, 5 -1.5 10, 5 -1.5 -10, -5 -1.5 -10 ] }\n"
             "    coordIndex [ 0 1 2 3 ] } }\n"
             "] }\n");
    assert_true(len < cap);
    return text;
}

/* CPU culling (cull.h) drops only triangles that make no fragment: the
 * same pixels with it and without it, near the origin and 100 km away. */
static void test_culling_keeps_pixels(void **state)
{
    Gpu *g = *state;
    const double offsets[2] = { 0.0, 100000.0 };
    for (int o = 0; o < 2; o++) {
        char *text = culling_world(offsets[o]);
        Parsed p;
        parse_scene(g, &p, text);
        free(text);
        static unsigned char all[W * H * 4], none[W * H * 4];
        renderer_set_culling(g->r, RENDER_CULLING_ALL);
        render_into(g, p.scene, g->lighting, all);
        RenderStats culled = renderer_stats(g->r);
        renderer_set_culling(g->r, RENDER_CULLING_OFF);
        render_into(g, p.scene, g->lighting, none);
        RenderStats whole = renderer_stats(g->r);
        renderer_set_culling(g->r, RENDER_CULLING_AUTO);
        int differ = 0, lit = 0;
        for (size_t k = 0; k < sizeof all; k++) {
            differ += all[k] != none[k];
            lit += k % 4 == 0 && none[k] > 20;
        }
        printf("  offset %g: culled %zu of %zu triangles, %d channels differ, %d lit pixels\n", offsets[o],
               culled.triangles_culled, whole.triangles_drawn, differ, lit);
        parsed_free(&p);
        assert_int_equal(differ, 0);
        assert_true(lit > W * H / 2);
        assert_int_equal(whole.triangles_culled, 0);
        assert_int_equal(culled.triangles_culled + culled.triangles_drawn, whole.triangles_drawn);
        if (o == 0)
            assert_true(culled.triangles_culled > whole.triangles_drawn / 2);
    }
}

/* A fixed linear congruential sequence in [0, 1). */
static double next_random(uint32_t *seed)
{
    *seed = *seed * 1664525u + 1013904223u;
    return (double)(*seed >> 8) / 16777216.0;
}

/* Random small triangles (0.05 to 3 pixels, both windings, at random
 * depths, some crossing the viewport's edges), each its own colour, in a
 * solid mesh: culled and unculled frames must be byte-identical. */
static void test_culling_random_triangles(void **state)
{
    Gpu *g = *state;
    enum { TRIANGLES = 8000 };
    size_t cap = TRIANGLES * 256 + 4096, len = 0; /* a triangle takes under 200 bytes */
    char *text = malloc(cap);
    assert_non_null(text);
    uint32_t seed = 12345;
    len += (size_t)snprintf(text + len, cap - len,
                            "#VRML V2.0 utf8\nViewpoint { position 0 0 5 }\nShape { geometry IndexedFaceSet {\n"
                            "  colorPerVertex FALSE coord Coordinate { point [\n");
    /* the view is 4.14 units high at z = 0, 120 pixels: 29 pixels a unit */
    for (int t = 0; t < TRIANGLES; t++) {
        double cx = next_random(&seed) * 6.0 - 3.0;
        double cy = next_random(&seed) * 4.6 - 2.3;
        double cz = next_random(&seed) * 2.0 - 1.0;
        double size = (0.05 + next_random(&seed) * 3.0) / 29.0;
        for (int v = 0; v < 3; v++) {
            double x = cx + (next_random(&seed) - 0.5) * size;
            double y = cy + (next_random(&seed) - 0.5) * size;
            double z = cz + (next_random(&seed) - 0.5) * size;
            len += (size_t)snprintf(text + len, cap - len, "%.6f %.6f %.6f,\n", x, y, z);
        }
    }
    len += (size_t)snprintf(text + len, cap - len, "] } coordIndex [\n");
    for (int t = 0; t < TRIANGLES; t++)
        len += (size_t)snprintf(text + len, cap - len, "%d %d %d -1\n", 3 * t, 3 * t + 1, 3 * t + 2);
    len += (size_t)snprintf(text + len, cap - len, "] color Color { color [\n");
    for (int t = 0; t < TRIANGLES; t++) {
        double r = next_random(&seed), gr = next_random(&seed), b = 0.2 + 0.8 * next_random(&seed);
        len += (size_t)snprintf(text + len, cap - len, "%.3f %.3f %.3f,\n", r, gr, b);
    }
    len += (size_t)snprintf(text + len, cap - len, "] } } }\n");
    assert_true(len < cap);
    Parsed p;
    parse_scene(g, &p, text);
    free(text);
    static unsigned char all[W * H * 4], none[W * H * 4];
    renderer_set_culling(g->r, RENDER_CULLING_ALL);
    render_into(g, p.scene, g->lighting, all);
    RenderStats culled = renderer_stats(g->r);
    renderer_set_culling(g->r, RENDER_CULLING_OFF);
    render_into(g, p.scene, g->lighting, none);
    renderer_set_culling(g->r, RENDER_CULLING_AUTO);
    int differ = 0, drawn = 0;
    for (size_t k = 0; k < sizeof all; k++) {
        differ += all[k] != none[k];
        drawn += k % 4 == 2 && none[k] > 0;
    }
    printf("  %zu of %d random triangles culled, %d channels differ, %d pixels drawn\n", culled.triangles_culled,
           TRIANGLES, differ, drawn);
    parsed_free(&p);
    assert_int_equal(differ, 0);
    assert_true(culled.triangles_culled > TRIANGLES / 3);
    assert_true(drawn > 500);
}

/* More batches and textures than their arrays first hold, and a
 * transparent textured shape whose texture is first read late: the draw
 * calls must not hold pointers into arrays that move (the sanitizer
 * build catches it). Two unlit boxes part the runs of lit ones, so each
 * run is a batch of its own. */
static void test_many_batches_and_textures(void **state)
{
    Gpu *g = *state;
    static char text[64 * 1024];
    size_t len = (size_t)snprintf(text, sizeof text, "#VRML V2.0 utf8\nViewpoint { position 0 0 30 }\n");
    for (int k = 0; k < 20; k++)
        len += (size_t)snprintf(text + len, sizeof text - len,
                                "Transform { translation %d -6 0 children [\n"
                                "  Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } } "
                                "geometry Box { size 0.4 0.4 0.4 } }\n"
                                "  Transform { translation 0 1 0 children Shape { appearance Appearance { material "
                                "Material { diffuseColor 0 1 0 } } geometry Box { size 0.4 0.4 0.4 } } }\n"
                                "  Transform { translation 0 2 0 children Shape { geometry Box { size 0.4 0.4 0.4 } } }\n"
                                "] }\n",
                                k - 10);
    for (int k = 0; k < 20; k++)
        len += (size_t)snprintf(text + len, sizeof text - len,
                                "Transform { translation %d 4 0 children Shape { appearance Appearance {\n"
                                "  material Material { }\n"
                                "  texture PixelTexture { image 1 1 3 0x%02x8040 } } geometry Box { size 0.8 0.8 0.8 } } }\n",
                                k - 10, 10 * k);
    snprintf(text + len, sizeof text - len,
             "Transform { translation 0 0 5 children Shape { appearance Appearance {\n"
             "  material Material { transparency 0.5 }\n"
             "  texture PixelTexture { image 1 1 3 0x0000ff } } geometry Box { size 3 3 0.1 } } }\n");
    Parsed p;
    parse_scene(g, &p, text);
    static unsigned char forward[W * H * 4], deferred[W * H * 4];
    for (int frame = 0; frame < 2; frame++) {
        render_into(g, p.scene, RENDER_LIGHTING_FORWARD, forward);
        render_into(g, p.scene, RENDER_LIGHTING_DEFERRED, deferred);
    }
    renderer_set_lighting(g->r, g->lighting);
    int differ = 0, lit = 0;
    for (size_t k = 0; k < sizeof forward; k++) {
        differ += abs(forward[k] - deferred[k]) > 1;
        lit += k % 4 == 1 && forward[k] > 40;
    }
    parsed_free(&p);
    assert_int_equal(differ, 0);
    assert_true(lit > 100);
}

/* Shapes that see 2 to 7 lights (the headlight and nested Groups, each
 * with a DirectionalLight: 4.6.6 scoping) in three kinds of shape: more
 * program variants than the renderer is told to keep (8), so programs
 * are dropped and linked again within a frame. The frame must be the
 * same as with all programs kept, forward and deferred must agree, and
 * each Group's box must be brighter than the one outside it (one more
 * light: every shape its own scope's lights). */
static void test_many_light_counts(void **state)
{
    Gpu *g = *state;
    static char text[64 * 1024];
    size_t len = (size_t)snprintf(text, sizeof text, "#VRML V2.0 utf8\nViewpoint { position 0 0 14 }\n");
    static const char *const looks[3] = {
        "appearance Appearance { material Material { diffuseColor 0.8 0.6 0.4 } } geometry Box { size 0.6 0.6 0.6 }",
        "appearance Appearance { material Material { } } geometry IndexedFaceSet { coord Coordinate { point [ 0 0 0, "
        "0.6 0 0, 0 0.6 0 ] } coordIndex [ 0 1 2 ] color Color { color [ 1 0 0, 0 1 0, 0 0 1 ] } }",
        "appearance Appearance { material Material { } texture PixelTexture { image 1 1 3 0x80ff40 } } "
        "geometry Box { size 0.6 0.6 0.6 }",
    };
    enum { DEPTH = 6 };
    for (int k = 0; k < DEPTH; k++) {
        len += (size_t)snprintf(text + len, sizeof text - len,
                                "Group { children [ DirectionalLight { direction %g -1 -1 intensity 0.05 }\n", k * 0.1);
        for (int j = 0; j < 3; j++)
            len += (size_t)snprintf(text + len, sizeof text - len,
                                    "Transform { translation %g %d 0 children Shape { %s } }\n", k * 2.5 - 6.5,
                                    j * 3 - 3, looks[j]);
    }
    for (int k = 0; k < DEPTH; k++)
        len += (size_t)snprintf(text + len, sizeof text - len, "] }\n");
    assert_true(len < sizeof text);
    Parsed p;
    parse_scene(g, &p, text);
    static unsigned char kept[W * H * 4], forward[W * H * 4], deferred[W * H * 4];
    render_into(g, p.scene, RENDER_LIGHTING_FORWARD, kept); /* all programs kept */
    renderer_keep_programs(g->r, 8);
    render_into(g, p.scene, RENDER_LIGHTING_FORWARD, forward);
    render_into(g, p.scene, RENDER_LIGHTING_FORWARD, forward);
    size_t relinked = renderer_stats(g->r).programs_linked; /* dropped the frame before */
    render_into(g, p.scene, RENDER_LIGHTING_DEFERRED, deferred);
    int sets = renderer_stats(g->r).light_sets;
    renderer_keep_programs(g->r, RENDER_PROGRAMS_MAX);
    render_into(g, p.scene, RENDER_LIGHTING_FORWARD, kept);
    render_into(g, p.scene, RENDER_LIGHTING_FORWARD, kept);
    size_t linked_when_kept = renderer_stats(g->r).programs_linked; /* none: all kept now */
    renderer_set_lighting(g->r, g->lighting);
    int differ = 0, evicted_differ = 0, lit = 0;
    for (size_t k = 0; k < sizeof forward; k++) {
        differ += abs(forward[k] - deferred[k]) > 1;
        evicted_differ += forward[k] != kept[k];
        lit += k % 4 == 1 && forward[k] > 40;
    }
    /* the plain boxes (row y = -3) at x = 2.5 k - 6.5: 10.35 pixels a unit */
    int green[DEPTH];
    for (int k = 0; k < DEPTH; k++) {
        int px = (int)(W / 2 + (k * 2.5 - 6.5) * 10.35 + 0.5), py = (int)(H / 2 + 3 * 10.35 + 0.5);
        green[k] = forward[((size_t)(H - 1 - py) * W + (size_t)px) * 4 + 1];
    }
    printf("  %d channels differ, %d after dropping programs, %zu programs relinked, %d lit pixels\n", differ,
           evicted_differ, relinked, lit);
    parsed_free(&p);
    assert_int_equal(differ, 0);
    assert_int_equal(evicted_differ, 0);
    assert_true(relinked > 0);
    assert_int_equal(linked_when_kept, 0);
    assert_true(sets >= DEPTH);
    assert_true(lit > 200);
    for (int k = 1; k < DEPTH; k++) {
        if (green[k] < green[k - 1] + 3)
            fprintf(stderr, "box %d: green %d, box %d: %d\n", k - 1, green[k - 1], k, green[k]);
        assert_true(green[k] >= green[k - 1] + 3);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_directional_with_specular),
        cmocka_unit_test(test_point_light_attenuation_radius),
        cmocka_unit_test(test_spot_light_beam_edges),
        cmocka_unit_test(test_light_in_scaled_system),
        cmocka_unit_test(test_directional_scope_and_headlight),
        cmocka_unit_test(test_fog_linear_and_exponential),
        cmocka_unit_test(test_eight_lights),
        cmocka_unit_test(test_unlit),
        cmocka_unit_test(test_bound_viewpoint),
        cmocka_unit_test(test_batched_shapes),
        cmocka_unit_test(test_shininess_zero),
        cmocka_unit_test(test_deferred_equals_forward),
        cmocka_unit_test(test_culling_keeps_pixels),
        cmocka_unit_test(test_culling_random_triangles),
        cmocka_unit_test(test_many_batches_and_textures),
        cmocka_unit_test(test_many_light_counts),
    };
    return run_both_ways(tests);
}
