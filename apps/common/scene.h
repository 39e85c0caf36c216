/*
 * scene.h - scene descriptions shared by the fastphong tools.
 *
 * A scene is plain data: one indexed triangle mesh, a camera, up to
 * FP_SCENE_MAX_LIGHTS GL-style lights, one material and a few global
 * settings.  Nothing here is tied to libfastphong's state, so a renderer on
 * real OpenGL can consume the same struct and draw the same picture.
 *
 * Coordinate conventions
 *  - Mesh positions and normals are in world space (the model matrix is the
 *    identity).
 *  - Light positions and spot directions are in WORLD space.  To reproduce
 *    them with a GL-like API, load the view matrix (fp_scene_view_matrix)
 *    into the modelview matrix first and then set the light position and
 *    spot direction: GL transforms them by the modelview matrix current at
 *    the time of the call.  w = 0 in position means a directional light
 *    whose direction *towards* the light is xyz, as in GL.
 *  - Triangles are counter-clockwise seen from outside (front faces are
 *    CCW), so back-face culling is safe on closed meshes.
 */
#ifndef FASTPHONG_APPS_SCENE_H
#define FASTPHONG_APPS_SCENE_H

#include "fastphong.h"

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define FP_SCENE_MAX_LIGHTS 8
#define FP_SCENE_NAME_MAX   64

typedef struct fp_scene_camera {
    float eye[3];     /* world-space eye position                       */
    float center[3];  /* world-space point looked at                    */
    float up[3];      /* world-space up hint (need not be orthogonal)   */
    float fovy_deg;   /* vertical field of view, degrees                */
    float znear;      /* near plane distance (> 0)                      */
    float zfar;       /* far plane distance (> znear)                   */
} fp_scene_camera;

typedef struct fp_scene_light {
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float position[4];        /* world space; w = 0: directional            */
    float spot_direction[3];  /* world space; used when spot_cutoff != 180  */
    float spot_exponent;      /* 0..128                                     */
    float spot_cutoff;        /* degrees, 0..90, or 180 (no spot)           */
    float attenuation[3];     /* constant k0, linear k1, quadratic k2       */
} fp_scene_light;

typedef struct fp_scene_material {
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float emission[4];
    float shininess;          /* 0..128                                     */
} fp_scene_material;

typedef struct fp_scene {
    char name[FP_SCENE_NAME_MAX];

    /* Mesh: nvertices positions and normals (xyz each), ntriangles*3
     * indices into them.  The arrays are malloc'ed and owned by the scene;
     * normals may be NULL until fp_mesh_compute_normals() fills them.      */
    float    *positions;
    float    *normals;
    unsigned *indices;
    int       nvertices;
    int       ntriangles;

    fp_scene_camera   camera;
    int               nlights;   /* lights[0..nlights-1] are enabled   */
    fp_scene_light    lights[FP_SCENE_MAX_LIGHTS];
    fp_scene_material material;  /* front and back                      */
    float             global_ambient[4];
    int               local_viewer; /* FP_LIGHT_MODEL_LOCAL_VIEWER      */
    int               two_side;     /* FP_LIGHT_MODEL_TWO_SIDE (0: off) */
    int               no_cull;      /* 1: draw back faces too (0: cull) */
    float             clear_color[4];
} fp_scene;

/* NULL-terminated list of the names fp_scene_builtin() accepts. */
const char *const *fp_scene_builtin_names(void);

/* Builds a procedural scene: "default" (smooth torus and sphere, a white
 * directional and a coloured positional light), "sphere" (coarse UV sphere
 * whose specular peak lies inside a triangle, so Gouraud misses it) or
 * "torus" (coarse torus).  Normals are the exact analytic unit normals.
 * The camera is framed for a square image; call fp_scene_frame_mesh() for
 * other aspect ratios.  Returns 0 on success, -1 for an unknown name or
 * when memory runs out (out is then empty).                               */
int fp_scene_builtin(const char *name, fp_scene *out);

/* Clears *s to an empty scene: no mesh, no lights (every slot holds
 * GL's LIGHT0 defaults), GL's default material and light model, a camera
 * at (0,0,5) looking at the origin, a black clear colour.                 */
void fp_scene_init(fp_scene *s);

/* Appends a light initialized to GL's LIGHT0 defaults (white diffuse and
 * specular, directional towards +z, no spot, no attenuation) and returns
 * it, or NULL when the scene has FP_SCENE_MAX_LIGHTS already.           */
fp_scene_light *fp_scene_add_light(fp_scene *s);

/* Procedural geometry appended to the scene's mesh (in world space),
 * growing its arrays; normals are the exact analytic unit normals and the
 * triangles are counter-clockwise seen from outside (from +normal for the
 * grid).  They are the generators of the built-in scenes:
 *   sphere  UV sphere of `slices` x `stacks` (>= 3 x >= 2), single poles;
 *   torus   ring radius R, tube radius r around the y axis, major x minor
 *           (>= 3 each) segments, then tilted by tilt_deg about x;
 *   grid    square of side `size` centred at center in the plane y =
 *           center[1], facing +y, n x n quads (n >= 1) split along the
 *           diagonal (-x,-z)-(+x,+z).
 * Return 0, or -1 on bad arguments or when memory runs out (the mesh is
 * then unchanged).                                                        */
int fp_scene_append_sphere(fp_scene *s, const double center[3], double radius,
                           int slices, int stacks);
int fp_scene_append_torus(fp_scene *s, const double center[3], double R,
                          double r, int major, int minor, double tilt_deg);
int fp_scene_append_grid(fp_scene *s, const double center[3], double size,
                         int n);

/* Frees the mesh arrays and empties *s (safe on an empty scene). */
void fp_scene_free(fp_scene *s);

/* Area-weighted vertex normals: each vertex gets the sum of the
 * unnormalized cross products of its triangles, normalized; a zero sum
 * stays the zero vector.  Allocates s->normals if needed.  Returns 0, or
 * -1 when an index is out of range or memory runs out (normals are then
 * unchanged).                                                              */
int fp_mesh_compute_normals(fp_scene *s);

/* Points the camera at the mesh's bounding sphere (centre of the bounding
 * box, radius to the farthest vertex) from its current viewing direction
 * (+z if eye == center) with fovy 30 degrees, at the distance where the
 * sphere fits both the width and the height of a width x height image.
 * Near and far planes enclose the sphere with margin.  Returns 0, or -1
 * (camera unchanged) when the mesh is empty, a size is not positive, or
 * the framed camera would not be finite in float.                         */
int fp_scene_frame_mesh(fp_scene *s, int width, int height);

/* Largest coordinate magnitude fp_scene_check() accepts in eye space (and
 * for the camera): squared distances, which lighting computes, then stay
 * within float range.                                                      */
#define FP_SCENE_MAX_COORD 1e18

/* Checks that s can be drawn as a w x h image by libfastphong or GL:
 * a mesh (arrays present, every index < nvertices, positions and normals
 * finite), a camera that defines a view (finite eye, center and up; eye !=
 * center; up neither zero nor parallel to the view direction; fovy in
 * (0, 180); 0 < near < far; finite view and projection matrices) and the
 * mesh's bounding box within FP_SCENE_MAX_COORD in eye space.  Returns 0,
 * or -1 with the reason in err (errlen bytes; may be NULL/0).              */
int fp_scene_check(const fp_scene *s, int width, int height, char *err,
                   size_t errlen);

/* How a mesh file's normals are used (fp_scene_load_mesh, mesh_vtk.h). */
typedef struct fp_mesh_options {
    int flip_normals;   /* turn the mesh inside out: every triangle's
                         * winding reversed and every normal negated       */
    int faceted;        /* ignore the file's normals: each triangle gets its
                         * own three vertices carrying its face normal     */
} fp_mesh_options;

/* Mesh file formats, chosen by the (case-insensitive) extension. */
enum {
    FP_MESH_UNKNOWN = -1,
    FP_MESH_OBJ, FP_MESH_PLY, FP_MESH_STL, FP_MESH_VTP, FP_MESH_VTK
};
int fp_mesh_format_from_path(const char *path);
/* ".obj, .ply, .stl, .vtp, .vtk" (for messages). */
const char *fp_mesh_format_list(void);

/* The two operations of fp_mesh_options on a loaded mesh.  fp_mesh_flip
 * cannot fail; fp_mesh_facet returns -1 when memory runs out or the mesh
 * is too large (the mesh is then unchanged).                              */
void fp_mesh_flip(fp_scene *s);
int fp_mesh_facet(fp_scene *s);

/* The camera's view matrix (gluLookAt), column-major. */
void fp_scene_view_matrix(const fp_scene_camera *c, float m[16]);

/* Loads the whole scene state into ctx: viewport, projection
 * (fp_perspective), modelview (the view matrix), lights (positions set
 * after the view matrix, so they are world space), light model, material,
 * enables (lighting, normalize, depth test LESS, back-face culling with
 * CCW front faces unless no_cull), two-sided lighting when two_side,
 * shade model and clear colour.                                           */
void fp_scene_apply(fp_context *ctx, const fp_scene *s, int width, int height,
                    fp_enum shade_model);

/* Draws the mesh with one fp_draw_elements(FP_TRIANGLES) call. */
void fp_scene_draw(fp_context *ctx, const fp_scene *s);

#ifdef __cplusplus
}
#endif
#endif
