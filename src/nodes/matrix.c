/* 4x4 matrix arithmetic. */
#include <stdbool.h>

#include "matrix.h"

#include <math.h>
#include <string.h>

void mat4_identity(Mat4 *a)
{
    memset(a, 0, sizeof *a);
    a->m[0] = a->m[5] = a->m[10] = a->m[15] = 1.0;
}

void mat4_mul(const Mat4 *a, const Mat4 *b, Mat4 *out)
{
    Mat4 r;
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += a->m[k * 4 + row] * b->m[c * 4 + k];
            r.m[c * 4 + row] = s;
        }
    *out = r;
}

/* Translation and scale touch only what they change, with the sums
 * mat4_mul would form in its order (the 0.0 + first, which makes a -0
 * +0, kept), so the results are bit for bit those of the full product
 * of finite matrices: the scene walk does one per Transform field. */
void mat4_translate(Mat4 *a, double x, double y, double z)
{
    double *m = a->m;
    for (int row = 0; row < 4; row++) {
        m[12 + row] = 0.0 + m[row] * x + m[4 + row] * y + m[8 + row] * z + m[12 + row];
        m[row] += 0.0;
        m[4 + row] += 0.0;
        m[8 + row] += 0.0;
    }
}

void mat4_scale(Mat4 *a, double x, double y, double z)
{
    double *m = a->m;
    for (int row = 0; row < 4; row++) {
        m[row] = 0.0 + m[row] * x;
        m[4 + row] = 0.0 + m[4 + row] * y;
        m[8 + row] = 0.0 + m[8 + row] * z;
        m[12 + row] += 0.0;
    }
}

/* Rotation about a (normalised here) axis, right-handed (5.8). */
void mat4_rotate(Mat4 *a, double x, double y, double z, double angle)
{
    double len = sqrt(x * x + y * y + z * z);
    if (len == 0.0 || angle == 0.0)
        return;
    x /= len, y /= len, z /= len;
    double c = cos(angle), s = sin(angle), t = 1.0 - c;
    Mat4 r;
    mat4_identity(&r);
    r.m[0] = t * x * x + c;     r.m[4] = t * x * y - s * z; r.m[8] = t * x * z + s * y;
    r.m[1] = t * x * y + s * z; r.m[5] = t * y * y + c;     r.m[9] = t * y * z - s * x;
    r.m[2] = t * x * z - s * y; r.m[6] = t * y * z + s * x; r.m[10] = t * z * z + c;
    mat4_mul(a, &r, a);
}

bool mat4_invert(const Mat4 *a, Mat4 *out)
{
    /* Gauss-Jordan with partial pivoting */
    double m[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            m[r][c] = a->m[c * 4 + r];
            m[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int r = c + 1; r < 4; r++)
            if (fabs(m[r][c]) > fabs(m[p][c]))
                p = r;
        if (fabs(m[p][c]) < 1e-300)
            return false;
        if (p != c)
            for (int k = 0; k < 8; k++) {
                double t = m[c][k];
                m[c][k] = m[p][k];
                m[p][k] = t;
            }
        double d = m[c][c];
        for (int k = 0; k < 8; k++)
            m[c][k] /= d;
        for (int r = 0; r < 4; r++) {
            if (r == c)
                continue;
            double f = m[r][c];
            for (int k = 0; k < 8; k++)
                m[r][k] -= f * m[c][k];
        }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out->m[c * 4 + r] = m[r][c + 4];
    return true;
}

void mat4_point(const Mat4 *a, const double p[3], double out[3])
{
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = a->m[i] * p[0] + a->m[4 + i] * p[1] + a->m[8 + i] * p[2] + a->m[12 + i];
    memcpy(out, r, sizeof r);
}

void mat4_vector(const Mat4 *a, const double v[3], double out[3])
{
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = a->m[i] * v[0] + a->m[4 + i] * v[1] + a->m[8 + i] * v[2];
    memcpy(out, r, sizeof r);
}

double mat4_det3(const Mat4 *a)
{
    const double *m = a->m;
    return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
           m[8] * (m[1] * m[6] - m[5] * m[2]);
}

void mat4_normal_matrix(const Mat4 *a, Mat4 *out)
{
    Mat4 lin = *a, inv;
    lin.m[12] = lin.m[13] = lin.m[14] = 0.0;
    if (!mat4_invert(&lin, &inv)) {
        mat4_identity(out);
        return;
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            out->m[c * 4 + r] = inv.m[r * 4 + c];
}

void mat4_perspective(Mat4 *a, double fovy, double aspect, double near, double far)
{
    double f = 1.0 / tan(fovy / 2.0);
    memset(a, 0, sizeof *a);
    a->m[0] = f / aspect;
    a->m[5] = f;
    a->m[10] = (far + near) / (near - far);
    a->m[11] = -1.0;
    a->m[14] = 2.0 * far * near / (near - far);
}

void mat4_to_float(const Mat4 *a, float out[16])
{
    for (int k = 0; k < 16; k++)
        out[k] = (float)a->m[k];
}
