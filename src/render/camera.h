/* The camera of a frame: the bound Viewpoint's field of view (6.53), the
 * NavigationInfo's headlight (4.6.6) and near and far planes (6.29). */
#ifndef VRML_CAMERA_H
#define VRML_CAMERA_H

#include "plan.h"

#include <stdbool.h>

typedef struct {
    double near, far;
    Mat4 projection, view_projection;
    float view_projection16[16];
} Camera;

/* The headlight (NavigationInfo.headlight, 4.6.6). */
bool camera_headlight_on(const Frame *f);
/* 6.53 fieldOfView is the smaller of the two angles: the vertical one
 * when the image is wider than high. */
double camera_vertical_fov(const Frame *f, int width, int height);
/* Near at avatarSize[0] / 2, far at visibilityLimit or, when that is 0,
 * past every drawn box. */
void camera_setup(Camera *c, const Frame *f, const Draw *draws, size_t n, int width, int height);

#endif
