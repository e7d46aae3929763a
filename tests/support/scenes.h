/* scenes.h: small hand-built meshes and scenes for the suites. */
#ifndef SOFTRAST_TEST_SCENES_H
#define SOFTRAST_TEST_SCENES_H
#include "softrast.h"

/* A mesh over caller-owned arrays (no allocation; never destroy it). */
sr_mesh ts_mesh(int nv, sr_vec3 *pos, sr_vec3 *nrm, sr_vec4 *col, int nt, uint32_t *idx);
/* NDC coordinates of pixel-space point (px, py) in a w x h framebuffer
 * (pixel centres at +0.5, y down), at NDC depth z, for an identity
 * projection. */
sr_vec3 ts_ndc(float px, float py, float z, int w, int h);
/* Framebuffer with float colour, cleared to black. */
sr_framebuffer *ts_fb(sr_context *ctx, int w, int h);
/* Number of pixels whose RGB differs from (r,g,b). */
int ts_count_not(const sr_framebuffer *fb, uint8_t r, uint8_t g, uint8_t b);
#endif
