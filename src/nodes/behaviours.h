/* Behaviour of the standard node types (the NodeBehaviour vtables of
 * src/events/world.h), by family; node_traits.c says which type has
 * which. */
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
extern const NodeBehaviour background_behaviour;       /* bindables.c */
extern const NodeBehaviour fog_behaviour;
extern const NodeBehaviour navigation_info_behaviour;
extern const NodeBehaviour viewpoint_behaviour;
extern const NodeBehaviour geometry_events_behaviour;  /* geometry_events.c */
extern const NodeBehaviour pointer_sensor_behaviour;   /* pointer_sensors.c */
extern const NodeBehaviour inline_behaviour;           /* inline.c */
extern const NodeBehaviour movie_texture_behaviour;    /* media_nodes.c */
extern const NodeBehaviour audio_clip_behaviour;
extern const NodeBehaviour script_behaviour;           /* src/script/script_node.c */

#endif
