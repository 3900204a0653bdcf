/* The traits table (node_traits.h). */
#include "node_traits.h"

#include "catalog.h"
#include "unimplemented.h"

/* No standard type misses anything now (issue 12 brought the last:
 * Text, MovieTexture, AudioClip, Sound); `missing` stays the way to say
 * what a type cannot do yet (unimplemented.h). */
#define POINTER_SENSOR { .behaviour = &pointer_sensor_behaviour }

static const NodeTraits traits[STANDARD_COUNT] = {
    [STANDARD_Anchor] = { .behaviour = &grouping_behaviour },
    [STANDARD_AudioClip] = { .behaviour = &audio_clip_behaviour },
    [STANDARD_Background] = { .behaviour = &background_behaviour },
    [STANDARD_Billboard] = { .behaviour = &grouping_behaviour },
    [STANDARD_Box] = { .mesh = mesh_build_box },
    [STANDARD_Collision] = { .behaviour = &grouping_behaviour },
    [STANDARD_ColorInterpolator] = { .behaviour = &color_interpolator_behaviour },
    [STANDARD_Cone] = { .mesh = mesh_build_cone },
    [STANDARD_CoordinateInterpolator] = { .behaviour = &coordinate_interpolator_behaviour },
    [STANDARD_CylinderSensor] = POINTER_SENSOR,
    [STANDARD_Cylinder] = { .mesh = mesh_build_cylinder },
    [STANDARD_ElevationGrid] = { .behaviour = &geometry_events_behaviour, .mesh = mesh_build_elevation_grid },
    [STANDARD_Extrusion] = { .behaviour = &geometry_events_behaviour, .mesh = mesh_build_extrusion },
    [STANDARD_Fog] = { .behaviour = &fog_behaviour },
    [STANDARD_Group] = { .behaviour = &grouping_behaviour },
    [STANDARD_Inline] = { .behaviour = &inline_behaviour },
    [STANDARD_IndexedFaceSet] = { .behaviour = &geometry_events_behaviour, .mesh = mesh_build_indexed_face_set },
    [STANDARD_IndexedLineSet] = { .behaviour = &geometry_events_behaviour, .mesh = mesh_build_indexed_line_set },
    [STANDARD_MovieTexture] = { .behaviour = &movie_texture_behaviour },
    [STANDARD_NavigationInfo] = { .behaviour = &navigation_info_behaviour },
    [STANDARD_NormalInterpolator] = { .behaviour = &normal_interpolator_behaviour },
    [STANDARD_OrientationInterpolator] = { .behaviour = &orientation_interpolator_behaviour },
    [STANDARD_PlaneSensor] = POINTER_SENSOR,
    [STANDARD_PointSet] = { .mesh = mesh_build_point_set },
    [STANDARD_PositionInterpolator] = { .behaviour = &position_interpolator_behaviour },
    [STANDARD_ScalarInterpolator] = { .behaviour = &scalar_interpolator_behaviour },
    [STANDARD_Script] = { .behaviour = &script_behaviour },
    [STANDARD_Sphere] = { .mesh = mesh_build_sphere },
    [STANDARD_SphereSensor] = POINTER_SENSOR,
    [STANDARD_Text] = { .mesh = mesh_build_text, .mesh_unique = true },
    [STANDARD_TimeSensor] = { .behaviour = &time_sensor_behaviour },
    [STANDARD_TouchSensor] = POINTER_SENSOR,
    [STANDARD_Transform] = { .behaviour = &grouping_behaviour },
    [STANDARD_Viewpoint] = { .behaviour = &viewpoint_behaviour },
};

const NodeTraits *node_traits(int standard)
{
    static const NodeTraits none = { 0 };
    return standard >= 0 && standard < STANDARD_COUNT ? &traits[standard] : &none;
}
