/* The traits table (node_traits.h). */
#include "node_traits.h"

#include "catalog.h"

static const NodeTraits traits[STANDARD_COUNT] = {
    [STANDARD_Anchor] = { &grouping_behaviour, NULL },
    [STANDARD_Background] = { &background_behaviour, NULL },
    [STANDARD_Billboard] = { &grouping_behaviour, NULL },
    [STANDARD_Box] = { NULL, mesh_build_box },
    [STANDARD_Collision] = { &grouping_behaviour, NULL },
    [STANDARD_ColorInterpolator] = { &color_interpolator_behaviour, NULL },
    [STANDARD_Cone] = { NULL, mesh_build_cone },
    [STANDARD_CoordinateInterpolator] = { &coordinate_interpolator_behaviour, NULL },
    [STANDARD_Cylinder] = { NULL, mesh_build_cylinder },
    [STANDARD_ElevationGrid] = { &geometry_events_behaviour, mesh_build_elevation_grid },
    [STANDARD_Extrusion] = { &geometry_events_behaviour, mesh_build_extrusion },
    [STANDARD_Fog] = { &fog_behaviour, NULL },
    [STANDARD_Group] = { &grouping_behaviour, NULL },
    [STANDARD_IndexedFaceSet] = { &geometry_events_behaviour, mesh_build_indexed_face_set },
    [STANDARD_IndexedLineSet] = { &geometry_events_behaviour, mesh_build_indexed_line_set },
    [STANDARD_NavigationInfo] = { &navigation_info_behaviour, NULL },
    [STANDARD_NormalInterpolator] = { &normal_interpolator_behaviour, NULL },
    [STANDARD_OrientationInterpolator] = { &orientation_interpolator_behaviour, NULL },
    [STANDARD_PointSet] = { NULL, mesh_build_point_set },
    [STANDARD_PositionInterpolator] = { &position_interpolator_behaviour, NULL },
    [STANDARD_ScalarInterpolator] = { &scalar_interpolator_behaviour, NULL },
    [STANDARD_Sphere] = { NULL, mesh_build_sphere },
    [STANDARD_TimeSensor] = { &time_sensor_behaviour, NULL },
    [STANDARD_Transform] = { &grouping_behaviour, NULL },
    [STANDARD_Viewpoint] = { &viewpoint_behaviour, NULL },
};

const NodeTraits *node_traits(int standard)
{
    static const NodeTraits none = { NULL, NULL };
    return standard >= 0 && standard < STANDARD_COUNT ? &traits[standard] : &none;
}
