/* scenes.c: see scenes.h. */
#include "support.h"
#include "scenes.h"

sr_mesh ts_mesh(int nv, sr_vec3 *pos, sr_vec3 *nrm, sr_vec4 *col, int nt, uint32_t *idx)
{
    sr_mesh m = {0};
    m.vertex_count = nv;
    m.positions = pos;
    m.normals = nrm;
    m.colors = col;
    m.triangle_count = nt;
    m.indices = idx;
    return m;
}

sr_vec3 ts_ndc(float px, float py, float z, int w, int h)
{
    return sr_v3(2.0f * px / (float)w - 1.0f, 1.0f - 2.0f * py / (float)h, z);
}

sr_framebuffer *ts_fb(sr_context *ctx, int w, int h)
{
    sr_framebuffer *fb = NULL;
    assert_int_equal(sr_framebuffer_create(ctx, &(sr_framebuffer_desc){.width = w, .height = h, .float_color = true}, &fb),
                     SR_OK);
    return fb;
}

int ts_count_not(const sr_framebuffer *fb, uint8_t r, uint8_t g, uint8_t b)
{
    int n = 0;
    for (int y = 0; y < fb->height; y++)
        for (int x = 0; x < fb->width; x++) {
            const uint8_t *p = ts_px(fb, x, y);
            if (p[0] != r || p[1] != g || p[2] != b) n++;
        }
    return n;
}
