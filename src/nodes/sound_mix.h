/* The soundtrack of a frame's Sound nodes (6.42), mixed in double
 * precision at SOUND_MIX_RATE, stereo: what `vrml snap --audio` writes
 * and the player plays (through OpenAL, one stream: the gains and pan are
 * ours, from 6.42, not OpenAL's distance model).
 *
 * Each Sound's gain is its intensity (a factor on the samples, 6.42)
 * times its attenuation: 0 dB inside the ellipsoid of minFront/minBack,
 * silent outside that of maxFront/maxBack, -20 dB * d' / d" between
 * (6.42: along the ray from location to the listener, d' from the inner
 * boundary to the listener, d" from the inner boundary to the outer),
 * each ellipsoid with a focus at location and its axis along direction,
 * measured in the Sound's own coordinate system (ratios along a line are
 * what transformations keep). spatialize FALSE plays the clip at its
 * gain in both channels; TRUE pans it by equal power (the squared channel
 * gains sum to the gain squared) by the source's direction from the
 * listener: its angle from straight ahead in the listener's horizontal
 * plane. A stereo clip keeps its channels (6.42); one of more channels
 * plays its first two. Clips are resampled linearly by their sound time
 * (6.4: pitch changes the rate). */
#ifndef VRML_SOUND_MIX_H
#define VRML_SOUND_MIX_H

#include "scene_walk.h"

#include <stddef.h>
#include <stdint.h>

#define SOUND_MIX_RATE 44100

/* The left and right gains of Sound node sound (in coordinate system
 * model) for the listener of frame f. */
void sound_gains(const Node *sound, const Mat4 *model, const Frame *f, double *left, double *right);

/* The distance from a focus to the boundary of the ellipsoid that
 * crosses its axis `front` ahead and `back` behind the focus, in the
 * direction at angle acos(cos_angle) from the axis. */
double sound_ellipsoid_reach(double front, double back, double cos_angle);

/* The first output sample at or after time t (sample 0 at origin), and
 * a mixed sample as 16-bit PCM (clipped to [-1, 1], rounded to the
 * nearest of 32767 steps): one rule for the soundtrack file and the
 * player. */
uint64_t sound_mix_sample_at(double origin, double t);
int16_t sound_mix_pcm16(double x);

/* Adds what f's Sounds play at output samples k0 .. k1-1 (sample k at
 * time origin + k / SOUND_MIX_RATE) to out: 2 doubles a sample, left
 * then right, out[0] for sample k0. */
void sound_mix(const Frame *f, double origin, uint64_t k0, uint64_t k1, double *out);

#endif
