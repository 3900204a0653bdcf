#define _POSIX_C_SOURCE 200809L /* clock_gettime, mkdtemp */
/* bench_media: MovieTexture decoding and the soundtrack mixer (issue 12).
 *
 *   bench_media MOVIE.mpg [SECONDS [RUNS]]   (defaults 60 and 5)
 *
 * (i) The movie given (bench/media.sh makes a 320x240 MPEG-1 one with
 * ffmpeg): the time of a frame decoded and converted when played forward
 * (each frame once, in order), backward (last to first: the decoder
 * starts again from the beginning and the kept frames serve the rest),
 * and at times out of order (a frame at a time spread over the movie).
 * (ii) A world of 8 Sounds, each a looping 1 s clip (440 to 790 Hz, made
 * here), around a listener, 4 spatialized: SECONDS of soundtrack mixed
 * as `snap --audio` does (a 10 ms tick, the world ticked and its frame
 * collected each time), and the mixing alone; printed as times real
 * time. Medians of RUNS. */
#include "../src/core/parser.h"
#include "../src/events/world.h"
#include "../src/media/movie_decode.h"
#include "../src/nodes/catalog.h"
#include "../src/nodes/sound_mix.h"
#include "../src/core/plugin.h"
#include "bench_clock.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static double seconds(void) { return clock_seconds(CLOCK_MONOTONIC); }

static int bench_movie(const char *path, int runs)
{
    char why[256];
    void *lib = plugin_open(MOVIE_LIBRARY_NAME, why, sizeof why);
    MovieApiFn fn = lib ? (MovieApiFn)plugin_function(lib, MOVIE_API_SYMBOL) : NULL;
    const MovieApi *api = fn ? fn() : NULL;
    if (!api) {
        fprintf(stderr, "bench_media: no movie decoder: %s\n", why);
        return 1;
    }
    double *fwd = malloc(sizeof(double) * (size_t)runs), *back = malloc(sizeof(double) * (size_t)runs),
           *jump = malloc(sizeof(double) * (size_t)runs);
    MovieInfo info = { 0 };
    for (int r = 0; r < runs; r++) {
        MovieDecoder *m = api->open(path, NULL, 0, &info, why, sizeof why);
        if (!m) {
            fprintf(stderr, "bench_media: %s: %s\n", path, why);
            return 1;
        }
        long n = info.frame_count, index;
        double step = info.duration / (double)n;
        double t0 = seconds();
        for (long k = 0; k < n; k++)
            api->frame(m, ((double)k + 0.5) * step, &index);
        double t1 = seconds();
        api->close(m);
        m = api->open(path, NULL, 0, &info, why, sizeof why);
        double t2 = seconds();
        for (long k = n - 1; k >= 0; k--)
            api->frame(m, ((double)k + 0.5) * step, &index);
        double t3 = seconds();
        api->close(m);
        m = api->open(path, NULL, 0, &info, why, sizeof why);
        double t4 = seconds();
        long asks = 50;
        for (long k = 0; k < asks; k++) /* spread: 0, 0.37, 0.74 ... of the movie, wrapped */
            api->frame(m, fmod((double)k * 0.37, 1.0) * info.duration, &index);
        double t5 = seconds();
        api->close(m);
        fwd[r] = (t1 - t0) / (double)n;
        back[r] = (t3 - t2) / (double)n;
        jump[r] = (t5 - t4) / (double)asks;
    }
    printf("(i) %s: %dx%d, %ld frames, %.2f s; median of %d runs, a frame:\n", path, info.width, info.height,
           info.frame_count, info.duration, runs);
    printf("    forward %.2f ms, backward %.2f ms, out of order %.2f ms\n", median_of(fwd, runs) * 1e3,
           median_of(back, runs) * 1e3, median_of(jump, runs) * 1e3);
    free(fwd);
    free(back);
    free(jump);
    return 0;
}

/* A 1 s mono 16-bit WAV of a sine at hz. */
static void write_tone(const char *path, double hz)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        exit(1);
    uint32_t rate = 44100, n = rate, data = n * 2;
    unsigned char h[44] = "RIFF....WAVEfmt ";
    uint32_t v[] = { 36 + data, 16, 1 | (1u << 16), rate, rate * 2, 2 | (16u << 16) };
    memcpy(h + 4, &v[0], 4);
    memcpy(h + 16, &v[1], 4);
    memcpy(h + 20, &v[2], 4);
    memcpy(h + 24, &v[3], 4);
    memcpy(h + 28, &v[4], 4);
    memcpy(h + 32, &v[5], 4);
    memcpy(h + 36, "data", 4);
    memcpy(h + 40, &data, 4);
    fwrite(h, 1, 44, f);
    for (uint32_t k = 0; k < n; k++) {
        int16_t s = (int16_t)lrint(8000 * sin(2 * 3.14159265358979 * hz * k / rate));
        fwrite(&s, 2, 1, f);
    }
    fclose(f);
}

static int bench_sound(double span, int runs)
{
    char dir[] = "/tmp/vrml-bench-media-XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    char world[8192], path[400];
    int len = snprintf(world, sizeof world, "#VRML V2.0 utf8\nViewpoint { position 0 0 0 }\n");
    for (int k = 0; k < 8; k++) {
        snprintf(path, sizeof path, "%s/tone%d.wav", dir, k);
        write_tone(path, 440 + 50 * k);
        double a = k * 3.14159265358979 / 4;
        len += snprintf(world + len, sizeof world - (size_t)len,
                        "Transform { translation %g 0 %g children Sound { source AudioClip { url \"%s\" loop TRUE } "
                        "minFront 1 minBack 1 maxFront 20 maxBack 20 spatialize %s } }\n",
                        4 * sin(a), -4 * cos(a), path, k % 2 ? "TRUE" : "FALSE");
    }
    Registry reg;
    DiagList d;
    registry_init(&reg);
    diag_init(&d);
    catalog_register(&reg, &d);
    double *whole = malloc(sizeof(double) * (size_t)runs), *mixing = malloc(sizeof(double) * (size_t)runs);
    uint64_t total = (uint64_t)(span * SOUND_MIX_RATE);
    double *out = malloc((size_t)(0.01 * SOUND_MIX_RATE + 2) * 2 * sizeof *out);
    for (int r = 0; r < runs; r++) {
        Scene *s = vrml_parse_memory(&reg, "sounds.wrl", world, (size_t)len, &d);
        SimClock clock;
        sim_clock_init(&clock, 0);
        World *w = s ? world_new(s, &clock.base) : NULL;
        if (!w) {
            diag_print(&d, stderr);
            return 1;
        }
        double mix_time = 0, t0 = seconds();
        uint64_t done = 0;
        for (long k = 0; done < total; k++) {
            double t = (double)k * 0.01;
            sim_clock_set(&clock, t);
            world_tick(w);
            Frame f;
            frame_collect(s, NULL, &f);
            uint64_t end = sound_mix_sample_at(0, t);
            if (end > total)
                end = total;
            if (end > done) {
                memset(out, 0, (size_t)(end - done) * 2 * sizeof *out);
                double m0 = seconds();
                sound_mix(&f, 0, done, end, out);
                mix_time += seconds() - m0;
                done = end;
            }
            frame_free(&f);
        }
        whole[r] = seconds() - t0;
        mixing[r] = mix_time;
        world_free(w);
        scene_free(s);
    }
    printf("(ii) 8 Sounds (4 spatialized), %.0f s of soundtrack at %d Hz; median of %d runs:\n", span, SOUND_MIX_RATE,
           runs);
    double a = median_of(whole, runs), b = median_of(mixing, runs);
    printf("    with the world ticked every 10 ms: %.3f s (%.0fx real time); mixing alone %.3f s (%.0fx)\n", a,
           span / a, b, span / b);
    for (int k = 0; k < 8; k++) {
        snprintf(path, sizeof path, "%s/tone%d.wav", dir, k);
        unlink(path);
    }
    rmdir(dir);
    free(whole);
    free(mixing);
    free(out);
    registry_free(&reg);
    diag_free(&d);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: bench_media MOVIE.mpg [SECONDS [RUNS]]\n");
        return 2;
    }
    double span = argc > 2 ? atof(argv[2]) : 60;
    int runs = argc > 3 ? atoi(argv[3]) : 5;
    if (runs < 1)
        runs = 1;
    if (!(span > 0))
        span = 60;
    return bench_movie(argv[1], runs) || bench_sound(span, runs);
}
