/* The viewer's geometry (viewer.h) and the input lines (input.h), against
 * values worked out by hand. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "../src/events/input.h"
#include "../src/nodes/viewer.h"

#include <math.h>
#include <string.h>

static void expect_rotation(const Mat4 *m, double x, double y, double z, double angle)
{
    float r[4];
    rotation_of_matrix(m, r);
    assert_true(fabs(r[0] - x) < 1e-6 && fabs(r[1] - y) < 1e-6 && fabs(r[2] - z) < 1e-6);
    assert_true(fabs(r[3] - angle) < 1e-6);
}

static void test_rotation_of_matrix(void **state)
{
    (void)state;
    Mat4 m;
    mat4_identity(&m);
    expect_rotation(&m, 0, 0, 1, 0); /* none: the default SFRotation */
    mat4_rotate(&m, 0, 1, 0, 0.5);
    expect_rotation(&m, 0, 1, 0, 0.5);
    mat4_identity(&m);
    mat4_rotate(&m, 1, 1, 0, 2.0); /* the axis comes back normalised */
    expect_rotation(&m, sqrt(0.5), sqrt(0.5), 0, 2.0);
    mat4_identity(&m);
    mat4_rotate(&m, 0, 0, 1, 3.0); /* the angle stays in [0, pi] */
    expect_rotation(&m, 0, 0, 1, 3.0);
    mat4_identity(&m);
    mat4_rotate(&m, 0, 0, 1, -1.0); /* a negative angle turns the axis */
    expect_rotation(&m, 0, 0, -1, 1.0);
    /* translation and scale play no part */
    mat4_identity(&m);
    mat4_translate(&m, 5, 6, 7);
    mat4_rotate(&m, 1, 0, 0, 1.2);
    mat4_scale(&m, 2, 3, 4);
    expect_rotation(&m, 1, 0, 0, 1.2);
}

static void camera_frame(Frame *f, double x, double y, double z)
{
    memset(f, 0, sizeof *f);
    mat4_identity(&f->camera);
    mat4_translate(&f->camera, x, y, z);
    f->eye[0] = x, f->eye[1] = y, f->eye[2] = z;
    mat4_invert(&f->camera, &f->view);
}

static void test_bearing(void **state)
{
    (void)state;
    Frame f;
    camera_frame(&f, 0, 0, 10); /* no Viewpoint: fieldOfView pi/4 */
    double o[3], d[3];
    viewer_bearing(&f, 640, 480, 320, 240, o, d);
    assert_true(o[2] == 10 && fabs(d[0]) < 1e-15 && fabs(d[1]) < 1e-15 && fabs(d[2] + 1) < 1e-15);
    /* the top-left corner: tan(pi/8) up, 4/3 of it left, 1 ahead */
    viewer_bearing(&f, 640, 480, 0, 0, o, d);
    double t = tan(0.785398 / 2), e[3] = { -t * 4.0 / 3.0, t, -1 };
    double l = sqrt(e[0] * e[0] + e[1] * e[1] + 1);
    for (int k = 0; k < 3; k++)
        assert_true(fabs(d[k] - e[k] / l) < 1e-12);
    /* portrait: the angle is the horizontal one (6.53, the smaller) */
    viewer_bearing(&f, 480, 640, 480, 320, o, d);
    assert_true(fabs(d[0] / -d[2] - t) < 1e-12 && fabs(d[1]) < 1e-12);
}

static void test_sees_box(void **state)
{
    (void)state;
    Frame f;
    camera_frame(&f, 0, 0, 10);
    Mat4 id;
    mat4_identity(&id);
    float c[3] = { 0, 0, 0 }, s[3] = { 1, 1, 1 };
    assert_true(viewer_sees_box(&f, 640, 480, &id, c, s));
    float behind[3] = { 0, 0, 12 };
    assert_false(viewer_sees_box(&f, 640, 480, &id, behind, s));
    /* 10 ahead the half width is 10 tan(pi/8) 4/3 = 5.52: a box whose
     * near side is at x 6 is out, one reaching x 5 is in */
    float right[3] = { 6.5, 0, 0 }, edge[3] = { 5.5, 0, 0 };
    assert_false(viewer_sees_box(&f, 640, 480, &id, right, s));
    assert_true(viewer_sees_box(&f, 640, 480, &id, edge, s));
    /* nearer than the near plane (avatarSize[0] / 2 = 0.125) */
    float close[3] = { 0, 0, 9.9 }, tiny[3] = { 0.01f, 0.01f, 0.01f };
    assert_false(viewer_sees_box(&f, 640, 480, &id, close, tiny));
}

static void test_clean(void **state)
{
    (void)state;
    double v[3] = { -4.44089e-16, 3, 4 };
    viewer_clean(v, 3);
    assert_true(v[0] == 0 && v[1] == 3 && v[2] == 4);
    double w[3] = { 1e-9, 0, 0 }; /* small, but not noise */
    viewer_clean(w, 3);
    assert_true(w[0] == 1e-9);
}

static void round_trip(const char *line, const char *again)
{
    Input in;
    char err[200], buf[200];
    assert_true(input_parse(line, &in, err, sizeof err));
    input_format(&in, buf, sizeof buf);
    assert_string_equal(buf, again);
}

static void test_input_lines(void **state)
{
    (void)state;
    round_trip("pointer 320 240", "pointer 320 240");
    round_trip("  pointer\t0.1   2.5e1 ", "pointer 0.1 25");
    round_trip("press", "press");
    round_trip("release\r", "release");
    round_trip("view 0 1.6 5 0 1 0 0.3", "view 0 1.6 5 0 1 0 0.3");
    round_trip("pointer 0.30000000000000004 1", "pointer 0.30000000000000004 1");
    round_trip("move -1 -2 -3", "move -1 -2 -3");
    round_trip("key PageDown", "key PageDown");
    Input in;
    char err[200];
    assert_false(input_parse("pointer 1", &in, err, sizeof err));
    assert_false(input_parse("key Escape", &in, err, sizeof err));
    assert_false(input_parse("pressed", &in, err, sizeof err));
    assert_false(input_parse("view 0 0 0 0 0 0 1", &in, err, sizeof err));
    for (int k = 0; input_key_name(k); k++)
        assert_true(strlen(input_key_name(k)) < sizeof in.key);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rotation_of_matrix), cmocka_unit_test(test_bearing),
        cmocka_unit_test(test_sees_box),           cmocka_unit_test(test_clean),
        cmocka_unit_test(test_input_lines),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
