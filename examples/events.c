/* Drives a world and prints its events: the first use of libvrml.
 *
 *   vrml_events WORLD [UNTIL [STEP]]   (defaults 2 and 0.1)
 *
 * Build against the installed library:
 *   cc events.c -o vrml_events $(pkg-config --cflags --libs vrml) */
#include <vrml/vrml.h>

#include <stdio.h>
#include <stdlib.h>

static void print_event(void *user, const char *line)
{
    (void)user;
    puts(line);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: vrml_events WORLD [UNTIL [STEP]]\n");
        return 2;
    }
    double until = argc > 2 ? atof(argv[2]) : 2, step = argc > 3 ? atof(argv[3]) : 0.1;
    char *error = NULL;
    vrml_world *world = vrml_world_open(argv[1], &error);
    if (!world) {
        fprintf(stderr, "%s\n", error);
        vrml_free(error);
        return 1;
    }
    vrml_world_on_event(world, print_event, NULL);
    for (int k = 0; k * step <= until + 1e-9; k++)
        vrml_world_advance(world, k * step);
    vrml_world_close(world);
    return 0;
}
