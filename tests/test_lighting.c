/* The 4.14 lighting equations (CPU reference) against values worked out
 * by hand from the spec's tables, one case per row and per light type. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "../src/render/lighting.h"

#include <math.h>
#include <string.h>

#define EPS 1e-9
#define PI 3.14159265358979323846

static void near(double got, double want)
{
    if (fabs(got - want) > EPS) {
        print_error("got %.12g, want %.12g\n", got, want);
        fail();
    }
}

static void near_rgba(const double got[4], double r, double g, double b, double a)
{
    near(got[0], r);
    near(got[1], g);
    near(got[2], b);
    near(got[3], a);
}

static const double ORIGIN[3] = { 0, 0, 0 }, UP[3] = { 0, 0, 1 }, EYE[3] = { 0, 0, 10 };

static Light directional(double intensity, double ambient)
{
    Light l;
    memset(&l, 0, sizeof l);
    l.kind = LIGHT_DIRECTIONAL;
    l.on = true;
    l.intensity = intensity;
    l.ambient_intensity = ambient;
    l.color[0] = l.color[1] = l.color[2] = 1.0;
    l.direction[2] = -1.0;
    affine_identity(&l.to_local);
    return l;
}

static Light point_at(double x, double y, double z)
{
    Light l = directional(1.0, 0.0);
    l.kind = LIGHT_POINT;
    l.location[0] = l.local_location[0] = x;
    l.location[1] = l.local_location[1] = y;
    l.location[2] = l.local_location[2] = z;
    l.attenuation[0] = 1.0;
    l.radius = 100.0;
    return l;
}

static Surface material(double r, double g, double b)
{
    Surface s;
    memset(&s, 0, sizeof s);
    s.lit = true;
    s.diffuse[0] = r;
    s.diffuse[1] = g;
    s.diffuse[2] = b;
    return s;
}

static void test_attenuation(void **state)
{
    (void)state;
    near(lighting_attenuation((double[]){ 1, 0, 0 }, 5), 1.0);
    near(lighting_attenuation((double[]){ 0, 1, 0 }, 4), 0.25);
    near(lighting_attenuation((double[]){ 0, 0, 1 }, 0.5), 1.0); /* max(0.25, 1) */
    near(lighting_attenuation((double[]){ 0, 0, 0 }, 3), 1.0);
    near(lighting_attenuation((double[]){ 0.5, 0.25, 0.125 }, 2), 1.0 / 1.5);
}

static void test_spot_factor(void **state)
{
    (void)state;
    near(lighting_spot_factor(0.25, 0.5, 1.0), 1.0);  /* inside the beam */
    near(lighting_spot_factor(1.0, 0.5, 1.0), 0.0);   /* at the cut-off */
    near(lighting_spot_factor(0.75, 0.5, 1.0), 0.5);  /* halfway: linear */
    near(lighting_spot_factor(1.2, 0.5, 1.0), 0.0);
    near(lighting_spot_factor(0.9, 1.2, 1.0), 1.0);   /* beamWidth > cutOff: hard edge */
}

static void test_fog_interpolant(void **state)
{
    (void)state;
    near(lighting_fog_interpolant(FOG_NONE, 10, 5), 1.0);
    near(lighting_fog_interpolant(FOG_LINEAR, 10, 2.5), 0.75);
    near(lighting_fog_interpolant(FOG_LINEAR, 10, 10), 0.0);
    near(lighting_fog_interpolant(FOG_LINEAR, 10, 12), 0.0);
    near(lighting_fog_interpolant(FOG_EXPONENTIAL, 10, 5), exp(-1.0)); /* exp(-5/(10-5)) */
    near(lighting_fog_interpolant(FOG_EXPONENTIAL, 10, 0), 1.0);
    near(lighting_fog_interpolant(FOG_LINEAR, 0, 5), 1.0); /* range 0: no fog */
}

/* Ambient + diffuse + emissive under a DirectionalLight straight on. */
static void test_directional_full_equation(void **state)
{
    (void)state;
    Surface s = material(0.8, 0.4, 0.2);
    s.ambient_intensity = 0.5;
    s.emissive[0] = 0.1;
    Light l = directional(0.5, 0.2);
    double out[4];
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    /* ambient 0.2*OD*0.5 = 0.1 OD, diffuse 0.5 OD (N.L = 1): 0.6 OD + OE */
    near_rgba(out, 0.58, 0.24, 0.12, 1.0);
    l.on = false;
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.1, 0, 0, 1.0);
}

static void test_specular(void **state)
{
    (void)state;
    Surface s = material(0, 0, 0);
    s.specular[0] = s.specular[1] = s.specular[2] = 1.0;
    s.shininess = 0.25; /* exponent 0.25 * 128 = 32 */
    Light l = directional(0.5, 0.0);
    double out[4];
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.5, 0.5, 0.5, 1.0); /* H = N: 1^32 */
    /* light 60 degrees off the normal, viewer on it: H is 30 degrees off,
     * (cos 30)^32 = (3/4)^16 */
    l.direction[0] = -sin((PI / 3));
    l.direction[2] = -cos((PI / 3));
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    double want = 0.5 * pow(0.75, 16);
    near_rgba(out, want, want, want, 1.0);
}

static void test_point_light_attenuation_and_radius(void **state)
{
    (void)state;
    Surface s = material(1, 1, 1);
    Light l = point_at(0, 0, 2);
    l.attenuation[0] = 0;
    l.attenuation[2] = 1; /* 1 / max(dL^2, 1) = 1/4 at dL = 2 */
    double out[4];
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.25, 0.25, 0.25, 1.0);
    l.radius = 1.5; /* beyond the radius: on_i = 0 */
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0, 0, 0, 1.0);
    /* the light under a Transform scale 2: dL and radius in its own
     * system, where the point is 1 away: attenuation 1, within radius */
    memset(&l.to_local, 0, sizeof l.to_local);
    l.to_local.m[0][0] = l.to_local.m[1][1] = l.to_local.m[2][2] = 0.5;
    l.local_location[2] = 1.0;
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 1, 1, 1, 1.0);
}

/* A SpotLight 1 above the surface pointing down; the point 0.3 rad off
 * the axis sits halfway between beamWidth 0.1 and cutOffAngle 0.5. */
static void test_spot_light(void **state)
{
    (void)state;
    Surface s = material(1, 1, 1);
    Light l = point_at(0, 0, 1);
    l.kind = LIGHT_SPOT;
    l.direction[2] = -1;
    l.beam_width = 0.1;
    l.cut_off_angle = 0.5;
    double p[3] = { tan(0.3), 0, 0 }, out[4];
    lighting_evaluate(&s, &l, 1, NULL, p, UP, EYE, out);
    double want = cos(0.3) * 0.5; /* N.L = cos 0.3, spot factor 0.5 */
    near_rgba(out, want, want, want, 1.0);
    /* the ambient term is inside the attenuated, spot-weighted sum */
    s.ambient_intensity = 1.0;
    l.intensity = 0.0;
    l.ambient_intensity = 1.0;
    lighting_evaluate(&s, &l, 1, NULL, p, UP, EYE, out);
    near_rgba(out, 0.5, 0.5, 0.5, 1.0);
    double q[3] = { tan(0.6), 0, 0 }; /* outside the cut-off */
    lighting_evaluate(&s, &l, 1, NULL, q, UP, EYE, out);
    near_rgba(out, 0, 0, 0, 1.0);
}

static void test_fog_blend_and_clamp(void **state)
{
    (void)state;
    Surface s = material(0.8, 0.4, 0.2);
    s.ambient_intensity = 0.5;
    s.emissive[0] = 0.1;
    Light l = directional(0.5, 0.2);
    Fog fog = { FOG_LINEAR, { 0, 0, 1 }, 20, { { { 0 } } } };
    affine_identity(&fog.to_local);
    double out[4];
    lighting_evaluate(&s, &l, 1, &fog, ORIGIN, UP, EYE, out); /* dV 10: f0 0.5 */
    near_rgba(out, 0.29, 0.12, 0.56, 1.0);
    /* dV in the fog's coordinate system: scale 2 makes it 20, f0 0 */
    fog.to_local.m[0][0] = fog.to_local.m[1][1] = fog.to_local.m[2][2] = 2.0;
    lighting_evaluate(&s, &l, 1, &fog, ORIGIN, UP, EYE, out);
    near_rgba(out, 0, 0, 1, 1.0);
    Surface bright = material(1, 1, 1);
    bright.emissive[1] = 1.0;
    Light two[2] = { directional(1, 0), directional(1, 0) };
    lighting_evaluate(&bright, two, 2, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 1, 1, 1, 1.0); /* 2 and 3 clamp to 1 */
}

/* Table 4.5: unlit shapes. */
static void test_unlit_table(void **state)
{
    (void)state;
    Surface s;
    memset(&s, 0, sizeof s);
    double out[4];
    lighting_evaluate(&s, NULL, 0, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 1, 1, 1, 1); /* no texture, no Color: white */
    s.has_color = true;
    s.color[0] = 0.2, s.color[1] = 0.4, s.color[2] = 0.6;
    lighting_evaluate(&s, NULL, 0, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.2, 0.4, 0.6, 1);
    s.texture_components = 1;
    s.tex[0] = 0.5;
    lighting_evaluate(&s, NULL, 0, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.1, 0.2, 0.3, 1); /* IT x IC */
    s.has_color = false;
    s.texture_components = 2;
    s.tex[1] = 0.25;
    lighting_evaluate(&s, NULL, 0, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.5, 0.5, 0.5, 0.25); /* (IT, IT, IT), A = AT */
    s.has_color = true;
    s.texture_components = 3;
    s.tex[0] = 0.9, s.tex[1] = 0.8, s.tex[2] = 0.7;
    lighting_evaluate(&s, NULL, 0, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.9, 0.8, 0.7, 1); /* RGB texture wins over Color */
    s.texture_components = 4;
    s.tex[3] = 0.6;
    lighting_evaluate(&s, NULL, 0, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.9, 0.8, 0.7, 0.6);
}

/* Table 4.6: the diffuse factor OD of lit shapes, seen through a light
 * straight on (colour = OD exactly). */
static void test_lit_table(void **state)
{
    (void)state;
    Light l = directional(1, 0);
    Surface s = material(0.5, 0.6, 0.7);
    s.transparency = 0.25;
    double out[4];
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.5, 0.6, 0.7, 0.75); /* ID, A = 1 - TM */
    s.has_color = true;
    s.color[0] = 0.1, s.color[1] = 0.2, s.color[2] = 0.3;
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.1, 0.2, 0.3, 0.75); /* IC overrides ID */
    s.texture_components = 1;
    s.tex[0] = 0.5;
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.05, 0.1, 0.15, 0.75); /* IT x IC */
    s.has_color = false;
    s.texture_components = 2;
    s.tex[1] = 0.4;
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.25, 0.3, 0.35, 0.4); /* IT x ID, A = AT */
    s.texture_components = 3;
    s.tex[0] = 0.9, s.tex[1] = 0.8, s.tex[2] = 0.7;
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.9, 0.8, 0.7, 0.75); /* ITrgb, A = 1 - TM */
    s.texture_components = 4;
    s.tex[3] = 0.2;
    lighting_evaluate(&s, &l, 1, NULL, ORIGIN, UP, EYE, out);
    near_rgba(out, 0.9, 0.8, 0.7, 0.2); /* A = AT */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_attenuation),
        cmocka_unit_test(test_spot_factor),
        cmocka_unit_test(test_fog_interpolant),
        cmocka_unit_test(test_directional_full_equation),
        cmocka_unit_test(test_specular),
        cmocka_unit_test(test_point_light_attenuation_and_radius),
        cmocka_unit_test(test_spot_light),
        cmocka_unit_test(test_fog_blend_and_clamp),
        cmocka_unit_test(test_unlit_table),
        cmocka_unit_test(test_lit_table),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
