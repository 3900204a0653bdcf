#define _POSIX_C_SOURCE 200809L /* readlink, execv */
/* vrml: the command-line program.
 *   vrml check WORLD  parse and validate, Inlines and all; exit 0 if
 *                     valid, 1 if not
 *   vrml print WORLD  canonical VRML97 on stdout
 * WORLD is a file or a URL (http:, https:, file:, data:), as for every
 * command, with the network options of options.h. */
#include "../core/parser.h"
#include "../core/writer.h"
#include "../nodes/catalog.h"
#include "../nodes/unimplemented.h"
#include "../script/scripting.h"
#include "commands.h"
#include "options.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static int usage(FILE *out)
{
    fputs("usage: vrml check WORLD     parse and validate (exit 0 valid, 1 not)\n"
          "       vrml print WORLD     write the world as canonical VRML97\n"
          "       (WORLD: a file or an http:, https:, file: or data: URL; every command takes\n"
          "        " NET_OPTIONS_USAGE ")\n"
          "       vrml trace FILE [--until T] [--step S] [--start T0] [--timeline FILE]\n"
          "                       [--script-timeout SECONDS] [--script-memory MB]\n"
          "                            run on a simulated clock, print delivered events\n"
          "       vrml snap FILE --out DIR [--at T,...] [--every S --until U] [--timeline FILE]\n"
          "                            [--size WxH] [--viewpoint NAME] [--fields A.x,...] [--aa]\n"
          "                            [--audio FILE.wav]\n"
          "                            render headless images and a state log\n"
          "       vrml play FILE [--size WxH] [--viewpoint NAME] [--record FILE]\n"
          "                      [--timeline FILE [--step DT] --out DIR]\n"
          "                            the world in a window, in real time\n", out);
    return out == stdout ? 0 : 2;
}

/* `vrml snap` is the vrml-snap program beside this one, so that check,
 * print and trace never load OSMesa and OpenImageIO; `vrml play` is
 * vrml-play, which links GLFW and never OSMesa (DESIGN 7). */
static int run_program(int argc, char **argv)
{
    char self[4096], path[4200];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) {
        fprintf(stderr, "vrml %s: cannot find this program's folder\n", argv[1]);
        return 2;
    }
    self[n] = '\0';
    char *slash = strrchr(self, '/');
    if (slash)
        *slash = '\0';
    const char *cmd = argv[1];
    snprintf(path, sizeof path, "%s/vrml-%s", self, cmd);
    argv[1] = path;
    execv(path, argv + 1);
    fprintf(stderr, "vrml %s: cannot run %s: %s\n", cmd, path, strerror(errno));
    (void)argc;
    return 2;
}

int main(int argc, char **argv)
{
    if (argc >= 2 && (strcmp(argv[1], "snap") == 0 || strcmp(argv[1], "play") == 0))
        return run_program(argc, argv);
    if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0))
        return usage(stdout);
    bool trace = argc >= 2 && strcmp(argv[1], "trace") == 0;
    if (!trace && (argc < 3 || (strcmp(argv[1], "check") != 0 && strcmp(argv[1], "print") != 0)))
        return usage(stderr);
    UrlOptions net;
    url_options_default(&net);
    const char *world = NULL;
    for (int k = 2; !trace && k < argc; k++) {
        int so = option_net(argv[1], argc, argv, &k, &net);
        if (so < 0)
            return 2;
        if (so)
            continue;
        if ((argv[k][0] == '-' && argv[k][1]) || world)
            return usage(stderr);
        world = argv[k];
    }
    if (!trace && !world)
        return usage(stderr);
    DiagList diags;
    diag_init(&diags);
    Registry reg;
    registry_init(&reg);
    if (!catalog_register(&reg, &diags)) {
        diag_print(&diags, stderr);
        fputs("vrml: cannot build the node catalogue\n", stderr);
        return 2;
    }
    if (trace) {
        int rc = cmd_trace(&reg, argc - 2, argv + 2);
        registry_free(&reg);
        diag_free(&diags);
        return rc;
    }
    UrlLoader loader;
    if (!url_loader_init(&loader, &net)) {
        fputs("vrml: out of memory\n", stderr);
        return 1;
    }
    ParseOptions po = { .loader = &loader.loader };
    Scene *scene = vrml_parse_argument(&reg, world, &po, &diags);
    if (scene && strcmp(argv[1], "check") == 0) {
        Unimplemented missing = { 0 };
        unimplemented_warn(&missing, scene, 0, MISSING_ANY, &diags);
        /* the Inlines' files too: read as the world starts (nothing runs) */
        SimClock clock;
        sim_clock_init(&clock, 0.0);
        World *w = world_new(scene, &clock.base);
        if (w) {
            world_report_to(w, &diags);
            load_world_parts(w, &loader.loader, &missing, MISSING_ANY, &diags);
        } else {
            diag_add(&diags, DIAG_WARNING, world, 0, 0, "out of memory: the Inlines were not read");
        }
        scripting_check(scene, &loader.loader, &diags); /* each Script's code compiles */
        world_free(w);
    }
    diag_print(&diags, stderr);
    int rc = scene ? 0 : 1;
    if (scene && strcmp(argv[1], "print") == 0 && !vrml_write(scene, stdout)) {
        fputs("vrml: error writing the output\n", stderr);
        rc = 1;
    }
    scene_free(scene);
    url_loader_free(&loader);
    registry_free(&reg);
    diag_free(&diags);
    return rc;
}
