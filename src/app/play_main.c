/* vrml-play: the play subcommand as its own program, which links a GLFW
 * window and never OSMesa (DESIGN 7: OSMesa and libGL in one process give
 * black frames), and keeps GL and OpenImageIO out of the plain `vrml`.
 * `vrml play ...` runs this with the same arguments. */
#include "commands.h"
#include "options.h"

int main(int argc, char **argv) { return command_main(cmd_play, argc, argv); }
