/* The player's sound through OpenAL (play_sound.h). */
#include "play_sound.h"

#include "../core/alloc.h"
#include "../nodes/sound_mix.h"

#include <AL/al.h>
#include <AL/alc.h>

#include <stdlib.h>
#include <string.h>

#define BUFFERS 32
/* Played once this much is queued (and again after running dry), so a
 * frame late now and then is not a gap. */
#define START_QUEUED (SOUND_MIX_RATE / 20)
/* A frame longer than this (a pause, a slow load) plays only its end. */
#define MAX_WINDOW (SOUND_MIX_RATE / 4)

struct PlaySound {
    bool tried, open;
    ALCdevice *device;
    ALCcontext *context;
    ALuint source, buffers[BUFFERS];
    ALuint free_buffers[BUFFERS];
    int nfree;
    uint64_t queued;        /* samples in the buffers not yet played back */
    uint64_t buffer_samples[BUFFERS]; /* by buffer name's place */
    double origin;          /* the time of sample 0 */
    uint64_t written;       /* samples mixed so far */
    double *mix;
    size_t mix_cap;
    int16_t *pcm;
    size_t pcm_cap;
};

/* The samples queued in buffer b. */
static uint64_t *samples_of(PlaySound *ps, ALuint b)
{
    int k = 0;
    while (k < BUFFERS - 1 && ps->buffers[k] != b)
        k++;
    return &ps->buffer_samples[k];
}

PlaySound *play_sound_new(void) { return calloc(1, sizeof(PlaySound)); }

static bool open_al(PlaySound *ps)
{
    ps->device = alcOpenDevice(NULL);
    ps->context = ps->device ? alcCreateContext(ps->device, NULL) : NULL;
    if (!ps->context || !alcMakeContextCurrent(ps->context))
        return false;
    alGenSources(1, &ps->source);
    alGenBuffers(BUFFERS, ps->buffers);
    if (alGetError() != AL_NO_ERROR)
        return false;
    /* one stream heard as it is: no distance model, no position */
    alDistanceModel(AL_NONE);
    alSourcei(ps->source, AL_SOURCE_RELATIVE, AL_TRUE);
    memcpy(ps->free_buffers, ps->buffers, sizeof ps->buffers);
    ps->nfree = BUFFERS;
    return true;
}

void play_sound_frame(PlaySound *ps, const Frame *f, double t, DiagList *warnings)
{
    if (!ps)
        return;
    if (!ps->tried) {
        if (f->nsounds == 0)
            return; /* no Sound yet: OpenAL stays closed */
        ps->tried = true;
        ps->open = open_al(ps);
        ps->origin = t;
        if (!ps->open && warnings)
            diag_add(warnings, DIAG_WARNING, "vrml play", 0, 0,
                     "no sound device could be opened through OpenAL: Sound nodes are not heard");
    }
    if (!ps->open)
        return;
    uint64_t end = sound_mix_sample_at(ps->origin, t);
    if (end <= ps->written)
        return;
    if (end - ps->written > MAX_WINDOW)
        ps->written = end - MAX_WINDOW;
    size_t n = (size_t)(end - ps->written);
    /* the buffers OpenAL has played come back */
    ALint done = 0;
    alGetSourcei(ps->source, AL_BUFFERS_PROCESSED, &done);
    while (done-- > 0 && ps->nfree < BUFFERS) {
        ALuint back;
        alSourceUnqueueBuffers(ps->source, 1, &back);
        ps->free_buffers[ps->nfree++] = back;
        ps->queued -= *samples_of(ps, back);
    }
    if (ps->nfree == 0 || !GROW(ps->mix, ps->mix_cap, 2 * n, 4096) || !GROW(ps->pcm, ps->pcm_cap, 2 * n, 4096)) {
        ps->written = end; /* behind: this frame's sound is dropped */
        return;
    }
    memset(ps->mix, 0, 2 * n * sizeof *ps->mix);
    sound_mix(f, ps->origin, ps->written, end, ps->mix);
    for (size_t j = 0; j < 2 * n; j++)
        ps->pcm[j] = sound_mix_pcm16(ps->mix[j]);
    ps->written = end;
    ALuint b = ps->free_buffers[--ps->nfree];
    alBufferData(b, AL_FORMAT_STEREO16, ps->pcm, (ALsizei)(2 * n * sizeof *ps->pcm), SOUND_MIX_RATE);
    alSourceQueueBuffers(ps->source, 1, &b);
    *samples_of(ps, b) = n;
    ps->queued += n;
    ALint state = 0;
    alGetSourcei(ps->source, AL_SOURCE_STATE, &state);
    if (state != AL_PLAYING && ps->queued >= START_QUEUED)
        alSourcePlay(ps->source);
}

void play_sound_free(PlaySound *ps)
{
    if (!ps)
        return;
    if (ps->open) {
        alSourceStop(ps->source);
        alDeleteSources(1, &ps->source);
        alDeleteBuffers(BUFFERS, ps->buffers);
    }
    if (ps->context) {
        alcMakeContextCurrent(NULL);
        alcDestroyContext(ps->context);
    }
    if (ps->device)
        alcCloseDevice(ps->device);
    free(ps->mix);
    free(ps->pcm);
    free(ps);
}
