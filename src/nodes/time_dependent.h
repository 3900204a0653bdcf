/* The time-dependent node rules (4.6.9) that TimeSensor (6.50),
 * MovieTexture (6.28) and AudioClip (6.4) share: when a node is due,
 * when it becomes active, its cycles, when its run ends, and what
 * startTime, stopTime and loop events do to a running node.
 *
 * Sampled at frames. A node becomes due when the clock reaches a
 * startTime it was given (by an event, or in the file for a start later
 * than the load), and stays due until it finishes. At load only a looping
 * node that is running is due: 4.6.9 makes a node with default values
 * inactive after reading, and a non-looping node whose startTime is the
 * load time or earlier counts as finished, as it would in a browser whose
 * clock is far past such times. A startTime at or before `now` that
 * arrives while inactive makes it due at once (4.6.9: active when now >=
 * startTime): a cycleTime or touchTime routed to set_startTime starts it
 * in the same timestamp. If the cascade that brings it comes after the
 * node's own evaluation in this tick, it is evaluated again at the end
 * of the tick (world_tick_again).
 *
 * A due node is active while it is running at `now` (now >= startTime,
 * before a stopTime > startTime, and looping or within the first cycle).
 * Its run ends at the end of its cycle (loop FALSE) or at stopTime,
 * whichever is first; the node's final outputs are those of that end
 * time, not of the tick that found it. */
#ifndef VRML_TIME_DEPENDENT_H
#define VRML_TIME_DEPENDENT_H

#include "../events/world.h"

#include <stdbool.h>

/* The node's fields as the rules read them. */
typedef struct {
    double start, stop;   /* startTime, stopTime */
    double cycle;         /* the length of a cycle; a node whose cycle is
                             not > 0 never runs */
    bool loop;
    bool enabled;         /* TimeSensor's enabled; TRUE for the others */
} TimedFields;

typedef struct {
    bool active;
    bool due;             /* startTime reached, not finished (see above) */
    bool start_given;     /* a startTime to wait for */
    bool ticked;          /* a tick has happened: last_tick is set */
    double last_tick;
    bool stopped;         /* it stopped at stopped_at (isActive FALSE sent) */
    double stopped_at;
    double cycle_start;   /* the beginning of the current cycle */
} Timed;

typedef enum {
    TIMED_IDLE,           /* nothing to send */
    TIMED_STARTS,         /* it became active now (cycle_start set) */
    TIMED_RUNS,           /* active on; *new_cycle when a cycle began */
    TIMED_ENDS            /* its run ended at *end: send the final
                             outputs of *end, then timed_stop, then
                             isActive FALSE */
} TimedStep;

/* What the node does at the tick of `now`. */
TimedStep timed_tick(Timed *s, const TimedFields *f, double now, bool *new_cycle, double *end);
/* The node stopped (its final outputs sent), at the world's now. */
void timed_stop(Timed *s, double now);
/* When the current run ends (INFINITY: it loops without a stopTime). */
double timed_end(const Timed *s, const TimedFields *f);
/* The beginning of the cycle that t falls in. */
double timed_cycle_begin(const TimedFields *f, double t);

/* For the nodes' behaviours: eventOut `field` of n sends b or t now. */
void timed_send_bool(World *w, Node *n, int field, bool b);
void timed_send_time(World *w, Node *n, int field, double t);

/* Which of the node's fields an event is for. */
typedef enum {
    TIMED_START,          /* startTime */
    TIMED_STOP,           /* stopTime */
    TIMED_LOOP,           /* loop */
    TIMED_CYCLE,          /* what sets the cycle (cycleInterval, speed,
                             pitch): ignored while active, no _changed */
    TIMED_ENABLED,        /* TimeSensor's enabled */
    TIMED_OTHER
} TimedField;

/* An event into `field` (which is `which`) of node n; finish(w, n, end)
 * sends the node's final outputs of time end, calls timed_stop and sends
 * isActive FALSE. Returns what an event_in hook returns: true when the
 * event was dealt with (or is ignored), false for the generic handling
 * (the field takes the value and emits _changed). */
bool timed_event_in(Timed *s, const TimedFields *f, TimedField which, World *w, Node *n, int field, const Value *v,
                    void (*finish)(World *w, Node *n, double end));

#endif
