/* What a user does in a world, and what reacts to it (4.6.7, 4.6.10,
 * 6.29, 6.53): the viewer, whose pose is an offset from the bound
 * Viewpoint; the pointer and the pointing-device sensors (TouchSensor,
 * PlaneSensor, SphereSensor, CylinderSensor, Anchor); the environment
 * sensors (ProximitySensor, VisibilitySensor); Collision and navigation
 * by NavigationInfo. Its state lives with the World (a WorldExtension);
 * picking and collision run on the CPU over the meshes the renderer
 * draws, so trace needs no GL.
 *
 * Input arrives as timeline lines ("pointer X Y", "press", "release",
 * "view X Y Z AX AY AZ ANGLE", "move X Y Z", "key NAME"), from a file or
 * from the player's window, which records the same lines. Each is
 * processed at its time, in order with world_send's events, as a cascade
 * of its own. */
#ifndef VRML_INTERACTION_H
#define VRML_INTERACTION_H

#include "../events/input.h"
#include "../events/world.h"
#include "scene_walk.h"

#include <stdbool.h>
#include <stddef.h>

/* Installs interaction for images of width x height pixels (picking needs
 * the camera); false when out of memory. A world without it still draws
 * (interaction_frame) from the bound Viewpoint. */
bool interaction_attach(World *w, int width, int height);
void interaction_resize(World *w, int width, int height);

/* Queues input for the frame at time t (a copy is taken). */
bool interaction_send(World *w, const Input *in, double t);

/* The frame the viewer sees now: frame_collect with the world's bound
 * nodes and the viewer's pose. False when out of memory. */
bool interaction_frame(World *w, Frame *f);

/* For the player's window. */
/* A sensor has the pointer (pressed on it, not yet released). */
bool interaction_sensor_active(World *w);
/* What the status line shows for the pointer: the description (or URL)
 * of the Anchor under it, else NULL. The world owns the string. */
const char *interaction_status(World *w);
/* The bound Viewpoint's description ("" when none), for the title. */
const char *interaction_viewpoint_description(World *w);
/* A navigation drag of the pointer from (x0, y0) to (x1, y1) with the
 * button down and no sensor active, as the bound NavigationInfo's type
 * navigates: the input that does it ("view", or "move" where collision
 * applies). False when the type does not navigate (NONE). */
bool interaction_drag_input(World *w, double x0, double y0, double x1, double y1, Input *out);
/* The headlight is on (NavigationInfo.headlight, toggled by key H). */
bool interaction_headlight(World *w);

#endif
