/* framebuffer.c: colour (RGBA8, optional linear float RGB) and depth
 * targets; creation with overflow-checked sizes, clearing, and the one
 * float -> 8-bit conversion of the library. */
#include <string.h>
#include "internal.h"

uint8_t sr_unorm8(float c) { return sr__unorm8(c); }

sr_result sr_framebuffer_create(sr_context *ctx, const sr_framebuffer_desc *desc, sr_framebuffer **out)
{
    if (!ctx) return SR_ERR_NULL;
    if (!desc || !out) return sr__error(ctx, SR_ERR_NULL, "sr_framebuffer_create: desc and out must not be NULL");
    *out = NULL;
    if (desc->width < 1 || desc->height < 1 || desc->width > SR_MAX_FRAMEBUFFER_SIZE ||
        desc->height > SR_MAX_FRAMEBUFFER_SIZE)
        return sr__error(ctx, SR_ERR_SIZE, "sr_framebuffer_create: size %dx%d outside 1..%d", desc->width,
                         desc->height, SR_MAX_FRAMEBUFFER_SIZE);
    size_t pixels, rgba_bytes, float_bytes, depth_bytes;
    if (!sr__mul_size((size_t)desc->width, (size_t)desc->height, &pixels) ||
        !sr__mul_size(pixels, 4, &rgba_bytes) || !sr__mul_size(pixels, 3 * sizeof(float), &float_bytes) ||
        !sr__mul_size(pixels, sizeof(float), &depth_bytes))
        return sr__error(ctx, SR_ERR_OVERFLOW, "sr_framebuffer_create: %dx%d overflows the address space",
                         desc->width, desc->height);
    sr_framebuffer *fb = sr__calloc(ctx, 1, sizeof *fb);
    if (!fb) return sr__error(ctx, SR_ERR_NOMEM, "sr_framebuffer_create: out of memory");
    fb->ctx = ctx;
    fb->width = desc->width;
    fb->height = desc->height;
    fb->rgba8 = sr__malloc(ctx, rgba_bytes);
    fb->depth = sr__malloc(ctx, depth_bytes);
    if (desc->float_color) fb->color = sr__malloc(ctx, float_bytes);
    if (!fb->rgba8 || !fb->depth || (desc->float_color && !fb->color)) {
        sr_framebuffer_destroy(fb);
        return sr__error(ctx, SR_ERR_NOMEM, "sr_framebuffer_create: out of memory for %dx%d", desc->width,
                         desc->height);
    }
    sr_framebuffer_clear(fb, sr_v3(0, 0, 0));
    *out = fb;
    return SR_OK;
}

void sr_framebuffer_destroy(sr_framebuffer *fb)
{
    if (!fb) return;
    sr_context *ctx = fb->ctx;
    sr__free(ctx, fb->rgba8);
    sr__free(ctx, fb->color);
    sr__free(ctx, fb->depth);
    sr__free(ctx, fb);
}

void sr_framebuffer_clear(sr_framebuffer *fb, sr_vec3 color)
{
    if (!fb) return;
    float r = sr__sat(color.x), g = sr__sat(color.y), b = sr__sat(color.z);
    size_t n = (size_t)fb->width * (size_t)fb->height;
    uint8_t px[4] = {sr__unorm8(r), sr__unorm8(g), sr__unorm8(b), 255};
    /* one row by hand, the rest by memcpy (the library's fastest copy);
     * a white clear is a plain memset */
    size_t row = (size_t)fb->width * 4;
    if (px[0] == px[1] && px[1] == px[2] && px[2] == 255) {
        memset(fb->rgba8, 255, n * 4);
    } else {
        for (size_t i = 0; i < (size_t)fb->width; i++) memcpy(fb->rgba8 + 4 * i, px, 4);
        for (int y = 1; y < fb->height; y++) memcpy(fb->rgba8 + (size_t)y * row, fb->rgba8, row);
    }
    /* 0.0f is all-zero bits: the far plane of reversed depth */
    memset(fb->depth, 0, n * sizeof(float));
    if (fb->color)
        for (size_t i = 0; i < n; i++) {
            fb->color[3 * i] = r;
            fb->color[3 * i + 1] = g;
            fb->color[3 * i + 2] = b;
        }
}
