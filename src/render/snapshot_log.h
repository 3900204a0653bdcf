/* The snapshot log: one JSON line of state a snapshot (issue 4): index,
 * time, image name, SHA-256 of the RGB bytes, the lights in effect, and
 * the exposedFields of the DEF-named nodes in file order (every one, the
 * ones asked for, or those whose text changed). Floats print %.6g, SFTime
 * %.6f. Each line is built in one buffer and written with one fwrite
 * (issue 15). */
#ifndef VRML_SNAPSHOT_LOG_H
#define VRML_SNAPSHOT_LOG_H

#include "../core/text_buffer.h"
#include "../events/world.h"
#include "../nodes/scene_walk.h"

#include <stdint.h>
#include <stdio.h>

/* One field's text at the previous snapshot, for `changed`. */
typedef struct {
    size_t node_id;
    int field;
    size_t at, len; /* in SnapshotLog.texts[which] */
} LoggedField;

typedef struct {
    FILE *out;
    char **fields;     /* "Label.field" names, NULL-terminated (owned, into the
                        * --fields text); NULL: all */
    bool changed_only;         /* only fields whose text differs from the previous line's */
    TextBuffer line, value;
    /* changed_only: the texts of the previous line (texts[previous]) and of
     * this one, in scan order (node id, then field) */
    TextBuffer texts[2];
    LoggedField *logged[2];
    size_t nlogged[2], cap[2];
    int previous;
    uint32_t scene_serial; /* the scene the previous texts are of (0: none) */
} SnapshotLog;

/* A log of every field, written to out. */
void snapshot_log_init(SnapshotLog *log, FILE *out);
/* --fields: "Label.field" names separated by commas, where the word
 * `changed` asks for only the fields that changed (their text in the log
 * differs from the previous snapshot's; the first snapshot lists them
 * all) and the names, if any, narrow it. spec is split in place and must
 * outlive the log. False when out of memory. */
bool snapshot_log_set_fields(SnapshotLog *log, char *spec);
void snapshot_log_free(SnapshotLog *log);

/* The line of snapshot `index`; false when out of memory or the file
 * cannot be written. */
bool snapshot_log_write(SnapshotLog *log, int index, double t, const char *image, const char *pixels_sha256,
                        World *w, const Scene *s, const Frame *f, bool headlight);

#endif
