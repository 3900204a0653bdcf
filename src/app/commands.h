/* The subcommands of `vrml`. Each returns the process exit status. */
#ifndef VRML_COMMANDS_H
#define VRML_COMMANDS_H

#include "../core/registry.h"

int cmd_trace(const Registry *reg, int argc, char **argv);
int cmd_snap(const Registry *reg, int argc, char **argv);
int cmd_play(const Registry *reg, int argc, char **argv);

#endif
