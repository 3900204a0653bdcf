/* PROTO instances (spec 4.8.2): an instance owns a copy of its PROTO's
 * body; interface values reach the inner fields through IS. */
#ifndef VRML_PROTO_H
#define VRML_PROTO_H

#include "diag.h"
#include "scene.h"

/* Expands an instance read from a file: node-valued interface fields the
 * file did not set get their own copy of the default (set[k] says which
 * were set), then the body is copied. Nested instances expand in turn,
 * within SCENE_MAX_PROTO_DEPTH and SCENE_MAX_EXPANDED_NODES; going past
 * either is an error at the instance. */
bool proto_instantiate(Scene *s, Node *instance, const bool *set,
                       DiagList *diags, const char *file);

#endif
