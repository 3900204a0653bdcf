/* Textures on the GPU, one for each PixelTexture or ImageTexture node
 * drawn and each face of the bound Background's panorama, uploaded from the pixels the image step made before the draw
 * (texture_images.h), keyed by node_key and made again when the node
 * changes. A texture no frame used for TEXTURES_IDLE_FRAMES frames is
 * dropped. */
#ifndef VRML_TEXTURES_H
#define VRML_TEXTURES_H

#include "gl.h"
#include "texture_images.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define TEXTURES_IDLE_FRAMES 32

typedef struct {
    uint64_t key;         /* node_key of the texture node */
    uint32_t signature;   /* its change count when made */
    unsigned last_used;   /* the frame that last drew with it */
    GLuint id;
    int components;       /* 1 to 4 */
    bool translucent;     /* some alpha below 255 */
} GpuTexture;

typedef struct {
    GpuTexture *items;
    size_t count, cap;
    unsigned frame;
    TextureImages *images; /* the pixels; NULL: none */
} Textures;

void textures_init(Textures *ts);
void textures_free(Textures *ts);
void textures_reset(Textures *ts);

/* A frame begins / ends (the end drops idle textures: indices move). */
void textures_begin_frame(Textures *ts);
void textures_end_frame(Textures *ts);

/* The index of texture node t's texture, NO_INDEX (plan.h) for other
 * types (MovieTexture) and for one whose pixels the image step did not
 * make. Uploaded pixels are freed in the image step. Indices stay valid
 * for the frame. */
size_t textures_for(Textures *ts, const Node *t);
/* The same for a face (BackgroundFace) of Background background's
 * panorama. */
size_t textures_for_face(Textures *ts, const Node *background, int face);

#endif
