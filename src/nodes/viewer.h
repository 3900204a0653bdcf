/* The viewer's geometry, without GL: the camera of a Viewpoint (6.53),
 * the bearing through a point of the image (4.6.7.5), poses as axis and
 * angle, and the frustum test of VisibilitySensor (6.54). */
#ifndef VRML_VIEWER_H
#define VRML_VIEWER_H

#include "scene_walk.h"

#include <stdbool.h>

/* 6.53: fieldOfView is the smaller of the two angles: the vertical one
 * when the image is wider than high. Radians; the default 0.785398 for
 * a value outside (0, pi) or no Viewpoint. */
double viewer_vertical_fov(const Node *viewpoint, int width, int height);

/* The bound NavigationInfo's values (its defaults when none), scaled by
 * the bound Viewpoint's transformation (6.29; a scale that is not uniform
 * by its mean): the near plane (avatarSize[0] / 2) and visibilityLimit
 * (0: none); avatarSize[k] (collision distance, eye height, step height,
 * the defaults 0.25, 1.6, 0.75 for missing or negative entries); speed. */
double viewer_scale(const Frame *f);
double viewer_near(const Frame *f);
double viewer_visibility_limit(const Frame *f);
double viewer_avatar(const Frame *f, int k);
double viewer_speed(const Frame *f);

/* The bearing from the viewer through image point (x, y) of a
 * width x height image ((0, 0) its top-left corner): origin and unit
 * direction in world coordinates. */
void viewer_bearing(const Frame *f, int width, int height, double x, double y, double origin[3], double dir[3]);

/* Rounding noise of double arithmetic (|x| under 1e-12 of the vector's
 * size, or of 1) set to 0, so that a point computed through a matrix
 * and its inverse prints as the 0 it is, not -4.44089e-16. */
void viewer_clean(double *v, int n);

/* The rotation part of m (its columns normalised) as an SFRotation
 * axis and angle; 0 0 1 0 for none. */
void rotation_of_matrix(const Mat4 *m, float out[4]);

/* A box (centre c, size s, in the coordinates of model) meets the view
 * frustum of f for a width x height image (6.54). */
bool viewer_sees_box(const Frame *f, int width, int height, const Mat4 *model, const float c[3], const float s[3]);

#endif
