/* vrml-snap: the snap subcommand as its own program, so that the plain
 * `vrml` (check, print, trace) never loads OSMesa or OpenImageIO.
 * `vrml snap ...` runs this with the same arguments. */
#include "commands.h"
#include "options.h"

int main(int argc, char **argv) { return command_main(cmd_snap, argc, argv); }
