/* Growing arrays and string copies, the two allocations every layer
 * makes. */
#ifndef VRML_ALLOC_H
#define VRML_ALLOC_H

#include <stdbool.h>
#include <stddef.h>

/* Makes room for `need` elements of `elem` bytes in the array *items
 * (items is a T **) of capacity *cap: the capacity doubles, from `first`,
 * until it holds them. False when out of memory, with nothing changed. */
bool grow_to(void *items, size_t *cap, size_t need, size_t elem, size_t first);

/* grow_to for an array `items` (a T *) with capacity `cap` (a size_t). */
#define GROW(items, cap, need, first) grow_to(&(items), &(cap), (need), sizeof *(items), (first))

/* A malloc'd copy of s; NULL for NULL or when out of memory. */
char *str_dup(const char *s);

#endif
