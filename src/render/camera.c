/* The frame's camera (camera.h). */
#include "camera.h"

#include "../nodes/viewer.h"

#include <math.h>

bool camera_headlight_on(const Frame *f)
{
    return f->headlight;
}

double camera_vertical_fov(const Frame *f, int width, int height)
{
    return viewer_vertical_fov(f->viewpoint, width, height);
}

void camera_setup(Camera *c, const Frame *f, const Draw *draws, size_t n, int width, int height)
{
    double near = viewer_near(f), limit = viewer_visibility_limit(f);
    c->near = near;
    c->far = limit > near ? limit : plan_far_plane(f, draws, n, near);
    mat4_perspective(&c->projection, camera_vertical_fov(f, width, height), (double)width / height, c->near, c->far);
    mat4_mul(&c->projection, &f->view, &c->view_projection);
    mat4_to_float(&c->view_projection, c->view_projection16);
}
