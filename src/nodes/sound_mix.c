/* The sound mixer (sound_mix.h). */
#include "sound_mix.h"

#include "catalog.h"
#include "media.h"

#include <math.h>

double sound_ellipsoid_reach(double front, double back, double c)
{
    front = fmax(front, 0);
    back = fmax(back, 0);
    double a = (front + back) / 2, centre = (front - back) / 2, minor = sqrt(front * back);
    if (a == 0)
        return 0;
    if (minor == 0) /* a segment along the axis */
        return c >= 1 ? front : c <= -1 ? back : 0;
    /* the point r along the direction on ((x - centre)/a)^2 + (y/minor)^2 = 1 */
    double s2 = fmax(0, 1 - c * c);
    double qa = c * c / (a * a) + s2 / (minor * minor), qb = -2 * centre * c / (a * a);
    double qc = centre * centre / (a * a) - 1;
    return (-qb + sqrt(fmax(0, qb * qb - 4 * qa * qc))) / (2 * qa);
}

void sound_gains(const Node *sound, const Mat4 *model, const Frame *f, double *left, double *right)
{
    *left = *right = 0;
    const Value *v = sound->values;
    double intensity = fmin(fmax(v[F_Sound_intensity].u.f, 0), 1);
    if (intensity == 0)
        return;
    Mat4 inverse;
    if (!mat4_invert(model, &inverse))
        return;
    double listener[3], to[3], dir[3];
    mat4_point(&inverse, f->eye, listener);
    const float *loc = v[F_Sound_location].u.v, *d = v[F_Sound_direction].u.v;
    double dl = sqrt((double)d[0] * d[0] + (double)d[1] * d[1] + (double)d[2] * d[2]);
    for (int k = 0; k < 3; k++) {
        to[k] = listener[k] - loc[k];
        dir[k] = dl > 0 ? d[k] / dl : (k == 2);
    }
    double dist = sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
    double c = dist > 0 ? (to[0] * dir[0] + to[1] * dir[1] + to[2] * dir[2]) / dist : 1;
    double min_front = v[F_Sound_minFront].u.f, min_back = v[F_Sound_minBack].u.f;
    /* 6.42 asks min <= max: a max below its min is taken as the min */
    double max_front = fmax(v[F_Sound_maxFront].u.f, min_front), max_back = fmax(v[F_Sound_maxBack].u.f, min_back);
    double inner = sound_ellipsoid_reach(min_front, min_back, c);
    double outer = sound_ellipsoid_reach(max_front, max_back, c);
    double gain;
    if (dist <= inner)
        gain = intensity;
    else if (dist >= outer)
        return;
    else
        gain = intensity * pow(10, -20 * (dist - inner) / (outer - inner) / 20);
    if (!v[F_Sound_spatialize].u.b) {
        *left = *right = gain;
        return;
    }
    /* where the source is from the listener, in the listener's axes */
    double world[3], eye[3];
    double local[3] = { loc[0], loc[1], loc[2] };
    mat4_point(model, local, world);
    mat4_point(&f->view, world, eye);
    double flat = sqrt(eye[0] * eye[0] + eye[2] * eye[2]);
    double pan = flat > 0 ? eye[0] / flat : 0; /* -1 left .. 1 right */
    double angle = (pan + 1) * (3.14159265358979323846 / 4);
    *left = gain * cos(angle);
    *right = gain * sin(angle);
}

uint64_t sound_mix_sample_at(double origin, double t)
{
    double k = ceil((t - origin) * SOUND_MIX_RATE - 1e-6);
    return k > 0 ? (uint64_t)k : 0;
}

int16_t sound_mix_pcm16(double x) { return (int16_t)lrint(fmin(fmax(x, -1.0), 1.0) * 32767.0); }

/* Sample frame i of channel ch (0 past the end). */
static double sample(const SoundClip *c, size_t i, int ch)
{
    if (i >= c->frames)
        return 0;
    return c->samples[i * (size_t)c->channels + (size_t)(ch < c->channels ? ch : 0)];
}

/* One run of clip c at output samples k0 .. k1-1, at the gains. */
static void mix_run(const SoundClip *c, const SoundRun *r, double origin, uint64_t k0, uint64_t k1, double gl,
                    double gr, double *out)
{
    double d = r->duration, speed = fabs(r->rate);
    if (!(d > 0) || speed == 0)
        return;
    for (uint64_t k = k0; k < k1; k++) {
        double t = origin + (double)k / SOUND_MIX_RATE;
        if (t < r->from || t >= r->to)
            continue;
        double x = (t - r->start) * speed;
        if (x < 0)
            continue;
        double m = fmod(x, d);
        if (r->rate < 0)
            m = d - m;
        double p = m * c->rate;
        size_t i = (size_t)p;
        double frac = p - (double)i;
        size_t j = i + 1 >= c->frames ? 0 : i + 1; /* a cycle wraps */
        double *o = &out[2 * (k - k0)];
        for (int ch = 0; ch < 2; ch++) {
            double s = sample(c, i, ch) * (1 - frac) + sample(c, j, ch) * frac;
            o[ch] += s * (ch == 0 ? gl : gr);
        }
    }
}

void sound_mix(const Frame *f, double origin, uint64_t k0, uint64_t k1, double *out)
{
    for (size_t k = 0; k < f->nsounds; k++) {
        const Node *sound = f->sounds[k].node;
        const Node *source = node_standing_for(sound->values[F_Sound_source].u.node);
        if (!source || !source->media)
            continue;
        const SoundClip *clip = media_sound(source->media);
        if (!clip)
            continue;
        double gl, gr;
        sound_gains(sound, &f->sounds[k].model, f, &gl, &gr);
        if (gl == 0 && gr == 0)
            continue;
        const NodeMedia *m = source->media;
        unsigned first = m->nruns > MEDIA_RUNS ? m->nruns - MEDIA_RUNS : 0;
        for (unsigned r = first; r < m->nruns; r++)
            mix_run(clip, &m->runs[r % MEDIA_RUNS], origin, k0, k1, gl, gr, out);
    }
}
