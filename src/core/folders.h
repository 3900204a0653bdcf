/* mkdir -p: the folder and those above it that are missing (snap's and
 * play's --out, the download cache). Its own file, so that the network
 * library (src/net) builds it in too. */
#ifndef VRML_FOLDERS_H
#define VRML_FOLDERS_H

#include <stdbool.h>

/* False with errno set; mode as mkdir's (less the umask). */
bool make_folders(const char *path, unsigned mode);

#endif
