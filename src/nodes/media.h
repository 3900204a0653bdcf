/* The media of MovieTexture (6.28) and AudioClip (6.4): their files read
 * through the world's loader and decoded by our decoder libraries
 * (src/media/movie_decode.h), each opened at the first node of a world
 * that needs it, so that worlds without media never load FFmpeg.
 *
 * A node's behaviour (movie_texture.c) owns its NodeMedia and points
 * Node.media at it while the world runs; whoever draws or plays the node
 * (the renderer's image step, the sound mixer) reads where it is from
 * there. */
#ifndef VRML_MEDIA_H
#define VRML_MEDIA_H

#include "../core/loader.h"
#include "../events/world.h"
#include "../media/movie_decode.h"
#include "../media/sound_decode.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct {
    const MovieApi *api;
    MovieDecoder *decoder;
    MovieInfo info;
    Resource resource;       /* its bytes, which the decoder reads */
} Movie;

/* Samples, decoded whole. */
typedef struct {
    float *samples;          /* interleaved: frames * channels */
    size_t frames;
    int rate, channels;
    double duration;         /* frames / rate, seconds */
} SoundClip;

/* One playing of a clip (4.6.9): heard from `from` to `to` (INFINITY
 * while it plays on), its sound time 0 at `start` (startTime) and
 * advancing `rate` seconds a second (6.4 pitch, 6.28 speed: negative
 * plays backwards from the end), cycle after cycle of `duration` (the
 * node's: a movie's picture sets it) until `to`, which the node's
 * rules set when the run ends (a set_loop while it plays changes only
 * that). */
typedef struct {
    double from, to, start, rate, duration;
} SoundRun;

#define MEDIA_RUNS 8           /* the latest runs kept for the mixer */
#define MEDIA_MAX_SOUND_SECONDS 600 /* of a clip decoded, two channels at
                                       most: 230 MB at 48 kHz */

typedef struct NodeMedia {
    Movie *movie;            /* MovieTexture: NULL when none of its urls
                                reads as a movie */
    double time;             /* the movie time shown now (6.28), seconds */
    SoundClip *sound;        /* AudioClip's samples; a MovieTexture's
                                sound track once a Sound asks for it
                                (media_sound) */
    bool sound_tried;
    SoundRun runs[MEDIA_RUNS];
    unsigned nruns;          /* runs begun in all: the latest is
                                runs[(nruns - 1) % MEDIA_RUNS] */
} NodeMedia;

/* The first of urls (relative to node n's file, 4.5.3) that reads as a
 * movie (4.5.2); NULL with why (the first URL's reason) when none does. */
Movie *movie_load(World *w, const Node *n, const Value *urls, char *why, size_t whyn);
void movie_free(Movie *m);
/* The frame shown at movie time t (movie_decode.h); NULL when none. */
const unsigned char *movie_frame(Movie *m, double t, long *index);

/* The first of urls that reads as a sound (a MIDI file is not played:
 * there is no synthesizer); NULL with why as movie_load. */
SoundClip *sound_load(World *w, const Node *n, const Value *urls, char *why, size_t whyn);
void sound_clip_free(SoundClip *c);
/* The node's samples: an AudioClip's, or its movie's sound track, decoded
 * at the first call; NULL when it has none. */
const SoundClip *media_sound(NodeMedia *m);
/* For behaviours: a run begins (from, start, rate, duration as
 * SoundRun), or the one playing stops at `to`. */
void media_run_begin(NodeMedia *m, double from, double start, double rate, double duration);
void media_run_end(NodeMedia *m, double to);

#endif
