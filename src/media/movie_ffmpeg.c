/* Movies through FFmpeg (movie_decode.h): libvrml_movie_ffmpeg.so.
 *
 * At open, one pass over the packets lists the video frames' timestamps
 * (display order), which give the duration and which frame a movie time
 * shows. Frames are decoded forward from the start; a time behind the
 * decoder's position opens the movie afresh (a new demuxer and decoder:
 * the frames then are exactly those of the first pass). Converted frames
 * are kept, the most recently used first, up to MOVIE_CACHE_BYTES, so a
 * movie played backwards decodes each stretch once. */
#define _POSIX_C_SOURCE 200809L

#include "movie_decode.h"

#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <sys/stat.h>
#include <time.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MOVIE_CACHE_BYTES (64u << 20)
#define MOVIE_CACHE_SLOTS 256
#define MOVIE_SECONDS_ALLOWED 30 /* to open and index a movie, or decode
                                    to a frame */
#define MOVIE_MAX_SIDE 4096
#define MOVIE_MAX_FRAMES 1000000

typedef struct {
    long index;              /* -1: free */
    unsigned long used;      /* when last asked for */
    unsigned char *rgba;
} Cached;

struct MovieDecoder {
    char *path;              /* the file, or (NULL) the bytes: */
    const unsigned char *data;
    size_t size;
    AVFormatContext *fmt;
    AVCodecContext *video;
    int video_stream, audio_stream;
    int width, height;
    int64_t *pts;            /* the frames' timestamps, sorted */
    long count;
    double time_base;        /* seconds per timestamp unit */
    bool counted;            /* pts are frame numbers (a raw stream) */
    AVPacket *packet;
    AVFrame *frame;
    bool drained;            /* the decoder was told the input ended */
    bool ended;              /* ... and gave its last frame */
    long decoded;            /* the last frame decoded, -1: none yet */
    long first_shown, last_shown; /* the first and last frames that ever
                                     came out of the decoder (-1: not
                                     known yet): times outside show them */
    double deadline;         /* CLOCK_MONOTONIC seconds: FFmpeg is
                                interrupted past it */
    struct SwsContext *sws;
    Cached *cache;
    int cache_slots;
    unsigned long clock;
};

/* ---- Reading: a cursor over the file or the bytes, one per demuxer ---- */

typedef struct {
    FILE *file;              /* or: */
    const unsigned char *data;
    size_t size, pos;
} Cursor;

static int cursor_read(void *opaque, uint8_t *buf, int n)
{
    Cursor *c = opaque;
    if (c->file) {
        size_t k = fread(buf, 1, (size_t)n, c->file);
        return k ? (int)k : AVERROR_EOF;
    }
    size_t left = c->size - c->pos;
    if (left == 0)
        return AVERROR_EOF;
    size_t k = (size_t)n < left ? (size_t)n : left;
    memcpy(buf, c->data + c->pos, k);
    c->pos += k;
    return (int)k;
}

static int64_t cursor_seek(void *opaque, int64_t offset, int whence)
{
    Cursor *c = opaque;
    if (whence & AVSEEK_SIZE)
        return (int64_t)c->size;
    int64_t base = (whence & 3) == SEEK_CUR ? (int64_t)c->pos : (whence & 3) == SEEK_END ? (int64_t)c->size : 0;
    int64_t to = base + offset;
    if (to < 0 || to > (int64_t)c->size || (c->file && fseeko(c->file, (off_t)to, SEEK_SET) != 0))
        return -1;
    c->pos = (size_t)to;
    return to;
}

static double monotonic(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* A demuxer that takes too long (a hostile file) gives up. */
static int past_deadline(void *opaque) { return monotonic() > ((MovieDecoder *)opaque)->deadline; }

/* Demuxers may not open other files or URLs (an HLS or concat list
 * would): the world's loader is the only way in (4.5). */
static int refuse_open(struct AVFormatContext *s, AVIOContext **pb, const char *url, int flags, AVDictionary **options)
{
    (void)s;
    (void)pb;
    (void)url;
    (void)flags;
    (void)options;
    return AVERROR(EPERM);
}

/* The containers read: movies and sound, not playlists or lists. */
#define MOVIE_DEMUXERS                                                                                              \
    "mpeg,mpegts,mpegvideo,m4v,h261,h263,h264,hevc,avi,mov,matroska,ogg,flv,asf,gif,mjpeg,ivf,dv,nut,rm,swf,"      \
    "yuv4mpegpipe,wav,mp3,aac,flac,aiff,au"

static void close_input(AVFormatContext **fmt)
{
    if (!*fmt)
        return;
    AVIOContext *io = (*fmt)->pb;
    avformat_close_input(fmt);
    if (io) {
        Cursor *c = io->opaque;
        if (c->file)
            fclose(c->file);
        free(c);
        av_freep(&io->buffer);
        avio_context_free(&io);
    }
}

/* A demuxer over the movie from its start. */
static AVFormatContext *open_input(MovieDecoder *m, char *why, size_t whyn)
{
    Cursor *c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(why, whyn, "out of memory");
        return NULL;
    }
    c->data = m->data;
    c->size = m->size;
    if (m->path) {
        struct stat st;
        c->file = fopen(m->path, "rb");
        if (!c->file || fstat(fileno(c->file), &st) != 0) {
            snprintf(why, whyn, "cannot read it: %s", strerror(errno));
            if (c->file)
                fclose(c->file);
            free(c);
            return NULL;
        }
        c->size = (size_t)st.st_size;
    }
    AVFormatContext *fmt = avformat_alloc_context();
    unsigned char *buffer = fmt ? av_malloc(1 << 16) : NULL;
    AVIOContext *io = buffer ? avio_alloc_context(buffer, 1 << 16, 0, c, cursor_read, NULL, cursor_seek) : NULL;
    if (!io) {
        av_free(buffer);
        avformat_free_context(fmt);
        if (c->file)
            fclose(c->file);
        free(c);
        snprintf(why, whyn, "out of memory");
        return NULL;
    }
    fmt->pb = io;
    fmt->flags |= AVFMT_FLAG_CUSTOM_IO;
    fmt->io_open = refuse_open;
    fmt->format_whitelist = av_strdup(MOVIE_DEMUXERS);
    fmt->interrupt_callback = (AVIOInterruptCB){ past_deadline, m };
    m->deadline = monotonic() + MOVIE_SECONDS_ALLOWED;
    int err = avformat_open_input(&fmt, NULL, NULL, NULL);
    if (err < 0) {
        /* avformat_open_input freed fmt, but not a custom io */
        if (c->file)
            fclose(c->file);
        free(c);
        av_freep(&io->buffer);
        avio_context_free(&io);
        char e[128];
        av_strerror(err, e, sizeof e);
        snprintf(why, whyn, "not a movie FFmpeg can read (%s)", e);
        return NULL;
    }
    fmt->flags |= AVFMT_FLAG_GENPTS;
    if (avformat_find_stream_info(fmt, NULL) < 0) {
        snprintf(why, whyn, "not a movie FFmpeg can read (no stream information)");
        close_input(&fmt);
        return NULL;
    }
    return fmt;
}

static AVCodecContext *open_decoder(AVFormatContext *fmt, int stream)
{
    const AVCodecParameters *par = fmt->streams[stream]->codecpar;
    const AVCodec *codec = avcodec_find_decoder(par->codec_id);
    AVCodecContext *c = codec ? avcodec_alloc_context3(codec) : NULL;
    if (!c)
        return NULL;
    c->thread_count = 1; /* the same frames in the same order */
    c->flags |= AV_CODEC_FLAG_BITEXACT;
    if (avcodec_parameters_to_context(c, par) < 0)
        avcodec_free_context(&c);
    if (c)
        c->pkt_timebase = fmt->streams[stream]->time_base; /* for best_effort_timestamp */
    if (c && avcodec_open2(c, codec, NULL) < 0)
        avcodec_free_context(&c);
    return c;
}

static int compare_pts(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* The first pass: every video packet's timestamp, and where the last
 * packet of any stream ends. */
static bool index_frames(MovieDecoder *m, double *duration, char *why, size_t whyn)
{
    AVStream *vs = m->video_stream >= 0 ? m->fmt->streams[m->video_stream] : NULL;
    size_t cap = 0;
    double end = 0, first = -1;
    while (av_read_frame(m->fmt, m->packet) >= 0) {
        AVStream *s = m->fmt->streams[m->packet->stream_index];
        int64_t t = m->packet->pts != AV_NOPTS_VALUE ? m->packet->pts : m->packet->dts;
        if (t != AV_NOPTS_VALUE) {
            double start = (double)t * av_q2d(s->time_base);
            double stop = start + (double)(m->packet->duration > 0 ? m->packet->duration : 0) * av_q2d(s->time_base);
            if (first < 0 || start < first)
                first = start;
            if (stop > end)
                end = stop;
        }
        if (vs && m->packet->stream_index == m->video_stream && t != AV_NOPTS_VALUE) {
            if (m->count >= MOVIE_MAX_FRAMES) {
                av_packet_unref(m->packet);
                snprintf(why, whyn, "more than %d frames", MOVIE_MAX_FRAMES);
                return false;
            }
            if ((size_t)m->count == cap) {
                cap = cap ? 2 * cap : 256;
                int64_t *p = realloc(m->pts, cap * sizeof *p);
                if (!p) {
                    av_packet_unref(m->packet);
                    snprintf(why, whyn, "out of memory");
                    return false;
                }
                m->pts = p;
            }
            m->pts[m->count++] = t;
        }
        av_packet_unref(m->packet);
    }
    if (vs && m->count == 0) {
        snprintf(why, whyn, "its video has no frames");
        return false;
    }
    if (m->count)
        qsort(m->pts, (size_t)m->count, sizeof *m->pts, compare_pts);
    if (vs) {
        m->time_base = av_q2d(vs->time_base);
        double last = (double)m->pts[m->count - 1] * m->time_base;
        /* a last frame without a duration shows for one frame's time */
        AVRational rate = av_guess_frame_rate(m->fmt, vs, NULL);
        double frame_time = rate.num > 0 ? av_q2d(av_inv_q(rate)) : 0;
        if (end < last + frame_time)
            end = last + frame_time;
        first = (double)m->pts[0] * m->time_base;
    }
    *duration = first >= 0 && end > first ? end - first : 0;
    return true;
}

/* Back to the start: a demuxer and decoder of its own, so the frames are
 * those a first run gives. */
static bool rewind_movie(MovieDecoder *m)
{
    char why[200];
    close_input(&m->fmt);
    avcodec_free_context(&m->video);
    m->fmt = open_input(m, why, sizeof why);
    m->video = m->fmt ? open_decoder(m->fmt, m->video_stream) : NULL;
    m->drained = m->ended = false;
    m->decoded = -1;
    return m->video != NULL;
}

static bool decode_next(MovieDecoder *m);

/* A raw stream (MPEG-1 video alone, 6.28) has no timestamps of its own:
 * the demuxer's made-up ones (B-frames reordered) need not be the
 * decoder's. Its frames are counted as the decoder gives them, by one
 * decoding pass, and timed by its frame rate. */
static bool index_by_decoding(MovieDecoder *m, double *duration, char *why, size_t whyn)
{
    AVRational rate = av_guess_frame_rate(m->fmt, m->fmt->streams[m->video_stream], NULL);
    if (rate.num <= 0 || rate.den <= 0 || !rewind_movie(m)) {
        snprintf(why, whyn, "its video has no frame rate, or cannot be decoded");
        return false;
    }
    long n = 0;
    m->deadline = monotonic() + MOVIE_SECONDS_ALLOWED;
    while (n < m->count && decode_next(m)) {
        m->pts[n] = n;
        n++;
        av_frame_unref(m->frame);
    }
    if (n == 0) {
        snprintf(why, whyn, "its video has no frames that decode");
        return false;
    }
    m->count = n;
    m->counted = true;
    m->time_base = av_q2d(av_inv_q(rate));
    *duration = (double)n * m->time_base;
    return true;
}

static void movie_close(MovieDecoder *m)
{
    if (!m)
        return;
    close_input(&m->fmt);
    avcodec_free_context(&m->video);
    av_packet_free(&m->packet);
    av_frame_free(&m->frame);
    sws_freeContext(m->sws);
    for (int k = 0; k < m->cache_slots; k++)
        free(m->cache[k].rgba);
    free(m->cache);
    free(m->pts);
    free(m->path);
    free(m);
}

static MovieDecoder *movie_open(const char *path, const unsigned char *data, size_t size, MovieInfo *info,
                                char *why, size_t whyn)
{
    memset(info, 0, sizeof *info);
    snprintf(why, whyn, "out of memory");
    MovieDecoder *m = calloc(1, sizeof *m);
    if (!m)
        return NULL;
    m->data = data;
    m->size = size;
    m->path = path ? strdup(path) : NULL;
    m->packet = av_packet_alloc();
    m->frame = av_frame_alloc();
    m->decoded = -1;
    m->first_shown = m->last_shown = -1;
    av_log_set_level(AV_LOG_QUIET); /* what went wrong is told by why */
    if ((path && !m->path) || !m->packet || !m->frame || !(m->fmt = open_input(m, why, whyn))) {
        movie_close(m);
        return NULL;
    }
    m->video_stream = av_find_best_stream(m->fmt, AVMEDIA_TYPE_VIDEO, -1, -1, NULL, 0);
    m->audio_stream = av_find_best_stream(m->fmt, AVMEDIA_TYPE_AUDIO, -1, -1, NULL, 0);
    if (m->video_stream < 0)
        m->video_stream = -1;
    if (m->video_stream < 0 && m->audio_stream < 0) {
        snprintf(why, whyn, "it has neither video nor sound");
        movie_close(m);
        return NULL;
    }
    if (m->video_stream >= 0) {
        const AVCodecParameters *par = m->fmt->streams[m->video_stream]->codecpar;
        if (par->width <= 0 || par->height <= 0 || par->width > MOVIE_MAX_SIDE || par->height > MOVIE_MAX_SIDE) {
            snprintf(why, whyn, "its frames are %dx%d (at most %d a side)", par->width, par->height, MOVIE_MAX_SIDE);
            movie_close(m);
            return NULL;
        }
        m->width = par->width;
        m->height = par->height;
        if (!(m->video = open_decoder(m->fmt, m->video_stream))) {
            snprintf(why, whyn, "FFmpeg has no decoder for its video (%s)", avcodec_get_name(par->codec_id));
            movie_close(m);
            return NULL;
        }
    }
    double duration = 0;
    /* elementary streams (their demuxers index by themselves) */
    bool raw = m->fmt->iformat->flags & (AVFMT_NOTIMESTAMPS | AVFMT_GENERIC_INDEX);
    if (!index_frames(m, &duration, why, whyn) ||
        (m->video_stream >= 0 && raw && !index_by_decoding(m, &duration, why, whyn)) ||
        (m->video_stream >= 0 && !rewind_movie(m))) {
        movie_close(m);
        return NULL;
    }
    size_t frame_bytes = (size_t)m->width * (size_t)m->height * 4;
    m->cache_slots = frame_bytes ? (int)(MOVIE_CACHE_BYTES / frame_bytes) : 0;
    if (m->cache_slots < 2 && frame_bytes)
        m->cache_slots = 2;
    if (m->cache_slots > MOVIE_CACHE_SLOTS)
        m->cache_slots = MOVIE_CACHE_SLOTS; /* searched linearly */
    if (m->cache_slots > m->count)
        m->cache_slots = (int)m->count;
    m->cache = m->cache_slots ? calloc((size_t)m->cache_slots, sizeof *m->cache) : NULL;
    if (m->cache_slots && !m->cache) {
        movie_close(m);
        return NULL;
    }
    for (int k = 0; k < m->cache_slots; k++)
        m->cache[k].index = -1;
    info->width = m->width;
    info->height = m->height;
    info->duration = duration;
    info->frame_count = m->count;
    info->has_audio = m->audio_stream >= 0;
    why[0] = 0;
    return m;
}

/* ---- Frames ---- */

/* The frame number of timestamp pts: the last listed at or before it. */
static long index_of_pts(const MovieDecoder *m, int64_t pts)
{
    long lo = 0, hi = m->count; /* the first listed after pts, in [lo, hi] */
    while (lo < hi) {
        long mid = lo + (hi - lo) / 2;
        if (m->pts[mid] <= pts)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo > 0 ? lo - 1 : 0;
}

static long index_of_time(const MovieDecoder *m, double t)
{
    double at = t / m->time_base + (double)m->pts[0];
    if (!(at < (double)INT64_MAX / 2))
        return m->count - 1;
    if (!(at >= (double)m->pts[0]))
        return 0;
    /* a hair over, so a time given as a frame's own lands on it */
    return index_of_pts(m, (int64_t)floor(at + 1e-6));
}

static Cached *cached(MovieDecoder *m, long index)
{
    for (int k = 0; k < m->cache_slots; k++)
        if (m->cache[k].index == index)
            return &m->cache[k];
    return NULL;
}

/* A slot for a new frame: a free one, or the least recently used. */
static Cached *cache_slot(MovieDecoder *m)
{
    Cached *best = &m->cache[0];
    for (int k = 0; k < m->cache_slots; k++) {
        Cached *c = &m->cache[k];
        if (c->index < 0)
            return c;
        if (c->used < best->used)
            best = c;
    }
    return best;
}

static bool convert(MovieDecoder *m, const AVFrame *f, unsigned char *rgba)
{
    m->sws = sws_getCachedContext(m->sws, f->width, f->height, (enum AVPixelFormat)f->format, m->width, m->height,
                                  AV_PIX_FMT_RGBA, SWS_POINT | SWS_ACCURATE_RND | SWS_BITEXACT, NULL, NULL, NULL);
    if (!m->sws)
        return false;
    /* rows bottom to top: start at the last row, step back */
    int stride = m->width * 4;
    uint8_t *dst[4] = { rgba + (size_t)stride * (size_t)(m->height - 1), NULL, NULL, NULL };
    int dst_stride[4] = { -stride, 0, 0, 0 };
    return sws_scale(m->sws, (const uint8_t *const *)f->data, f->linesize, 0, f->height, dst, dst_stride) ==
           m->height;
}

/* The next frame out of the decoder into m->frame; false at the end. */
static bool decode_next(MovieDecoder *m)
{
    for (;;) {
        int r = avcodec_receive_frame(m->video, m->frame);
        if (r == 0)
            return true;
        if (r != AVERROR(EAGAIN) || m->drained) {
            m->ended = true;
            return false;
        }
        /* the decoder wants input */
        for (;;) {
            if (av_read_frame(m->fmt, m->packet) < 0) {
                avcodec_send_packet(m->video, NULL);
                m->drained = true;
                break;
            }
            bool ours = m->packet->stream_index == m->video_stream;
            if (ours)
                avcodec_send_packet(m->video, m->packet);
            av_packet_unref(m->packet);
            if (ours)
                break;
        }
    }
}

/* A slot holding frame k, made from m->frame (converted); NULL when
 * memory runs out. */
static Cached *keep_frame(MovieDecoder *m, long k)
{
    Cached *slot = cached(m, k);
    if (!slot) {
        slot = cache_slot(m);
        if (!slot->rgba)
            slot->rgba = malloc((size_t)m->width * (size_t)m->height * 4);
        slot->index = -1;
        if (!slot->rgba || !convert(m, m->frame, slot->rgba))
            return NULL;
        slot->index = k;
    }
    slot->used = ++m->clock;
    return slot;
}

/* The latest kept frame at or before want, or NULL. */
static Cached *kept_before(MovieDecoder *m, long want)
{
    Cached *best = NULL;
    for (int k = 0; k < m->cache_slots; k++)
        if (m->cache[k].index >= 0 && m->cache[k].index <= want && (!best || m->cache[k].index > best->index))
            best = &m->cache[k];
    return best;
}

static const unsigned char *movie_frame(MovieDecoder *m, double t, long *index)
{
    if (m->video_stream < 0 || !m->count)
        return NULL;
    long want = index_of_time(m, t);
    /* frames the decoder never gives (a stream cut inside a group of
     * pictures) show the nearest it gave */
    if (m->first_shown >= 0 && want < m->first_shown)
        want = m->first_shown;
    if (m->last_shown >= 0 && want > m->last_shown)
        want = m->last_shown;
    Cached *c = cached(m, want);
    if (c) {
        c->used = ++m->clock;
        *index = want;
        return c->rgba;
    }
    if ((m->decoded >= want || m->ended || !m->video) && !rewind_movie(m))
        return NULL;
    m->deadline = monotonic() + MOVIE_SECONDS_ALLOWED;
    Cached *last = NULL; /* the latest frame at or before want */
    while (m->decoded < want && !m->ended && decode_next(m)) {
        int64_t pts = m->frame->best_effort_timestamp;
        long k = m->counted || pts == AV_NOPTS_VALUE ? m->decoded + 1 : index_of_pts(m, pts);
        if (k <= m->decoded)
            k = m->decoded + 1; /* a timestamp out of order: counted on */
        if (k >= m->count)
            k = m->count - 1;
        if (m->first_shown < 0)
            m->first_shown = k;
        m->decoded = k;
        /* kept when it is near enough to want to be asked for soon (the
         * one past want too: the next time asks for it) */
        if (k + m->cache_slots > want) {
            Cached *slot = keep_frame(m, k);
            if (!slot) {
                av_frame_unref(m->frame);
                return NULL;
            }
            if (k <= want || !last)
                last = slot;
        }
        av_frame_unref(m->frame);
        if (k > want)
            break;
    }
    if (m->ended && m->last_shown < 0)
        m->last_shown = m->decoded;
    if (!last || last->index > want) /* want had no frame of its own */
        last = kept_before(m, want) ? kept_before(m, want) : last;
    if (!last)
        return NULL;
    *index = last->index;
    return last->rgba;
}

/* ---- Sound ---- */

/* Sample s of channel ch of a decoded frame, as a float. */
static float sample_at(const AVFrame *f, enum AVSampleFormat fmt, int channels, int ch, int s)
{
    bool planar = av_sample_fmt_is_planar(fmt);
    const uint8_t *base = planar ? f->extended_data[ch] : f->extended_data[0];
    size_t k = planar ? (size_t)s : (size_t)s * (size_t)channels + (size_t)ch;
    switch (av_get_packed_sample_fmt(fmt)) {
    case AV_SAMPLE_FMT_U8:
        return ((float)base[k] - 128.0f) / 128.0f;
    case AV_SAMPLE_FMT_S16:
        return (float)((const int16_t *)base)[k] / 32768.0f;
    case AV_SAMPLE_FMT_S32:
        return (float)((double)((const int32_t *)base)[k] / 2147483648.0);
    case AV_SAMPLE_FMT_FLT:
        return ((const float *)base)[k];
    case AV_SAMPLE_FMT_DBL:
        return (float)((const double *)base)[k];
    default:
        return 0;
    }
}

static float *movie_audio(MovieDecoder *m, double max_seconds, size_t *frames, int *rate, int *channels)
{
    *frames = 0;
    if (m->audio_stream < 0)
        return NULL;
    char why[200];
    /* a demuxer of its own, so the video's position stays */
    AVFormatContext *fmt = open_input(m, why, sizeof why);
    AVCodecContext *dec = fmt ? open_decoder(fmt, m->audio_stream) : NULL;
    int ch = 0, sr = 0, first_ch = 0; /* from the first frame (ch: at
                                         most two of its first_ch) */
    float *out = NULL;
    size_t n = 0, cap = 0, max_frames = 0;
    double offset = NAN; /* of the first sample from the first frame of video */
    AVPacket *p = av_packet_alloc();
    AVFrame *f = av_frame_alloc();
    bool ok = dec && p && f, input_done = false;
    m->deadline = monotonic() + MOVIE_SECONDS_ALLOWED;
    while (ok && (n < max_frames || !sr)) {
        int r = avcodec_receive_frame(dec, f);
        if (r == AVERROR(EAGAIN) && !input_done) {
            if (av_read_frame(fmt, p) < 0) {
                avcodec_send_packet(dec, NULL);
                input_done = true;
            } else {
                if (p->stream_index == m->audio_stream)
                    avcodec_send_packet(dec, p);
                av_packet_unref(p);
            }
            continue;
        }
        if (r < 0)
            break;
        int fch = f->ch_layout.nb_channels;
        if (!sr && fch > 0 && f->sample_rate > 0) {
            first_ch = fch;
            ch = fch < 2 ? fch : 2; /* a Sound plays two at most */
            sr = f->sample_rate;
            max_frames = (size_t)(max_seconds * sr);
            int64_t t = f->best_effort_timestamp;
            double first_video = m->count ? (double)m->pts[0] * m->time_base : 0;
            offset = t == AV_NOPTS_VALUE ? 0 : (double)t * av_q2d(fmt->streams[m->audio_stream]->time_base) - first_video;
        }
        /* a frame whose layout or rate changed is left out */
        if (!sr || fch != first_ch || f->sample_rate != sr) {
            av_frame_unref(f);
            continue;
        }
        size_t take = (size_t)f->nb_samples;
        if (take > max_frames - n)
            take = max_frames - n;
        if (n + take > cap) {
            size_t c = cap ? cap : 4096;
            while (c < n + take)
                c *= 2;
            float *o = realloc(out, c * (size_t)ch * sizeof *o);
            if (!o) {
                ok = false;
                break;
            }
            out = o;
            cap = c;
        }
        for (size_t s = 0; s < take; s++)
            for (int c = 0; c < ch; c++)
                out[(n + s) * (size_t)ch + (size_t)c] = sample_at(f, (enum AVSampleFormat)f->format, fch, c, (int)s);
        n += take;
        av_frame_unref(f);
    }
    av_packet_free(&p);
    av_frame_free(&f);
    avcodec_free_context(&dec);
    close_input(&fmt);
    /* where the picture starts, the sound starts: a track that begins
     * later is led by silence, one that begins earlier loses its head */
    long shift = ok && n ? lround(offset * sr) : 0;
    if (shift > (long)(60.0 * sr))
        shift = (long)(60.0 * sr);
    if (ok && n && shift < 0) {
        size_t drop = (size_t)-shift < n ? (size_t)-shift : n;
        memmove(out, out + drop * (size_t)ch, (n - drop) * (size_t)ch * sizeof *out);
        n -= drop;
    } else if (ok && n && shift > 0) {
        float *o = realloc(out, (n + (size_t)shift) * (size_t)ch * sizeof *o);
        if (o) {
            out = o;
            memmove(out + (size_t)shift * (size_t)ch, out, n * (size_t)ch * sizeof *out);
            memset(out, 0, (size_t)shift * (size_t)ch * sizeof *out);
            n += (size_t)shift;
        } else {
            ok = false;
        }
    }
    if (!ok || n == 0) {
        free(out);
        return NULL;
    }
    *rate = sr;
    *channels = ch;
    *frames = n;
    return out;
}

static const MovieApi api = { MOVIE_API_VERSION, movie_open, movie_frame, movie_audio, movie_close };

__attribute__((visibility("default"))) const MovieApi *vrml_movie_api(void);
const MovieApi *vrml_movie_api(void) { return &api; }
