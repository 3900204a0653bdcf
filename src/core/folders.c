/* Folders made. See folders.h. */
#define _POSIX_C_SOURCE 200809L /* mode_t, mkdir */
#include "folders.h"

#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

bool make_folders(const char *path, unsigned mode)
{
    char buf[4096];
    size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf) {
        errno = ENAMETOOLONG;
        return false;
    }
    memcpy(buf, path, n + 1);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/')
            continue;
        *p = '\0';
        if (mkdir(buf, (mode_t)mode) != 0 && errno != EEXIST)
            return false;
        *p = '/';
    }
    return mkdir(buf, (mode_t)mode) == 0 || errno == EEXIST;
}
