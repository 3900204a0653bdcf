/* `vrml snap --audio FILE.wav`: the run's soundtrack (sound_mix.h), from
 * its first tick to its last snapshot, written as it is mixed to a
 * 44.1 kHz stereo 16-bit PCM WAV file: each window between two ticks is
 * mixed in double precision, clipped to [-1, 1] and rounded to the
 * nearest of 32767 steps, so the same run gives the same bytes. */
#ifndef VRML_SOUNDTRACK_H
#define VRML_SOUNDTRACK_H

#include "../nodes/scene_walk.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

/* How often the world runs while a soundtrack is made (between the
 * snapshots' own ticks), as a player's frames would: clips start and
 * stop where the rules of 4.6.9 find them, and the listener moves. */
#define SOUNDTRACK_TICK 0.01
/* A WAV file stops at 4 GiB: 6.7 hours of it. */
#define SOUNDTRACK_MAX_SAMPLES ((uint64_t)(0xffffffffu - 44) / 4)

typedef struct {
    FILE *out;
    double origin;          /* the time of sample 0 */
    uint64_t written;       /* samples so far */
    double *mix;            /* a window's samples, 2 a sample */
    size_t mix_cap;
    bool failed;
} Soundtrack;

/* Opens path for a soundtrack whose sample 0 is at time origin; false
 * with errno when it cannot be written. */
bool soundtrack_open(Soundtrack *st, const char *path, double origin);
/* The samples from the end of the last window up to (not including) time
 * t, of the sounds of frame f (the world as it is at t). */
void soundtrack_add(Soundtrack *st, const Frame *f, double t);
/* Finishes the file (its header's sizes); false when writing failed. */
bool soundtrack_close(Soundtrack *st);

#endif
