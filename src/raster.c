/* raster.c: coverage, fragment interpolation, depth test and output.
 *
 * In:  an sr__tri from setup.c and a pixel rectangle (a tile, or the whole
 *      framebuffer when drawing on one thread).
 * Out: pixels written to the framebuffer, counters.
 * Coverage is exact: the three integer edge functions are stepped by
 * constants along each row and a pixel is inside when all three are >= 0
 * (the top-left bias is already in the constants). Everything a pixel's
 * colour depends on is a pure function of (x, y) and the triangle: the
 * barycentrics come from the float planes of setup.c evaluated at the pixel
 * centre, never from an accumulated step, so the image does not depend on
 * the traversal order or the tiling (any thread count gives the same bytes).
 * Per pixel: depth first (nothing is shaded before it passes), then the
 * varyings (perspective-correct: one division for 1/w), then the colour.
 *
 * The loop is written once (raster_impl) and instantiated for each variant
 * with constant flags, so the compiler drops what a variant never does; the
 * general variant takes the same flags at run time.
 */
#include <string.h>
#include "pipeline.h"
#include "vertex.h"

enum {
    RF_CONSTANT = 1,    /* one colour for the triangle */
    RF_COLOR = 2,       /* interpolated RGB at var[off_color] */
    RF_PHONG = 4,       /* per-pixel lighting */
    RF_PERSPECTIVE = 8, /* perspective-correct varyings */
    RF_PROBE = 16       /* report to rs->probe (one pixel only) */
};

static inline float clamp01(float x) { return fminf(fmaxf(x, 0.0f), 1.0f); }

static inline void write_color(sr_framebuffer *fb, size_t idx, sr_vec3 c)
{
    float r = clamp01(c.x), g = clamp01(c.y), b = clamp01(c.z);
    uint8_t *p = fb->rgba8 + idx * 4;
    p[0] = sr_unorm8(r);
    p[1] = sr_unorm8(g);
    p[2] = sr_unorm8(b);
    p[3] = 255;
    if (fb->color) {
        float *f = fb->color + idx * 3;
        f[0] = r;
        f[1] = g;
        f[2] = b;
    }
}

/* Phong: renormalise the interpolated normal (unless the knob says not to),
 * fall back to the face normal when it vanishes (opposite vertex normals),
 * rebuild the tangent frame, light. */
static sr_vec3 shade_pixel(const sr__raster_state *rs, const sr__tri *tri, const float *var, sr__counters *c,
                           sr_vec3 *n_used, sr_vec3 *p_used)
{
    const sr_plan *pl = rs->plan;
    sr_vec3 n = sr_v3(var[pl->off_normal], var[pl->off_normal + 1], var[pl->off_normal + 2]);
    bool ok;
    if (rs->renormalize) {
        ok = sr_vec3_try_normalize(&n);
    } else {
        float d = sr_vec3_dot(n, n);
        ok = d > 1e-30f && d < 1e30f;
    }
    if (!ok) n = tri->face_normal;
    sr_vec3 P = sr_v3(0, 0, 0), T = sr_v3(0, 0, 0), B = sr_v3(0, 0, 0);
    sr_vec2 uv = sr_v2(0, 0);
    if (pl->off_position >= 0) P = sr_v3(var[pl->off_position], var[pl->off_position + 1], var[pl->off_position + 2]);
    if (pl->off_tangent >= 0) {
        sr_vec3 t = sr_v3(var[pl->off_tangent], var[pl->off_tangent + 1], var[pl->off_tangent + 2]);
        sr_vec3 nn = sr_vec3_normalize(n);
        T = sr__orthonormal_tangent(nn, t);
        B = sr_vec3_scale(sr_vec3_cross(nn, T), var[pl->off_tangent + 3] < 0.0f ? -1.0f : 1.0f);
    } else if (rs->shader->need_tangent) {
        T = sr__tangent_from_normal(n);
        B = sr_vec3_cross(n, T);
    }
    if (pl->off_uv >= 0) uv = sr_v2(var[pl->off_uv], var[pl->off_uv + 1]);
    if (n_used) *n_used = n;
    if (p_used) *p_used = P;
    return sr__shade(rs->shader, P, n, T, B, uv, c, NULL);
}

/* Fills what a probe report knows before shading: the triangle, its
 * vertices, the barycentrics and the depth test. setup.c may have swapped
 * vertices 1 and 2 to orient the triangle; the report maps the weights back
 * to the triangle's own vertex order (tri->vid). */
static void probe_begin(const sr__raster_state *rs, const sr__tri *tri, sr_probe_hit *h, float l1, float l2, float z,
                        float stored, bool pass)
{
    memset(h, 0, sizeof *h);
    h->event = SR_PROBE_FRAGMENT;
    h->triangle = tri->source;
    float a1 = tri->swapped ? l2 : l1, a2 = tri->swapped ? l1 : l2;
    h->lambda[0] = 1.0f - l1 - l2;
    h->lambda[1] = a1;
    h->lambda[2] = a2;
    h->weight[0] = h->lambda[0];
    h->weight[1] = a1;
    h->weight[2] = a2;
    h->clipped = tri->clipped;
    h->depth = z;
    h->stored_depth = stored;
    h->passed = pass;
    h->face_normal = tri->face_normal;
    const sr_plan *pl = rs->plan;
    for (int i = 0; i < 3; i++) {
        uint32_t v = tri->vid[i];
        h->eye_position[i] = rs->eye[v];
        /* the vertex stage's own expression, so the bits match */
        if (rs->mesh->normals)
            h->eye_normal[i] = sr_vec3_normalize(sr_mat3_mul_vec3(rs->normal_matrix, rs->mesh->normals[v]));
        if (pl->off_color >= 0) {
            const float *c = rs->verts[v].var + pl->off_color;
            h->vertex_color[i] = sr_v3(c[0], c[1], c[2]);
        }
    }
}

SR__INLINE void raster_impl(const sr__raster_state *rs, const sr__tri *tri, int rx0, int ry0, int rx1, int ry1,
                            sr__raster_counts *counts, const unsigned F)
{
    sr_framebuffer *fb = rs->fb;
    int x0 = tri->x0 > rx0 ? tri->x0 : rx0, x1 = tri->x1 < rx1 ? tri->x1 : rx1;
    int y0 = tri->y0 > ry0 ? tri->y0 : ry0, y1 = tri->y1 < ry1 ? tri->y1 : ry1;
    if (x0 > x1 || y0 > y1) return;
    const int nvar = (F & (RF_COLOR | RF_PHONG)) ? rs->nvar : 0;
    const sr_depth_func df = rs->depth_func;
    const bool dwrite = rs->depth_write;
    const int oc = rs->plan->off_color;
    uint64_t tested = 0, passed = 0;
    float var[SR__MAX_VARYINGS];
    for (int y = y0; y <= y1; y++) {
        int64_t e0 = tri->A[0] * x0 + tri->B[0] * y + tri->C[0];
        int64_t e1 = tri->A[1] * x0 + tri->B[1] * y + tri->C[1];
        int64_t e2 = tri->A[2] * x0 + tri->B[2] * y + tri->C[2];
        const float dy = ((float)y + 0.5f) - tri->oy;
        const float l1y = tri->l1y * dy, l2y = tri->l2y * dy;
        size_t row = (size_t)y * (size_t)fb->width;
        for (int x = x0; x <= x1; x++, e0 += tri->A[0], e1 += tri->A[1], e2 += tri->A[2]) {
            if ((e0 | e1 | e2) < 0) continue;
            const float dx = ((float)x + 0.5f) - tri->ox;
            const float l1 = tri->l1x * dx + l1y;
            const float l2 = tri->l2x * dx + l2y;
            const float z = tri->z0 + l1 * tri->dz1 + l2 * tri->dz2;
            size_t idx = row + (size_t)x;
            tested++;
            float stored = fb->depth[idx];
            /* reversed depth: nearer is larger */
            bool pass = df == SR_DEPTH_ALWAYS || (df == SR_DEPTH_LESS ? z > stored : z >= stored);
            sr_probe_hit hit;
            if (F & RF_PROBE) {
                probe_begin(rs, tri, &hit, l1, l2, z, stored, pass);
                if (!pass) rs->probe->hit(rs->probe->user, &hit);
            }
            if (!pass) continue;
            passed++;
            if (dwrite) fb->depth[idx] = z;
            sr_vec3 color;
            float b1 = l1, b2 = l2;
            if (F & RF_CONSTANT) {
                color = tri->flat_color;
            } else {
                if (F & RF_PERSPECTIVE) {
                    float p0 = (1.0f - l1 - l2) * tri->q0, p1 = l1 * tri->q1, p2 = l2 * tri->q2;
                    float r = 1.0f / (p0 + p1 + p2);
                    b1 = p1 * r;
                    b2 = p2 * r;
                }
                for (int k = 0; k < nvar; k++) var[k] = tri->v0[k] + b1 * tri->d1[k] + b2 * tri->d2[k];
                if (F & RF_COLOR) {
                    color = sr_v3(var[oc], var[oc + 1], var[oc + 2]);
                } else {
                    counts->pixels_lit++;
                    color = shade_pixel(rs, tri, var, &counts->shade, (F & RF_PROBE) ? &hit.normal : NULL,
                                        (F & RF_PROBE) ? &hit.position : NULL);
                }
            }
            write_color(fb, idx, color);
            if (F & RF_PROBE) {
                hit.weight[0] = 1.0f - b1 - b2;
                hit.weight[1] = tri->swapped ? b2 : b1;
                hit.weight[2] = tri->swapped ? b1 : b2;
                hit.color = color;
                memcpy(hit.rgba, fb->rgba8 + idx * 4, 4);
                rs->probe->hit(rs->probe->user, &hit);
            }
        }
    }
    counts->tested += tested;
    counts->passed += passed;
    counts->shaded += passed;
    counts->varyings += passed * (uint64_t)nvar;
}

static void raster_constant(const sr__raster_state *rs, const sr__tri *t, int a, int b, int c, int d,
                            sr__raster_counts *k)
{
    raster_impl(rs, t, a, b, c, d, k, RF_CONSTANT);
}
static void raster_color_affine(const sr__raster_state *rs, const sr__tri *t, int a, int b, int c, int d,
                                sr__raster_counts *k)
{
    raster_impl(rs, t, a, b, c, d, k, RF_COLOR);
}
static void raster_color_persp(const sr__raster_state *rs, const sr__tri *t, int a, int b, int c, int d,
                               sr__raster_counts *k)
{
    raster_impl(rs, t, a, b, c, d, k, RF_COLOR | RF_PERSPECTIVE);
}
static void raster_phong(const sr__raster_state *rs, const sr__tri *t, int a, int b, int c, int d,
                         sr__raster_counts *k)
{
    if (rs->perspective)
        raster_impl(rs, t, a, b, c, d, k, RF_PHONG | RF_PERSPECTIVE);
    else
        raster_impl(rs, t, a, b, c, d, k, RF_PHONG);
}

/* The general path: the same body, every decision taken per call. */
static SR__NOINLINE void raster_general(const sr__raster_state *rs, const sr__tri *t, int a, int b,
                                                     int c, int d, sr__raster_counts *k)
{
    unsigned f = rs->constant ? RF_CONSTANT : rs->plan->shading == SR_SHADING_PHONG ? RF_PHONG : RF_COLOR;
    if (rs->perspective) f |= RF_PERSPECTIVE;
    raster_impl(rs, t, a, b, c, d, k, f);
}

void sr__raster_triangle(const sr__raster_state *rs, const sr__tri *tri, int rx0, int ry0, int rx1, int ry1,
                         sr__raster_counts *counts)
{
    switch (rs->plan->variant) {
    case SR_VARIANT_CONSTANT: raster_constant(rs, tri, rx0, ry0, rx1, ry1, counts); break;
    case SR_VARIANT_COLOR_AFFINE: raster_color_affine(rs, tri, rx0, ry0, rx1, ry1, counts); break;
    case SR_VARIANT_COLOR_PERSPECTIVE: raster_color_persp(rs, tri, rx0, ry0, rx1, ry1, counts); break;
    case SR_VARIANT_PHONG: raster_phong(rs, tri, rx0, ry0, rx1, ry1, counts); break;
    default: raster_general(rs, tri, rx0, ry0, rx1, ry1, counts); break;
    }
}

/* The probe runs the variant's own arithmetic (the same raster_impl body,
 * with the same flags) on one pixel, plus the reports. */
void sr__raster_probe(const sr__raster_state *rs, const sr__tri *tri, sr__raster_counts *counts)
{
    int x = rs->probe->x, y = rs->probe->y;
    unsigned f = rs->constant ? RF_CONSTANT : rs->plan->shading == SR_SHADING_PHONG ? RF_PHONG : RF_COLOR;
    if (rs->perspective) f |= RF_PERSPECTIVE;
    switch (f) {
    case RF_CONSTANT: raster_impl(rs, tri, x, y, x, y, counts, RF_CONSTANT | RF_PROBE); break;
    case RF_CONSTANT | RF_PERSPECTIVE: raster_impl(rs, tri, x, y, x, y, counts, RF_CONSTANT | RF_PERSPECTIVE | RF_PROBE); break;
    case RF_COLOR: raster_impl(rs, tri, x, y, x, y, counts, RF_COLOR | RF_PROBE); break;
    case RF_COLOR | RF_PERSPECTIVE: raster_impl(rs, tri, x, y, x, y, counts, RF_COLOR | RF_PERSPECTIVE | RF_PROBE); break;
    case RF_PHONG: raster_impl(rs, tri, x, y, x, y, counts, RF_PHONG | RF_PROBE); break;
    default: raster_impl(rs, tri, x, y, x, y, counts, RF_PHONG | RF_PERSPECTIVE | RF_PROBE); break;
    }
}

bool sr__raster_covers(const sr__tri *tri, int x, int y)
{
    if (x < tri->x0 || x > tri->x1 || y < tri->y0 || y > tri->y1) return false;
    for (int e = 0; e < 3; e++)
        if (tri->A[e] * x + tri->B[e] * y + tri->C[e] < 0) return false;
    return true;
}
