/* internal.h: what the library's files share and callers never see:
 * the context layout, allocation through the context, error reporting. */
#ifndef SOFTRAST_INTERNAL_H
#define SOFTRAST_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#include "softrast.h"

#if defined(__GNUC__) || defined(__clang__)
#define SR__PRINTF(f, a) __attribute__((format(printf, f, a)))
#define SR__INLINE static inline __attribute__((always_inline))
#define SR__NOINLINE __attribute__((noinline))
#else
#define SR__NOINLINE
#define SR__PRINTF(f, a)
#define SR__INLINE static inline
#endif

#define SR__ERRMSG_SIZE 512
#define SR__SCRATCH_SLOTS 6

struct sr_threadpool;

struct sr_context {
    sr_alloc_fn alloc;
    void *alloc_user;
    int threads;
    struct sr_threadpool *pool;   /* created on first multi-threaded draw */
    void *scratch[SR__SCRATCH_SLOTS]; /* per-draw working memory, reused */
    size_t scratch_size[SR__SCRATCH_SLOTS];
    char errmsg[SR__ERRMSG_SIZE];
};

/* Allocation through the context's hook. sizes of 0 allocate 1 byte so a
 * NULL return always means failure. */
void *sr__malloc(sr_context *ctx, size_t size);
/* count * size with overflow check; zero-filled. */
void *sr__calloc(sr_context *ctx, size_t count, size_t size);
void *sr__realloc(sr_context *ctx, void *ptr, size_t size);
void sr__free(sr_context *ctx, void *ptr);
/* Working memory of at least size bytes in slot (kept between draws so a
 * frame loop does not allocate); NULL on failure. */
void *sr__scratch(sr_context *ctx, int slot, size_t size);
/* a * b into *out; false on overflow. */
static inline int sr__mul_size(size_t a, size_t b, size_t *out)
{
    if (a != 0 && b > SIZE_MAX / a) return 0;
    *out = a * b;
    return 1;
}

/* Records a formatted message in ctx (may be NULL) and returns code, so
 * callers write `return sr__error(ctx, SR_ERR_X, "...", ...)`. */
sr_result sr__error(sr_context *ctx, sr_result code, const char *fmt, ...) SR__PRINTF(3, 4);

/* Float clamps that map NaN to lo (fmaxf returns the non-NaN operand). */
static inline float sr__clampf(float x, float lo, float hi) { return fminf(fmaxf(x, lo), hi); }
static inline float sr__sat(float x) { return fminf(fmaxf(x, 0.0f), 1.0f); }

#endif
