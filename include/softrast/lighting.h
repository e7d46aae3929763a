/* softrast/lighting.h: lighting models as callbacks.
 *
 * A lighting model is a const table: its name, what it needs from the
 * pipeline, its parameter defaults, and `eval`, which returns ONE light's
 * diffuse and specular contribution at ONE surface point. The pipeline calls
 * eval once per enabled light per lit point (per face for flat shading, per
 * vertex for Gouraud, per pixel for Phong), scales the result by the light's
 * attenuation and spot factor, and adds the ambient terms itself (scene.h).
 *
 * Convention (fixed once, see docs/lighting.md): eval returns radiance in
 * the fixed-function normalisation, k(l,v) = pi * f(l,v) times the light
 * colour, times pos(n.l). Lambert is then exactly GL's d_m * d_l * (n.l),
 * and a physically based BRDF f drops in as pi * f * (n.l).
 *
 * All vectors are eye space and unit length. eval must return finite,
 * non-negative terms for every unit input (including grazing and back-facing
 * directions and l = -v); the library's models document their guards.
 */
#ifndef SOFTRAST_LIGHTING_H
#define SOFTRAST_LIGHTING_H

#include <stdbool.h>
#include <stddef.h>
#include "math.h"
#include "scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a model reads; the per-draw plan uses these to decide which varyings
 * to interpolate and which work to skip. */
enum {
    SR_NEEDS_VIEW = 1u << 0,     /* surface V (direction to the viewer) */
    SR_NEEDS_HALF = 1u << 1,     /* uses the half vector (implies VIEW) */
    SR_NEEDS_TANGENT = 1u << 2,  /* surface T and B (tangent frame) */
    SR_NEEDS_UV = 1u << 3,       /* surface uv */
    SR_NEEDS_SPECULAR = 1u << 4, /* has a specular term scaled by material
                                    specular x light specular: when either is
                                    zero for a light, the pipeline sets
                                    surface.specular = false for it */
    SR_NEEDS_DIFFUSE = 1u << 5   /* has a diffuse term scaled by material
                                    diffuse x light diffuse */
};

/* The point being lit. */
typedef struct sr_surface {
    sr_vec3 P;                   /* eye-space position */
    sr_vec3 N;                   /* unit normal */
    sr_vec3 V;                   /* unit direction to the viewer */
    sr_vec3 T, B;                /* unit tangent and bitangent (only when the
                                    model needs SR_NEEDS_TANGENT) */
    sr_vec2 uv;                  /* only with SR_NEEDS_UV */
    float n_dot_v;               /* dot(N, V), unclamped */
    const sr_material *material;
    const void *params;          /* the material's model_params, or the
                                    model's default_params */
    bool specular;               /* false: skip the specular term (the plan
                                    found it zero); return specular = 0 */
} sr_surface;

/* One light at that point, prepared by the pipeline. */
typedef struct sr_light_sample {
    sr_vec3 L;                   /* unit direction from the point to the light;
                                    zero when the point is on the light */
    float n_dot_l;               /* dot(N, L), unclamped */
    float distance;              /* to the light; INFINITY for directional */
    float attenuation;           /* applied by the pipeline, for information */
    float spot;                  /* applied by the pipeline, for information */
    sr_vec3 ambient, diffuse, specular; /* the light's colours */
} sr_light_sample;

typedef struct sr_light_terms {
    sr_vec3 diffuse;
    sr_vec3 specular;
} sr_light_terms;

typedef sr_light_terms (*sr_lighting_eval_fn)(const sr_surface *s, const sr_light_sample *l);

/* A named float parameter of a model's params struct (for scene files, the
 * command-line tool and docs). */
typedef struct sr_lighting_param {
    const char *name;
    size_t offset;               /* of the first float in the params struct */
    int components;              /* 1 (scalar) or 3 (colour/vector) */
    float min, max;              /* allowed range of each component */
    const char *doc;
} sr_lighting_param;

typedef struct sr_lighting_model {
    const char *name;            /* short identifier, e.g. "blinn-phong" */
    const char *description;     /* one line */
    unsigned needs;              /* SR_NEEDS_* */
    const void *default_params;  /* NULL when the model has no parameters */
    size_t params_size;
    const sr_lighting_param *params;
    int param_count;
    sr_lighting_eval_fn eval;
} sr_lighting_model;

#ifdef __cplusplus
}
#endif
#endif
