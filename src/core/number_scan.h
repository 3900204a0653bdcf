/* Number scanning for field values (spec 5: SFFloat, SFTime, SFInt32).
 *
 * Hand-written because strtof is too slow for big coordinate arrays; the
 * result is exactly what correct rounding gives (the same as strtof), see
 * number_scan.c. Each function scans the longest number at p (reading at
 * most n bytes) and returns how many bytes it used, or 0 when p does not
 * start with a number of that kind. */
#ifndef VRML_NUMBER_SCAN_H
#define VRML_NUMBER_SCAN_H

#include <stddef.h>
#include <stdint.h>

typedef enum { NUM_OK, NUM_RANGE } NumStatus;

size_t scan_float(const char *p, size_t n, float *out, NumStatus *st);
size_t scan_double(const char *p, size_t n, double *out, NumStatus *st);
/* Decimal [+-]digits in int32 range, or 0x/0X hex of up to 32 bits (the
 * bit pattern is kept, so 0xFFFFFFFF is -1: SFImage pixels use this). */
size_t scan_int32(const char *p, size_t n, int32_t *out, NumStatus *st);

#endif
