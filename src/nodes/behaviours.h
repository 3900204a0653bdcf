/* Behaviour of the standard node types (the NodeBehaviour vtables of
 * src/events/world.h), by family. */
#ifndef VRML_BEHAVIOURS_H
#define VRML_BEHAVIOURS_H

#include "../events/world.h"

extern const NodeBehaviour time_sensor_behaviour;      /* time_sensor.c */
extern const NodeBehaviour scalar_interpolator_behaviour;  /* interpolators.c */
extern const NodeBehaviour position_interpolator_behaviour;
extern const NodeBehaviour color_interpolator_behaviour;
extern const NodeBehaviour orientation_interpolator_behaviour;
extern const NodeBehaviour coordinate_interpolator_behaviour;
extern const NodeBehaviour normal_interpolator_behaviour;
extern const NodeBehaviour grouping_behaviour;         /* grouping.c */
extern const NodeBehaviour bindable_behaviour;         /* bindables.c */
extern const NodeBehaviour geometry_events_behaviour;  /* geometry_events.c */

/* The behaviour of a standard type by its name, or NULL (most nodes need
 * none: exposedFields behave generically). */
const NodeBehaviour *node_behaviour(const char *type_name);

#endif
