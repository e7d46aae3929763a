/* accuracy_scene.h: the specular test scene of the accuracy suite and
 * benchmark (tests/test_accuracy.c, tests/bench/bench_accuracy.c), so the
 * numbers in docs/accuracy.md and the tests come from one definition. */
#ifndef SOFTRAST_TEST_ACCURACY_SCENE_H
#define SOFTRAST_TEST_ACCURACY_SCENE_H
#include "softrast.h"

/* A sphere of radius 1 tilted in front of a perspective camera, a white
 * point light above right and a weaker directional fill from the left,
 * local viewer, a red plastic material with shininess 60. */
typedef struct as_scene {
    int width, height;
    sr_scene scene;
    sr_light lights[2];
    sr_material material;
    sr_mat4 model;
    sr_shape shape;
} as_scene;

/* Fills *s for a width x height framebuffer; the lights live in *s. */
void as_scene_init(as_scene *s, int width, int height);
/* The sphere tessellated with `segments` slices and segments/2 stacks
 * (sr_mesh_uv_sphere); NULL on error. */
sr_mesh *as_sphere_mesh(sr_context *ctx, int segments);
/* Clears fb and draws mesh under the scene with `draw` (mesh, model and
 * material filled in here); returns sr_draw's result. */
sr_result as_render(sr_context *ctx, sr_framebuffer *fb, const as_scene *s, const sr_mesh *mesh, sr_draw_desc draw,
                    sr_stats *stats);
/* Clears fb and draws the reference of the scene's shape. */
sr_result as_reference(sr_context *ctx, sr_framebuffer *fb, const as_scene *s, const sr_material *material);
#endif
