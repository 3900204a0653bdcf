/* The movie decoder: MovieTexture's frames and a movie's sound (6.28,
 * 6.42) through FFmpeg's libavformat, libavcodec and libswscale. It is
 * the shared library libvrml_movie_ffmpeg.so, which the media step
 * (src/nodes/media.c) opens at a world's first movie, so that runs
 * without one never load FFmpeg's hundred libraries. This header is the
 * whole contract between the two: plain C types, one function looked up
 * by name.
 *
 * Determinism: one decoding thread, bit-exact colour conversion, and the
 * frame for a movie time chosen by the frames' timestamps alone, so the
 * same file gives the same pixels for the same time on every run,
 * whatever order the times are asked in. */
#ifndef VRML_MOVIE_DECODE_H
#define VRML_MOVIE_DECODE_H

#include <stdbool.h>
#include <stddef.h>

#define MOVIE_LIBRARY_NAME "libvrml_movie_ffmpeg.so"
#define MOVIE_API_VERSION 1

typedef struct MovieDecoder MovieDecoder;

typedef struct {
    int width, height;       /* of the frames; 0 when it has no video */
    double duration;         /* seconds, from the first frame's time to the
                                end of the last frame (or of the sound) */
    long frame_count;
    bool has_audio;
} MovieInfo;

typedef struct {
    int version;             /* MOVIE_API_VERSION */
    /* Opens the movie in the file at path, or (path NULL) in the size
     * bytes at data, which the caller keeps until close. NULL with why
     * when it is not a movie FFmpeg can decode. */
    MovieDecoder *(*open)(const char *path, const unsigned char *data, size_t size, MovieInfo *info, char *why,
                          size_t whyn);
    /* The frame shown at movie time t (seconds from the first frame): the
     * last whose time is at most t, the first when t is before it. RGBA,
     * width * height * 4 bytes, rows bottom to top (GL's t = 0 first);
     * valid until the next call. *index: its number from 0. NULL when
     * decoding fails or there is no video. */
    const unsigned char *(*frame)(MovieDecoder *m, double t, long *index);
    /* The sound track, decoded whole (at most max_seconds of it, and two
     * channels: a Sound plays no more), placed where the picture starts
     * (led by silence when it begins later): interleaved floats in [-1,
     * 1], malloc'd (the caller frees it). Frames whose channels or rate
     * differ from the first one's are left out. NULL when there is none or
     * it cannot be decoded. */
    float *(*audio)(MovieDecoder *m, double max_seconds, size_t *frames, int *rate, int *channels);
    void (*close)(MovieDecoder *m);
} MovieApi;

typedef const MovieApi *(*MovieApiFn)(void);
#define MOVIE_API_SYMBOL "vrml_movie_api"

#endif
