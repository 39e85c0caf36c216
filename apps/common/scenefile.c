/*
 * scenefile.c - the scene description file parser (format: scenefile.h and
 * data/scenes/README.md) and the scene loading shared by the renderers.
 */
#include "scenefile.h"
#ifdef FASTPHONG_HAVE_VTK
#include "mesh_vtk.h"
#endif
#include "opts.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define LINE_MAX_LEN 1024
#define MAX_TOKENS   16

static const struct { const char *name; fp_enum value; } shading_names[] = {
    { "flat", FP_FLAT },
    { "gouraud", FP_SMOOTH },
    { "phong", FP_PHONG },
    { "fastphong", FP_FASTPHONG },
};

int fp_scene_shading_from_name(const char *name, fp_enum *out)
{
    size_t i;
    for (i = 0; i < sizeof shading_names / sizeof *shading_names; i++) {
        if (strcmp(shading_names[i].name, name) == 0) {
            *out = shading_names[i].value;
            return 0;
        }
    }
    return -1;
}

const char *fp_scene_shading_name(fp_enum shading)
{
    size_t i;
    for (i = 0; i < sizeof shading_names / sizeof *shading_names; i++)
        if (shading_names[i].value == shading)
            return shading_names[i].name;
    return "unknown";
}

/* ---- parser state ------------------------------------------------------- */

enum section { SEC_NONE, SEC_MATERIAL, SEC_LIGHT };

typedef struct parser {
    const char *path;
    int line;
    char *err;
    size_t errlen;
    char dir[FP_SCENE_PATH_MAX];   /* the scene file's directory          */
    char root[FP_SCENE_PATH_MAX];  /* base of relative mesh paths         */
    fp_scene *s;
    fp_scene_file_info *info;
    enum section sec;
    fp_scene_light *light;         /* current light in SEC_LIGHT          */
    int rig_lights;                /* lights still from the mesh's rig    */
    int have_mesh;                 /* a mesh/procedural line was seen     */
    int missing;                   /* an OBJ file does not exist          */
    int state_seen;                /* a directive other than root/name    */
    int camera_line;               /* last eye/center/up line (0: none)   */
    int up_line;                   /* the 'up' line (0: the default up)   */
    char name[FP_SCENE_NAME_MAX];
} parser;

static int fail(parser *p, const char *fmt, ...)
{
    va_list ap;
    size_t n;
    if (!p->err || p->errlen == 0)
        return -1;
    n = (size_t)snprintf(p->err, p->errlen, "%s:%d: ", p->path, p->line);
    if (n < p->errlen) {
        va_start(ap, fmt);
        vsnprintf(p->err + n, p->errlen - n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

/* Joins base and rel into out unless rel is absolute. */
static int join_path(char *out, size_t outlen, const char *base, const char *rel)
{
    int n;
    if (rel[0] == '/' || base[0] == '\0')
        n = snprintf(out, outlen, "%s", rel);
    else
        n = snprintf(out, outlen, "%s/%s", base, rel);
    return n < 0 || (size_t)n >= outlen ? -1 : 0;
}

static int parse_num(parser *p, const char *tok, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(tok, &end);
    if (end == tok || *end != '\0' || !isfinite(*v) ||
        (errno == ERANGE && fabs(*v) > 1.0))
        return fail(p, "'%s' is not a finite number", tok);
    /* the scene holds floats: no overflow, no non-zero value that
     * becomes 0 */
    if (fabs(*v) > FLT_MAX)
        return fail(p, "'%s' is too large for a float (at most %g)", tok, FLT_MAX);
    if (*v != 0.0 && fabs(*v) < FLT_MIN)
        return fail(p, "'%s' is too small for a float (use 0 or at least %g)",
                    tok, FLT_MIN);
    return 0;
}

/* Parses tokens tok[0..n-1] as numbers into v. */
static int parse_nums(parser *p, char **tok, int n, double *v)
{
    int i;
    for (i = 0; i < n; i++)
        if (parse_num(p, tok[i], &v[i]))
            return -1;
    return 0;
}

static int parse_int_tok(parser *p, const char *tok, int lo, int hi, int *out)
{
    double v;
    if (parse_num(p, tok, &v))
        return -1;
    if (v != floor(v) || v < lo || v > hi)
        return fail(p, "'%s' must be an integer in %d..%d", tok, lo, hi);
    *out = (int)v;
    return 0;
}

static int want(parser *p, const char *key, int got, int lo, int hi)
{
    if (got < lo || got > hi) {
        if (lo == hi)
            return fail(p, "'%s' takes %d value%s, got %d", key, lo,
                        lo == 1 ? "" : "s", got);
        return fail(p, "'%s' takes %d to %d values, got %d", key, lo, hi, got);
    }
    return 0;
}

/* r g b [a]: colours; a defaults to 1. */
static int parse_color(parser *p, const char *key, char **tok, int n, float c[4])
{
    double v[4] = { 0, 0, 0, 1 };
    int i;
    if (want(p, key, n, 3, 4) || parse_nums(p, tok, n, v))
        return -1;
    for (i = 0; i < 4; i++)
        c[i] = (float)v[i];
    return 0;
}

static int parse_vec3(parser *p, const char *key, char **tok, int n, float c[3])
{
    double v[3];
    if (want(p, key, n, 3, 3) || parse_nums(p, tok, 3, v))
        return -1;
    c[0] = (float)v[0]; c[1] = (float)v[1]; c[2] = (float)v[2];
    return 0;
}

static int parse_flag(parser *p, const char *key, char **tok, int n, int *out)
{
    if (want(p, key, n, 1, 1) || parse_int_tok(p, tok[0], 0, 1, out))
        return -1;
    return 0;
}

static int check_cutoff(parser *p, double c)
{
    if (!((c >= 0.0 && c <= 90.0) || c == 180.0))
        return fail(p, "spot cutoff %g must be in 0..90 or 180", c);
    return 0;
}

static int check_exponent(parser *p, const char *what, double e)
{
    if (!(e >= 0.0 && e <= 128.0))
        return fail(p, "%s %g must be in 0..128", what, e);
    return 0;
}

/* ---- directives --------------------------------------------------------- */

static int do_mesh(parser *p, char **tok, int n)
{
    fp_scene *s = p->s;
    if (p->have_mesh || p->state_seen)
        return fail(p, "'mesh' must come first (only 'root' and 'name' "
                       "may precede it)");
    if (n != 2)
        return fail(p, "'mesh' takes 'builtin NAME', 'obj PATH' or 'file PATH'");
    fp_scene_free(s);
    if (strcmp(tok[0], "builtin") == 0) {
        if (fp_scene_builtin(tok[1], s) != 0)
            return fail(p, "unknown built-in scene '%s'", tok[1]);
    } else if (strcmp(tok[0], "obj") == 0 || strcmp(tok[0], "file") == 0) {
        char full[FP_SCENE_PATH_MAX];
        FILE *f;
        if (join_path(full, sizeof full, p->root, tok[1]))
            return fail(p, "mesh path too long");
        if (p->info)
            snprintf(p->info->mesh_path, sizeof p->info->mesh_path, "%s", full);
        f = fopen(full, "rb");
        if (!f) {
            p->missing = errno == ENOENT || errno == ENOTDIR;
            return fail(p, "mesh '%s' not found (%s)", full, strerror(errno));
        }
        fclose(f);
        if (tok[0][0] == 'o' && fp_mesh_format_from_path(full) != FP_MESH_OBJ)
            return fail(p, "'mesh obj' needs a .obj file; use 'mesh file PATH' "
                           "for %s", fp_mesh_format_list());
        if (fp_mesh_format_from_path(full) == FP_MESH_UNKNOWN)
            return fail(p, "mesh '%s': unknown format (known: %s)", full,
                        fp_mesh_format_list());
#ifdef FASTPHONG_HAVE_VTK
        {
            char merr[FP_SCENE_PATH_MAX + 256];
            int mrc = fp_scene_load_mesh(full, NULL, s, merr, sizeof merr);
            if (mrc != 0) {
                p->missing = mrc == -2;
                return fail(p, "%s", merr);
            }
        }
#else
        return fail(p, "'mesh %s' needs VTK, and this build has no VTK", tok[0]);
#endif
    } else {
        return fail(p, "'mesh' takes 'builtin NAME', 'obj PATH' or 'file PATH'");
    }
    p->rig_lights = 1;
    p->have_mesh = 1;
    return 0;
}

static int do_light(parser *p, char **tok, int n)
{
    fp_scene *s = p->s;
    fp_scene_light *l;
    double v[8];
    if (p->rig_lights) {        /* the file's lights replace the rig's */
        s->nlights = 0;
        p->rig_lights = 0;
    }
    l = fp_scene_add_light(s);
    if (!l)
        return fail(p, "more than %d lights", FP_SCENE_MAX_LIGHTS);
    p->sec = SEC_LIGHT;
    p->light = l;
    if (n == 0)
        return 0;
    if (strcmp(tok[0], "directional") == 0 || strcmp(tok[0], "point") == 0) {
        if (want(p, tok[0], n - 1, 3, 3) || parse_nums(p, tok + 1, 3, v))
            return -1;
        l->position[0] = (float)v[0];
        l->position[1] = (float)v[1];
        l->position[2] = (float)v[2];
        l->position[3] = tok[0][0] == 'd' ? 0.0f : 1.0f;
        if (tok[0][0] == 'd' && v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0)
            return fail(p, "directional light with a zero direction");
        return 0;
    }
    if (strcmp(tok[0], "spot") == 0) {
        if (want(p, "spot", n - 1, 8, 8) || parse_nums(p, tok + 1, 8, v) ||
            check_cutoff(p, v[6]) || check_exponent(p, "spot exponent", v[7]))
            return -1;
        l->position[0] = (float)v[0];
        l->position[1] = (float)v[1];
        l->position[2] = (float)v[2];
        l->position[3] = 1.0f;
        l->spot_direction[0] = (float)v[3];
        l->spot_direction[1] = (float)v[4];
        l->spot_direction[2] = (float)v[5];
        l->spot_cutoff = (float)v[6];
        l->spot_exponent = (float)v[7];
        return 0;
    }
    return fail(p, "'light' takes nothing, 'directional x y z', 'point x y z' "
                   "or 'spot x y z dx dy dz cutoff exponent'");
}

static int do_light_key(parser *p, const char *key, char **tok, int n)
{
    fp_scene_light *l = p->light;
    double v[4];
    if (strcmp(key, "ambient") == 0)
        return parse_color(p, key, tok, n, l->ambient);
    if (strcmp(key, "diffuse") == 0)
        return parse_color(p, key, tok, n, l->diffuse);
    if (strcmp(key, "specular") == 0)
        return parse_color(p, key, tok, n, l->specular);
    if (strcmp(key, "position") == 0) {
        if (want(p, key, n, 4, 4) || parse_nums(p, tok, 4, v))
            return -1;
        l->position[0] = (float)v[0]; l->position[1] = (float)v[1];
        l->position[2] = (float)v[2]; l->position[3] = (float)v[3];
        return 0;
    }
    if (strcmp(key, "spot_direction") == 0)
        return parse_vec3(p, key, tok, n, l->spot_direction);
    if (strcmp(key, "spot_cutoff") == 0) {
        if (want(p, key, n, 1, 1) || parse_nums(p, tok, 1, v) ||
            check_cutoff(p, v[0]))
            return -1;
        l->spot_cutoff = (float)v[0];
        return 0;
    }
    if (strcmp(key, "spot_exponent") == 0) {
        if (want(p, key, n, 1, 1) || parse_nums(p, tok, 1, v) ||
            check_exponent(p, "spot exponent", v[0]))
            return -1;
        l->spot_exponent = (float)v[0];
        return 0;
    }
    if (strcmp(key, "attenuation") == 0) {
        if (want(p, key, n, 3, 3) || parse_nums(p, tok, 3, v))
            return -1;
        if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] + v[1] + v[2] == 0)
            return fail(p, "attenuation factors must be >= 0, not all 0");
        l->attenuation[0] = (float)v[0];
        l->attenuation[1] = (float)v[1];
        l->attenuation[2] = (float)v[2];
        return 0;
    }
    return 1;   /* not a light key */
}

static int do_material_key(parser *p, const char *key, char **tok, int n)
{
    fp_scene_material *m = &p->s->material;
    double v;
    if (strcmp(key, "ambient") == 0)
        return parse_color(p, key, tok, n, m->ambient);
    if (strcmp(key, "diffuse") == 0)
        return parse_color(p, key, tok, n, m->diffuse);
    if (strcmp(key, "specular") == 0)
        return parse_color(p, key, tok, n, m->specular);
    if (strcmp(key, "emission") == 0)
        return parse_color(p, key, tok, n, m->emission);
    if (strcmp(key, "shininess") == 0) {
        if (want(p, key, n, 1, 1) || parse_nums(p, tok, 1, &v) ||
            check_exponent(p, "shininess", v))
            return -1;
        m->shininess = (float)v;
        return 0;
    }
    return 1;
}

static int do_geometry(parser *p, const char *key, char **tok, int n)
{
    double v[8];
    int a, b;
    int rc;
    if (strcmp(key, "sphere") == 0) {
        if (want(p, key, n, 6, 6) || parse_nums(p, tok, 4, v) ||
            parse_int_tok(p, tok[4], 3, 4096, &a) ||
            parse_int_tok(p, tok[5], 2, 4096, &b))
            return -1;
        rc = fp_scene_append_sphere(p->s, v, v[3], a, b);
    } else if (strcmp(key, "torus") == 0) {
        if (want(p, key, n, 8, 8) || parse_nums(p, tok, 5, v) ||
            parse_int_tok(p, tok[5], 3, 4096, &a) ||
            parse_int_tok(p, tok[6], 3, 4096, &b) ||
            parse_num(p, tok[7], &v[5]))
            return -1;
        rc = fp_scene_append_torus(p->s, v, v[3], v[4], a, b, v[5]);
    } else {   /* grid */
        if (want(p, key, n, 5, 5) || parse_nums(p, tok, 4, v) ||
            parse_int_tok(p, tok[4], 1, 4096, &a))
            return -1;
        rc = fp_scene_append_grid(p->s, v, v[3], a);
    }
    if (rc)
        return fail(p, "bad '%s' (sizes must be > 0) or out of memory", key);
    p->have_mesh = 1;
    return 0;
}

static int do_line(parser *p, char **tok, int n)
{
    fp_scene *s = p->s;
    const char *key = tok[0];
    fp_scene_camera *c = &s->camera;
    double v[4];
    int rc;

    tok++;
    n--;
    if (p->sec == SEC_LIGHT && (rc = do_light_key(p, key, tok, n)) <= 0)
        return rc;
    if (p->sec == SEC_MATERIAL && (rc = do_material_key(p, key, tok, n)) <= 0)
        return rc;

    if (strcmp(key, "scene") == 0)
        return fail(p, "'scene' only on the first line");
    if (strcmp(key, "root") == 0) {
        if (want(p, key, n, 1, 1))
            return -1;
        if (p->have_mesh)
            return fail(p, "'root' must come before the geometry");
        if (join_path(p->root, sizeof p->root, p->dir, tok[0]))
            return fail(p, "root path too long");
        return 0;
    }
    if (strcmp(key, "name") == 0) {
        if (want(p, key, n, 1, 1))
            return -1;
        snprintf(p->name, sizeof p->name, "%s", tok[0]);
        return 0;
    }
    if (strcmp(key, "mesh") == 0)
        return do_mesh(p, tok, n);
    p->state_seen = 1;
    if (strcmp(key, "sphere") == 0 || strcmp(key, "torus") == 0 ||
        strcmp(key, "grid") == 0)
        return do_geometry(p, key, tok, n);
    if (strcmp(key, "light") == 0)
        return do_light(p, tok, n);
    if (strcmp(key, "material") == 0) {
        if (want(p, key, n, 0, 0))
            return -1;
        p->sec = SEC_MATERIAL;
        return 0;
    }
    if (strcmp(key, "eye") == 0 || strcmp(key, "center") == 0 ||
        strcmp(key, "up") == 0) {
        p->camera_line = p->line;
        if (key[0] == 'u')
            p->up_line = p->line;
        return parse_vec3(p, key, tok, n, key[0] == 'e' ? c->eye
                                          : key[0] == 'c' ? c->center : c->up);
    }
    if (strcmp(key, "fovy") == 0 || strcmp(key, "near") == 0 ||
        strcmp(key, "far") == 0) {
        if (want(p, key, n, 1, 1) || parse_nums(p, tok, 1, v))
            return -1;
        if (key[0] == 'f' && key[1] == 'o') {
            if (!(v[0] > 0.0 && v[0] < 180.0))
                return fail(p, "fovy must be in (0, 180)");
            c->fovy_deg = (float)v[0];
        } else if (!(v[0] > 0.0)) {
            return fail(p, "'%s' must be > 0", key);
        } else if (key[0] == 'n') {
            c->znear = (float)v[0];
        } else {
            c->zfar = (float)v[0];
        }
        return 0;
    }
    if (strcmp(key, "frame") == 0) {
        if (want(p, key, n, 0, 0))
            return -1;
        if (p->info)
            p->info->frame = 1;
        return 0;
    }
    if (strcmp(key, "clear") == 0)
        return parse_color(p, key, tok, n, s->clear_color);
    if (strcmp(key, "global_ambient") == 0)
        return parse_color(p, key, tok, n, s->global_ambient);
    if (strcmp(key, "local_viewer") == 0)
        return parse_flag(p, key, tok, n, &s->local_viewer);
    if (strcmp(key, "two_side") == 0)
        return parse_flag(p, key, tok, n, &s->two_side);
    if (strcmp(key, "cull") == 0) {
        int cull;
        if (parse_flag(p, key, tok, n, &cull))
            return -1;
        s->no_cull = !cull;
        return 0;
    }
    if (strcmp(key, "shading") == 0) {
        fp_enum sh;
        if (want(p, key, n, 1, 1))
            return -1;
        if (fp_scene_shading_from_name(tok[0], &sh))
            return fail(p, "unknown shading '%s'", tok[0]);
        if (p->info) {
            p->info->has_shading = 1;
            p->info->shading = sh;
        }
        return 0;
    }
    if (p->sec == SEC_NONE &&
        (strcmp(key, "ambient") == 0 || strcmp(key, "diffuse") == 0 ||
         strcmp(key, "specular") == 0 || strcmp(key, "emission") == 0 ||
         strcmp(key, "shininess") == 0 || strcmp(key, "attenuation") == 0))
        return fail(p, "'%s' outside a 'material' or 'light' section", key);
    return fail(p, "unknown directive '%s'", key);
}

/* Splits line in place at blanks, dropping a '#' comment. */
static int tokenize(char *line, char **tok, int max)
{
    int n = 0;
    char *c = strchr(line, '#');
    if (c)
        *c = '\0';
    for (c = line; *c;) {
        while (*c && isspace((unsigned char)*c))
            *c++ = '\0';
        if (!*c)
            break;
        if (n == max)
            return -1;
        tok[n++] = c;
        while (*c && !isspace((unsigned char)*c))
            c++;
    }
    return n;
}

int fp_scene_load_file(const char *path, fp_scene *out,
                       fp_scene_file_info *info, char *err, size_t errlen)
{
    parser p;
    char line[LINE_MAX_LEN + 2];
    char *tok[MAX_TOKENS];
    const char *slash;
    FILE *f;
    int seen_header = 0, rc = 0;

    memset(&p, 0, sizeof p);
    p.path = path;
    p.err = err;
    p.errlen = errlen;
    p.s = out;
    p.info = info;
    if (err && errlen)
        err[0] = '\0';
    fp_scene_init(out);
    if (info) {
        memset(info, 0, sizeof *info);
        info->shading = FP_FASTPHONG;
    }
    slash = strrchr(path, '/');
    if (slash)
        snprintf(p.dir, sizeof p.dir, "%.*s", (int)(slash - path), path);
    else
        snprintf(p.dir, sizeof p.dir, ".");
    if (slash == path)
        snprintf(p.dir, sizeof p.dir, "/");
    snprintf(p.root, sizeof p.root, "%s", p.dir);

    {
        struct stat st;
        if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
            if (err && errlen)
                snprintf(err, errlen, "%s: %s", path, S_ISDIR(st.st_mode)
                         ? "is a directory, not a scene file" : "not a regular file");
            return -1;
        }
    }
    f = fopen(path, "r");
    if (!f) {
        int e = errno;
        if (err && errlen)
            snprintf(err, errlen, "%s: cannot open: %s", path, strerror(e));
        return e == ENOENT || e == ENOTDIR ? -2 : -1;
    }
    while (rc == 0 && fgets(line, sizeof line, f)) {
        int n;
        p.line++;
        if (strlen(line) > LINE_MAX_LEN) {
            rc = fail(&p, "line longer than %d characters", LINE_MAX_LEN);
            break;
        }
        n = tokenize(line, tok, MAX_TOKENS);
        if (n < 0) {
            rc = fail(&p, "more than %d words", MAX_TOKENS);
            break;
        }
        if (n == 0)
            continue;
        if (!seen_header) {
            if (strcmp(tok[0], "scene") != 0 || n != 2 || strcmp(tok[1], "1") != 0)
                rc = fail(&p, "the first line must be 'scene 1'");
            seen_header = 1;
            continue;
        }
        rc = do_line(&p, tok, n);
    }
    if (rc == 0 && ferror(f))
        rc = fail(&p, "read error");
    fclose(f);
    if (rc == 0 && !seen_header)
        rc = fail(&p, "empty file (the first line must be 'scene 1')");
    if (rc == 0 && out->ntriangles == 0)
        rc = fail(&p, "no geometry (mesh, sphere, torus or grid)");
    if (rc == 0) {
        fp_scene_camera *c = &out->camera;
        double d[3] = { (double)c->eye[0] - c->center[0],
                        (double)c->eye[1] - c->center[1],
                        (double)c->eye[2] - c->center[2] };
        double u[3] = { c->up[0], c->up[1], c->up[2] }, x[3], lx, ld, lu;
        x[0] = d[1] * u[2] - d[2] * u[1];
        x[1] = d[2] * u[0] - d[0] * u[2];
        x[2] = d[0] * u[1] - d[1] * u[0];
        lx = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        ld = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        if (!(c->zfar > c->znear))
            rc = fail(&p, "far (%g) must be greater than near (%g)",
                      c->zfar, c->znear);
        else if (!(ld > 0.0) || !isfinite(ld)) {
            p.line = p.camera_line;
            rc = fail(&p, "eye and center coincide");
        } else if (!(lu > 0.0)) {
            p.line = p.up_line;
            rc = fail(&p, "'up' is the zero vector");
        } else if (!(lx > 1e-6 * ld * lu)) {
            p.line = p.up_line ? p.up_line : p.camera_line;
            rc = fail(&p, "'up' (%g %g %g) is parallel to the view direction "
                      "(eye to center)", u[0], u[1], u[2]);
        }
    }
    if (rc == 0 && p.name[0])
        snprintf(out->name, sizeof out->name, "%s", p.name);
    else if (rc == 0) {
        const char *base = slash ? slash + 1 : path;
        const char *dot = strrchr(base, '.');
        int len = dot ? (int)(dot - base) : (int)strlen(base);
        snprintf(out->name, sizeof out->name, "%.*s", len, base);
    }
    if (rc != 0) {
        fp_scene_free(out);
        return p.missing ? -2 : -1;
    }
    return 0;
}

/* ---- the tools' scene options ---------------------------------------------- */

const fp_opt *fp_scene_options(fp_scene_args *a)
{
    static fp_opt table[6];
    fp_opt t[6] = {
        { "--scene", FP_OPT_PATH, &a->scene, "NAME",
          "built-in scene: default (the default), sphere or torus",
          0, 0, NULL, &a->scene_given },
        { "--scene-file", FP_OPT_PATH, &a->scene_file, "FILE",
          "a scene description file (data/scenes/README.md)",
          0, 0, NULL, &a->scene_file_given },
        { "--mesh", FP_OPT_PATH, &a->mesh, "FILE",
          "a mesh file: .obj, .ply, .stl, .vtp or .vtk (VTK's readers)",
          0, 0, NULL, &a->mesh_given },
        { "--flip-normals", FP_OPT_FLAG, &a->flip_normals, NULL,
          "--mesh: turn the mesh inside out (winding and normals)",
          0, 0, NULL, NULL },
        { "--no-normals", FP_OPT_FLAG, &a->no_normals, NULL,
          "--mesh: ignore the file's normals, faceted normals instead",
          0, 0, NULL, NULL },
        { NULL, FP_OPT_FLAG, NULL, NULL, NULL, 0, 0, NULL, NULL },
    };
    memcpy(table, t, sizeof table);
    return table;
}

int fp_scene_args_check(const fp_scene_args *a)
{
    int sources = (a->scene_given || (a->scene && *a->scene)) +
                  (a->scene_file_given || (a->scene_file && *a->scene_file)) +
                  (a->mesh_given || (a->mesh && *a->mesh));
    if (sources > 1) {
        fp_cli_error("give one of --scene, --scene-file and --mesh");
        return FP_EXIT_USAGE;
    }
    if ((a->flip_normals || a->no_normals) && !(a->mesh && *a->mesh)) {
        fp_cli_error("--flip-normals and --no-normals need --mesh");
        return FP_EXIT_USAGE;
    }
    if (a->mesh && *a->mesh && fp_mesh_format_from_path(a->mesh) == FP_MESH_UNKNOWN) {
        fp_cli_error("%s: unknown mesh format (known: %s)", a->mesh,
                     fp_mesh_format_list());
        return FP_EXIT_USAGE;
    }
    return -1;
}

static int load_source(const char *tool, const fp_scene_args *a, int width,
                       int height, fp_scene *out, fp_scene_file_info *info)
{
    char err[2 * FP_SCENE_PATH_MAX];
    const char *what;
    fp_scene_file_info local;
    if (!info)
        info = &local;
    memset(info, 0, sizeof *info);
    info->shading = FP_FASTPHONG;
    fp_scene_init(out);
    if (a->scene_file && *a->scene_file) {
        int rc = fp_scene_load_file(a->scene_file, out, info, err, sizeof err);
        what = a->scene_file;
        if (rc != 0) {
            fprintf(stderr, "%s: %s\n", tool, err);
            return rc;
        }
        if (info->frame && fp_scene_frame_mesh(out, width, height) != 0) {
            fprintf(stderr, "%s: %s: coordinates too large: a camera framing the "
                            "mesh overflows float\n", tool, what);
            fp_scene_free(out);
            return -1;
        }
    } else if (a->mesh && *a->mesh) {
        fp_mesh_options opt;
        what = a->mesh;
        opt.flip_normals = a->flip_normals;
        opt.faceted = a->no_normals;
        snprintf(info->mesh_path, sizeof info->mesh_path, "%s", a->mesh);
#ifdef FASTPHONG_HAVE_VTK
        {
            int rc = fp_scene_load_mesh(a->mesh, &opt, out, err, sizeof err);
            if (rc != 0) {
                fprintf(stderr, "%s: %s\n", tool, err);
                return rc;
            }
        }
#else
        (void)opt;
        {
            FILE *f = fopen(a->mesh, "rb");
            if (!f) {
                fprintf(stderr, "%s: %s: cannot open: %s\n", tool, a->mesh,
                        strerror(errno));
                return errno == ENOENT ? -2 : -1;
            }
            fclose(f);
        }
        fprintf(stderr, "%s: --mesh needs VTK, and this build has no VTK "
                        "(meson option 'vtk')\n", tool);
        return -1;
#endif
        info->frame = 1;
        if (fp_scene_frame_mesh(out, width, height) != 0) {
            fprintf(stderr, "%s: %s: coordinates too large: a camera framing the "
                            "mesh overflows float\n", tool, what);
            fp_scene_free(out);
            return -1;
        }
    } else {
        const char *name = a->scene && *a->scene ? a->scene : "default";
        what = name;
        if (fp_scene_builtin(name, out) != 0) {
            fprintf(stderr, "%s: unknown scene '%s' (or out of memory); see "
                            "--help\n", tool, name);
            return -1;
        }
        info->frame = 1;
        fp_scene_frame_mesh(out, width, height);
    }
    if (fp_scene_check(out, width, height, err, sizeof err) != 0) {
        fprintf(stderr, "%s: %s: %s\n", tool, what, err);
        fp_scene_free(out);
        return -1;
    }
    return 0;
}

int fp_scene_args_load(const fp_scene_args *a, int width, int height,
                       fp_scene *out, fp_scene_file_info *info)
{
    int rc = fp_scene_args_check(a);
    if (rc >= 0) {
        fp_scene_init(out);
        return rc;
    }
    rc = load_source(fp_cli_tool(), a, width, height, out, info);
    return rc == 0 ? FP_EXIT_OK : rc == -2 ? FP_EXIT_NOINPUT : FP_EXIT_FAILURE;
}

int fp_scene_load_source(const char *tool, const char *builtin,
                         const char *file, const char *mesh, int width,
                         int height, fp_scene *out, fp_scene_file_info *info)
{
    fp_scene_args a;
    memset(&a, 0, sizeof a);
    a.scene = builtin;
    a.scene_file = file;
    a.mesh = mesh;
    if (file && *file)
        a.scene = NULL, a.mesh = NULL;
    else if (mesh && *mesh)
        a.scene = NULL;
    return load_source(tool, &a, width, height, out, info);
}
