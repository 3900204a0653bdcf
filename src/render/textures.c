/* The texture cache (textures.h). */
#include "textures.h"

#include "../core/alloc.h"
#include "../nodes/catalog.h"
#include "plan.h"

#include <stdlib.h>
#include <string.h>

void textures_init(Textures *ts) { memset(ts, 0, sizeof *ts); }

/* Drops texture k (indices move); the image step makes its pixels again
 * when a frame draws it. */
static void drop(Textures *ts, size_t k)
{
    glDeleteTextures(1, &ts->items[k].id);
    if (ts->images)
        texture_images_forget(ts->images, ts->items[k].key);
    ts->items[k] = ts->items[--ts->count];
}

void textures_reset(Textures *ts)
{
    while (ts->count)
        drop(ts, ts->count - 1);
}

void textures_free(Textures *ts)
{
    textures_reset(ts);
    free(ts->items);
    ts->items = NULL;
    ts->cap = 0;
}

void textures_begin_frame(Textures *ts) { ts->frame++; }

void textures_end_frame(Textures *ts)
{
    for (size_t k = 0; k < ts->count;) {
        if (ts->frame - ts->items[k].last_used >= TEXTURES_IDLE_FRAMES)
            drop(ts, k);
        else
            k++;
    }
}

/* Uploads the pixels: PixelTextures are small and exact, drawn nearest;
 * images are mipmapped; a panorama's face (t NULL) is drawn at its full
 * size, clamped to its edges. */
static void upload(GpuTexture *g, const Node *t, const TextureImage *img, bool pixel)
{
    glGenTextures(1, &g->id);
    glBindTexture(GL_TEXTURE_2D, g->id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img->width, img->height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img->rgba);
    if (!t) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        return;
    }
    int standard = t->type->standard;
    bool rs = t->values[pixel                                   ? F_PixelTexture_repeatS
                        : standard == STANDARD_MovieTexture ? F_MovieTexture_repeatS
                                                            : F_ImageTexture_repeatS]
                  .u.b;
    bool rt = t->values[pixel                                   ? F_PixelTexture_repeatT
                        : standard == STANDARD_MovieTexture ? F_MovieTexture_repeatT
                                                            : F_ImageTexture_repeatT]
                  .u.b;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, rs ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, rt ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    if (pixel) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    } else {
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
}

/* The slot of the texture under key, made from img (t: its node, NULL
 * for a panorama's face) when missing or out of date. */
static size_t slot_for(Textures *ts, uint64_t key, TextureImage *img, uint32_t signature, const Node *t, bool pixel)
{
    size_t slot = NO_INDEX;
    for (size_t k = 0; k < ts->count && slot == NO_INDEX; k++)
        if (ts->items[k].key == key)
            slot = k;
    if (slot != NO_INDEX && ts->items[slot].signature == signature) {
        ts->items[slot].last_used = ts->frame;
        texture_image_uploaded(img); /* made again after the step dropped it idle */
        return slot;
    }
    if (!img->rgba) { /* another renderer took them: made again next frame */
        texture_images_forget(ts->images, key);
        return NO_INDEX;
    }
    if (slot != NO_INDEX) {
        glDeleteTextures(1, &ts->items[slot].id); /* changed: made again in its slot, so indices stay */
    } else {
        if (!GROW(ts->items, ts->cap, ts->count + 1, 16))
            return NO_INDEX;
        slot = ts->count++;
    }
    GpuTexture *g = &ts->items[slot];
    memset(g, 0, sizeof *g);
    g->key = key;
    g->signature = signature;
    g->last_used = ts->frame;
    g->components = img->components;
    g->translucent = img->translucent;
    upload(g, t, img, pixel);
    texture_image_uploaded(img);
    return slot;
}

size_t textures_for(Textures *ts, const Node *t)
{
    bool pixel = t->type->standard == STANDARD_PixelTexture;
    if (!pixel && t->type->standard != STANDARD_ImageTexture && t->type->standard != STANDARD_MovieTexture)
        return NO_INDEX;
    uint32_t signature = 0;
    TextureImage *img = ts->images ? texture_images_get(ts->images, t, &signature) : NULL;
    return img ? slot_for(ts, node_key(t), img, signature, t, pixel) : NO_INDEX;
}

size_t textures_for_face(Textures *ts, const Node *background, int face)
{
    uint32_t signature = 0;
    uint64_t key = texture_images_face_key(background, face);
    TextureImage *img = ts->images ? texture_images_get_key(ts->images, key, &signature) : NULL;
    return img ? slot_for(ts, key, img, signature, NULL, false) : NO_INDEX;
}
