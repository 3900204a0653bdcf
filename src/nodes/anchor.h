/* Following an Anchor (6.2): "#Name" binds that Viewpoint; another URL
 * replaces the world with the one it names (4.5.2: the first of the list
 * that loads); what cannot be used is a warning and the world goes on. */
#ifndef VRML_ANCHOR_H
#define VRML_ANCHOR_H

#include "../events/world.h"

/* Returns the Viewpoint it binds ("#Name", or the new world's first), to
 * be jumped to whatever its jump (6.53), or NULL. */
Node *anchor_follow(World *w, Node *anchor);

#endif
