/* Which standard types have behaviour. */
#include "behaviours.h"

#include <string.h>

const NodeBehaviour *node_behaviour(const char *type_name)
{
    static const struct { const char *name; const NodeBehaviour *b; } table[] = {
        { "Anchor", &grouping_behaviour },
        { "Background", &bindable_behaviour },
        { "Billboard", &grouping_behaviour },
        { "Collision", &grouping_behaviour },
        { "ColorInterpolator", &color_interpolator_behaviour },
        { "CoordinateInterpolator", &coordinate_interpolator_behaviour },
        { "ElevationGrid", &geometry_events_behaviour },
        { "Extrusion", &geometry_events_behaviour },
        { "Fog", &bindable_behaviour },
        { "Group", &grouping_behaviour },
        { "IndexedFaceSet", &geometry_events_behaviour },
        { "IndexedLineSet", &geometry_events_behaviour },
        { "NavigationInfo", &bindable_behaviour },
        { "NormalInterpolator", &normal_interpolator_behaviour },
        { "OrientationInterpolator", &orientation_interpolator_behaviour },
        { "PositionInterpolator", &position_interpolator_behaviour },
        { "ScalarInterpolator", &scalar_interpolator_behaviour },
        { "TimeSensor", &time_sensor_behaviour },
        { "Transform", &grouping_behaviour },
        { "Viewpoint", &bindable_behaviour },
    };
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++)
        if (strcmp(table[k].name, type_name) == 0)
            return table[k].b;
    return NULL;
}
