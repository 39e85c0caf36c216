/*
 * fastphong-viewer - an interactive window on libfastphong (GLFW).
 *
 * fastphong renders every frame into its own RGBA8 buffer; the window only
 * shows that buffer (glDrawPixels, origin bottom-left as both use).  GL is
 * reached through glfwGetProcAddress, so nothing links libGL.
 *
 * Steering:
 *   mouse drag (left button)  orbit the camera about the scene centre
 *   scroll wheel              zoom (move the eye along the view direction)
 *   arrows                    orbit in steps
 *   1 2 3 4                   flat, Gouraud, Phong, fast Phong
 *   T                         next traversal (cwh, pineda, bbox)
 *   F                         fast Phong: Taylor / 6-point fit
 *   O                         fast Phong tolerance: off, 1, 2, 4 (1/255)
 *   V                         heatmap of visits per pixel (below)
 *   H                         HUD on/off
 *   R                         reset the view (orbit and zoom)
 *   S                         screenshot: fastphong-NNN.png in --shots DIR
 *   Esc                       quit
 * The window can be resized: the image is rendered at the window's size.
 *
 * The HUD (drawn into the image) shows the shading mode, traversal,
 * tolerance and frame time; triangles, covered and visited pixels and
 * cycles per covered pixel from the cycle model of the paper's pipeline
 * (fp_pipeline_model, run on every frame the HUD or the heatmap is shown);
 * and, in fast Phong, the share of rasterized triangles shaded exactly.
 *
 * Heatmap: the library counts visits per triangle (fp_triangle_stats), not
 * per pixel, so each triangle's visited positions are spread evenly over
 * its bounding box, where every one of them lies; the heat of a pixel is
 * the sum over triangles, so the image integrates to the frame's visited
 * count.  Black is 0, white the frame's maximum (shown in the HUD), on a
 * square-root scale.
 *
 * Scripted runs (--frames N) render N frames and print one JSON line;
 * --script applies one action per frame, after the first:
 *   a key name (1-4, T, F, O, V, H, R, S), drag:DX:DY (pixels), scroll:N,
 *   size:WxH (resize the window).
 * With --check every frame is read back from the window and compared with
 * fastphong's buffer; the JSON line then lists a hash of each frame's
 * window content, and the exit status is 1 unless every frame matched.
 * Scripted runs show no frame time in the HUD, so frames are reproducible.
 */
#include "fastphong.h"
#include "opts.h"
#include "scene.h"
#include "scenefile.h"
#include "viewer_io.h"
#include <GLFW/glfw3.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*pfn_draw_pixels)(int, int, unsigned, unsigned, const void *);
typedef void (*pfn_raster_pos)(int, int);
typedef void (*pfn_viewport)(int, int, int, int);
typedef void (*pfn_read_pixels)(int, int, int, int, unsigned, unsigned, void *);
typedef void (*pfn_pixel_store)(unsigned, int);

static const fp_enum shades[4] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
static const char *shade_names[4] = { "flat", "gouraud", "phong", "fastphong" };
static const fp_enum travs[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
static const char *trav_names[3] = { "cwh", "pineda", "bbox" };
static const float tolerances[4] = { 0.0f, 1.0f, 2.0f, 4.0f };

typedef struct view {
    int shade, trav, fit, tol, hud, heat;
    double yaw, pitch;       /* orbit of the eye about the scene centre */
    double zoom;             /* eye distance factor                     */
    int dragging;
    double mx, my;           /* last cursor position while dragging     */
    int shot_request;
} view;

static void view_reset(view *v)
{
    v->yaw = 0.0;
    v->pitch = 0.0;
    v->zoom = 1.0;
}

static void orbit_by(view *v, double dx, double dy)
{
    v->yaw += dx * 0.01;
    v->pitch += dy * 0.01;
    if (v->pitch > 1.45) v->pitch = 1.45;
    if (v->pitch < -1.45) v->pitch = -1.45;
}

static void zoom_by(view *v, double steps)
{
    v->zoom *= pow(0.9, steps);
    if (v->zoom < 0.3) v->zoom = 0.3;
    if (v->zoom > 10.0) v->zoom = 10.0;
}

/* Returns 1 when key is one of the viewer's keys. */
static int apply_key(GLFWwindow *w, view *v, int key)
{
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_4) v->shade = key - GLFW_KEY_1;
    else if (key == GLFW_KEY_T) v->trav = (v->trav + 1) % 3;
    else if (key == GLFW_KEY_F) v->fit = !v->fit;
    else if (key == GLFW_KEY_O) v->tol = (v->tol + 1) % 4;
    else if (key == GLFW_KEY_V) v->heat = !v->heat;
    else if (key == GLFW_KEY_H) v->hud = !v->hud;
    else if (key == GLFW_KEY_R) view_reset(v);
    else if (key == GLFW_KEY_S) v->shot_request = 1;
    else if (key == GLFW_KEY_LEFT) orbit_by(v, -10, 0);
    else if (key == GLFW_KEY_RIGHT) orbit_by(v, 10, 0);
    else if (key == GLFW_KEY_UP) orbit_by(v, 0, 10);
    else if (key == GLFW_KEY_DOWN) orbit_by(v, 0, -10);
    else if (key == GLFW_KEY_ESCAPE && w) glfwSetWindowShouldClose(w, 1);
    else return 0;
    return 1;
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    (void)scancode; (void)mods;
    if (action == GLFW_PRESS || action == GLFW_REPEAT)
        apply_key(w, (view *)glfwGetWindowUserPointer(w), key);
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    view *v = (view *)glfwGetWindowUserPointer(w);
    (void)mods;
    if (button != GLFW_MOUSE_BUTTON_LEFT)
        return;
    v->dragging = action == GLFW_PRESS;
    if (v->dragging)
        glfwGetCursorPos(w, &v->mx, &v->my);
}

static void on_cursor(GLFWwindow *w, double x, double y)
{
    view *v = (view *)glfwGetWindowUserPointer(w);
    if (!v->dragging)
        return;
    /* dragging right turns the scene right; dragging up raises the eye */
    orbit_by(v, -(x - v->mx), y - v->my);
    v->mx = x;
    v->my = y;
}

static void on_scroll(GLFWwindow *w, double dx, double dy)
{
    (void)dx;
    zoom_by((view *)glfwGetWindowUserPointer(w), dy);
}

/* The scene's camera orbited by (yaw, pitch) about its centre and moved
 * zoom times as far; near and far planes follow the eye. */
static void orbit(const fp_scene *base, const view *v, fp_scene *out)
{
    const float *c = base->camera.center, *e = base->camera.eye;
    double d[3] = { e[0] - c[0], e[1] - c[1], e[2] - c[2] }, r, az, el;
    double n = base->camera.znear, f = base->camera.zfar, rr;
    r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    az = atan2(d[0], d[2]) + v->yaw;
    el = asin(r > 0 ? d[1] / r : 0) + v->pitch;
    if (el > 1.5) el = 1.5;
    if (el < -1.5) el = -1.5;
    *out = *base;
    rr = r * v->zoom;
    out->camera.eye[0] = (float)(c[0] + rr * cos(el) * sin(az));
    out->camera.eye[1] = (float)(c[1] + rr * sin(el));
    out->camera.eye[2] = (float)(c[2] + rr * cos(el) * cos(az));
    /* keep what lay between the planes there: the planes move with the
     * eye by (zoom - 1) r */
    n += (v->zoom - 1.0) * r;
    f += (v->zoom - 1.0) * r;
    if (n < 0.01 * base->camera.znear) n = 0.01 * base->camera.znear;
    if (f <= n) f = n * 2.0;
    out->camera.znear = (float)n;
    out->camera.zfar = (float)f;
}

/* ---- statistics and heatmap ------------------------------------------------ */

typedef struct heat_acc {
    int w, h;
    double *diff;      /* (w+1) x (h+1) 2D difference array */
} heat_acc;

static void on_triangle(void *user, const fp_triangle_stats *t)
{
    heat_acc *a = (heat_acc *)user;
    int x0 = t->bbox[0], y0 = t->bbox[1], x1 = t->bbox[2], y1 = t->bbox[3];
    double per;
    if (!a->diff || t->visited == 0)
        return;
    if (x0 < 0) x0 = 0;
    if (y0 < 0) y0 = 0;
    if (x1 > a->w - 1) x1 = a->w - 1;
    if (y1 > a->h - 1) y1 = a->h - 1;
    if (x1 < x0 || y1 < y0)
        return;
    per = (double)t->visited / ((double)(x1 - x0 + 1) * (y1 - y0 + 1));
    a->diff[(size_t)y0 * (a->w + 1) + x0] += per;
    a->diff[(size_t)y0 * (a->w + 1) + x1 + 1] -= per;
    a->diff[(size_t)(y1 + 1) * (a->w + 1) + x0] -= per;
    a->diff[(size_t)(y1 + 1) * (a->w + 1) + x1 + 1] += per;
}

/* Turns the accumulated difference array into the heat image (bottom-up
 * rows, as fastphong's buffer: the bbox is in window pixels, y up).
 * Returns the maximum heat. */
static double heat_image(heat_acc *a, uint8_t *rgba, int stride)
{
    int x, y, W = a->w, H = a->h;
    double maxv = 0.0;
    double *row = (double *)calloc((size_t)W + 1, sizeof(double));
    double *heat = (double *)malloc((size_t)W * H * sizeof(double));
    if (!row || !heat) {
        free(row);
        free(heat);
        return 0.0;
    }
    for (y = 0; y < H; y++) {
        double run = 0.0;
        for (x = 0; x < W; x++) {
            row[x] += a->diff[(size_t)y * (W + 1) + x];
            run += row[x];
            heat[(size_t)y * W + x] = run > 1e-9 ? run : 0.0;
            if (run > maxv) maxv = run;
        }
    }
    for (y = 0; y < H; y++) {
        uint8_t *p = rgba + (size_t)y * stride;
        for (x = 0; x < W; x++) {
            /* square-root scale: the few pixels under many overlapping
             * boxes do not leave the rest black */
            double t = maxv > 0.0 ? sqrt(heat[(size_t)y * W + x] / maxv) : 0.0;
            /* black -> red -> yellow -> white */
            double r = t * 3.0, g = t * 3.0 - 1.0, b = t * 3.0 - 2.0;
            p[4 * x + 0] = (uint8_t)(255.0 * (r < 0 ? 0 : r > 1 ? 1 : r) + 0.5);
            p[4 * x + 1] = (uint8_t)(255.0 * (g < 0 ? 0 : g > 1 ? 1 : g) + 0.5);
            p[4 * x + 2] = (uint8_t)(255.0 * (b < 0 ? 0 : b > 1 ? 1 : b) + 0.5);
            p[4 * x + 3] = 255;
        }
    }
    free(row);
    free(heat);
    return maxv;
}

/* ---- script -------------------------------------------------------------------- */

static int key_from_name(const char *s)
{
    if (strlen(s) != 1) return -1;
    if (s[0] >= '1' && s[0] <= '4') return GLFW_KEY_1 + (s[0] - '1');
    switch (s[0] >= 'a' && s[0] <= 'z' ? s[0] - 'a' + 'A' : s[0]) {
    case 'T': return GLFW_KEY_T;
    case 'F': return GLFW_KEY_F;
    case 'O': return GLFW_KEY_O;
    case 'V': return GLFW_KEY_V;
    case 'H': return GLFW_KEY_H;
    case 'R': return GLFW_KEY_R;
    case 'S': return GLFW_KEY_S;
    default: return -1;
    }
}

/* Checks (win == NULL) or applies one script action.  Returns 0, or -1
 * when the action is not valid. */
static int script_action(GLFWwindow *win, view *v, const char *act)
{
    double a, b;
    int w, h, k;
    char tail;
    if (sscanf(act, "drag:%lf:%lf%c", &a, &b, &tail) == 2) {
        if (!isfinite(a) || !isfinite(b) || fabs(a) > 1e5 || fabs(b) > 1e5) return -1;
        if (win) orbit_by(v, -a, b);
        return 0;
    }
    if (sscanf(act, "scroll:%lf%c", &a, &tail) == 1) {
        if (!isfinite(a) || fabs(a) > 100) return -1;
        if (win) zoom_by(v, a);
        return 0;
    }
    if (strncmp(act, "size:", 5) == 0) {
        if (fp_cli_parse_size(act + 5, 16, 4096, &w, &h) != 0) return -1;
        if (win) glfwSetWindowSize(win, w, h);
        return 0;
    }
    k = key_from_name(act);
    if (k < 0) return -1;
    if (win) apply_key(win, v, k);
    return 0;
}

/* Splits the comma-separated script in place. */
static int split_script(char *s, char **acts, int max)
{
    int n = 0;
    char *p = s;
    while (p && *p) {
        char *c = strchr(p, ',');
        if (c) *c = '\0';
        if (n == max) return -1;
        acts[n++] = p;
        p = c ? c + 1 : NULL;
    }
    return n;
}

static uint64_t fnv1a(const uint8_t *p, size_t n, size_t step, size_t take)
{
    uint64_t h = 1469598103934665603ull;
    size_t i, k;
    for (i = 0; i + take <= n; i += step)
        for (k = 0; k < take; k++) {
            h ^= p[i + k];
            h *= 1099511628211ull;
        }
    return h;
}

/* ---- main ------------------------------------------------------------------------ */

#define MAX_SCRIPT 256

int main(int argc, char **argv)
{
    fp_scene_args src;
    fp_scene_file_info info;
    const char *script_arg = NULL, *shots = ".";
    char *script_buf = NULL, *acts[MAX_SCRIPT];
    int size[2] = { 800, 600 }, frames = 0, check = 0, no_hud = 0, nacts = 0;
    int W, H, i, n = 0, rc, status = FP_EXIT_OK, shot_no = 0, mismatched = 0;
    fp_scene base, sc;
    fp_context *ctx = NULL;
    GLFWwindow *win;
    pfn_draw_pixels draw_pixels;
    pfn_raster_pos raster_pos;
    pfn_viewport viewport;
    pfn_read_pixels read_pixels;
    pfn_pixel_store pixel_store;
    view v;
    double t_last = 0.0, ms = 0.0, heat_max = 0.0;
    heat_acc heat = { 0, 0, NULL };
    uint8_t *shown = NULL;
    char hashes[MAX_SCRIPT * 20 + 64] = "";
    char title[200], hud[600];
    const fp_opt viewer_opts[] = {
        { "--size", FP_OPT_SIZE, size, "WxH", "initial window size (default 800x600)",
          16, 4096, NULL, NULL },
        { "--frames", FP_OPT_INT, &frames, "N",
          "render N frames, print one JSON line and exit", 1, 100000, NULL, NULL },
        { "--check", FP_OPT_FLAG, &check, NULL,
          "with --frames: compare the window with fastphong's\n"
          "buffer after every frame (exit 1 on a difference)", 0, 0, NULL, NULL },
        { "--script", FP_OPT_PATH, &script_arg, "A,B,..",
          "with --frames: one action per frame (keys 1-4 T F O V\n"
          "H R S, drag:DX:DY, scroll:N, size:WxH)", 0, 0, NULL, NULL },
        { "--no-hud", FP_OPT_FLAG, &no_hud, NULL, "start with the HUD off", 0, 0, NULL, NULL },
        { "--shots", FP_OPT_PATH, &shots, "DIR",
          "where S saves screenshots (default: the current directory)", 0, 0, NULL, NULL },
        { NULL, FP_OPT_FLAG, NULL, NULL, NULL, 0, 0, NULL, NULL },
    };
    const fp_opt *tables[3];
    fp_cli cli;

    memset(&src, 0, sizeof src);
    tables[0] = fp_scene_options(&src);
    tables[1] = viewer_opts;
    tables[2] = NULL;
    memset(&cli, 0, sizeof cli);
    cli.tool = "fastphong-viewer";
    cli.about = "An interactive window on libfastphong.  Mouse drag orbits, the wheel\n"
                "zooms; keys 1-4 shading, T traversal, F fit, O tolerance, V heatmap,\n"
                "H HUD, R reset, S screenshot, arrows orbit, Esc quits.";
    cli.tables = tables;
    if ((rc = fp_cli_parse(&cli, argc, argv)) >= 0)
        return rc;
    if ((check || script_arg) && frames <= 0) {
        fp_cli_error("--check and --script need --frames N");
        return FP_EXIT_USAGE;
    }
    if (script_arg) {
        script_buf = (char *)malloc(strlen(script_arg) + 1);
        if (!script_buf) {
            fp_cli_error("out of memory");
            return FP_EXIT_FAILURE;
        }
        strcpy(script_buf, script_arg);
        nacts = split_script(script_buf, acts, MAX_SCRIPT);
        if (nacts < 0) {
            fp_cli_error("--script: more than %d actions", MAX_SCRIPT);
            free(script_buf);
            return FP_EXIT_USAGE;
        }
        for (i = 0; i < nacts; i++)
            if (script_action(NULL, NULL, acts[i]) != 0) {
                fp_cli_error("--script: bad action '%s'", acts[i]);
                free(script_buf);
                return FP_EXIT_USAGE;
            }
    }
    W = size[0];
    H = size[1];
    rc = fp_scene_args_load(&src, W, H, &base, &info);
    if (rc != FP_EXIT_OK) {
        free(script_buf);
        return rc;
    }
    if (!glfwInit()) {
        fp_cli_error("no display (run under xvfb-run?)");
        fp_scene_free(&base);
        free(script_buf);
        return FP_EXIT_FAILURE;
    }
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    win = glfwCreateWindow(W, H, "fastphong", NULL, NULL);
    if (!win) {
        fp_cli_error("cannot open a %dx%d window", W, H);
        glfwTerminate();
        fp_scene_free(&base);
        free(script_buf);
        return FP_EXIT_FAILURE;
    }
    memset(&v, 0, sizeof v);
    v.shade = 3;
    v.hud = !no_hud;
    view_reset(&v);
    glfwMakeContextCurrent(win);
    glfwSwapInterval(0);
    glfwSetWindowUserPointer(win, &v);
    glfwSetKeyCallback(win, on_key);
    glfwSetMouseButtonCallback(win, on_button);
    glfwSetCursorPosCallback(win, on_cursor);
    glfwSetScrollCallback(win, on_scroll);
    draw_pixels = (pfn_draw_pixels)glfwGetProcAddress("glDrawPixels");
    raster_pos = (pfn_raster_pos)glfwGetProcAddress("glRasterPos2i");
    viewport = (pfn_viewport)glfwGetProcAddress("glViewport");
    read_pixels = (pfn_read_pixels)glfwGetProcAddress("glReadPixels");
    pixel_store = (pfn_pixel_store)glfwGetProcAddress("glPixelStorei");
    if (!draw_pixels || !raster_pos || !viewport || !read_pixels || !pixel_store) {
        fp_cli_error("no GL 1.x entry points");
        status = FP_EXIT_FAILURE;
        goto done;
    }
    pixel_store(0x0CF5 /* GL_UNPACK_ALIGNMENT */, 1);
    pixel_store(0x0D05 /* GL_PACK_ALIGNMENT */, 1);

    while (!glfwWindowShouldClose(win) && (frames <= 0 || n < frames)) {
        double t0;
        int fw, fh, stride;
        uint8_t *buf;
        fp_frame_stats st;
        const int want_stats = v.hud || v.heat;

        /* the image follows the window's framebuffer size */
        glfwGetFramebufferSize(win, &fw, &fh);
        if (fw > 0 && fh > 0 && fw <= FP_MAX_SIZE && fh <= FP_MAX_SIZE &&
            (!ctx || fw != W || fh != H)) {
            fp_enum err = FP_NO_ERROR;
            fp_context *nc = fp_context_create(NULL, fw, fh, 0, &err);
            double *nd = (double *)calloc(((size_t)fw + 1) * ((size_t)fh + 1), sizeof(double));
            if (!nc || !nd) {
                fp_cli_error("cannot create a %dx%d context: %s", fw, fh,
                             nc ? "out of memory" : fp_error_string(err));
                if (nc) fp_context_destroy(nc);
                free(nd);
                status = FP_EXIT_FAILURE;
                break;
            }
            if (ctx) fp_context_destroy(ctx);
            ctx = nc;
            free(heat.diff);
            heat.diff = nd;
            heat.w = W = fw;
            heat.h = H = fh;
            free(shown);
            shown = (uint8_t *)malloc((size_t)W * H * 4);
            if (!shown) {
                fp_cli_error("out of memory");
                status = FP_EXIT_FAILURE;
                break;
            }
            if (info.frame)
                fp_scene_frame_mesh(&base, W, H);
        }
        if (!ctx)
            break;

        t0 = glfwGetTime();
        orbit(&base, &v, &sc);
        fp_scene_apply(ctx, &sc, W, H, shades[v.shade]);
        fp_traversal(ctx, travs[v.trav]);
        fp_quadratic(ctx, v.fit ? FP_QUADRATIC_FIT6 : FP_QUADRATIC_TAYLOR_CENTROID);
        fp_tolerance(ctx, tolerances[v.tol]);
        if (want_stats) {
            fp_pipeline_config cfg;
            fp_pipeline_defaults(&cfg);
            fp_pipeline_model(ctx, &cfg);
        } else {
            fp_pipeline_model(ctx, NULL);
        }
        if (v.heat) {
            memset(heat.diff, 0, ((size_t)W + 1) * ((size_t)H + 1) * sizeof(double));
            fp_set_triangle_stats_callback(ctx, on_triangle, &heat);
        } else {
            fp_set_triangle_stats_callback(ctx, NULL, NULL);
        }
        fp_reset_stats(ctx);
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_scene_draw(ctx, &sc);
        ms = (glfwGetTime() - t0) * 1e3;
        {
            const char *msg = fp_get_error_message(ctx);
            char saved[256];
            fp_enum err;
            snprintf(saved, sizeof saved, "%s", msg ? msg : "");
            err = fp_get_error(ctx);
            if (err != FP_NO_ERROR) {
                fp_cli_error("fastphong error %s: %s", fp_error_string(err), saved);
                status = FP_EXIT_FAILURE;
                break;
            }
        }
        fp_get_stats(ctx, &st);
        buf = fp_color_buffer(ctx, NULL, NULL, &stride);
        if (v.heat)
            heat_max = heat_image(&heat, buf, stride);
        if (v.hud) {
            char ftime[32], exact[64] = "";
            if (frames > 0)
                snprintf(ftime, sizeof ftime, "--");
            else
                snprintf(ftime, sizeof ftime, "%.1f ms", ms);
            if (v.shade == 3)
                snprintf(exact, sizeof exact, "\nfast Phong shaded exactly: %.1f%% of %llu",
                         st.triangles_rasterized
                             ? 100.0 * (double)(st.fastphong_fallbacks + st.fastphong_small) /
                                   (double)st.triangles_rasterized
                             : 0.0,
                         (unsigned long long)st.triangles_rasterized);
            snprintf(hud, sizeof hud,
                     "%s, %s traversal%s, tolerance %s  [%s]\n"
                     "triangles %llu (rasterized %llu)\n"
                     "covered %llu, visited %llu (%.3f per covered)\n"
                     "cycles per covered pixel %.3f%s",
                     shade_names[v.shade], trav_names[v.trav],
                     v.shade == 3 ? (v.fit ? ", 6-point fit" : ", Taylor") : "",
                     v.tol ? (v.tol == 1 ? "1/255" : v.tol == 2 ? "2/255" : "4/255") : "off",
                     ftime, (unsigned long long)st.triangles_in,
                     (unsigned long long)st.triangles_rasterized,
                     (unsigned long long)st.covered, (unsigned long long)st.visited,
                     st.covered ? (double)st.visited / (double)st.covered : 0.0,
                     st.covered ? (double)st.cycles / (double)st.covered : 0.0, exact);
            if (v.heat) {
                size_t len = strlen(hud);
                snprintf(hud + len, sizeof hud - len,
                         "\nheatmap: visits per pixel, white = %.2f", heat_max);
            }
            if (fpv_draw_hud(buf, W, H, stride, hud) != 0 && n == 0)
                fp_cli_error("no font for the HUD (fonts-dejavu-core)");
        }
        if (v.shot_request) {
            char path[1200];
            v.shot_request = 0;
            snprintf(path, sizeof path, "%s/fastphong-%03d.png", shots, shot_no++);
            if (fpv_save_image(path, buf, W, H, stride) == 0)
                fprintf(stderr, "fastphong-viewer: saved %s\n", path);
        }

        viewport(0, 0, W, H);
        raster_pos(-1, -1);
        draw_pixels(W, H, 0x1908 /* GL_RGBA */, 0x1401 /* GL_UNSIGNED_BYTE */, buf);
        if (check) {
            /* what the window shows, against fastphong's buffer */
            size_t k, diff = 0, len = strlen(hashes);
            glfwGetFramebufferSize(win, &fw, &fh);
            if (fw != W || fh != H) {
                diff = (size_t)W * H;
            } else {
                read_pixels(0, 0, W, H, 0x1908, 0x1401, shown);
                for (k = 0; k < (size_t)W * H; k++)   /* RGB; window alpha may be absent */
                    diff += memcmp(shown + 4 * k, buf + 4 * k, 3) != 0;
            }
            mismatched += diff != 0;
            if (len + 24 < sizeof hashes)
                snprintf(hashes + len, sizeof hashes - len, "%s\"%016llx\"", n ? ", " : "",
                         (unsigned long long)fnv1a(shown, (size_t)W * H * 4, 4, 3));
        }
        glfwSwapBuffers(win);
        glfwPollEvents();
        if (frames <= 0 && glfwGetTime() - t_last > 0.25) {
            snprintf(title, sizeof title, "fastphong - %s, %s traversal - %.1f ms",
                     shade_names[v.shade], trav_names[v.trav], ms);
            glfwSetWindowTitle(win, title);
            t_last = glfwGetTime();
        }
        if (n < nacts)
            script_action(win, &v, acts[n]);
        n++;
    }
    if (frames > 0 && status == FP_EXIT_OK)
        printf("{\"frames\":%d, \"last_ms\":%.3f, \"shading\":\"%s\", \"width\":%d, "
               "\"height\":%d, \"hud\":%d, \"heatmap\":%d, \"screenshots\":%d, "
               "\"mismatched_frames\":%d, \"window_hashes\":[%s]}\n",
               n, ms, shade_names[v.shade], W, H, v.hud, v.heat, shot_no,
               check ? mismatched : -1, hashes);
    if (check && mismatched)
        status = FP_EXIT_FAILURE;
done:
    if (ctx) fp_context_destroy(ctx);
    fp_scene_free(&base);
    free(heat.diff);
    free(shown);
    free(script_buf);
    glfwDestroyWindow(win);
    glfwTerminate();
    return status;
}
