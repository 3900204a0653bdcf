/* The sound file reader: AudioClip's WAV files (6.4, E.[WAVE]), and
 * whatever else libsndfile reads (AIFF, FLAC, Ogg Vorbis). It is the
 * shared library libvrml_sound_sndfile.so, which the media step
 * (src/nodes/media.c) opens at a world's first sound, so that runs
 * without one never load libsndfile. This header is the whole contract
 * between the two: plain C types, one function looked up by name. */
#ifndef VRML_SOUND_DECODE_H
#define VRML_SOUND_DECODE_H

#include <stddef.h>

#define SOUND_LIBRARY_NAME "libvrml_sound_sndfile.so"
#define SOUND_API_VERSION 1

typedef struct {
    int version;             /* SOUND_API_VERSION */
    /* The sound in the file at path, or (path NULL) in the size bytes at
     * data, decoded whole (at most max_seconds of it, and its first two
     * channels: a Sound plays no more): interleaved floats in [-1, 1],
     * malloc'd (the caller frees it), with its sample rate and the
     * channels kept. NULL with why when libsndfile cannot read it or it is
     * empty. */
    float *(*read)(const char *path, const unsigned char *data, size_t size, double max_seconds, size_t *frames,
                   int *rate, int *channels, char *why, size_t whyn);
} SoundApi;

typedef const SoundApi *(*SoundApiFn)(void);
#define SOUND_API_SYMBOL "vrml_sound_api"

#endif
