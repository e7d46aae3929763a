/* softrast/mesh.h: indexed triangle meshes, polygon faces, generators,
 * vertex normals and the OBJ loader.
 *
 * A mesh is a struct of arrays. positions is always present; normals,
 * colors, uvs and tangents are optional (NULL when absent) and, when present,
 * have vertex_count entries. Triangles index the vertex arrays (3 indices
 * each, counter-clockwise when seen from the front). Polygon faces (kept for
 * the classic polygon path) index the same vertices: face i has
 * polygon_sizes[i] corners listed consecutively in polygon_indices.
 *
 * The fields are public for reading and for filling by hand; use the
 * functions below to grow the arrays so the capacities stay consistent.
 */
#ifndef SOFTRAST_MESH_H
#define SOFTRAST_MESH_H

#include <stdint.h>
#include "context.h"
#include "math.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sr_mesh {
    sr_context *ctx;          /* allocator and error messages */
    int vertex_count;
    sr_vec3 *positions;       /* required */
    sr_vec3 *normals;         /* optional, unit length */
    sr_vec4 *colors;          /* optional, linear RGBA */
    sr_vec2 *uvs;             /* optional */
    sr_vec4 *tangents;        /* optional: xyz unit tangent, w = +-1
                                 handedness (bitangent = w * cross(n, t)) */
    int triangle_count;
    uint32_t *indices;        /* 3 * triangle_count */
    int polygon_count;        /* faces kept as polygons (may be 0) */
    uint32_t *polygon_sizes;  /* polygon_count entries, each >= 3 */
    uint32_t *polygon_indices;/* sum of polygon_sizes entries */
    int polygon_index_count;
    /* capacities, managed by the functions below */
    int vertex_capacity, index_capacity, polygon_capacity, polygon_index_capacity;
} sr_mesh;

#ifdef __cplusplus
}
#endif
#endif
