/* vrml-snap: the snap subcommand as its own program, so that the plain
 * `vrml` (check, print, trace) never loads OSMesa or OpenImageIO.
 * `vrml snap ...` runs this with the same arguments. */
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
    int rc = cmd_snap(&reg, argc - 1, argv + 1);
    registry_free(&reg);
    diag_free(&diags);
    return rc;
}
