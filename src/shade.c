/* shade.c: the lighting equation at one point.
 *
 *   c = e_m + a_m a_scene + SUM_i att_i spot_i (a_m a_i + diffuse_i + specular_i)
 *
 * (GL 2.1 section 2.14.1), with diffuse_i and specular_i from the material's
 * lighting model, or, when the material names none, from the built-in GL
 * terms written out here (Blinn-Phong with the normalised half vector):
 *   diffuse  = d_m d_i max(N.L, 0)
 *   specular = s_m s_i [N.L > 0] max(N.H, 0)^shininess,  H = normalize(L + V)
 * The same function serves flat (per face), Gouraud (per vertex) and Phong
 * (per pixel) shading, so the three modes differ only in where it runs.
 */
#include <string.h>
#include "draw_setup.h"
#include "vertex.h"

/* x^e for the specular exponent. Integer exponents (the common case) use
 * repeated squaring: faster than powf and the same bits on every libm.
 * Base <= 0 gives 0, including 0^0 (Mesa's convention: no highlight where
 * N.H <= 0, whatever the shininess). Tiny results flush to 0 (no denormals). */
float sr__pow_spec(float base, float exponent, int pow_int)
{
    if (!(base > 0.0f)) return 0.0f;
    float r;
    if (pow_int >= 0) {
        r = 1.0f;
        float b = base;
        for (int e = pow_int; e > 0; e >>= 1) {
            if (e & 1) r *= b;
            b *= b;
            if (b < 1e-30f) b = 0.0f;
        }
    } else {
        r = powf(base, exponent);
    }
    return r < 1e-30f ? 0.0f : r;
}

static sr_light_terms gl_terms(const sr__shader *sh, const sr__light *l, const sr_light_sample *s, sr_vec3 N, sr_vec3 V)
{
    sr_light_terms t = {{0, 0, 0}, {0, 0, 0}};
    float ndl = s->n_dot_l;
    if (!(ndl > 0.0f)) return t; /* f_i = 0: no diffuse, no specular */
    t.diffuse = sr_vec3_scale(sr_vec3_mul(sh->material->diffuse, l->diffuse), ndl);
    if (l->specular_on) {
        sr_vec3 h;
        if (l->kind == SR_LIGHT_DIRECTIONAL && !sh->local_viewer) {
            h = l->half_inf;
        } else {
            h = sr_vec3_add(s->L, V);
            /* L = -V gives h = 0: no highlight rather than NaN */
            if (!sr_vec3_try_normalize(&h)) return t;
        }
        float ndh = sr_vec3_dot(N, h);
        float sp = sr__pow_spec(ndh, sh->shininess, sh->pow_int);
        t.specular = sr_vec3_scale(sr_vec3_mul(sh->material->specular, l->specular), sp);
    }
    return t;
}

static bool finite_nonneg3(sr_vec3 v) { return v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f && sr_vec3_isfinite(v); }

sr_vec3 sr__shade(const sr__shader *sh, sr_vec3 P, sr_vec3 N, sr_vec3 T, sr_vec3 B, sr_vec2 uv, sr__counters *c,
                  sr__shade_trace *trace)
{
    sr_vec3 col = sh->base;
    sr_vec3 V = sr_v3(0, 0, 1);
    if (sh->local_viewer) {
        V = sr_vec3_neg(P);
        /* the eye itself: fall back to the infinite viewer (REFERENCE G3) */
        if (!sr_vec3_try_normalize(&V)) V = sr_v3(0, 0, 1);
    }
    sr_surface surf;
    if (sh->model) {
        surf.P = P;
        surf.N = N;
        surf.V = V;
        surf.T = T;
        surf.B = B;
        surf.uv = uv;
        surf.n_dot_v = sr_vec3_dot(N, V);
        surf.material = sh->material;
        surf.params = sh->params;
    }
    if (trace) trace->base = col;
    for (int i = 0; i < sh->light_count; i++) {
        const sr__light *l = &sh->lights[i];
        sr_light_sample s;
        bool lit = sr__light_sample(l, P, &s, c);
        sr_light_terms t = {{0, 0, 0}, {0, 0, 0}};
        if (lit && l->eval) {
            c->light_evals[l->kind]++;
            /* counted where the term is asked for, the same for every
             * model (each gates it on n.l > 0 itself) */
            if (l->specular_on) c->specular_evals++;
            s.n_dot_l = sr_vec3_dot(N, s.L);
            if (sh->model) {
                surf.specular = l->specular_on;
                t = sh->model->eval(&surf, &s);
                /* A user model is trusted with nothing: a NaN or negative term
                 * must never reach a pixel. */
                if (!finite_nonneg3(t.diffuse)) t.diffuse = sr_v3(0, 0, 0);
                if (!finite_nonneg3(t.specular)) t.specular = sr_v3(0, 0, 0);
            } else {
                t = gl_terms(sh, l, &s, N, V);
            }
        } else if (trace) {
            s.n_dot_l = sr_vec3_dot(N, s.L); /* for the report only */
        }
        float k = s.attenuation * s.spot;
        sr_vec3 amb = sr_vec3_scale(l->ambient_term, k);
        sr_vec3 dif = sr_vec3_scale(t.diffuse, k);
        sr_vec3 spe = sr_vec3_scale(t.specular, k);
        col = sr_vec3_add(col, sr_vec3_add(amb, sr_vec3_add(dif, spe)));
        if (trace && i < trace->light_count) {
            sr__light_trace *lt = &trace->lights[i];
            lt->distance = s.distance;
            lt->attenuation = s.attenuation;
            lt->spot = s.spot;
            lt->n_dot_l = s.n_dot_l;
            lt->ambient = amb;
            lt->diffuse = dif;
            lt->specular = spe;
        }
    }
    return col;
}

sr_result sr_shade_point(sr_context *ctx, const sr_scene *scene, const sr_draw_desc *draw, const sr_shade_input *in,
                         sr_shade_report *out)
{
    if (!ctx) return SR_ERR_NULL;
    if (!in || !out) return sr__error(ctx, SR_ERR_NULL, "sr_shade_point: in and out must not be NULL");
    sr__draw_setup *s = sr__malloc(ctx, sizeof *s);
    sr__light_trace *lt = sr__calloc(ctx, SR_MAX_LIGHTS, sizeof *lt);
    if (!s || !lt) {
        sr__free(ctx, s);
        sr__free(ctx, lt);
        return sr__error(ctx, SR_ERR_NOMEM, "sr_shade_point: out of memory");
    }
    sr_result r = sr__draw_resolve(ctx, scene, draw, s);
    if (r == SR_OK) {
        sr__counters c;
        memset(&c, 0, sizeof c);
        memset(out, 0, sizeof *out);
        sr__shade_trace tr = {.light_count = s->shader.light_count, .lights = lt};
        sr_vec3 t = in->tangent, b = in->bitangent;
        if (t.x == 0.0f && t.y == 0.0f && t.z == 0.0f) {
            /* the pipeline's own fallback frame when a mesh has no tangents */
            t = sr__tangent_from_normal(in->normal);
            b = sr_vec3_cross(in->normal, t);
        }
        out->color = sr__shade(&s->shader, in->position, in->normal, t, b, in->uv, &c, &tr);
        out->base = tr.base;
        out->light_count = s->shader.light_count;
        for (int i = 0; i < out->light_count; i++) {
            sr_light_report *o = &out->lights[i];
            o->light = s->light_index[i];
            o->distance = lt[i].distance;
            o->attenuation = lt[i].attenuation;
            o->spot = lt[i].spot;
            o->n_dot_l = lt[i].n_dot_l;
            o->ambient = lt[i].ambient;
            o->diffuse = lt[i].diffuse;
            o->specular = lt[i].specular;
        }
    }
    sr__free(ctx, lt);
    sr__free(ctx, s);
    return r;
}
