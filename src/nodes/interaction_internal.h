/* The insides of interaction (interaction.h), shared by interaction.c
 * (the state, the viewer, navigation), pointer_sensors.c and
 * env_sensors.c. */
#ifndef VRML_INTERACTION_INTERNAL_H
#define VRML_INTERACTION_INTERNAL_H

#include "interaction.h"
#include "pick.h"

/* A pointing-device sensor the pointer activated (4.6.7.4): its
 * coordinate system and virtual geometry as they were at activation. */
typedef struct {
    Node *node;
    Mat4 model, inverse;
    double hit[3];       /* the first intersection, local */
    bool disk;           /* CylinderSensor: disk or cylinder mode */
    double radius;       /* SphereSensor, CylinderSensor */
    double angle;        /* CylinderSensor: the rotation so far */
    double last_raw;     /* ... and the last raw angle, to unwrap it */
    Value last;          /* the last <value>_changed (autoOffset) */
    bool has_last;
    bool over;           /* TouchSensor: over its geometry now */
} ActiveSensor;

/* A TouchSensor the pointer is over (isOver TRUE), or an Anchor. */
typedef struct {
    Node *node;
    double point[3];     /* the last hitPoint sent, local */
    bool has_point;
} OverSensor;

/* The state of a ProximitySensor or VisibilitySensor. */
typedef struct {
    Node *node;
    bool active;
    float position[3], orientation[4];
    bool has_pose;
} EnvSensor;

typedef struct Queued Queued;

typedef struct {
    World *w;
    int width, height;
    /* the viewer (6.53): the user's pose, eye -> world, set when the
     * bound Viewpoint's own pose was camera_from (Bound) */
    bool moved;              /* false: the Viewpoint's own pose */
    Mat4 camera, camera_from;
    const Node *vp_seen;     /* the Viewpoint it belongs to */
    double vp_bind_time;     /* its bindTime then: a new bind jumps */
    Mat4 last_camera;
    bool replaced;           /* the world was: the next bind jumps */
    bool headlight_flipped;
    uint32_t view_version;   /* changes with every change of the pose */
    /* the pointer (4.6.7.5) */
    double px, py;
    bool pressed;
    ActiveSensor *active;
    size_t nactive, active_cap;
    OverSensor *over;
    size_t nover, over_cap;
    const Node *anchor;      /* the Anchor under the pointer */
    char *status;
    EnvSensor *env;
    size_t nenv, env_cap;
    size_t env_scanned;      /* the scene's node count when last looked */
    bool env_any;            /* ... and whether it had any */
    Queued **queued;         /* inputs waiting for their time */
    size_t nqueued, queued_cap;
    /* the frame the queries see, made again when anything changed */
    Frame frame;
    PickScene scene;
    PickCache cache;
    bool have_frame;
    unsigned long long frame_events;
    uint32_t frame_view;
    size_t frame_nodes, frame_roots;
} Interaction;

/* The interaction of w, or NULL when none is attached. */
Interaction *interaction_of(World *w);
/* The current frame and its queries; NULL when out of memory. */
const PickScene *interaction_scene(Interaction *ia);

/* pointer_sensors.c: the pointer moved, was pressed or released. */
void pointer_moved(Interaction *ia);
void pointer_pressed(Interaction *ia);
void pointer_released(Interaction *ia);
/* A sensor let go (enabled FALSE, or it leaves the world). */
void pointer_forget(Interaction *ia, const bool *gone, size_t count);
void pointer_free(Interaction *ia);

/* env_sensors.c: ProximitySensor and VisibilitySensor, each tick. */
void env_sensors_tick(Interaction *ia, double now);
void env_forget(Interaction *ia, const bool *gone, size_t count);

/* Helpers for the sensors. */
void send_bool(World *w, Node *n, int field, bool b);
void send_time(World *w, Node *n, int field, double t);
void send_vec3(World *w, Node *n, int field, const double v[3]);

#endif
