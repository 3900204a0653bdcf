/* Sound files through libsndfile (sound_decode.h): libvrml_sound_sndfile.so. */
#include "sound_decode.h"

#include <sndfile.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* libsndfile's virtual I/O over bytes in memory. */
typedef struct {
    const unsigned char *data;
    sf_count_t size, pos;
} Memory;

static sf_count_t memory_length(void *user) { return ((Memory *)user)->size; }

static sf_count_t memory_seek(sf_count_t offset, int whence, void *user)
{
    Memory *m = user;
    sf_count_t to = whence == SEEK_CUR ? m->pos + offset : whence == SEEK_END ? m->size + offset : offset;
    if (to < 0 || to > m->size)
        return -1;
    m->pos = to;
    return to;
}

static sf_count_t memory_read(void *dst, sf_count_t n, void *user)
{
    Memory *m = user;
    sf_count_t k = n < m->size - m->pos ? n : m->size - m->pos;
    memcpy(dst, m->data + m->pos, (size_t)k);
    m->pos += k;
    return k;
}

static sf_count_t memory_write(const void *src, sf_count_t n, void *user)
{
    (void)src;
    (void)n;
    (void)user;
    return 0;
}

static sf_count_t memory_tell(void *user) { return ((Memory *)user)->pos; }

static float *sound_read(const char *path, const unsigned char *data, size_t size, double max_seconds, size_t *frames,
                         int *rate, int *channels, char *why, size_t whyn)
{
    *frames = 0;
    SF_INFO info;
    memset(&info, 0, sizeof info);
    Memory mem = { data, (sf_count_t)size, 0 };
    SF_VIRTUAL_IO io = { memory_length, memory_seek, memory_read, memory_write, memory_tell };
    SNDFILE *f = path ? sf_open(path, SFM_READ, &info) : sf_open_virtual(&io, SFM_READ, &info, &mem);
    if (!f) {
        snprintf(why, whyn, "not a sound file libsndfile reads (%s)", sf_strerror(NULL));
        return NULL;
    }
    if (info.channels < 1 || info.channels > 64 || info.samplerate < 1 || info.samplerate > 384000 ||
        info.frames <= 0) {
        snprintf(why, whyn, "%s", info.frames <= 0 ? "it holds no sound" : "it has an unusual layout");
        sf_close(f);
        return NULL;
    }
    /* the bound before anything is decoded: the file's own rate */
    double limit = max_seconds * info.samplerate;
    size_t n = (double)info.frames < limit ? (size_t)info.frames : (size_t)limit;
    int keep = info.channels < 2 ? info.channels : 2;
    float *out = n ? malloc(n * (size_t)keep * sizeof *out) : NULL;
    float block[4096];
    size_t per = sizeof block / sizeof *block / (size_t)info.channels;
    if (!out) {
        snprintf(why, whyn, n ? "out of memory" : "it holds no sound");
        sf_close(f);
        return NULL;
    }
    /* integer samples map to [-1, 1) by their full scale */
    sf_command(f, SFC_SET_NORM_FLOAT, NULL, SF_TRUE);
    size_t got = 0;
    while (got < n) {
        size_t want = n - got < per ? n - got : per;
        sf_count_t k = sf_readf_float(f, block, (sf_count_t)want);
        if (k <= 0)
            break;
        for (sf_count_t i = 0; i < k; i++)
            for (int c = 0; c < keep; c++)
                out[(got + (size_t)i) * (size_t)keep + (size_t)c] = block[(size_t)i * (size_t)info.channels + (size_t)c];
        got += (size_t)k;
    }
    sf_close(f);
    if (got == 0) {
        free(out);
        snprintf(why, whyn, "its samples could not be read");
        return NULL;
    }
    *frames = got;
    *rate = info.samplerate;
    *channels = keep;
    return out;
}

static const SoundApi api = { SOUND_API_VERSION, sound_read };

__attribute__((visibility("default"))) const SoundApi *vrml_sound_api(void);
const SoundApi *vrml_sound_api(void) { return &api; }
