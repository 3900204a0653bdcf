/* The simulated clock. */
#include "clock.h"

static double sim_now(const Clock *c) { return ((const SimClock *)c)->t; }

void sim_clock_init(SimClock *c, double t0)
{
    c->base.now = sim_now;
    c->t = t0;
}

void sim_clock_set(SimClock *c, double t) { c->t = t; }
