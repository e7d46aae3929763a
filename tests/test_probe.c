/* test_probe.c: probing one pixel gives exactly the bytes of the full draw,
 * touches nothing else, and its report explains the colour: for Phong the
 * reported normal and position re-lit by sr_shade_point give the pixel, for
 * Gouraud the weights times the vertex colours give it, and a culled
 * triangle over the pixel is reported as culled. */
#include <stdlib.h>
#include <string.h>
#include "support.h"
#include "scenes.h"

enum { W = 48, H = 40, N = 6 };

static sr_vec3 pos[(N + 1) * (N + 1)], nrm[(N + 1) * (N + 1)];
static uint32_t idx[N * N * 6];

/* a bumpy grid facing the camera, normals tilted per vertex */
static sr_mesh grid(void)
{
    for (int j = 0; j <= N; j++)
        for (int i = 0; i <= N; i++) {
            float u = (float)i / N * 2 - 1, v = (float)j / N * 2 - 1;
            pos[j * (N + 1) + i] = sr_v3(u * 1.2f, v, -3.0f + 0.3f * sinf(3 * u) * cosf(2 * v));
            nrm[j * (N + 1) + i] = sr_vec3_normalize(sr_v3(0.6f * sinf(4 * u), 0.5f * cosf(3 * v), 1));
        }
    int k = 0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) {
            uint32_t a = (uint32_t)(j * (N + 1) + i), b = a + 1, c = a + N + 1, d = c + 1;
            idx[k++] = a, idx[k++] = b, idx[k++] = d;
            idx[k++] = a, idx[k++] = d, idx[k++] = c;
        }
    return ts_mesh((N + 1) * (N + 1), pos, nrm, NULL, N * N * 2, idx);
}

typedef struct {
    int n;
    sr_probe_hit hits[8];
} hits;

static void on_hit(void *user, const sr_probe_hit *h)
{
    hits *hs = user;
    if (hs->n < 8) hs->hits[hs->n++] = *h;
}

static sr_light light = {.kind = SR_LIGHT_POINT, .space = SR_SPACE_EYE, .position = {0.5f, 0.8f, -1.0f},
                         .ambient = {0.1f, 0.1f, 0.1f}, .diffuse = {1, 1, 1}, .specular = {1, 1, 1},
                         .attenuation = true, .k0 = 1, .k1 = 0.1f, .k2 = 0.05f};
static sr_material mat = {.ambient = {0.3f, 0.2f, 0.2f}, .diffuse = {0.8f, 0.4f, 0.3f}, .specular = {0.6f, 0.6f, 0.6f},
                          .shininess = 24};

static void check_mode(sr_shading mode)
{
    sr_context *ctx = ts_context();
    sr_mesh m = grid();
    sr_scene scene = {.projection = sr_mat4_perspective(0.9f, (float)W / H, 0.5f, 10), .global_ambient = {0.1f, 0.1f, 0.1f},
                      .lights = &light, .light_count = 1, .local_viewer = true};
    sr_draw_desc d = {.mesh = &m, .material = &mat, .shading = mode};
    sr_framebuffer *full = ts_fb(ctx, W, H), *one = ts_fb(ctx, W, H);
    assert_int_equal(sr_draw(ctx, full, &scene, &d, NULL), SR_OK);
    int probed = 0;
    for (int y = 1; y < H; y += 5)
        for (int x = 2; x < W; x += 7) {
            hits hs = {0};
            sr_probe pr = {x, y, on_hit, &hs};
            sr_draw_desc dp = d;
            dp.probe = &pr;
            sr_framebuffer_clear(one, sr_v3(0, 0, 0));
            assert_int_equal(sr_draw(ctx, one, &scene, &dp, NULL), SR_OK);
            assert_memory_equal(ts_px(one, x, y), ts_px(full, x, y), 4);
            /* nothing else touched */
            assert_int_equal(ts_count_not(one, 0, 0, 0), ts_px(one, x, y)[0] || ts_px(one, x, y)[1] || ts_px(one, x, y)[2]);
            const sr_probe_hit *last = NULL;
            for (int i = 0; i < hs.n; i++)
                if (hs.hits[i].event == SR_PROBE_FRAGMENT && hs.hits[i].passed) last = &hs.hits[i];
            if (!last) {
                assert_int_equal(ts_count_not(one, 0, 0, 0), 0);
                continue;
            }
            probed++;
            assert_memory_equal(last->rgba, ts_px(full, x, y), 4);
            ts_assert_near(last->weight[0] + last->weight[1] + last->weight[2], 1, 1e-5);
            if (last->clipped) continue;
            if (mode == SR_SHADING_PHONG) {
                sr_shade_report rep;
                sr_shade_input in = {.position = last->position, .normal = last->normal};
                assert_int_equal(sr_shade_point(ctx, &scene, &d, &in, &rep), SR_OK);
                assert_true(rep.color.x == last->color.x && rep.color.y == last->color.y && rep.color.z == last->color.z);
                assert_int_equal(rep.light_count, 1);
                sr_vec3 sum = rep.base;
                sum = sr_vec3_add(sum, sr_vec3_add(rep.lights[0].ambient, sr_vec3_add(rep.lights[0].diffuse, rep.lights[0].specular)));
                ts_assert_near(sum.x, rep.color.x, 1e-6);
                assert_int_equal(sr_unorm8(fminf(fmaxf(rep.color.x, 0), 1)), ts_px(full, x, y)[0]);
            } else {
                for (int k = 0; k < 3; k++) {
                    float c0 = k == 0 ? last->vertex_color[0].x : k == 1 ? last->vertex_color[0].y : last->vertex_color[0].z;
                    float c1 = k == 0 ? last->vertex_color[1].x : k == 1 ? last->vertex_color[1].y : last->vertex_color[1].z;
                    float c2 = k == 0 ? last->vertex_color[2].x : k == 1 ? last->vertex_color[2].y : last->vertex_color[2].z;
                    float got = k == 0 ? last->color.x : k == 1 ? last->color.y : last->color.z;
                    ts_assert_near(got, last->weight[0] * c0 + last->weight[1] * c1 + last->weight[2] * c2, 1e-5);
                }
            }
        }
    assert_true(probed > 20);
    sr_framebuffer_destroy(full);
    sr_framebuffer_destroy(one);
    sr_context_destroy(ctx);
}

static void test_probe_phong(void **state) { (void)state; check_mode(SR_SHADING_PHONG); }

/* Gouraud: the vertex colours the probe reports are the lighting equation at
 * the vertices, term by term (sr_shade_point at eye position + normal). */
static void test_probe_gouraud(void **state)
{
    (void)state;
    check_mode(SR_SHADING_GOURAUD);
    sr_context *ctx = ts_context();
    sr_mesh m = grid();
    sr_scene scene = {.projection = sr_mat4_perspective(0.9f, (float)W / H, 0.5f, 10), .lights = &light, .light_count = 1};
    sr_draw_desc d = {.mesh = &m, .material = &mat};
    sr_framebuffer *fb = ts_fb(ctx, W, H);
    hits hs = {0};
    sr_probe pr = {W / 2, H / 2, on_hit, &hs};
    d.probe = &pr;
    assert_int_equal(sr_draw(ctx, fb, &scene, &d, NULL), SR_OK);
    assert_true(hs.n >= 1);
    for (int v = 0; v < 3; v++) {
        sr_shade_report rep;
        sr_shade_input in = {.position = hs.hits[0].eye_position[v], .normal = hs.hits[0].eye_normal[v]};
        assert_int_equal(sr_shade_point(ctx, &scene, &d, &in, &rep), SR_OK);
        assert_true(rep.color.x == hs.hits[0].vertex_color[v].x);
        assert_true(rep.color.z == hs.hits[0].vertex_color[v].z);
    }
    sr_framebuffer_destroy(fb);
    sr_context_destroy(ctx);
}

/* A back-facing triangle over the pixel is reported as culled. */
static void test_probe_culled(void **state)
{
    (void)state;
    sr_context *ctx = ts_context();
    sr_framebuffer *fb = ts_fb(ctx, 16, 16);
    /* clockwise as seen: a back face */
    sr_vec3 p[3] = {ts_ndc(2, 2, 0.5f, 16, 16), ts_ndc(14, 2, 0.5f, 16, 16), ts_ndc(14, 14, 0.5f, 16, 16)};
    sr_vec3 n[3] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    uint32_t id[3] = {0, 1, 2};
    sr_mesh m = ts_mesh(3, p, n, NULL, 1, id);
    sr_scene scene = {0};
    hits hs = {0};
    sr_probe pr = {10, 5, on_hit, &hs};
    sr_stats st;
    assert_int_equal(sr_draw(ctx, fb, &scene, &(sr_draw_desc){.mesh = &m, .probe = &pr}, &st), SR_OK);
    assert_int_equal(st.triangles_culled, 1);
    assert_int_equal(hs.n, 1);
    assert_int_equal(hs.hits[0].event, SR_PROBE_CULLED);
    assert_int_equal(hs.hits[0].triangle, 0);
    hs.n = 0;
    pr.x = 3;
    pr.y = 12; /* outside the triangle */
    assert_int_equal(sr_draw(ctx, fb, &scene, &(sr_draw_desc){.mesh = &m, .probe = &pr}, &st), SR_OK);
    assert_int_equal(hs.n, 0);
    sr_framebuffer_destroy(fb);
    sr_context_destroy(ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_probe_phong),
        cmocka_unit_test(test_probe_gouraud),
        cmocka_unit_test(test_probe_culled),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
