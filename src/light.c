/* light.c: lights, from the scene's description to one light at one point.
 *
 * Per draw, sr__light_prepare moves each light into eye space and
 * precomputes what is constant (unit directions, cosines of the cone,
 * a_m * a_l, whether the model has anything to evaluate). Per lit point,
 * sr__light_sample gives the direction to the light, the distance, the
 * attenuation and the spot factor (GL 2.1 section 2.14.1), with the guards of
 * REFERENCE.md 1.8: no normalisation of a zero vector (point on the light),
 * all-zero attenuation coefficients mean no attenuation, cos(90 deg) clamped
 * to 0 so a 90-degree cone is exactly a half-space.
 */
#include <float.h>
#include "pipeline.h"

static bool is_zero3(sr_vec3 v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

void sr__light_prepare(const sr_light *in, const sr_mat4 *view, const sr_material *m,
                       bool model_has_specular, bool model_has_diffuse, bool local_viewer, sr__light *out)
{
    sr__light l = {0};
    l.kind = in->kind;
    bool world = in->space == SR_SPACE_WORLD;
    sr_vec3 dir = is_zero3(in->direction) ? sr_v3(0, 0, -1) : in->direction;
    if (world) dir = sr_mat4_mul_dir(*view, dir);
    dir = sr_vec3_normalize(dir);
    if (is_zero3(dir)) dir = sr_v3(0, 0, -1); /* a view matrix that kills it */
    l.position = world ? sr_mat4_mul_point(*view, in->position) : in->position;
    l.to_light = sr_vec3_neg(dir);
    l.spot_dir = dir;
    l.ambient_term = sr_vec3_mul(m->ambient, in->ambient);
    l.diffuse = in->diffuse;
    l.specular = in->specular;
    bool positional = in->kind != SR_LIGHT_DIRECTIONAL;
    /* att is identically 1 when off, when k = (0,0,0) (the documented
     * meaning) and when k = (1,0,0) (GL's default: 1/(1 + 0d + 0d^2) is 1
     * exactly for every finite d), so no arithmetic is spent on it. */
    bool k_zero = in->k0 == 0.0f && in->k1 == 0.0f && in->k2 == 0.0f;
    bool k_one = in->k0 == 1.0f && in->k1 == 0.0f && in->k2 == 0.0f;
    l.attenuation = positional && in->attenuation && !k_zero && !k_one;
    l.k0 = in->k0;
    l.k1 = in->k1;
    l.k2 = in->k2;
    if (in->kind == SR_LIGHT_SPOT && in->spot_cutoff != 180.0f) {
        l.cone = true;
        /* cosf(pi/2) is -4.4e-8 in float: clamp so 90 degrees is a half-space */
        l.cos_cutoff = fmaxf(cosf(in->spot_cutoff * (SR_PI / 180.0f)), 0.0f);
        if (in->spot_cutoff <= 0.0f) l.cos_cutoff = 1.0f;
        l.spot_exponent = in->spot_exponent;
        if (in->spot_inner > 0.0f && in->spot_inner < in->spot_cutoff) {
            l.smooth_edge = true;
            l.cos_inner = cosf(in->spot_inner * (SR_PI / 180.0f));
        }
    }
    bool diffuse_on = model_has_diffuse && !is_zero3(sr_vec3_mul(m->diffuse, in->diffuse));
    l.specular_on = model_has_specular && !is_zero3(sr_vec3_mul(m->specular, in->specular));
    l.eval = diffuse_on || l.specular_on;
    /* Infinite viewer and a directional light: h = normalize(L + (0,0,1))
     * is the same at every point (Mesa's _h_inf_norm). */
    if (!positional && !local_viewer) l.half_inf = sr_vec3_normalize(sr_vec3_add(l.to_light, sr_v3(0, 0, 1)));
    *out = l;
}

/* The general path (sr_draw_desc.force_general) skips nothing: the model is
 * called for every light at every point, with the specular term whenever the
 * model has one, and every positional light runs the attenuation formula
 * and the cone test. Where the plan would have skipped them they are run
 * with values that give the skipped result exactly (k = (1,0,0): att = 1;
 * a cone with cos_cutoff -2 and exponent 0: every cosine passes, spot = 1;
 * zero colours: zero terms), so the bytes equal the specialised path's and
 * the difference shows only in the counters. */
void sr__light_generalize(sr__light *l, bool model_has_specular)
{
    l->eval = true;
    l->specular_on = model_has_specular;
    if (l->kind == SR_LIGHT_DIRECTIONAL) return;
    if (!l->attenuation) {
        l->attenuation = true;
        l->k0 = 1.0f;
        l->k1 = 0.0f;
        l->k2 = 0.0f;
    }
    if (!l->cone) {
        l->cone = true;
        l->cos_cutoff = -2.0f; /* below any cosine, rounding included */
        l->spot_exponent = 0.0f;
        l->smooth_edge = false;
    }
}

bool sr__light_sample(const sr__light *l, sr_vec3 P, sr_light_sample *s, sr__counters *c)
{
    s->ambient = l->ambient_term;
    s->diffuse = l->diffuse;
    s->specular = l->specular;
    s->attenuation = 1.0f;
    s->spot = 1.0f;
    if (l->kind == SR_LIGHT_DIRECTIONAL) {
        s->L = l->to_light;
        s->distance = INFINITY;
        return true;
    }
    sr_vec3 vp = sr_vec3_sub(l->position, P);
    float d = sr_vec3_length(vp);
    s->distance = d;
    /* A point on the light has no direction to it (Mesa: d > 1e-6). */
    s->L = d > 1e-6f ? sr_vec3_scale(vp, 1.0f / d) : sr_v3(0, 0, 0);
    if (l->attenuation) {
        c->attenuation_evals++;
        float den = l->k0 + d * (l->k1 + d * l->k2);
        /* k0 = 0 at d = 0 would divide by zero: the limit is +inf, keep it
         * finite (FLT_MIN keeps 1/den representable... barely; cap at 1e30). */
        s->attenuation = den > 1e-30f ? 1.0f / den : 1e30f;
    }
    if (l->cone) {
        c->spot_tests++;
        /* the cone test on the unclamped cosine (Mesa t_vb_lighttmp.h):
         * with the clamp first, a 90-degree cone (cos_cutoff 0) would pass
         * points BEHIND the light (max(cos, 0) = 0 >= 0) and light them with
         * 0^0 = 1 at exponent 0; this way 90 degrees is exactly the closed
         * half-space in front of the light. The clamp then keeps powf's base
         * non-negative. */
        float sd = -sr_vec3_dot(s->L, l->spot_dir);
        if (!(sd >= l->cos_cutoff)) {
            s->spot = 0.0f;
            return false;
        }
        sd = sd > 0.0f ? sd : 0.0f;
        float f = l->spot_exponent == 0.0f ? 1.0f : powf(sd, l->spot_exponent);
        if (l->smooth_edge && sd < l->cos_inner) {
            float t = (sd - l->cos_cutoff) / (l->cos_inner - l->cos_cutoff);
            t = sr__sat(t);
            f *= t * t * (3.0f - 2.0f * t);
        }
        s->spot = f;
    }
    return true;
}
