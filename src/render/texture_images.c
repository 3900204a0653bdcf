/* Texture pixels without GL (texture_images.h). */
#include "texture_images.h"
#include "../core/string_hash.h"

#include "../core/alloc.h"
#include "../nodes/catalog.h"
#include "../nodes/media.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Whether some pixel's alpha is below 255: a texture with an alpha
 * channel that is everywhere opaque draws as an opaque one. */
static bool translucent(const TextureImage *t)
{
    size_t n = (size_t)t->width * (size_t)t->height;
    for (size_t k = 0; k < n; k++)
        if (t->rgba[4 * k + 3] != 255)
            return true;
    return false;
}

/* 6.33: rows already bottom to top, each pixel an int with the high byte
 * first (5.5). False when the image is empty or memory runs out. */
static bool pixel_texture(const Node *t, TextureImage *out)
{
    const Image *img = &t->values[F_PixelTexture_image].u.img;
    if (img->width <= 0 || img->height <= 0 || img->components < 1)
        return false;
    size_t n = (size_t)img->width * (size_t)img->height;
    out->rgba = malloc(n * 4);
    if (!out->rgba)
        return false;
    int c = img->components;
    for (size_t k = 0; k < n; k++) {
        uint32_t p = img->pixels[k];
        unsigned char b[4] = { 0, 0, 0, 0 };
        for (int j = 0; j < c; j++)
            b[j] = (unsigned char)(p >> (8 * (c - 1 - j)));
        unsigned char *o = out->rgba + 4 * k;
        if (c <= 2) {
            o[0] = o[1] = o[2] = b[0];
            o[3] = c == 2 ? b[1] : 255;
        } else {
            o[0] = b[0], o[1] = b[1], o[2] = b[2];
            o[3] = c == 4 ? b[3] : 255;
        }
    }
    out->width = img->width;
    out->height = img->height;
    out->components = c;
    return true;
}

/* One decoded file: turned over (files list rows top to bottom). */
static bool from_file(const unsigned char *px, int w, int h, int c, TextureImage *out)
{
    out->rgba = malloc((size_t)w * (size_t)h * 4);
    if (!out->rgba)
        return false;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const unsigned char *i = px + ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * (size_t)c;
            unsigned char *o = out->rgba + ((size_t)y * (size_t)w + (size_t)x) * 4;
            o[0] = i[0];
            o[1] = c >= 3 ? i[1] : i[0];
            o[2] = c >= 3 ? i[2] : i[0];
            o[3] = c == 2 ? i[1] : c == 4 ? i[3] : 255;
        }
    out->width = w;
    out->height = h;
    out->components = c;
    return true;
}

/* Halves the image (2x2 box average; the halves of an odd side round
 * down, so its last row or column goes) until each side is at most max.
 * False when memory runs out. */
static bool fit(TextureImage *t, int max)
{
    while (max > 0 && (t->width > max || t->height > max)) {
        int w = t->width > 1 ? t->width / 2 : 1, h = t->height > 1 ? t->height / 2 : 1;
        unsigned char *o = malloc((size_t)w * (size_t)h * 4);
        if (!o)
            return false;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                for (int c = 0; c < 4; c++) {
                    int x0 = t->width > 1 ? 2 * x : 0, y0 = t->height > 1 ? 2 * y : 0;
                    int x1 = t->width > 1 ? x0 + 1 : 0, y1 = t->height > 1 ? y0 + 1 : 0;
                    unsigned sum = 0;
                    const int xs[2] = { x0, x1 }, ys[2] = { y0, y1 };
                    for (int j = 0; j < 2; j++)
                        for (int i = 0; i < 2; i++)
                            sum += t->rgba[((size_t)ys[j] * (size_t)t->width + (size_t)xs[i]) * 4 + (size_t)c];
                    o[((size_t)y * (size_t)w + (size_t)x) * 4 + (size_t)c] = (unsigned char)((sum + 2) / 4);
                }
        free(t->rgba);
        t->rgba = o;
        t->width = w;
        t->height = h;
    }
    return true;
}

/* 6.22, 6.5: the first of urls that reads as an image (4.5.2), relative
 * to base (4.5.3: inside a PROTO too, the file that instantiates it).
 * Without one, why the first URL failed goes to why. */
static bool urls_image(const TextureImages *ti, const Value *urls, const char *base, TextureImage *out, char *why,
                       size_t whyn)
{
    for (size_t k = 0; k < urls->u.mf.count; k++) {
        const char *url = ((char **)urls->u.mf.data)[k];
        char reason[512] = "no image reader";
        Resource res;
        if (!loader_load(ti->loader, base, url, &res, reason, sizeof reason)) {
            if (k == 0)
                snprintf(why, whyn, "%s", reason);
            continue;
        }
        unsigned char *px = NULL;
        int w = 0, h = 0, c = 0;
        bool ok = res.path && ti->reader.read && ti->reader.read(ti->reader.user, res.path, &px, &w, &h, &c,
                                                                 reason, sizeof reason);
        if (!res.path)
            snprintf(reason, sizeof reason, "\"%s\": images held in memory are not read yet", url);
        resource_free(&res);
        if (!ok || w <= 0 || h <= 0 || c < 1 || c > 4) {
            if (k == 0 && ok)
                snprintf(why, whyn, "\"%s\": not a 1 to 4 channel image", url);
            else if (k == 0)
                snprintf(why, whyn, "%s", reason); /* it names the file */
            free(px);
            continue;
        }
        ok = from_file(px, w, h, c, out);
        free(px);
        return ok;
    }
    return false;
}

void texture_images_init(TextureImages *ti, const Loader *loader, const ImageReader *reader)
{
    memset(ti, 0, sizeof *ti);
    ti->loader = loader;
    if (reader)
        ti->reader = *reader;
}

void texture_images_free(TextureImages *ti)
{
    for (size_t k = 0; k < ti->count; k++)
        free(ti->items[k].image.rgba);
    free(ti->items);
    memset(ti, 0, sizeof *ti);
}

static TextureEntry *find(const TextureImages *ti, uint64_t key)
{
    for (size_t k = 0; k < ti->count; k++)
        if (ti->items[k].key == key)
            return &ti->items[k];
    return NULL;
}

/* A made entry's image within the GPU's size, and whether it shows
 * through; none when memory runs out halving it. */
static void fit_made(TextureEntry *e, int max_size)
{
    if (e->ok && !fit(&e->image, max_size)) {
        free(e->image.rgba);
        memset(&e->image, 0, sizeof e->image);
        e->ok = false;
    }
    if (e->ok)
        e->image.translucent = translucent(&e->image);
}

/* The entry for key, emptied to be made from what signature names; NULL
 * when it is up to date already (then used this frame) or memory runs
 * out. */
static TextureEntry *entry_to_make(TextureImages *ti, uint64_t key, uint32_t signature)
{
    TextureEntry *e = find(ti, key);
    if (e && e->signature == signature) {
        e->last_used = ti->frame;
        return NULL;
    }
    if (!e) {
        if (!GROW(ti->items, ti->cap, ti->count + 1, 16))
            return NULL;
        e = &ti->items[ti->count++];
    } else {
        free(e->image.rgba);
    }
    memset(e, 0, sizeof *e);
    e->key = key;
    e->signature = signature;
    e->last_used = ti->frame;
    return e;
}

/* 6.28: the frame a MovieTexture shows now (its behaviour keeps where it
 * is, media.h), made again when the frame or the node changes. One
 * without a movie (none read, or no world running it) is untextured:
 * its behaviour warned of it. */
static void update_movie(TextureImages *ti, const Node *t)
{
    Movie *movie = t->media ? t->media->movie : NULL;
    long index = 0;
    const unsigned char *rgba = movie ? movie_frame(movie, t->media->time, &index) : NULL;
    uint32_t signature = t->changes * 2654435761u ^ (uint32_t)index;
    TextureEntry *e = entry_to_make(ti, node_key(t), signature);
    if (!e || !rgba)
        return; /* up to date, or none (e->ok false) */
    size_t bytes = (size_t)movie->info.width * (size_t)movie->info.height * 4;
    e->image.rgba = malloc(bytes);
    if (!e->image.rgba)
        return;
    memcpy(e->image.rgba, rgba, bytes);
    e->image.width = movie->info.width;
    e->image.height = movie->info.height;
    e->image.components = 3; /* frames are RGB */
    e->ok = true;
    fit_made(e, ti->max_size);
}

/* The texture node t of a shape, up to date. */
static void update_one(TextureImages *ti, const Node *t, const char *base, DiagList *diags)
{
    bool pixel = t->type->standard == STANDARD_PixelTexture;
    if (t->type->standard == STANDARD_MovieTexture) {
        update_movie(ti, t);
        return;
    }
    if (!pixel && t->type->standard != STANDARD_ImageTexture)
        return;
    TextureEntry *e = entry_to_make(ti, node_key(t), t->changes);
    if (!e)
        return;
    char why[600] = "";
    e->ok = pixel ? pixel_texture(t, &e->image)
                  : urls_image(ti, &t->values[F_ImageTexture_url], base, &e->image, why, sizeof why);
    fit_made(e, ti->max_size);
    size_t urls = pixel ? 0 : t->values[F_ImageTexture_url].u.mf.count;
    if (!e->ok && urls && diags) {
        /* at the statement of the file that holds it: a node copied into
         * a PROTO instance is told by the instance */
        const Node *at = t;
        while (at->owner)
            at = at->owner;
        diag_add(diags, DIAG_WARNING, base ? base : "(world)", at->line, at->col,
                 "ImageTexture: none of its %zu url%s could be read as an image (%s); drawn untextured", urls,
                 urls == 1 ? "" : "s", why[0] ? why : "out of memory");
    }
}

uint64_t texture_images_face_key(const Node *background, int face)
{
    return node_key(background) | (uint64_t)(face + 1) << 56;
}

/* The fields of the panorama's faces, in BackgroundFace order. */
static const int face_fields[BACKGROUND_FACES] = { F_Background_backUrl, F_Background_bottomUrl,
                                                   F_Background_frontUrl, F_Background_leftUrl,
                                                   F_Background_rightUrl, F_Background_topUrl };

/* What a face is made from: its URLs, so that other fields changing (an
 * animated skyColor, isBound) leave it be. */
static uint32_t urls_signature(const Value *urls)
{
    uint64_t h = STRING_HASH_START;
    for (size_t k = 0; k < urls->u.mf.count; k++)
        h = string_hash(h, ((char **)urls->u.mf.data)[k]);
    return (uint32_t)(h ^ h >> 32);
}

/* One face of a Background's panorama (6.5), up to date: made again when
 * its URLs change, gone when it has none. */
static void update_face(TextureImages *ti, const Node *bg, int face, const char *base, DiagList *diags)
{
    const Value *urls = &bg->values[face_fields[face]];
    uint64_t key = texture_images_face_key(bg, face);
    TextureEntry *e = find(ti, key);
    uint32_t signature = urls_signature(urls);
    if (!urls->u.mf.count) {
        if (e) {
            free(e->image.rgba);
            *e = ti->items[--ti->count];
        }
        return;
    }
    if (!(e = entry_to_make(ti, key, signature)))
        return;
    char why[600] = "";
    e->ok = urls_image(ti, urls, base, &e->image, why, sizeof why);
    fit_made(e, ti->max_size);
    if (!e->ok && diags) {
        const Node *at = bg;
        while (at->owner)
            at = at->owner;
        diag_add(diags, DIAG_WARNING, base ? base : "(world)", at->line, at->col,
                 "Background: none of its %s could be read as an image (%s); the sky and ground show there",
                 bg->type->fields[face_fields[face]].name, why[0] ? why : "out of memory");
    }
}

void texture_images_update(TextureImages *ti, const Frame *f, DiagList *diags)
{
    ti->frame++;
    const Node *bg = f->background;
    for (int face = 0; bg && face < BACKGROUND_FACES; face++)
        update_face(ti, bg, face, f->scene ? scene_node_url(f->scene, bg) : f->base_url, diags);
    for (size_t k = 0; k < f->count; k++) {
        const Node *app = f->items[k].appearance;
        const Node *t = app ? node_in_field(app, WF_texture) : NULL;
        if (t) /* 4.5.3: relative to the file that holds it (an Inline's) */
            update_one(ti, t, f->scene ? scene_node_url(f->scene, t) : f->base_url, diags);
    }
    for (size_t k = 0; k < ti->count;) {
        TextureEntry *e = &ti->items[k];
        /* one that could not be had stays (tiny), so it is warned of once */
        if (e->ok && ti->frame - e->last_used >= TEXTURE_IMAGES_IDLE_FRAMES) {
            free(e->image.rgba);
            *e = ti->items[--ti->count];
        } else {
            k++;
        }
    }
}

TextureImage *texture_images_get(TextureImages *ti, const Node *t, uint32_t *signature)
{
    return texture_images_get_key(ti, node_key(t), signature);
}

TextureImage *texture_images_get_key(TextureImages *ti, uint64_t key, uint32_t *signature)
{
    TextureEntry *e = find(ti, key);
    if (!e || !e->ok)
        return NULL;
    *signature = e->signature;
    return &e->image;
}

void texture_image_uploaded(TextureImage *img)
{
    free(img->rgba);
    img->rgba = NULL;
}

void texture_images_forget(TextureImages *ti, uint64_t key)
{
    TextureEntry *e = find(ti, key);
    if (e && e->ok) { /* one none could be had stays: warned of once */
        free(e->image.rgba);
        *e = ti->items[--ti->count];
    }
}
