/* The binding stacks of Background, Fog, NavigationInfo and Viewpoint
 * (4.6.10), one per type, kept by the World. */
#ifndef VRML_BINDABLE_H
#define VRML_BINDABLE_H

#include "world.h"

typedef enum { BIND_BACKGROUND, BIND_FOG, BIND_NAVIGATION, BIND_VIEWPOINT, BIND_KINDS } BindKind;

/* The stack a node type belongs to, or BIND_KINDS for other types. */
BindKind bind_kind_of(const Node *n);

/* set_bind TRUE / FALSE (4.6.10 rules 5-7): moves the node to or from the
 * top of its stack; the nodes that become or stop being bound send
 * isBound (and a Viewpoint bindTime) now. */
void world_bind(World *w, Node *n, bool bind);

/* 4.6.10 rule 4 (the file's first node of the kind is bound at the
 * first tick) left out for that kind: the caller binds another one, as
 * 6.53 says of a "#ViewpointName" in the world's URL (the command's
 * --viewpoint NAME), which is then the only one bound. Before the first
 * tick. */
void world_skip_first_bind(World *w, BindKind kind);

/* 6.53: an Anchor's "#Name", Browser.loadURL's, a Viewpoint the user
 * picks and a replaced world's first are jumped to whatever their jump
 * field says: who binds so tells the world (the set_bind may come later),
 * and the viewer (src/nodes/interaction.c) asks when the binding changes;
 * the request lasts until that Viewpoint is bound, or another is asked
 * for. */
void world_request_jump(World *w, const Node *viewpoint);
const Node *world_jump_requested(const World *w);
void world_clear_jump(World *w);

/* The bound node of a kind (top of its stack), or NULL when the stack is
 * empty and the type's defaults apply. */
Node *world_bound(const World *w, BindKind kind);

#endif
