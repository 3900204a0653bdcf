/* The frame's camera (camera.h). */
#include "camera.h"

#include "../nodes/catalog.h"

#include <math.h>

bool camera_headlight_on(const Frame *f)
{
    return f->navigation ? f->navigation->values[F_NavigationInfo_headlight].u.b : true;
}

double camera_vertical_fov(const Frame *f, int width, int height)
{
    double fov = f->viewpoint ? f->viewpoint->values[F_Viewpoint_fieldOfView].u.f : 0.785398;
    if (!(fov > 0.0 && fov < 3.14159))
        fov = 0.785398;
    if (width >= height)
        return fov;
    return 2.0 * atan(tan(fov / 2.0) * (double)height / (double)width);
}

void camera_setup(Camera *c, const Frame *f, const Draw *draws, size_t n, int width, int height)
{
    double near = 0.125, limit = 0.0;
    if (f->navigation) {
        const Value *av = &f->navigation->values[F_NavigationInfo_avatarSize];
        if (av->u.mf.count > 0 && ((float *)av->u.mf.data)[0] > 0.0f)
            near = ((float *)av->u.mf.data)[0] / 2.0;
        limit = f->navigation->values[F_NavigationInfo_visibilityLimit].u.f;
    }
    c->near = near;
    c->far = limit > near ? limit : plan_far_plane(f, draws, n, near);
    mat4_perspective(&c->projection, camera_vertical_fov(f, width, height), (double)width / height, c->near, c->far);
    mat4_mul(&c->projection, &f->view, &c->view_projection);
    mat4_to_float(&c->view_projection, c->view_projection16);
}
