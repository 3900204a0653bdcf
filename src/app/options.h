/* Small helpers the subcommands share for their arguments. */
#ifndef VRML_OPTIONS_H
#define VRML_OPTIONS_H

#include "../core/folders.h"
#include "../core/registry.h"
#include "../core/url_loader.h"
#include "../events/world.h"
#include "../nodes/unimplemented.h"
#include "../script/scripting.h"

#include <stdbool.h>

/* The main of a program that is one subcommand (vrml-snap, vrml-play):
 * the node catalogue, then cmd with the arguments after argv[0]. */
int command_main(int (*cmd)(const Registry *reg, int argc, char **argv), int argc, char **argv);
/* A whole argument as a finite number. */
bool option_number(const char *s, double *out);
/* The Script options of trace and snap at argv[*k]: --script-timeout
 * SECONDS (> 0), --script-memory MB (>= 1). 1 when it was one (*k moves
 * past its value), 0 when it is another option, -1 after an error
 * message (cmd names the command). */
int option_script(const char *cmd, int argc, char **argv, int *k, ScriptOptions *o);
/* The network options of every command at argv[*k] (issue 11):
 * --max-fetch BYTES (>= 1), --net-timeout SECONDS (> 0), --no-cache,
 * --offline. Returns as option_script. */
int option_net(const char *cmd, int argc, char **argv, int *k, UrlOptions *o);
#define NET_OPTIONS_USAGE "[--max-fetch BYTES] [--net-timeout SECONDS] [--no-cache] [--offline]"
/* Before time starts: the world's loader becomes loader, and its Inlines
 * are read (inline.h), with what they hold; the node types the runtime
 * cannot do yet among the nodes they bring are named in diags (as
 * unimplemented_warn with uses). */
void load_world_parts(World *w, const Loader *loader, Unimplemented *missing, unsigned uses, DiagList *diags);
/* --size WxH: both from 1 to 8192. */
bool option_size(const char *s, int *width, int *height);
/* qsort order of doubles, ascending. */
int compare_doubles(const void *a, const void *b);

#endif
