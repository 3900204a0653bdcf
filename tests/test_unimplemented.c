/* Warnings for what the runtime does not implement yet (unimplemented.h):
 * since issue 12 every standard node type is implemented, so a world
 * that makes one of each, in every part a command uses, gets none; and
 * the traits table names nothing as missing. */
#include "test_util.h"

#include "../src/nodes/node_traits.h"
#include "../src/nodes/unimplemented.h"

/* One node of each of the 54 types, where each may stand. */
static const char *every_node =
    "#VRML V2.0 utf8\n"
    "Anchor { children [ Billboard { children Collision { children Group { children [\n"
    "  Inline { url [] } LOD { level Switch { choice Transform { children [\n"
    "    Shape { appearance Appearance { material Material {} texture ImageTexture {}\n"
    "                                    textureTransform TextureTransform {} } geometry Box {} }\n"
    "    Shape { appearance Appearance { texture PixelTexture {} } geometry Cone {} }\n"
    "    Shape { appearance Appearance { texture MovieTexture {} } geometry Cylinder {} }\n"
    "    Shape { geometry Sphere {} }\n"
    "    Shape { geometry ElevationGrid { color Color {} normal Normal {} texCoord TextureCoordinate {} } }\n"
    "    Shape { geometry Extrusion {} }\n"
    "    Shape { geometry IndexedFaceSet { coord Coordinate {} } }\n"
    "    Shape { geometry IndexedLineSet {} }\n"
    "    Shape { geometry PointSet {} }\n"
    "    Shape { geometry Text { string \"a\" fontStyle FontStyle {} } }\n"
    "  ] } } } ] } } } ] }\n"
    "Background {} Fog {} NavigationInfo {} Viewpoint {} WorldInfo {}\n"
    "DirectionalLight {} PointLight {} SpotLight {}\n"
    "Sound { source AudioClip {} }\n"
    "ColorInterpolator {} CoordinateInterpolator {} NormalInterpolator {} OrientationInterpolator {}\n"
    "PositionInterpolator {} ScalarInterpolator {}\n"
    "CylinderSensor {} PlaneSensor {} ProximitySensor {} SphereSensor {} TimeSensor {} TouchSensor {}\n"
    "VisibilitySensor {}\n"
    "Script { url \"javascript: function initialize() {}\" }\n";

static void test_every_type_is_implemented(void **state)
{
    (void)state;
    for (int k = 0; k < STANDARD_COUNT; k++) {
        if (node_traits(k)->missing)
            fprintf(stderr, "standard type %d: %s\n", k, node_traits(k)->missing);
        assert_null(node_traits(k)->missing);
    }
}

static void test_a_world_of_every_node_gets_no_warning(void **state)
{
    (void)state;
    Parsed p;
    parsed_text(&p, every_node);
    if (!p.scene || p.diags.count)
        diag_print(&p.diags, stderr);
    assert_non_null(p.scene);
    assert_int_equal(p.diags.count, 0);
    /* all 54 types are there */
    bool seen[STANDARD_COUNT] = { false };
    size_t types = 0;
    for (size_t k = 0; k < p.scene->node_count; k++) {
        int t = p.scene->nodes[k]->type->standard;
        if (t >= 0 && !seen[t]) {
            seen[t] = true;
            types++;
        }
    }
    assert_int_equal(types, STANDARD_COUNT);
    static const unsigned uses[] = { MISSING_EVENTS, MISSING_DRAW | MISSING_EVENTS, MISSING_ANY };
    for (size_t k = 0; k < sizeof uses / sizeof *uses; k++) {
        Unimplemented u = { 0 };
        unimplemented_warn(&u, p.scene, 0, uses[k], &p.diags);
        assert_int_equal(p.diags.count, 0);
    }
    parsed_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_type_is_implemented),
        cmocka_unit_test(test_a_world_of_every_node_gets_no_warning),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
