/* The benchmarks' big mesh: one IndexedFaceSet of 1000 x 500 quads
 * (1,000,000 triangles) over 16 x 8 units, a little bumpy, creaseAngle 1,
 * written to f after `appearance` (VRML text of the Shape's appearance). */
#ifndef VRML_BENCH_MESH_H
#define VRML_BENCH_MESH_H

#include <stdio.h>

static inline void bench_write_big_mesh(FILE *f, const char *appearance)
{
    fprintf(f, "Shape { appearance %s\n"
               "geometry IndexedFaceSet { creaseAngle 1 coord Coordinate { point [\n", appearance);
    const int nx = 1000, ny = 500;
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++)
            fprintf(f, "%.4f %.4f %.4f,\n", i * 16.0 / nx - 8.0, j * 8.0 / ny - 4.0,
                    0.3 * ((i * 7 + j * 3) % 11) / 11.0);
    fputs("] } coordIndex [\n", f);
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
            fprintf(f, "%d %d %d -1 %d %d %d -1\n", a, b, c, a, c, d);
        }
    fputs("] } }\n", f);
}

#endif
