/* The media of MovieTexture (6.28) and AudioClip (6.4): their files read
 * through the world's loader and decoded by our decoder libraries
 * (src/media/movie_decode.h), each opened at the first node of a world
 * that needs it, so that worlds without media never load FFmpeg.
 *
 * A node's behaviour (movie_texture.c) owns its NodeMedia and points
 * Node.media at it while the world runs; whoever draws or plays the node
 * (the renderer's image step, the sound mixer) reads where it is from
 * there. */
#ifndef VRML_MEDIA_H
#define VRML_MEDIA_H

#include "../core/loader.h"
#include "../events/world.h"
#include "../media/movie_decode.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct {
    const MovieApi *api;
    MovieDecoder *decoder;
    MovieInfo info;
    Resource resource;       /* its bytes, which the decoder reads */
} Movie;

typedef struct NodeMedia {
    Movie *movie;            /* MovieTexture: NULL when none of its urls
                                reads as a movie */
    double time;             /* the movie time shown now (6.28), seconds */
} NodeMedia;

/* The first of urls (relative to node n's file, 4.5.3) that reads as a
 * movie (4.5.2); NULL with why (the first URL's reason) when none does. */
Movie *movie_load(World *w, const Node *n, const Value *urls, char *why, size_t whyn);
void movie_free(Movie *m);
/* The frame shown at movie time t (movie_decode.h); NULL when none. */
const unsigned char *movie_frame(Movie *m, double t, long *index);

#endif
