/* vertex.h: the vertex stage (vertex.c). */
#ifndef SOFTRAST_VERTEX_H
#define SOFTRAST_VERTEX_H
#include "draw_setup.h"

/* Transforms vertices [begin, end) into out/eye_out; valid[i] = 0 for a
 * vertex whose transformed position is not finite. Gouraud lighting here. */
void sr__vertex_run(const sr__draw_setup *s, int begin, int end, sr__vtx *out, sr_vec3 *eye_out, uint8_t *valid,
                    sr__counters *c, uint64_t *lit);
sr_vec3 sr__tangent_from_normal(sr_vec3 n);
sr_vec3 sr__orthonormal_tangent(sr_vec3 n, sr_vec3 t);
#endif
