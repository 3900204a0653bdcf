/* The viewer's geometry. See viewer.h. */
#include "viewer.h"

#include "catalog.h"

#include <math.h>

double viewer_vertical_fov(const Node *vp, int width, int height)
{
    double fov = vp ? vp->values[F_Viewpoint_fieldOfView].u.f : 0.785398;
    if (!(fov > 0.0 && fov < 3.14159))
        fov = 0.785398;
    if (width >= height)
        return fov;
    return 2.0 * atan(tan(fov / 2.0) * (double)height / (double)width);
}

double viewer_scale(const Frame *f)
{
    double s = cbrt(fabs(mat4_det3(&f->viewpoint_model)));
    return s > 0.0 && isfinite(s) ? s : 1.0;
}

double viewer_avatar(const Frame *f, int k)
{
    static const double defaults[3] = { 0.25, 1.6, 0.75 };
    const Node *nav = f->navigation;
    double a = defaults[k];
    if (nav) {
        const Value *av = &nav->values[F_NavigationInfo_avatarSize];
        if ((size_t)k < av->u.mf.count && ((const float *)av->u.mf.data)[k] >= 0.0f)
            a = ((const float *)av->u.mf.data)[k];
    }
    return a * viewer_scale(f);
}

double viewer_near(const Frame *f)
{
    double a = viewer_avatar(f, 0);
    return a > 0.0 ? a / 2.0 : 0.125 * viewer_scale(f);
}

double viewer_visibility_limit(const Frame *f)
{
    double v = f->navigation ? f->navigation->values[F_NavigationInfo_visibilityLimit].u.f : 0.0;
    return v > 0.0 ? v * viewer_scale(f) : 0.0;
}

double viewer_speed(const Frame *f)
{
    double s = f->navigation ? f->navigation->values[F_NavigationInfo_speed].u.f : 1.0;
    return (s >= 0.0 ? s : 1.0) * viewer_scale(f);
}

void viewer_bearing(const Frame *f, int width, int height, double x, double y, double origin[3], double dir[3])
{
    double t = tan(viewer_vertical_fov(f->viewpoint, width, height) / 2.0);
    double aspect = (double)width / (double)height;
    double e[3] = { (2.0 * x / width - 1.0) * t * aspect, (1.0 - 2.0 * y / height) * t, -1.0 };
    double w[3];
    mat4_vector(&f->camera, e, w);
    double len = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (int k = 0; k < 3; k++) {
        origin[k] = f->eye[k];
        dir[k] = len > 0.0 ? w[k] / len : 0.0;
    }
}

void viewer_clean(double *v, int n)
{
    double size = 1.0;
    for (int k = 0; k < n; k++)
        size = fmax(size, fabs(v[k]));
    for (int k = 0; k < n; k++)
        if (fabs(v[k]) < 1e-12 * size)
            v[k] = 0.0;
}

void rotation_of_matrix(const Mat4 *m, float out[4])
{
    /* orthonormal columns (Gram-Schmidt), then the axis and angle */
    double c[3][3];
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            c[j][i] = m->m[j * 4 + i];
    /* a mirror (det < 0) is no rotation: its X turned back makes one,
     * keeping where -Z looks and where Y is up */
    if (mat4_det3(m) < 0.0)
        for (int i = 0; i < 3; i++)
            c[0][i] = -c[0][i];
    for (int j = 0; j < 3; j++) {
        for (int p = 0; p < j; p++) {
            double d = c[j][0] * c[p][0] + c[j][1] * c[p][1] + c[j][2] * c[p][2];
            for (int i = 0; i < 3; i++)
                c[j][i] -= d * c[p][i];
        }
        double l = sqrt(c[j][0] * c[j][0] + c[j][1] * c[j][1] + c[j][2] * c[j][2]);
        if (l < 1e-300) {
            out[0] = 0, out[1] = 0, out[2] = 1, out[3] = 0;
            return;
        }
        for (int i = 0; i < 3; i++)
            c[j][i] /= l;
    }
    /* R[row][col] = c[col][row]; quaternion from the rotation matrix */
    double r00 = c[0][0], r11 = c[1][1], r22 = c[2][2];
    double qw, qx, qy, qz, tr = r00 + r11 + r22;
    if (tr > 0.0) {
        double s = sqrt(tr + 1.0) * 2.0;
        qw = 0.25 * s;
        qx = (c[1][2] - c[2][1]) / s;
        qy = (c[2][0] - c[0][2]) / s;
        qz = (c[0][1] - c[1][0]) / s;
    } else if (r00 > r11 && r00 > r22) {
        double s = sqrt(1.0 + r00 - r11 - r22) * 2.0;
        qw = (c[1][2] - c[2][1]) / s;
        qx = 0.25 * s;
        qy = (c[1][0] + c[0][1]) / s;
        qz = (c[2][0] + c[0][2]) / s;
    } else if (r11 > r22) {
        double s = sqrt(1.0 + r11 - r00 - r22) * 2.0;
        qw = (c[2][0] - c[0][2]) / s;
        qx = (c[1][0] + c[0][1]) / s;
        qy = 0.25 * s;
        qz = (c[2][1] + c[1][2]) / s;
    } else {
        double s = sqrt(1.0 + r22 - r00 - r11) * 2.0;
        qw = (c[0][1] - c[1][0]) / s;
        qx = (c[2][0] + c[0][2]) / s;
        qy = (c[2][1] + c[1][2]) / s;
        qz = 0.25 * s;
    }
    if (qw < 0.0)
        qw = -qw, qx = -qx, qy = -qy, qz = -qz;
    double q[3] = { qx, qy, qz };
    viewer_clean(q, 3);
    qx = q[0], qy = q[1], qz = q[2];
    double sl = sqrt(qx * qx + qy * qy + qz * qz);
    if (sl < 1e-12) {
        out[0] = 0, out[1] = 0, out[2] = 1, out[3] = 0;
        return;
    }
    out[0] = (float)(qx / sl);
    out[1] = (float)(qy / sl);
    out[2] = (float)(qz / sl);
    out[3] = (float)(2.0 * atan2(sl, qw));
}

bool viewer_sees_box(const Frame *f, int width, int height, const Mat4 *model, const float c[3], const float s[3])
{
    /* the box's corners in eye coordinates against the frustum's planes:
     * outside when all corners are outside one plane */
    Mat4 to_eye;
    mat4_mul(&f->view, model, &to_eye);
    double t = tan(viewer_vertical_fov(f->viewpoint, width, height) / 2.0);
    double tx = t * (double)width / (double)height;
    double near = viewer_near(f), far = viewer_visibility_limit(f);
    double p[8][3];
    for (int k = 0; k < 8; k++) {
        double corner[3] = { c[0] + ((k & 1) ? 0.5 : -0.5) * s[0], c[1] + ((k & 2) ? 0.5 : -0.5) * s[1],
                             c[2] + ((k & 4) ? 0.5 : -0.5) * s[2] };
        mat4_point(&to_eye, corner, p[k]);
    }
    int planes = far > 0.0 ? 6 : 5;
    for (int pl = 0; pl < planes; pl++) {
        int out = 0;
        for (int k = 0; k < 8; k++) {
            double x = p[k][0], y = p[k][1], z = -p[k][2]; /* z: distance ahead */
            bool o = pl == 0 ? z < near : pl == 1 ? x > tx * z : pl == 2 ? x < -tx * z
                   : pl == 3 ? y > t * z : pl == 4 ? y < -t * z : z > far;
            out += o;
        }
        if (out == 8)
            return false;
    }
    return true;
}
