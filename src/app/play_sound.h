/* The player's sound: each frame's soundtrack (sound_mix.h: the gains and
 * pan of 6.42, computed each frame) queued to OpenAL as one stereo
 * stream, so OpenAL's own distance model plays no part. OpenAL is opened
 * at the first frame with a Sound node; without a device, one warning and
 * silence. */
#ifndef VRML_PLAY_SOUND_H
#define VRML_PLAY_SOUND_H

#include "../core/diag.h"
#include "../nodes/scene_walk.h"

typedef struct PlaySound PlaySound;

/* NULL when out of memory. Opens nothing yet. */
PlaySound *play_sound_new(void);
/* The sound of frame f (the world at time t, after its tick) since the
 * last call, queued to play. */
void play_sound_frame(PlaySound *ps, const Frame *f, double t, DiagList *warnings);
void play_sound_free(PlaySound *ps);

#endif
