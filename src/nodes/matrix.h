/* 4x4 matrices in double, column-major like GL (m[col*4 + row]). */
#ifndef VRML_MATRIX_H
#define VRML_MATRIX_H

#include <stdbool.h>

typedef struct { double m[16]; } Mat4;

void mat4_identity(Mat4 *a);
void mat4_mul(const Mat4 *a, const Mat4 *b, Mat4 *out); /* out = a * b */
void mat4_translate(Mat4 *a, double x, double y, double z);      /* a = a * T */
void mat4_scale(Mat4 *a, double x, double y, double z);          /* a = a * S */
void mat4_rotate(Mat4 *a, double x, double y, double z, double angle); /* a = a * R */
bool mat4_invert(const Mat4 *a, Mat4 *out);
void mat4_point(const Mat4 *a, const double p[3], double out[3]);
void mat4_vector(const Mat4 *a, const double v[3], double out[3]); /* no translation */
double mat4_det3(const Mat4 *a); /* of the upper-left 3x3 */
/* The inverse transpose of the upper-left 3x3, for normals, as a Mat4. */
void mat4_normal_matrix(const Mat4 *a, Mat4 *out);
void mat4_perspective(Mat4 *a, double fovy, double aspect, double near, double far);
void mat4_to_float(const Mat4 *a, float out[16]);

#endif
