/* threads.c: the fixed worker pool behind tiled rasterisation.
 *
 * A job is "call fn(arg, i) for i in [0, count)"; workers (and the calling
 * thread) take indices from a shared counter. Which thread runs which index
 * never affects the image: each index is a screen tile that only one thread
 * touches, and each tile's work is fixed by the submission order.
 */
#include <pthread.h>
#include <stdatomic.h>
#include "internal.h"
#include "threads.h"

struct sr_threadpool {
    sr_context *ctx;
    int worker_count;
    pthread_t *workers;
    pthread_mutex_t lock;
    pthread_cond_t wake, done;
    unsigned generation;      /* bumped per job */
    int busy;                 /* workers still inside the current job */
    int quit;
    sr__job_fn fn;
    void *arg;
    int count;
    atomic_int next;
};

static void run_indices(struct sr_threadpool *p)
{
    for (;;) {
        int i = atomic_fetch_add(&p->next, 1);
        if (i >= p->count) break;
        p->fn(p->arg, i);
    }
}

static void *worker_main(void *arg)
{
    struct sr_threadpool *p = arg;
    unsigned seen = 0;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!p->quit && p->generation == seen) pthread_cond_wait(&p->wake, &p->lock);
        if (p->quit) break;
        seen = p->generation;
        pthread_mutex_unlock(&p->lock);
        run_indices(p);
        pthread_mutex_lock(&p->lock);
        if (--p->busy == 0) pthread_cond_signal(&p->done);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

void sr__threadpool_destroy(sr_context *ctx)
{
    struct sr_threadpool *p = ctx->pool;
    if (!p) return;
    pthread_mutex_lock(&p->lock);
    p->quit = 1;
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->lock);
    for (int i = 0; i < p->worker_count; i++) pthread_join(p->workers[i], NULL);
    pthread_cond_destroy(&p->wake);
    pthread_cond_destroy(&p->done);
    pthread_mutex_destroy(&p->lock);
    sr__free(ctx, p->workers);
    sr__free(ctx, p);
    ctx->pool = NULL;
}

static sr_result pool_create(sr_context *ctx)
{
    struct sr_threadpool *p = sr__calloc(ctx, 1, sizeof *p);
    if (!p) return SR_ERR_NOMEM;
    int want = ctx->threads - 1; /* the calling thread works too */
    p->workers = sr__calloc(ctx, (size_t)want, sizeof *p->workers);
    if (!p->workers) {
        sr__free(ctx, p);
        return SR_ERR_NOMEM;
    }
    p->ctx = ctx;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->wake, NULL);
    pthread_cond_init(&p->done, NULL);
    ctx->pool = p;
    for (int i = 0; i < want; i++) {
        if (pthread_create(&p->workers[i], NULL, worker_main, p) != 0) break;
        p->worker_count++;
    }
    /* Fewer workers than asked (a thread limit) still draws correctly. */
    return SR_OK;
}

sr_result sr__parallel_for(sr_context *ctx, int count, sr__job_fn fn, void *arg)
{
    if (ctx->threads <= 1 || count <= 1) {
        for (int i = 0; i < count; i++) fn(arg, i);
        return SR_OK;
    }
    if (!ctx->pool) {
        sr_result r = pool_create(ctx);
        if (r != SR_OK) {
            /* Out of memory for the pool: draw on this thread instead. */
            for (int i = 0; i < count; i++) fn(arg, i);
            return SR_OK;
        }
    }
    struct sr_threadpool *p = ctx->pool;
    pthread_mutex_lock(&p->lock);
    p->fn = fn;
    p->arg = arg;
    p->count = count;
    atomic_store(&p->next, 0);
    p->busy = p->worker_count;
    p->generation++;
    pthread_cond_broadcast(&p->wake);
    pthread_mutex_unlock(&p->lock);
    run_indices(p);
    pthread_mutex_lock(&p->lock);
    while (p->busy > 0) pthread_cond_wait(&p->done, &p->lock);
    pthread_mutex_unlock(&p->lock);
    return SR_OK;
}
