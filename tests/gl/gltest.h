/*
 * gltest.h - helpers of the differential GL programs in tests/gl/.
 *
 * Each program is an ordinary OSMesa program: compiled against the
 * system's GL/gl.h, GL/osmesa.h and GL/glu.h and linked with -lOSMesa.
 * difftest.py runs it twice, on Mesa and through fastphong
 * (LD_LIBRARY_PATH), and compares what it prints (exactly) and the images
 * it dumps (glcompare, per-test thresholds).  Programs print only what both
 * libraries must agree on.
 *
 *   PROGRAM OUTDIR     images go to OUTDIR/NAME.pix (pixel dumps)
 */
#ifndef GLTEST_H
#define GLTEST_H

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Write the pixels of an 8-bit image of w x h pixels with nchan channels,
 * rows bottom-up when bottom_up (flipped so that the dump shows GL's
 * picture), stride bytes apart: a line "fpgl-pixels W H C", then the rows
 * top-down.  The program only dumps what it rendered; glcompare
 * (OpenImageIO) reads the dumps of both runs, compares them and writes
 * PNG images when they differ. */
static inline int gt_write_image(const char *path, const unsigned char *px, int w, int h,
                                 int nchan, size_t stride, int bottom_up)
{
    FILE *f = fopen(path, "wb");
    int y, ok;
    if (!f) return 0;
    ok = fprintf(f, "fpgl-pixels %d %d %d\n", w, h, nchan) > 0;
    for (y = 0; y < h && ok; y++) {
        const unsigned char *row = px + (size_t)(bottom_up ? h - 1 - y : y) * stride;
        ok = fwrite(row, 1, (size_t)w * nchan, f) == (size_t)w * nchan;
    }
    return fclose(f) == 0 && ok;
}

static const char *gt_outdir = ".";

static inline void gt_init(int argc, char **argv)
{
    if (argc > 1) gt_outdir = argv[1];
    setvbuf(stdout, NULL, _IOLBF, 0);
}

/* 1 when the library is fastphong (for checks only it must pass). */
static inline int gt_is_fastphong(void)
{
    const char *r = (const char *)glGetString(GL_RENDERER);
    return r && strstr(r, "fastphong") != NULL;
}

static inline void gt_err(const char *tag)
{
    GLenum e = glGetError();
    printf("%s: error 0x%04x\n", tag, e);
    while (e != GL_NO_ERROR && (e = glGetError()) != GL_NO_ERROR) printf("%s: more 0x%04x\n", tag, e);
}

static inline void gt_geti(const char *tag, GLenum p, int n)
{
    GLint v[16];
    int i;
    memset(v, 0x55, sizeof v);
    glGetIntegerv(p, v);
    printf("%s:", tag);
    for (i = 0; i < n; i++) printf(" %d", v[i]);
    printf("\n");
}

static inline void gt_getf(const char *tag, GLenum p, int n)
{
    GLfloat v[16];
    int i;
    glGetFloatv(p, v);
    printf("%s:", tag);
    for (i = 0; i < n; i++) printf(" %.5g", v[i] == 0.0f ? 0.0f : v[i]);
    printf("\n");
}

/* Save the current RGBA image read with glReadPixels. */
static inline void gt_save_read(const char *name, int w, int h)
{
    unsigned char *px = (unsigned char *)malloc((size_t)w * h * 4);
    char path[1024];
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    snprintf(path, sizeof path, "%s/%s.pix", gt_outdir, name);
    gt_write_image(path, px, w, h, 4, (size_t)w * 4, 1);
    free(px);
}

/* Save a user image of nchan bytes per pixel (after glFinish). */
static inline void gt_save_buffer(const char *name, const unsigned char *px, int w, int h, int nchan,
                           size_t stride, int bottom_up)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.pix", gt_outdir, name);
    gt_write_image(path, px, w, h, nchan, stride, bottom_up);
}

/* A context and an RGBA image of w x h, made current; exits on failure. */
static inline OSMesaContext gt_context(int w, int h, unsigned char **buf)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx) { printf("no context\n"); exit(1); }
    *buf = (unsigned char *)calloc((size_t)w * h, 4);
    if (!OSMesaMakeCurrent(ctx, *buf, GL_UNSIGNED_BYTE, w, h)) { printf("no make current\n"); exit(1); }
    return ctx;
}

#endif
