/*
 * fastphong-viewer - an interactive window on libfastphong (GLFW).
 *
 * fastphong renders every frame into its own RGBA8 buffer; the window only
 * shows that buffer (glDrawPixels, origin bottom-left as both use).  GL is
 * reached through glfwGetProcAddress, so nothing links libGL.
 *
 *   fastphong-viewer [--scene NAME | --scene-file FILE | --mesh FILE]
 *                    [--size WxH] [--frames N] [--check]
 *
 * Keys: 1 flat, 2 Gouraud, 3 Phong, 4 fast Phong; T cycles the traversal;
 * F toggles the 6-point fit; arrows orbit the camera; Esc quits.  The title
 * shows the mode and the frame time.  --frames N renders N frames and exits
 * (prints one JSON line), for scripted runs under xvfb-run; --check also
 * reads the window back after the last frame and exits 1 unless it shows
 * exactly fastphong's image.
 */
#include "fastphong.h"
#include "scene.h"
#include "scenefile.h"
#include <GLFW/glfw3.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*pfn_draw_pixels)(int, int, unsigned, unsigned, const void *);
typedef void (*pfn_raster_pos)(int, int);
typedef void (*pfn_viewport)(int, int, int, int);
typedef void (*pfn_read_pixels)(int, int, int, int, unsigned, unsigned, void *);

static const fp_enum shades[4] = { FP_FLAT, FP_SMOOTH, FP_PHONG, FP_FASTPHONG };
static const char *shade_names[4] = { "flat", "gouraud", "phong", "fastphong" };
static const fp_enum travs[3] = { FP_TRAVERSAL_CWH, FP_TRAVERSAL_PINEDA, FP_TRAVERSAL_BBOX };
static const char *trav_names[3] = { "cwh", "pineda", "bbox" };

typedef struct view {
    int shade, trav, fit;
    double yaw, pitch;       /* orbit of the eye about the scene centre */
} view;

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    view *v = (view *)glfwGetWindowUserPointer(w);
    (void)scancode; (void)mods;
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_4) v->shade = key - GLFW_KEY_1;
    else if (key == GLFW_KEY_T) v->trav = (v->trav + 1) % 3;
    else if (key == GLFW_KEY_F) v->fit = !v->fit;
    else if (key == GLFW_KEY_LEFT) v->yaw -= 0.1;
    else if (key == GLFW_KEY_RIGHT) v->yaw += 0.1;
    else if (key == GLFW_KEY_UP && v->pitch < 1.4) v->pitch += 0.1;
    else if (key == GLFW_KEY_DOWN && v->pitch > -1.4) v->pitch -= 0.1;
    else if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, 1);
}

/* The scene's camera orbited by (yaw, pitch) about its centre. */
static void orbit(const fp_scene *base, const view *v, fp_scene *out)
{
    const float *c = base->camera.center, *e = base->camera.eye;
    double d[3] = { e[0] - c[0], e[1] - c[1], e[2] - c[2] }, r, az, el;
    r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    az = atan2(d[0], d[2]) + v->yaw;
    el = asin(r > 0 ? d[1] / r : 0) + v->pitch;
    if (el > 1.5) el = 1.5;
    if (el < -1.5) el = -1.5;
    *out = *base;
    out->camera.eye[0] = (float)(c[0] + r * cos(el) * sin(az));
    out->camera.eye[1] = (float)(c[1] + r * sin(el));
    out->camera.eye[2] = (float)(c[2] + r * cos(el) * cos(az));
}

static double now_s(void) { return glfwGetTime(); }

int main(int argc, char **argv)
{
    const char *scene = NULL, *file = NULL, *mesh = NULL;
    int W = 800, H = 600, frames = 0, check = 0, mismatch = -1, i, n = 0;
    fp_scene base, sc;
    fp_context *ctx;
    GLFWwindow *win;
    pfn_draw_pixels draw_pixels;
    pfn_raster_pos raster_pos;
    pfn_viewport viewport;
    view v = { 3, 0, 0, 0.0, 0.0 };
    double t_last = 0.0, ms = 0.0;

    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--scene") && i + 1 < argc) scene = argv[++i];
        else if (!strcmp(argv[i], "--scene-file") && i + 1 < argc) file = argv[++i];
        else if (!strcmp(argv[i], "--mesh") && i + 1 < argc) mesh = argv[++i];
        else if (!strcmp(argv[i], "--size") && i + 1 < argc) {
            if (sscanf(argv[++i], "%dx%d", &W, &H) != 2 || W < 1 || H < 1 ||
                W > FP_MAX_SIZE || H > FP_MAX_SIZE) {
                fprintf(stderr, "fastphong-viewer: bad --size\n");
                return 2;
            }
        } else if (!strcmp(argv[i], "--frames") && i + 1 < argc) frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--check")) check = 1;
        else {
            fprintf(stderr, "usage: fastphong-viewer [--scene NAME | --scene-file FILE | "
                            "--mesh FILE] [--size WxH] [--frames N]\n");
            return 2;
        }
    }
    if (fp_scene_load_source("fastphong-viewer", scene, file, mesh, W, H, &base, NULL) != 0)
        return 1;
    if (!glfwInit()) {
        fprintf(stderr, "fastphong-viewer: no display (run under xvfb-run?)\n");
        return 1;
    }
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    win = glfwCreateWindow(W, H, "fastphong", NULL, NULL);
    if (!win) {
        fprintf(stderr, "fastphong-viewer: cannot open a %dx%d window\n", W, H);
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(win);
    glfwSwapInterval(0);
    glfwSetWindowUserPointer(win, &v);
    glfwSetKeyCallback(win, on_key);
    draw_pixels = (pfn_draw_pixels)glfwGetProcAddress("glDrawPixels");
    raster_pos = (pfn_raster_pos)glfwGetProcAddress("glRasterPos2i");
    viewport = (pfn_viewport)glfwGetProcAddress("glViewport");
    ctx = fp_context_create(NULL, W, H, 0, NULL);
    if (!draw_pixels || !raster_pos || !viewport || !ctx) {
        fprintf(stderr, "fastphong-viewer: no GL 1.x entry points or no memory\n");
        glfwTerminate();
        return 1;
    }
    while (!glfwWindowShouldClose(win) && (frames <= 0 || n < frames)) {
        char title[160];
        double t0 = now_s();
        int fw, fh;
        orbit(&base, &v, &sc);
        fp_scene_apply(ctx, &sc, W, H, shades[v.shade]);
        fp_traversal(ctx, travs[v.trav]);
        fp_quadratic(ctx, v.fit ? FP_QUADRATIC_FIT6 : FP_QUADRATIC_TAYLOR_CENTROID);
        fp_clear(ctx, FP_COLOR_BUFFER_BIT | FP_DEPTH_BUFFER_BIT);
        fp_scene_draw(ctx, &sc);
        ms = (now_s() - t0) * 1e3;
        glfwGetFramebufferSize(win, &fw, &fh);
        viewport(0, 0, fw, fh);
        raster_pos(-1, -1);
        draw_pixels(W, H, 0x1908 /* GL_RGBA */, 0x1401 /* GL_UNSIGNED_BYTE */,
                    fp_color_buffer(ctx, NULL, NULL, NULL));
        if (check && frames > 0 && n + 1 == frames) {
            /* what the window shows, against fastphong's buffer */
            pfn_read_pixels read_pixels = (pfn_read_pixels)glfwGetProcAddress("glReadPixels");
            unsigned char *shown = malloc((size_t)W * H * 4);
            const unsigned char *mine = fp_color_buffer(ctx, NULL, NULL, NULL);
            size_t k;
            mismatch = 0;
            if (!read_pixels || !shown || fw != W || fh != H) mismatch = W * H;
            else {
                read_pixels(0, 0, W, H, 0x1908, 0x1401, shown);
                for (k = 0; k < (size_t)W * H; k++)   /* RGB; window alpha may be absent */
                    mismatch += memcmp(shown + 4 * k, mine + 4 * k, 3) != 0;
            }
            free(shown);
        }
        glfwSwapBuffers(win);
        glfwPollEvents();
        if (now_s() - t_last > 0.25) {
            snprintf(title, sizeof title, "fastphong - %s, %s traversal%s - %.1f ms",
                     shade_names[v.shade], trav_names[v.trav],
                     v.shade == 3 ? (v.fit ? ", 6-point fit" : ", Taylor") : "", ms);
            glfwSetWindowTitle(win, title);
            t_last = now_s();
        }
        n++;
    }
    if (frames > 0)
        printf("{\"frames\":%d, \"last_ms\":%.3f, \"shading\":\"%s\", \"width\":%d, "
               "\"height\":%d, \"window_mismatch\":%d}\n", n, ms, shade_names[v.shade], W, H,
               mismatch);
    fp_context_destroy(ctx);
    fp_scene_free(&base);
    glfwDestroyWindow(win);
    glfwTerminate();
    return check && mismatch != 0 ? 1 : 0;
}
