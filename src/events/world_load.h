/* A world read from a URL joining the running one, and the top level
 * replaced by other nodes: what Browser.loadURL and replaceWorld do
 * (4.12.10) and what an Anchor does when it is followed (6.2). */
#ifndef VRML_WORLD_LOAD_H
#define VRML_WORLD_LOAD_H

#include "../core/loader.h"
#include "bindable.h"
#include "world.h"

/* The first of urls (MFString, each relative to base) that reads as a
 * world through loader (NULL: local files) (4.5.2): its nodes join w's
 * scene and the world (world_adopt), its top-level nodes go to *roots
 * (an MFNode the caller frees), its URL to *url when url is not NULL
 * (malloc'd) and its place in urls to *which when which is not NULL.
 * Each URL that fails is given to warn with the reason. 1 when one was
 * read, 0 when none was, -1 when out of memory. */
int world_load_urls(World *w, const Loader *loader, const char *base, const Value *urls, Value *roots, char **url,
                    size_t *which, void (*warn)(void *user, const char *url, const char *why), void *user);

/* The world's top-level nodes become roots (an MFNode; the nodes are the
 * scene's); the old ones are let go (world_release). first[] gets the
 * first Background, Fog, NavigationInfo and Viewpoint of roots, depth
 * first (4.6.10 rule 4: the caller binds them). False when out of
 * memory, and nothing changed. */
bool world_replace_roots(World *w, const Value *roots, Node *first[BIND_KINDS]);

#endif
