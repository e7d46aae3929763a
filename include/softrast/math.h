/* softrast/math.h: vectors, matrices and the conventions of the whole library.
 *
 * CONVENTIONS (every module follows them)
 *   Handedness   right-handed object, world and eye spaces. In eye space the
 *                camera sits at the origin and looks down -Z, +Y is up, +X
 *                is right.
 *   Vectors      column vectors: a point p is transformed as M * p, and
 *                transforms compose right to left (P * V * M * p).
 *   Memory       sr_mat4/sr_mat3 are column-major: element (row r, column c)
 *                is m[c * N + r], the layout OpenGL uses. m[12..14] of a
 *                sr_mat4 hold the translation.
 *   Angles       radians everywhere in this header (scene lights take their
 *                spot cut-off in degrees, as OpenGL does; see scene.h).
 *   Clip space   after projection, the visible volume is -w <= x,y <= w and
 *                0 <= z <= w. NDC depth is z/w in [0, 1] and REVERSED: the
 *                near plane maps to 1, the far plane to 0. Reversed float
 *                depth keeps a near-uniform relative precision (Reed 2015),
 *                see docs/architecture.md. sr_mat4_perspective and
 *                sr_mat4_ortho build matrices with this convention.
 *   Window       pixel (0,0) is the TOP-LEFT pixel, x grows right, y grows
 *                down. Pixel (x,y) covers [x, x+1) x [y, y+1) and is sampled
 *                at its centre (x + 0.5, y + 0.5). NDC y = +1 is the top row.
 *   Winding      front faces are counter-clockwise as seen by the viewer (the
 *                OpenGL default), i.e. counter-clockwise in NDC with y up.
 *   Precision    float everywhere; the library is built with
 *                -ffp-contract=off, so these inline functions give the same
 *                bits in every translation unit and at every -O level.
 */
#ifndef SOFTRAST_MATH_H
#define SOFTRAST_MATH_H

#include <math.h>
#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SR_PI 3.14159265358979323846f

typedef struct sr_vec2 { float x, y; } sr_vec2;
typedef struct sr_vec3 { float x, y, z; } sr_vec3;
typedef struct sr_vec4 { float x, y, z, w; } sr_vec4;
/* Column-major 3x3: element (r, c) is m[c * 3 + r]. */
typedef struct sr_mat3 { float m[9]; } sr_mat3;
/* Column-major 4x4: element (r, c) is m[c * 4 + r]. */
typedef struct sr_mat4 { float m[16]; } sr_mat4;

/* ---- constructors ---- */
static inline sr_vec2 sr_v2(float x, float y) { sr_vec2 r = {x, y}; return r; }
static inline sr_vec3 sr_v3(float x, float y, float z) { sr_vec3 r = {x, y, z}; return r; }
static inline sr_vec4 sr_v4(float x, float y, float z, float w) { sr_vec4 r = {x, y, z, w}; return r; }
static inline sr_vec4 sr_v4_from3(sr_vec3 v, float w) { sr_vec4 r = {v.x, v.y, v.z, w}; return r; }
static inline sr_vec3 sr_v3_from4(sr_vec4 v) { sr_vec3 r = {v.x, v.y, v.z}; return r; }

/* ---- sr_vec2 ---- */
static inline sr_vec2 sr_vec2_add(sr_vec2 a, sr_vec2 b) { return sr_v2(a.x + b.x, a.y + b.y); }
static inline sr_vec2 sr_vec2_sub(sr_vec2 a, sr_vec2 b) { return sr_v2(a.x - b.x, a.y - b.y); }
static inline sr_vec2 sr_vec2_scale(sr_vec2 a, float s) { return sr_v2(a.x * s, a.y * s); }
static inline float sr_vec2_dot(sr_vec2 a, sr_vec2 b) { return a.x * b.x + a.y * b.y; }
static inline float sr_vec2_length(sr_vec2 a) { return sqrtf(sr_vec2_dot(a, a)); }

/* ---- sr_vec3 ---- */
static inline sr_vec3 sr_vec3_add(sr_vec3 a, sr_vec3 b) { return sr_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline sr_vec3 sr_vec3_sub(sr_vec3 a, sr_vec3 b) { return sr_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline sr_vec3 sr_vec3_mul(sr_vec3 a, sr_vec3 b) { return sr_v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline sr_vec3 sr_vec3_scale(sr_vec3 a, float s) { return sr_v3(a.x * s, a.y * s, a.z * s); }
static inline sr_vec3 sr_vec3_neg(sr_vec3 a) { return sr_v3(-a.x, -a.y, -a.z); }
static inline float sr_vec3_dot(sr_vec3 a, sr_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline sr_vec3 sr_vec3_cross(sr_vec3 a, sr_vec3 b)
{
    return sr_v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline float sr_vec3_length(sr_vec3 a) { return sqrtf(sr_vec3_dot(a, a)); }
static inline sr_vec3 sr_vec3_lerp(sr_vec3 a, sr_vec3 b, float t)
{
    return sr_v3(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t);
}
/* Unit vector of a; the zero vector (or NaN) when |a|^2 is not above 1e-30,
 * so callers never divide by zero. Uses 1/sqrtf, never an rsqrt estimate. */
static inline sr_vec3 sr_vec3_normalize(sr_vec3 a)
{
    float d = sr_vec3_dot(a, a);
    if (!(d > 1e-30f)) return sr_v3(0.0f, 0.0f, 0.0f);
    return sr_vec3_scale(a, 1.0f / sqrtf(d));
}
/* Normalizes *a in place; returns false (and leaves *a unchanged) when it is
 * too short or not finite. */
static inline bool sr_vec3_try_normalize(sr_vec3 *a)
{
    float d = sr_vec3_dot(*a, *a);
    if (!(d > 1e-30f) || !(d < 1e30f)) return false;
    *a = sr_vec3_scale(*a, 1.0f / sqrtf(d));
    return true;
}
/* Reflection of the direction l (pointing away from the surface) about the
 * unit normal n: r = 2 (n.l) n - l. */
static inline sr_vec3 sr_vec3_reflect(sr_vec3 l, sr_vec3 n)
{
    return sr_vec3_sub(sr_vec3_scale(n, 2.0f * sr_vec3_dot(n, l)), l);
}
static inline bool sr_vec3_isfinite(sr_vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

/* ---- sr_vec4 ---- */
static inline sr_vec4 sr_vec4_add(sr_vec4 a, sr_vec4 b) { return sr_v4(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w); }
static inline sr_vec4 sr_vec4_sub(sr_vec4 a, sr_vec4 b) { return sr_v4(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w); }
static inline sr_vec4 sr_vec4_scale(sr_vec4 a, float s) { return sr_v4(a.x * s, a.y * s, a.z * s, a.w * s); }
static inline float sr_vec4_dot(sr_vec4 a, sr_vec4 b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
static inline sr_vec4 sr_vec4_lerp(sr_vec4 a, sr_vec4 b, float t)
{
    return sr_v4(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t, a.w + (b.w - a.w) * t);
}

/* ---- sr_mat4 ---- */
static inline float sr_mat4_at(const sr_mat4 *a, int row, int col) { return a->m[col * 4 + row]; }
static inline sr_mat4 sr_mat4_identity(void)
{
    sr_mat4 r = {{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    return r;
}
static inline sr_mat4 sr_mat4_mul(sr_mat4 a, sr_mat4 b)
{
    sr_mat4 r;
    for (int c = 0; c < 4; c++)
        for (int rr = 0; rr < 4; rr++)
            r.m[c * 4 + rr] = a.m[0 * 4 + rr] * b.m[c * 4 + 0] + a.m[1 * 4 + rr] * b.m[c * 4 + 1] +
                              a.m[2 * 4 + rr] * b.m[c * 4 + 2] + a.m[3 * 4 + rr] * b.m[c * 4 + 3];
    return r;
}
static inline sr_vec4 sr_mat4_mul_vec4(sr_mat4 a, sr_vec4 v)
{
    return sr_v4(a.m[0] * v.x + a.m[4] * v.y + a.m[8] * v.z + a.m[12] * v.w,
                 a.m[1] * v.x + a.m[5] * v.y + a.m[9] * v.z + a.m[13] * v.w,
                 a.m[2] * v.x + a.m[6] * v.y + a.m[10] * v.z + a.m[14] * v.w,
                 a.m[3] * v.x + a.m[7] * v.y + a.m[11] * v.z + a.m[15] * v.w);
}
/* M * (p, 1) without the w row: for affine matrices. */
static inline sr_vec3 sr_mat4_mul_point(sr_mat4 a, sr_vec3 p)
{
    return sr_v3(a.m[0] * p.x + a.m[4] * p.y + a.m[8] * p.z + a.m[12],
                 a.m[1] * p.x + a.m[5] * p.y + a.m[9] * p.z + a.m[13],
                 a.m[2] * p.x + a.m[6] * p.y + a.m[10] * p.z + a.m[14]);
}
/* M * (d, 0): directions ignore the translation. */
static inline sr_vec3 sr_mat4_mul_dir(sr_mat4 a, sr_vec3 d)
{
    return sr_v3(a.m[0] * d.x + a.m[4] * d.y + a.m[8] * d.z,
                 a.m[1] * d.x + a.m[5] * d.y + a.m[9] * d.z,
                 a.m[2] * d.x + a.m[6] * d.y + a.m[10] * d.z);
}

sr_mat4 sr_mat4_transpose(sr_mat4 a);
sr_mat4 sr_mat4_translate(sr_vec3 t);
sr_mat4 sr_mat4_scale(sr_vec3 s);
/* Rotation by angle radians about axis (normalized here; a zero axis gives
 * the identity). Positive angles turn counter-clockwise looking down the axis
 * towards the origin (right-hand rule). */
sr_mat4 sr_mat4_rotate(sr_vec3 axis, float angle);
sr_mat4 sr_mat4_rotate_x(float angle);
sr_mat4 sr_mat4_rotate_y(float angle);
sr_mat4 sr_mat4_rotate_z(float angle);
/* View matrix of a camera at eye looking at target with the given up vector
 * (gluLookAt). Degenerate input (eye == target, up parallel to the view
 * direction) picks a perpendicular up so the result stays a rotation. */
sr_mat4 sr_mat4_look_at(sr_vec3 eye, sr_vec3 target, sr_vec3 up);
/* Perspective projection, vertical field of view fovy (radians), aspect =
 * width/height, near and far distances (0 < near < far). Reversed depth:
 * z/w = 1 at near, 0 at far (see CONVENTIONS). */
sr_mat4 sr_mat4_perspective(float fovy, float aspect, float near, float far);
/* Off-axis perspective (glFrustum planes at the near distance), reversed depth. */
sr_mat4 sr_mat4_frustum(float left, float right, float bottom, float top, float near, float far);
/* Orthographic projection (glOrtho planes), reversed depth: z/w = 1 at near. */
sr_mat4 sr_mat4_ortho(float left, float right, float bottom, float top, float near, float far);
/* Determinant. */
float sr_mat4_determinant(sr_mat4 a);
/* Inverse; returns false and writes the identity when a is singular (|det|
 * below 1e-30 relative to its scale) or not finite. */
bool sr_mat4_inverse(sr_mat4 a, sr_mat4 *out);
/* True when every element is finite. */
bool sr_mat4_isfinite(sr_mat4 a);
/* True when all 16 elements are zero (the "unset" value of desc fields). */
bool sr_mat4_is_zero(sr_mat4 a);
/* Upper-left 3x3. */
sr_mat3 sr_mat4_upper3(sr_mat4 a);

/* ---- sr_mat3 ---- */
static inline sr_vec3 sr_mat3_mul_vec3(sr_mat3 a, sr_vec3 v)
{
    return sr_v3(a.m[0] * v.x + a.m[3] * v.y + a.m[6] * v.z,
                 a.m[1] * v.x + a.m[4] * v.y + a.m[7] * v.z,
                 a.m[2] * v.x + a.m[5] * v.y + a.m[8] * v.z);
}
sr_mat3 sr_mat3_identity(void);
sr_mat3 sr_mat3_mul(sr_mat3 a, sr_mat3 b);
sr_mat3 sr_mat3_transpose(sr_mat3 a);
float sr_mat3_determinant(sr_mat3 a);
bool sr_mat3_inverse(sr_mat3 a, sr_mat3 *out);
/* The normal matrix of a model-view matrix: the inverse transpose of its
 * upper-left 3x3 (GL 2.1 section 2.11.3), so normals stay perpendicular to
 * transformed tangents under non-uniform scale and shear. A singular 3x3
 * yields its cofactor matrix (the inverse transpose up to the factor det,
 * still direction-correct where defined) and false. */
bool sr_mat4_normal_matrix(sr_mat4 modelview, sr_mat3 *out);

#ifdef __cplusplus
}
#endif
#endif
