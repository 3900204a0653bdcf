/* The soundtrack file (soundtrack.h). */
#include "soundtrack.h"

#include "../core/alloc.h"
#include "../nodes/sound_mix.h"

#include <stdlib.h>
#include <string.h>


static void put16(unsigned char *p, unsigned v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
}

static void put32(unsigned char *p, uint32_t v)
{
    put16(p, v & 0xffff);
    put16(p + 2, v >> 16);
}

/* RIFF/WAVE, PCM, 2 channels of 16 bits at SOUND_MIX_RATE. */
static void header(unsigned char h[44], uint64_t samples)
{
    uint32_t data = (uint32_t)(samples * 4);
    memcpy(h, "RIFF", 4);
    put32(h + 4, 36 + data);
    memcpy(h + 8, "WAVEfmt ", 8);
    put32(h + 16, 16);
    put16(h + 20, 1);
    put16(h + 22, 2);
    put32(h + 24, SOUND_MIX_RATE);
    put32(h + 28, SOUND_MIX_RATE * 4);
    put16(h + 32, 4);
    put16(h + 34, 16);
    memcpy(h + 36, "data", 4);
    put32(h + 40, data);
}

bool soundtrack_open(Soundtrack *st, const char *path, double origin)
{
    memset(st, 0, sizeof *st);
    st->origin = origin;
    st->out = fopen(path, "wb");
    if (!st->out)
        return false;
    unsigned char h[44];
    header(h, 0);
    st->failed = fwrite(h, 1, sizeof h, st->out) != sizeof h;
    return true;
}

void soundtrack_add(Soundtrack *st, const Frame *f, double t)
{
    uint64_t end = sound_mix_sample_at(st->origin, t);
    if (end > SOUNDTRACK_MAX_SAMPLES)
        end = SOUNDTRACK_MAX_SAMPLES;
    if (st->failed || end <= st->written)
        return;
    size_t n = (size_t)(end - st->written);
    if (!GROW(st->mix, st->mix_cap, 2 * n, 4096)) {
        st->failed = true;
        return;
    }
    memset(st->mix, 0, 2 * n * sizeof *st->mix);
    sound_mix(f, st->origin, st->written, end, st->mix);
    unsigned char buf[4096];
    size_t used = 0;
    for (size_t k = 0; k < 2 * n; k++) {
        put16(buf + used, (uint16_t)sound_mix_pcm16(st->mix[k]));
        used += 2;
        if (used == sizeof buf || k + 1 == 2 * n) {
            if (fwrite(buf, 1, used, st->out) != used)
                st->failed = true;
            used = 0;
        }
    }
    st->written = end;
}

bool soundtrack_close(Soundtrack *st)
{
    bool ok = st->out && !st->failed;
    if (st->out) {
        unsigned char h[44];
        header(h, st->written);
        ok = ok && fseek(st->out, 0, SEEK_SET) == 0 && fwrite(h, 1, sizeof h, st->out) == sizeof h;
        ok = fclose(st->out) == 0 && ok;
    }
    free(st->mix);
    memset(st, 0, sizeof *st);
    return ok;
}
