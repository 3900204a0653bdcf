/* The clock is an interface (DESIGN 5): the player gives a real-time one,
 * snap and trace a simulated one that moves only to the times it is told.
 * Nothing under src/events reads the wall clock. */
#ifndef VRML_CLOCK_H
#define VRML_CLOCK_H

typedef struct Clock {
    double (*now)(const struct Clock *c);
} Clock;

typedef struct {
    Clock base; /* first, so a SimClock* is a Clock* */
    double t;
} SimClock;

void sim_clock_init(SimClock *c, double t0);
void sim_clock_set(SimClock *c, double t);

static inline double clock_now(const Clock *c) { return c->now(c); }

#endif
