/* What a frame shows, read from the scene's current field values: the
 * shapes with their world transforms and the lights in their scope, the
 * bound Viewpoint, NavigationInfo, Background and Fog with their
 * transforms, and every light.
 *
 * Scoping (4.6.6): a DirectionalLight lights its parent group's subtree;
 * PointLight and SpotLight light everything within their radius. Switch
 * draws its chosen child, LOD the level for the viewer's distance,
 * Billboard turns its children to face the viewer, a PROTO instance draws
 * its first body node (4.8.2). */
#ifndef VRML_SCENE_WALK_H
#define VRML_SCENE_WALK_H

#include "../core/scene.h"
#include "matrix.h"

#include <stddef.h>

typedef struct {
    const Node *node;    /* DirectionalLight, PointLight or SpotLight */
    Mat4 model;          /* its coordinate system -> world */
} LightItem;

typedef struct {
    const Node *shape, *geometry, *appearance; /* appearance may be NULL */
    Mat4 model;
    size_t scope_first, scope_count;  /* directional lights in scope:
                                         scope_ids[first .. first+count) */
    /* 4.6.7.3: the lowest enabled pointing-device sensors above it, all
     * tied for lowest: sensors[first .. first+count) */
    size_t sensor_first, sensor_count;
    size_t collision;       /* the innermost Collision group above it:
                               collisions[collision - 1]; 0: none */
    bool collidable;        /* no Collision above it has collide FALSE,
                               and none has a proxy (6.8) */
} DrawItem;

/* A sensor where it stands: the node, and its coordinate system (for a
 * pointing-device sensor its parent group's, for an Anchor its own). A
 * DEF/USE'd sensor has one for each place. */
typedef struct {
    const Node *node;
    Mat4 model;
} SensorItem;

/* Geometry that is only collided with: a Collision's proxy (6.8). */
typedef struct {
    const Node *geometry;
    size_t collision;       /* as DrawItem's */
    Mat4 model;
} ProxyItem;

/* A Collision group where it stands, and the one around it (6.8: both
 * send collideTime): collisions[parent - 1]; 0: none. */
typedef struct {
    const Node *node;
    size_t parent;
} CollisionItem;

typedef struct {
    DrawItem *items;
    size_t count, cap;
    LightItem *lights;   /* every light that is on the drawn paths */
    size_t nlights, lights_cap;
    size_t *scope_ids;   /* indices into lights */
    size_t nscope, scope_cap;
    SensorItem *sensors;  /* the pointing-device sensors of the items */
    size_t nsensors, sensors_cap;
    SensorItem *env;      /* ProximitySensors and VisibilitySensors on the
                             drawn paths, in scene order */
    size_t nenv, env_cap;
    SensorItem *sounds;   /* Sound nodes on the drawn paths (6.42: heard
                             only when traversed), in scene order */
    size_t nsounds, sounds_cap;
    ProxyItem *proxies;
    size_t nproxies, proxies_cap;
    CollisionItem *collisions;
    size_t ncollisions, collisions_cap;
    const Node *viewpoint, *navigation, *background, *fog;
    Mat4 viewpoint_model, background_model, fog_model;
    const char *base_url; /* the world's file */
    const Scene *scene;   /* where each node's file is (scene_node_url:
                             the base of its relative URLs, 4.5.3) */
    double eye[3];       /* world position of the viewer */
    Mat4 view;           /* world -> eye */
    Mat4 camera;         /* eye -> world (the inverse of view) */
    bool headlight;      /* NavigationInfo.headlight, or the user's choice */
} Frame;

/* The bound nodes (4.6.10): from the World's stacks (NULL where a stack
 * is empty: the type's defaults apply). */
typedef struct {
    const Node *viewpoint, *navigation, *background, *fog;
    /* The user's pose (6.53: the offset from the bound Viewpoint), eye ->
     * world, as it was when the Viewpoint's own pose was camera_from: it
     * moves with the Viewpoint (interaction.h). NULL: the Viewpoint's. */
    const Mat4 *camera, *camera_from;
    bool headlight_flipped; /* the user turned NavigationInfo's headlight
                               the other way (the player's key H) */
} Bound;

/* Fills frame. bound NULL takes the first node of each kind in the file,
 * for callers without a World. Returns false when out of memory. */
bool frame_collect(const Scene *s, const Bound *bound, Frame *frame);
/* The Viewpoint's own pose in the world, eye -> world (6.53: position and
 * orientation in the coordinate system model); vp NULL: from (0, 0, 10)
 * down -Z. */
void viewpoint_pose(const Node *vp, const Mat4 *model, Mat4 *camera);
void frame_free(Frame *frame);

/* The node that stands for n: the first body node of a PROTO instance,
 * followed through nested instances; n itself otherwise. */
const Node *node_standing_for(const Node *n);

/* The node in SFNode field `name` of n, standing for itself
 * (node_standing_for), or NULL. */
const Node *node_in_field(const Node *n, WellKnownField name);
/* The same when it is of standard type `type` (catalog.h): a node of
 * another kind there is only a warning when read (a Box as a material),
 * and then it is as if the field were NULL. */
const Node *node_typed_in_field(const Node *n, WellKnownField name, int type);

/* The fields every frame reads (registry.h). */
static inline const Value *node_known(const Node *n, WellKnownField name)
{
    int k = n->type->well_known[name];
    return k >= 0 ? &n->values[k] : NULL;
}

#endif
