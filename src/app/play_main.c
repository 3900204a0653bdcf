/* vrml-play: the play subcommand as its own program, which links a GLFW
 * window and never OSMesa (DESIGN 7: OSMesa and libGL in one process give
 * black frames), and keeps GL and OpenImageIO out of the plain `vrml`.
 * `vrml play ...` runs this with the same arguments. */
#include "../nodes/catalog.h"
#include "commands.h"

#include <stdio.h>

int main(int argc, char **argv)
{
    DiagList diags;
    diag_init(&diags);
    Registry reg;
    registry_init(&reg);
    if (!catalog_register(&reg, &diags)) {
        diag_print(&diags, stderr);
        return 2;
    }
    int rc = cmd_play(&reg, argc - 1, argv + 1);
    registry_free(&reg);
    diag_free(&diags);
    return rc;
}
