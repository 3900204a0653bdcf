/* The traits table (node_traits.h). */
#include "node_traits.h"

#include "catalog.h"
#include "unimplemented.h"

/* 6.5: a Background whose panorama the runtime would have to draw */
static bool has_panorama(const Node *n)
{
    static const int urls[] = { F_Background_backUrl,  F_Background_bottomUrl, F_Background_frontUrl,
                                F_Background_leftUrl,  F_Background_rightUrl,  F_Background_topUrl };
    for (size_t k = 0; k < sizeof urls / sizeof *urls; k++)
        if (n->values[urls[k]].u.mf.count > 0)
            return true;
    return false;
}

/* The issues that will implement each: interaction (sensors, Anchor),
 * Script, URLs (Inline), media (Text, Background images, MovieTexture,
 * sound). */
#define NOT_YET "is not implemented yet: "
#define NOT_SENT "it sends no events"
#define SENSOR { NULL, NULL, NOT_YET NOT_SENT, MISSING_EVENTS, NULL }

static const NodeTraits traits[STANDARD_COUNT] = {
    [STANDARD_Anchor] = { &grouping_behaviour, NULL, "links are not implemented yet: its url is not followed when chosen; its children are drawn", MISSING_INPUT, NULL },
    [STANDARD_AudioClip] = { NULL, NULL, NOT_YET "no sound is loaded or played, and " NOT_SENT, MISSING_EVENTS | MISSING_SOUND, NULL },
    [STANDARD_Background] = { &background_behaviour, NULL, "panorama images are not implemented yet: only its sky and ground colours are drawn", MISSING_DRAW, has_panorama },
    [STANDARD_Billboard] = { &grouping_behaviour, NULL },
    [STANDARD_Box] = { NULL, mesh_build_box },
    [STANDARD_Collision] = { &grouping_behaviour, NULL },
    [STANDARD_ColorInterpolator] = { &color_interpolator_behaviour, NULL },
    [STANDARD_Cone] = { NULL, mesh_build_cone },
    [STANDARD_CoordinateInterpolator] = { &coordinate_interpolator_behaviour, NULL },
    [STANDARD_CylinderSensor] = SENSOR,
    [STANDARD_Cylinder] = { NULL, mesh_build_cylinder },
    [STANDARD_ElevationGrid] = { &geometry_events_behaviour, mesh_build_elevation_grid },
    [STANDARD_Extrusion] = { &geometry_events_behaviour, mesh_build_extrusion },
    [STANDARD_Fog] = { &fog_behaviour, NULL },
    [STANDARD_Group] = { &grouping_behaviour, NULL },
    [STANDARD_Inline] = { NULL, NULL, NOT_YET "the world its url names is not read", MISSING_DRAW | MISSING_EVENTS, NULL },
    [STANDARD_IndexedFaceSet] = { &geometry_events_behaviour, mesh_build_indexed_face_set },
    [STANDARD_IndexedLineSet] = { &geometry_events_behaviour, mesh_build_indexed_line_set },
    [STANDARD_MovieTexture] = { NULL, NULL, NOT_YET "no movie is loaded or shown, and " NOT_SENT, MISSING_DRAW | MISSING_EVENTS, NULL },
    [STANDARD_NavigationInfo] = { &navigation_info_behaviour, NULL },
    [STANDARD_NormalInterpolator] = { &normal_interpolator_behaviour, NULL },
    [STANDARD_OrientationInterpolator] = { &orientation_interpolator_behaviour, NULL },
    [STANDARD_PlaneSensor] = SENSOR,
    [STANDARD_PointSet] = { NULL, mesh_build_point_set },
    [STANDARD_PositionInterpolator] = { &position_interpolator_behaviour, NULL },
    [STANDARD_ProximitySensor] = SENSOR,
    [STANDARD_ScalarInterpolator] = { &scalar_interpolator_behaviour, NULL },
    [STANDARD_Script] = { NULL, NULL, NOT_YET "its code does not run; events sent to it are dropped and it sends none", MISSING_EVENTS, NULL },
    [STANDARD_Sound] = { NULL, NULL, NOT_YET "nothing is heard", MISSING_SOUND, NULL },
    [STANDARD_Sphere] = { NULL, mesh_build_sphere },
    [STANDARD_SphereSensor] = SENSOR,
    [STANDARD_Text] = { NULL, NULL, NOT_YET "it is not drawn", MISSING_DRAW, NULL },
    [STANDARD_TimeSensor] = { &time_sensor_behaviour, NULL },
    [STANDARD_TouchSensor] = SENSOR,
    [STANDARD_Transform] = { &grouping_behaviour, NULL },
    [STANDARD_Viewpoint] = { &viewpoint_behaviour, NULL },
    [STANDARD_VisibilitySensor] = SENSOR,
};

const NodeTraits *node_traits(int standard)
{
    static const NodeTraits none = { 0 };
    return standard >= 0 && standard < STANDARD_COUNT ? &traits[standard] : &none;
}
