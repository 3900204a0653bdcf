/* Inline (6.25): the file its url names is read, and its top-level nodes
 * become the Inline's children (Node.inlined) for drawing, picking,
 * sensors and lights; its nodes join the world (world_adopt) with their
 * DEF names their own, labelled INLINE/NAME (SceneFile.inliner). The
 * URLs are the world's loader's (world_set_loader; 4.5.2: the first that
 * reads as a VRML97 file), relative to the file holding the Inline
 * (4.5.3). A file that inlines itself, directly or not, and Inlines
 * nested deeper than INLINE_MAX_DEPTH are warnings; nothing of the
 * Inline's file stops the world: its errors are warnings at their place,
 * and one at the Inline says it was not read. */
#ifndef VRML_INLINE_H
#define VRML_INLINE_H

#include "../events/world.h"

#define INLINE_MAX_DEPTH 32          /* Inlines within Inlines */
#define INLINE_MAX_NODES 1000000     /* nodes a world may hold through them */
#define INLINE_MAX_FILES 10000       /* files a world reads for them */

/* Reads every Inline of the world not read yet, then those the files
 * read hold, level by level, each level's URLs (and its textures',
 * sounds', movies') fetched together (loader_prefetch). The commands
 * call it before time starts, so the whole world is there at the first
 * tick. */
void inline_load_all(World *w);
/* From now on the Inlines that join the world while it runs (a world an
 * Anchor or Browser.loadURL brings, createVrmlFromString's nodes) are
 * read as they join (inline_load_all). False when out of memory. */
bool inline_attach(World *w);
/* One level of that: the Inlines not read yet are read; how many (0:
 * none was waiting). The file-reading fields of the nodes from id
 * *media_from on are fetched with them, and *media_from moves past the
 * nodes there were. The player reads a level between two frames, so the
 * world shows at once and its parts as they come. */
size_t inline_load_level(World *w, size_t *media_from);
/* The two halves of a level, for a loader that fetches in the background
 * (url_loader_set_background): the URLs of the Inlines not read yet go to
 * loader_prefetch, and the level's end (0: none was waiting) is kept for
 * inline_read_level, which reads those Inlines (the ones from before the
 * end) once the downloads are in. */
size_t inline_prefetch_level(World *w, size_t *media_from);
/* 6.25: until its file is read, an Inline that gives bboxSize shows its
 * box there (grey, translucent; drawn, picked and collided with as any
 * shape), which its children replace when they come. The player, whose
 * Inlines come while it runs, calls it before each level. */
void inline_show_bounds(World *w);
size_t inline_read_level(World *w, size_t level_end);

#endif
