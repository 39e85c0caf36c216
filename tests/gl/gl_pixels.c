/* gl_pixels: the raster position, glBitmap and glDrawPixels.
 *   raster positions: every glRasterPos form, the window coordinates,
 *     w, distance, colour and texture coordinates read back; clipped by
 *     the view volume and a user clip plane (invalid, the rest kept);
 *     lit raster colours (a positional light, colour material); the depth
 *     range; glPushAttrib(GL_CURRENT_BIT); errors;
 *   bitmaps: alignment 1 and 4, LSB_FIRST, row length with skipped rows
 *     and pixels, fractional origins, moves, NULL bitmaps, off the buffer's
 *     edges, outside the viewport, an invalid raster position, display
 *     lists (unpacked when compiled); depth-tested bitmaps, bitmaps through
 *     the alpha test, the colour mask, the scissor, fog and blending;
 *   glDrawPixels: GL_RGBA, GL_RGB, GL_BGRA, GL_LUMINANCE,
 *     GL_LUMINANCE_ALPHA, GL_ALPHA as GL_UNSIGNED_BYTE, GL_FLOAT and
 *     GL_UNSIGNED_SHORT, the signed types, unpack alignment / row length / skips, zoom of
 *     either sign, blending, a depth-tested image, a display list;
 *     GL_DEPTH_COMPONENT images seen through a depth-tested quad; errors;
 *   both through the stencil test and operations;
 *   glCopyPixels of colour (zooms, an overlapping copy, alpha and depth
 *     tests) and of depth;
 *   the pixel transfer's scale and bias (colour, depth) in glDrawPixels,
 *     glCopyPixels and glReadPixels, its state; pixel maps (GL_MAP_COLOR),
 *     set and read back in every type.
 * Zooms have odd denominators (3, -2, 1.4, 0.6, -1.4) and raster
 * positions are integers or far from .5 so that no pixel centre falls on
 * a zoomed pixel's edge (GL's tie, where libraries may differ). */
#include "gltest.h"
#include <GL/glu.h>

#define W 128
#define H 128

static void rp(const char *tag)
{
    printf("-- %s\n", tag);
    gt_geti("valid", GL_CURRENT_RASTER_POSITION_VALID, 1);
    gt_getf("position", GL_CURRENT_RASTER_POSITION, 4);
    gt_getf("distance", GL_CURRENT_RASTER_DISTANCE, 1);
    gt_getf("color", GL_CURRENT_RASTER_COLOR, 4);
    gt_getf("texcoords", GL_CURRENT_RASTER_TEXTURE_COORDS, 4);
    gt_err(tag);
}

static void pixel_ortho(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void raster_positions(void)
{
    static const GLshort sv[4] = { 3, 4, 0, 1 };
    static const GLint iv[3] = { 5, 6, 0 };
    static const GLfloat fv[4] = { 0.5f, 1.5f, 0.25f, 2.0f };
    static const GLdouble dv[2] = { 7.25, 8.75 };
    static const GLfloat lpos[4] = { 1, 2, 3, 1 }, amb[4] = { 0.1f, 0.1f, 0.2f, 1 };
    static const GLfloat dif[4] = { 0.8f, 0.6f, 0.4f, 0.7f }, spec[4] = { 0.5f, 0.5f, 0.5f, 1 };
    static const GLdouble plane[4] = { 1, 0, 0, -40 };
    rp("initial");
    pixel_ortho();
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glRasterPos2f(10.25f, 20.75f); rp("2f");
    glColor3f(1, 0, 0);   /* the raster colour stays until the next glRasterPos */
    gt_getf("raster color after glColor", GL_CURRENT_RASTER_COLOR, 4);
    glRasterPos2sv(sv); rp("2sv");
    glRasterPos3iv(iv); rp("3iv");
    glRasterPos4fv(fv); rp("4fv");
    glRasterPos2dv(dv); rp("2dv");
    glRasterPos3d(100, 50, -0.5); rp("3d");
    glRasterPos4i(20, 30, 0, 2); rp("4i");
    glRasterPos2i(-1, 5); rp("2i outside (left)");
    glRasterPos3f(10, 10, 2); rp("3f outside (far)");
    glRasterPos2i(W, H); rp("on the right and top edges");
    glRasterPos2s(0, 0); rp("origin");
    /* a user clip plane, x >= 40 */
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glRasterPos2i(30, 30); rp("clip plane: outside");
    glRasterPos2i(50, 30); rp("clip plane: inside");
    glDisable(GL_CLIP_PLANE0);
    /* perspective, depth range */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1, 2, 6, 0, 0, 0, 0, 1, 0);
    glDepthRange(0.2, 0.8);
    glRasterPos3f(0.5f, -0.25f, 1.0f); rp("perspective");
    glRasterPos3f(0, 0, 7.5f); rp("perspective, behind the near plane");
    glRasterPos4f(1, 1, 1, 0.5f); rp("perspective, w 0.5");
    glDepthRange(0, 1);
    /* lighting: a positional light, specular, colour material, under an
     * identity modelview (Mesa 22.3 lights raster positions with a stale
     * inverse modelview otherwise: measured, 0.02 0.02 0.04 for 0.82 0.62
     * 0.44 under gluLookAt; fastphong is checked against itself below) */
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glNormal3f(0.267261f, 0.534522f, 0.801784f);
    glRasterPos3f(0.2f, 0.1f, -3.3f); rp("lit");
    glNormal3f(0, 0.6f, 0.8f);
    glShadeModel(GL_FLAT);
    glRasterPos3f(-0.4f, 0.3f, -2.5f); rp("lit, flat");
    glShadeModel(GL_SMOOTH);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.1f, 0.9f, 0.3f, 0.5f);
    glRasterPos3f(0.2f, 0.1f, -3.3f); rp("lit, colour material");
    glDisable(GL_COLOR_MATERIAL);
    glNormal3f(0, 0, -1);   /* facing away: ambient only */
    glRasterPos3f(0.2f, 0.1f, -3.3f); rp("lit, facing away");
    if (gt_is_fastphong()) {
        /* the same point, normal and light under a modelview: equal colour */
        GLfloat a[4], b[4];
        int k;
        glNormal3f(0.267261f, 0.534522f, 0.801784f);
        glRasterPos3f(0.2f, 0.1f, -3.3f);
        glGetFloatv(GL_CURRENT_RASTER_COLOR, a);
        glTranslatef(1, -2, 0.5f);
        glRotatef(90, 0, 0, 1);   /* exact in float: (x, y) -> (-y, x) */
        {
            static const GLfloat lp[4] = { 4, 0, 2.5f, 1 };   /* eye (1, 2, 3), lpos */
            glLightfv(GL_LIGHT0, GL_POSITION, lp);
            glNormal3f(0.534522f, -0.267261f, 0.801784f);
            glRasterPos3f(2.1f, 0.8f, -3.8f);
            glGetFloatv(GL_CURRENT_RASTER_COLOR, b);
        }
        for (k = 0; k < 4; k++)
            if (!(b[k] > a[k] - 1e-5f && b[k] < a[k] + 1e-5f)) {
                printf("FAIL: lit raster colour under a modelview %g, without %g\n", b[k], a[k]);
                exit(1);
            }
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    }
    glDisable(GL_LIGHTING);
    /* glPushAttrib(GL_CURRENT_BIT) keeps the raster position */
    pixel_ortho();
    glColor3f(0.5f, 0.25f, 0.75f);
    glRasterPos2i(12, 34);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(1, 1, 1);
    glRasterPos2i(-5, 0);
    rp("pushed, then invalid");
    glPopAttrib();
    rp("popped");
    glBegin(GL_POINTS);
    glRasterPos2i(1, 1);
    glEnd();
    gt_err("glRasterPos between glBegin and glEnd");
}

/* a 13 x 9 glyph: an 'F' in a frame, one row per line, MSB first */
static const char *glyph[9] = {
    "1111111111111",
    "1...........1",
    "1.1111111...1",
    "1.1.........1",
    "1.11111.....1",
    "1.1.........1",
    "1.1.......1.1",
    "1.........1.1",
    "1111111111111",
};

/* Pack the glyph (top row last: GL's bitmaps are bottom-up) into rows of
 * rowbytes bytes, lsb: LSB first, starting at bit skip of each row and
 * skiprows rows down. */
static void pack(unsigned char *out, size_t n, int rowbytes, int lsb, int skip, int skiprows)
{
    int i, j;
    memset(out, 0, n);
    for (j = 0; j < 9; j++)
        for (i = 0; i < 13; i++) {
            int b = skip + i;
            unsigned char *p = out + (size_t)(j + skiprows) * rowbytes + b / 8;
            if (glyph[8 - j][i] != '1') continue;
            *p |= (unsigned char)(lsb ? 1u << (b & 7) : 0x80u >> (b & 7));
        }
    /* noise in the skipped bits, which must not show */
    for (j = 0; j < skiprows; j++) out[(size_t)j * rowbytes] = 0xff;
    if (skip) for (j = 0; j < 9; j++) out[(size_t)(j + skiprows) * rowbytes] |= 0x80;
}

static void bitmaps(void)
{
    unsigned char b1[9 * 2], b4[9 * 4], bl[9 * 2], bs[12 * 4];
    GLuint list;
    pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    pack(b1, sizeof b1, 2, 0, 0, 0);
    pack(b4, sizeof b4, 4, 0, 0, 0);
    pack(bl, sizeof bl, 2, 1, 0, 0);
    pack(bs, sizeof bs, 4, 0, 3, 2);   /* row length 27 (4 bytes at alignment 4) */
    glColor3f(1, 1, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(4, 4);
    glBitmap(13, 9, 0, 0, 15, 0, b1);
    glColor3f(0, 1, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glRasterPos2i(4, 16);
    glBitmap(13, 9, 0, 0, 15, 0, b4);   /* alignment 4: rows of 4 bytes */
    glBitmap(13, 9, 0, 0, 15, 2, b4);   /* moved on by the first */
    gt_getf("after two bitmaps", GL_CURRENT_RASTER_POSITION, 4);
    glColor3f(1, 0.5f, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glRasterPos2i(50, 4);
    glBitmap(13, 9, 0, 0, 0, 0, bl);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glColor3f(0.5f, 1, 0.5f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 27);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glRasterPos2i(70, 4);
    glBitmap(13, 9, 0, 0, 0, 0, bs);
    gt_geti("unpack row length", GL_UNPACK_ROW_LENGTH, 1);
    gt_geti("unpack skip pixels", GL_UNPACK_SKIP_PIXELS, 1);
    gt_geti("unpack skip rows", GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* fractional positions and origins: floor(xr - xo) */
    glColor3f(1, 0.3f, 0.8f);
    glRasterPos2f(90.7f, 4.2f);
    glBitmap(13, 9, 0.3f, -0.6f, 0, 0, b1);
    glRasterPos2f(90.2f, 16.9f);
    glBitmap(13, 9, 2.6f, 0.75f, 0, 0, b1);
    /* within 1e-4 below an integer: Mesa's floor(xr - xo + 1e-4) */
    glRasterPos2f(100.99996f, 28.99996f);
    glBitmap(13, 9, 0, 0, 0, 0, b1);
    /* a string: moves, a NULL bitmap for a space */
    glColor3f(1, 1, 1);
    glRasterPos2i(4, 40);
    glBitmap(13, 9, 0, 0, 14, 0, b1);
    glBitmap(0, 0, 0, 0, 10, 0, NULL);
    glBitmap(13, 9, 0, 0, 14, 1, b1);
    glBitmap(13, 9, 0, 0, 14, -1, b1);
    gt_getf("after a string", GL_CURRENT_RASTER_POSITION, 4);
    /* off the edges: the origin left of and below the buffer, and a
     * raster position moved outside it by glBitmap (it stays valid) */
    glColor3f(0.3f, 0.6f, 1);
    glRasterPos2i(2, 60);
    glBitmap(13, 9, 7, 0, 0, 0, b1);
    glRasterPos2i(120, 2);
    glBitmap(13, 9, 0, 4, 0, 0, b1);
    glRasterPos2i(10, 70);
    glBitmap(0, 0, 0, 0, -16, 0, NULL);
    gt_geti("moved off the buffer: valid", GL_CURRENT_RASTER_POSITION_VALID, 1);
    gt_getf("moved off the buffer", GL_CURRENT_RASTER_POSITION, 4);
    glBitmap(13, 9, 0, 0, 0, 0, b1);
    /* an invalid raster position draws nothing and does not move */
    glRasterPos2i(-3, 80);
    glBitmap(13, 9, -10, 0, 5, 5, b1);
    gt_getf("invalid, after glBitmap", GL_CURRENT_RASTER_POSITION, 4);
    /* outside the viewport (but in the buffer): drawn */
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glRasterPos2i(60, 60);
    glColor3f(1, 0.2f, 0.2f);
    glRasterPos2i(60, 60);
    glBitmap(13, 9, 0, 0, 0, 0, b1);
    pixel_ortho();
    /* a display list: unpacked at compile time (alignment 1), called
     * with alignment 4; the raster position inside the list */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColor3f(0.9f, 0.9f, 0.2f);
    glRasterPos2i(40, 100);
    glBitmap(13, 9, 0, 0, 16, 0, b1);
    glBitmap(13, 9, 0, 0, 16, 0, b1);
    glEndList();
    gt_getf("compiled, not executed", GL_CURRENT_RASTER_POSITION, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glCallList(list);
    gt_getf("after the list", GL_CURRENT_RASTER_POSITION, 4);
    glTranslatef(0, 12, 0);
    glCallList(list);
    glLoadIdentity();
    glDeleteLists(list, 1);
    /* errors */
    glBitmap(-1, 9, 0, 0, 0, 0, b1);
    gt_err("glBitmap negative width");
    glBegin(GL_POINTS);
    glBitmap(13, 9, 0, 0, 0, 0, b1);
    glEnd();
    gt_err("glBitmap between glBegin and glEnd");
    gt_save_read("bitmaps", W, H);
}

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

/* Mesa 22.3 keeps bitmaps in a cache and draws them at the next flush
 * with the state of then (measured: a depth-tested bitmap drawn with the
 * depth function set after it); glFlush after a bitmap draws it with its
 * own state, as GL says. */
static void bitmap_ops(void)
{
    unsigned char b1[9 * 2], big[32 * 4];
    int i;
    pack(b1, sizeof b1, 2, 0, 0, 0);
    for (i = 0; i < (int)sizeof big; i++) big[i] = (unsigned char)(i & 1 ? 0xa5 : 0x3c);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    pixel_ortho();
    /* fog: linear, the fog coordinate the raster distance (GL 1.1 sec.
     * 2.12).  fastphong only: Mesa 22.3 fogs bitmaps and pixel rectangles
     * with fog coordinate 0 (measured: f = 1, no fog at distance 60.5) */
    if (gt_is_fastphong()) {
        unsigned char px[4];
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0);
        glFogf(GL_FOG_END, 100);
        glColor3f(1, 1, 1);
        glRasterPos3f(8, 60, 0.5f);   /* distance sqrt(8^2 + 60^2 + 0.5^2) */
        glBitmap(32, 32, 0, 0, 0, 0, big);
        glDisable(GL_FOG);
        glReadPixels(10, 60, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);   /* a 1 bit */
        /* f = (100 - 60.5324) / 100: 0.394676 * 255 = 100.6 */
        if (px[0] < 100 || px[0] > 101 || px[0] != px[1] || px[0] != px[2]) {
            printf("FAIL: fogged bitmap %d %d %d, want 100 or 101\n", px[0], px[1], px[2]);
            exit(1);
        }
        /* and a pixel rectangle (Mesa 22.3: not fogged either) */
        glEnable(GL_FOG);
        glRasterPos3f(8, 60, 0.5f);
        glDrawPixels(1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, big);   /* 0x3c: 60/255 */
        glDisable(GL_FOG);
        glReadPixels(8, 60, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        /* 0.394676 * 60/255 = 0.0929: 23.7 */
        if (px[0] < 23 || px[0] > 24) {
            printf("FAIL: fogged pixel rectangle %d, want 23 or 24\n", px[0]);
            exit(1);
        }
    }
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* depth: a quad at window z 0.5 over the left half; bitmaps in front
     * (z 0.25) and behind (0.75) */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.3f);
    quad(0, 0, 64, 128, 0);
    glColor3f(1, 1, 0);
    glRasterPos3f(56, 8, 0.5f);     /* eye z 0.5: window z 0.25 */
    glBitmap(32, 32, 0, 0, 0, 0, big);
    glColor3f(0, 1, 1);
    glRasterPos3f(56, 48, -0.5f);   /* window z 0.75: hidden on the left */
    glBitmap(32, 32, 0, 0, 0, 0, big);
    glFlush();
    glDepthFunc(GL_GREATER);
    glColor3f(1, 0, 1);
    glRasterPos3f(56, 88, -0.5f);
    glBitmap(32, 32, 0, 0, 0, 0, big);
    glFlush();
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    /* alpha test: passes for one, fails for the other */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(0.2f, 1, 0.2f, 0.6f);
    glRasterPos2i(96, 44);
    glBitmap(13, 9, 0, 0, 0, 0, b1);
    glColor4f(1, 0.2f, 0.2f, 0.4f);
    glRasterPos2i(110, 44);
    glBitmap(13, 9, 0, 0, 0, 0, b1);
    glFlush();
    glDisable(GL_ALPHA_TEST);
    /* colour mask, scissor, stencil (the stencil buffer of an RGBA
     * context with 8 stencil bits is not made here: see gl_stencil) */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor3f(0.8f, 0.8f, 0.8f);
    glRasterPos2i(96, 60);
    glBitmap(32, 32, 0, 0, 0, 0, big);
    glFlush();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(100, 100, 16, 12);
    glColor3f(1, 1, 1);
    glRasterPos2i(96, 96);
    glBitmap(32, 32, 0, 0, 0, 0, big);
    glFlush();
    glDisable(GL_SCISSOR_TEST);
    gt_err("bitmap ops");
    gt_save_read("bitmap_ops", W, H);

    /* blending with the raster colour's alpha (its own image: blending
     * rounds differently, gl_fragment) */
    glClearColor(0.2f, 0.4f, 0.6f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 0.5f, 0, 0.4f);
    glRasterPos2i(8, 8);
    glBitmap(32, 32, 0, 0, 0, 0, big);
    glFlush();
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.3f, 0.3f, 0.1f, 1);
    glRasterPos2i(30, 30);
    glBitmap(32, 32, 0, 0, 0, 0, big);
    glFlush();
    glDisable(GL_BLEND);
    gt_err("bitmap blend");
    gt_save_read("bitmap_blend", W, H);
}

/* a 7 x 5 RGBA test image, in bytes, floats and shorts */
static unsigned char img[5][7][4];
static void make_image(void)
{
    int i, j;
    for (j = 0; j < 5; j++)
        for (i = 0; i < 7; i++) {
            img[j][i][0] = (unsigned char)(30 + 30 * i);
            img[j][i][1] = (unsigned char)(40 + 50 * j);
            img[j][i][2] = (unsigned char)((i * 37 + j * 91) & 255);
            img[j][i][3] = (unsigned char)(255 - 20 * i - 10 * j);
        }
}

/* The image in format f (from RGBA bytes) into out, rows of rowlen
 * pixels padded to align bytes. */
static size_t convert(void *out, GLenum f, GLenum type, int rowlen, int align)
{
    static const int map_rgba[4] = { 0, 1, 2, 3 }, map_bgra[4] = { 2, 1, 0, 3 };
    const int *map = f == GL_BGRA ? map_bgra : map_rgba;
    int n = f == GL_RGBA || f == GL_BGRA ? 4 : f == GL_RGB ? 3 : f == GL_LUMINANCE_ALPHA ? 2 : 1;
    int cs = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4, i, j, k;
    size_t row = (size_t)rowlen * n * cs;
    row = (row + align - 1) / align * align;
    memset(out, 0, row * 5);
    for (j = 0; j < 5; j++)
        for (i = 0; i < 7; i++)
            for (k = 0; k < n; k++) {
                int ch = f == GL_ALPHA ? 3 : f == GL_LUMINANCE ? 0 : f == GL_LUMINANCE_ALPHA ? (k ? 3 : 0) : map[k];
                unsigned char v = img[j][i][ch];
                unsigned char *p = (unsigned char *)out + (size_t)j * row + ((size_t)i * n + k) * cs;
                if (type == GL_UNSIGNED_BYTE) *p = v;
                else if (type == GL_UNSIGNED_SHORT) { unsigned short s = (unsigned short)(v * 257); memcpy(p, &s, 2); }
                else { float x = v / 255.0f; memcpy(p, &x, 4); }
            }
    return row * 5;
}

static void draw_pixels(void)
{
    static const GLenum formats[6] = { GL_RGBA, GL_RGB, GL_BGRA, GL_LUMINANCE,
                                       GL_LUMINANCE_ALPHA, GL_ALPHA };
    static const float zooms[5][2] = { { 3, 2 }, { -2, 1.4f }, { 1.4f, -3 }, { 0.6f, 0.6f },
                                       { -1.4f, -2 } };
    static unsigned char buf[16 * 5 * 16];
    int f, z;
    GLuint list;
    make_image();
    pixel_ortho();
    glClearColor(0.2f, 0.2f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* every format as bytes (alignment 1), floats and shorts (alignment 4) */
    for (f = 0; f < 6; f++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        convert(buf, formats[f], GL_UNSIGNED_BYTE, 7, 1);
        glRasterPos2i(2 + 10 * f, 2);
        glDrawPixels(7, 5, formats[f], GL_UNSIGNED_BYTE, buf);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        convert(buf, formats[f], GL_FLOAT, 7, 4);
        glRasterPos2i(2 + 10 * f, 9);
        glDrawPixels(7, 5, formats[f], GL_FLOAT, buf);
        convert(buf, formats[f], GL_UNSIGNED_SHORT, 7, 4);
        glRasterPos2i(2 + 10 * f, 16);
        glDrawPixels(7, 5, formats[f], GL_UNSIGNED_SHORT, buf);
    }
    /* signed types: negative components clamp to 0 */
    {
        static const signed char sb[7 * 4] = { 0, 64, 127, -128, 10, 100, -5, 127, 1, 2, 3, 4,
                                               50, 60, 70, 80, -1, 126, 33, 99, 127, 0, 90, 45,
                                               20, 40, 60, 127 };
        short ss[7 * 4];
        int si[7 * 4], k;
        for (k = 0; k < 7 * 4; k++) { ss[k] = (short)(sb[k] * 258); si[k] = sb[k] * 16909320; }
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glRasterPos2i(64, 2);
        glDrawPixels(7, 1, GL_RGBA, GL_BYTE, sb);
        glRasterPos2i(64, 3);
        glDrawPixels(7, 1, GL_RGBA, GL_SHORT, ss);
        glRasterPos2i(64, 4);
        glDrawPixels(7, 1, GL_RGBA, GL_INT, si);
        glRasterPos2i(64, 5);
        glDrawPixels(14, 1, GL_LUMINANCE_ALPHA, GL_BYTE, sb);
    }
    /* GL_BGR, GL_RED, GL_GREEN, GL_BLUE; GL_UNSIGNED_INT; the packed
     * 8_8_8_8 types */
    {
        static const GLenum one[4] = { GL_BGR, GL_RED, GL_GREEN, GL_BLUE };
        unsigned int ui[7 * 4];
        int k;
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (k = 0; k < 4; k++) {
            glRasterPos2i(64, 7 + k);
            glDrawPixels(7, 1, one[k], GL_UNSIGNED_BYTE, img[k]);
        }
        for (k = 0; k < 7 * 4; k++) ui[k] = img[1][k / 4][k % 4] * 16843009u;
        glRasterPos2i(64, 11);
        glDrawPixels(7, 1, GL_RGBA, GL_UNSIGNED_INT, ui);
        for (k = 0; k < 7; k++)
            ui[k] = (unsigned)img[2][k][0] << 24 | (unsigned)img[2][k][1] << 16 |
                    (unsigned)img[2][k][2] << 8 | img[2][k][3];
        glRasterPos2i(64, 12);
        glDrawPixels(7, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, ui);
        glRasterPos2i(64, 13);
        glDrawPixels(7, 1, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, ui);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
        glRasterPos2i(64, 14);
        glDrawPixels(7, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, ui);
        glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
    gt_err("formats");
    /* zooms of either sign (the image of each starts at the raster
     * position and grows in the zoom's direction) */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    for (z = 0; z < 5; z++) {
        convert(buf, GL_RGBA, GL_UNSIGNED_BYTE, 7, 4);
        glPixelZoom(zooms[z][0], zooms[z][1]);
        glRasterPos2i(zooms[z][0] > 0 ? 2 + 24 * z : 20 + 24 * z, zooms[z][1] > 0 ? 26 : 50);
        glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    }
    gt_getf("zoom x", GL_ZOOM_X, 1);
    gt_getf("zoom y", GL_ZOOM_Y, 1);
    /* zoomed past the buffer's edges */
    glPixelZoom(3, 3);
    glRasterPos2i(110, 110);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glPixelZoom(-3, -3);
    glRasterPos2i(10, 54);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glPixelZoom(1, 1);
    /* a sub-image: row length 16, skip 2 rows and 3 pixels, alignment 8 */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    {
        static unsigned char big[8][16][3];
        int i, j;
        for (j = 0; j < 8; j++)
            for (i = 0; i < 16; i++) {
                big[j][i][0] = (unsigned char)(i * 16);
                big[j][i][1] = (unsigned char)(j * 32);
                big[j][i][2] = (unsigned char)(i >= 3 && i < 10 && j >= 2 && j < 7 ? 255 : 0);
            }
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
        glRasterPos2i(2, 60);
        glDrawPixels(7, 5, GL_RGB, GL_UNSIGNED_BYTE, big);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* the fractional raster position (rounded) */
    convert(buf, GL_RGBA, GL_UNSIGNED_BYTE, 7, 4);
    glPixelZoom(2, 2);
    glRasterPos2f(20.3f, 60.8f);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    /* depth test with the raster z: a quad at window z 0.5 on the left */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.5f, 0.5f, 0.5f);
    quad(40, 60, 56, 90, 0);
    glPixelZoom(3, 3);
    glRasterPos3f(36, 62, -0.5f);   /* behind: shows right of x = 56 only */
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glRasterPos3f(36, 76, 0.5f);    /* in front */
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glDisable(GL_DEPTH_TEST);
    glPixelZoom(1, 1);
    /* a display list: the pixels unpacked when compiled */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glRasterPos2i(70, 62);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glEndList();
    memset(buf, 0, sizeof buf);
    glPixelZoom(2, -2);
    glRasterPos2i(80, 90);
    glCallList(list);   /* its own glRasterPos; the zoom of now */
    glPixelZoom(1, 1);
    glDeleteLists(list, 1);
    /* errors */
    glDrawPixels(-1, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    gt_err("glDrawPixels negative width");
    glDrawPixels(7, 5, 0x1234, GL_UNSIGNED_BYTE, buf);
    gt_err("glDrawPixels bad format");
    glDrawPixels(7, 5, GL_RGBA, 0x1234, buf);
    gt_err("glDrawPixels bad type");
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, buf);
    gt_err("glDrawPixels packed type of another format");
    glDrawPixels(7, 5, GL_RGB, GL_BITMAP, buf);
    gt_err("glDrawPixels GL_BITMAP colour");
    glBegin(GL_POINTS);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glEnd();
    gt_err("glDrawPixels between glBegin and glEnd");
    /* compiled, the errors come at the list's execution (the first sticks) */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawPixels(7, 5, GL_RGBA, 0x1234, buf);
    gt_err("compiled glDrawPixels bad type");
    glBitmap(-1, 2, 0, 0, 0, 0, buf);
    glDrawPixels(-1, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glEndList();
    gt_err("compiled errors");
    glCallList(list);
    gt_err("compiled errors, executed");
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glBitmap(-1, 2, 0, 0, 0, 0, buf);
    gt_err("glBitmap bad size, compiled and executed");
    glEndList();
    glCallList(list);
    gt_err("glBitmap bad size, executed again");
    glDeleteLists(list, 1);
    gt_save_read("drawpixels", W, H);

    /* blending (its own image: blending rounds differently, gl_fragment) */
    glClearColor(0.2f, 0.4f, 0.6f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    convert(buf, GL_RGBA, GL_UNSIGNED_BYTE, 7, 4);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPixelZoom(3, 3);
    glRasterPos2i(10, 10);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glBlendFunc(GL_ONE, GL_ONE);
    glRasterPos2i(20, 18);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glDisable(GL_BLEND);
    glPixelZoom(1, 1);
    gt_err("drawpixels blend");
    gt_save_read("drawpixels_blend", W, H);
}

static void draw_depth(void)
{
    static float dep[16][24];
    static unsigned char dub[16][24];
    int i, j;
    pixel_ortho();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (j = 0; j < 16; j++)
        for (i = 0; i < 24; i++) {
            /* away from the probe quads' depths 0.5 and 0.3 */
            dep[j][i] = 0.05f + 0.9f * ((i * 7 + j * 11) % 23) / 22.0f;
            if (dep[j][i] > 0.45f && dep[j][i] < 0.55f) dep[j][i] = 0.6f;
            if (dep[j][i] > 0.25f && dep[j][i] < 0.35f) dep[j][i] = 0.2f;
            dub[j][i] = (unsigned char)(dep[j][i] * 255.0f + 0.5f);
        }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor3f(0.9f, 0.2f, 0.2f);
    glRasterPos2i(4, 4);
    glDrawPixels(24, 16, GL_DEPTH_COMPONENT, GL_FLOAT, dep);
    glPixelZoom(2, 3);
    glColor3f(0.2f, 0.9f, 0.2f);
    glRasterPos2i(40, 4);
    glDrawPixels(24, 16, GL_DEPTH_COMPONENT, GL_FLOAT, dep);
    glPixelZoom(-2, 2);
    glColor3f(0.2f, 0.2f, 0.9f);
    glRasterPos2i(124, 60);
    glDrawPixels(24, 16, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, dub);
    glPixelZoom(1, 1);
    glDepthFunc(GL_LESS);
    gt_err("depth pixels");
    /* probe the depths with quads at window z 0.5 (left half) and 0.3 */
    glColor3f(1, 1, 1);
    quad(0, 0, 64, 128, 0);
    glColor3f(1, 1, 0);
    quad(64, 0, 128, 128, 0.4f);
    glDisable(GL_DEPTH_TEST);
    gt_save_read("drawdepth", W, H);
}

/* glCopyPixels: colour with zooms, an overlapping copy, through the
 * alpha test and the depth test; depth copied and probed by a quad. */
static void copy_pixels(void)
{
    static float dep[8][12];
    int i, j;
    make_image();
    pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelZoom(2, 2);
    glRasterPos2i(2, 2);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);   /* 14 x 10 at (2, 2) */
    glPixelZoom(1, 1);
    glRasterPos2i(30, 2);
    glCopyPixels(2, 2, 14, 10, GL_COLOR);
    glPixelZoom(3, -2);
    glRasterPos2i(50, 40);
    glCopyPixels(2, 2, 14, 10, GL_COLOR);
    glPixelZoom(-1.4f, 1.4f);
    glRasterPos2i(126, 2);
    glCopyPixels(2, 2, 14, 10, GL_COLOR);
    glPixelZoom(1, 1);
    /* overlapping: read first, then drawn */
    glRasterPos2i(5, 4);
    glCopyPixels(2, 2, 14, 10, GL_COLOR);
    /* the alpha test on the copied alpha; the depth test at the raster z */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.85f);
    glRasterPos2i(2, 50);
    glCopyPixels(2, 2, 14, 10, GL_COLOR);
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.5f, 0.5f, 0.5f);
    quad(20, 45, 28, 70, 0);
    glRasterPos3f(20, 50, -0.5f);   /* behind the quad: right of it only */
    glCopyPixels(2, 2, 14, 10, GL_COLOR);
    /* depth: an image of depths, copied with zoom, probed at 0.5 */
    for (j = 0; j < 8; j++)
        for (i = 0; i < 12; i++) dep[j][i] = (i + j) % 3 == 0 ? 0.2f : 0.8f;
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.9f, 0.9f, 0.2f);
    glRasterPos2i(2, 80);
    glDrawPixels(12, 8, GL_DEPTH_COMPONENT, GL_FLOAT, dep);
    glColor3f(0.2f, 0.9f, 0.9f);
    glPixelZoom(2, 2);
    glRasterPos2i(30, 80);
    glCopyPixels(2, 80, 12, 8, GL_DEPTH);
    glPixelZoom(1, 1);
    glDepthFunc(GL_LESS);
    glColor3f(0.9f, 0.2f, 0.9f);
    quad(0, 76, 128, 128, 0);
    glDisable(GL_DEPTH_TEST);
    /* errors */
    glCopyPixels(0, 0, -1, 4, GL_COLOR);
    gt_err("glCopyPixels negative width");
    glCopyPixels(0, 0, 4, 4, GL_RGBA);
    gt_err("glCopyPixels bad type");
    gt_err("copy pixels");
    gt_save_read("copypixels", W, H);
}

/* The pixel transfer: scale and bias of colours and depth in
 * glDrawPixels (also of a list compiled before it is set), glCopyPixels
 * and glReadPixels; GL_MAP_COLOR with GL's initial maps; the state's
 * queries and glPushAttrib(GL_PIXEL_MODE_BIT). */
static void transfer(void)
{
    static float dep[4][6];
    unsigned char rb[4 * 4 * 4];
    float rf[4 * 4];
    GLuint list;
    int i, j;
    make_image();
    pixel_ortho();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* GL_MAP_COLOR through the initial maps (one entry, 0): all 0.  Only
     * fastphong: Mesa 22.3 leaves some pixels unmapped (measured: 35 of
     * 140, with blue and alpha as without the map) */
    if (gt_is_fastphong()) {
        unsigned char m[4] = { 1, 1, 1, 1 };
        glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
        glRasterPos2i(4, 30);
        glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
        glReadPixels(6, 33, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, m);
        if (m[0] || m[1] || m[2] || m[3]) {
            printf("FAIL: GL_MAP_COLOR: %d %d %d %d, want 0\n", m[0], m[1], m[2], m[3]);
            exit(1);
        }
    }
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos2i(60, 4);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEndList();
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.3f);
    glPixelTransferf(GL_BLUE_SCALE, -1);
    glPixelTransferf(GL_BLUE_BIAS, 1);
    glPixelTransferi(GL_ALPHA_SCALE, 2);
    glPixelZoom(2, 2);
    glRasterPos2i(4, 4);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glRasterPos2i(20, 4);
    glDrawPixels(7, 5, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, img);
    glCallList(list);   /* the transfer of now */
    glPixelZoom(1, 1);
    glRasterPos2i(80, 4);
    glCopyPixels(4, 4, 14, 10, GL_COLOR);   /* the transfer again */
    gt_getf("red scale", GL_RED_SCALE, 1);
    gt_getf("green bias", GL_GREEN_BIAS, 1);
    gt_getf("blue scale", GL_BLUE_SCALE, 1);
    gt_getf("alpha scale", GL_ALPHA_SCALE, 1);
    /* glReadPixels through it too (of an area drawn without it) */
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(100, 100, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, rb);
    printf("read with the transfer: %d %d %d %d\n", rb[0], rb[1], rb[2], rb[3]);
    glReadPixels(100, 100, 2, 2, GL_BGRA, GL_FLOAT, rf);
    printf("read with the transfer, BGRA float: %.5g %.5g %.5g %.5g\n", rf[0], rf[1], rf[2], rf[3]);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glPixelTransferi(GL_INDEX_SHIFT, 3);
    glPixelTransferi(GL_INDEX_OFFSET, -2);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    gt_geti("map color", GL_MAP_COLOR, 1);
    gt_geti("map stencil", GL_MAP_STENCIL, 1);
    gt_geti("index shift", GL_INDEX_SHIFT, 1);
    gt_geti("index offset", GL_INDEX_OFFSET, 1);
    gt_getf("depth scale", GL_DEPTH_SCALE, 1);
    gt_getf("depth bias", GL_DEPTH_BIAS, 1);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    /* depth scale and bias: 0.2 and 0.8 become 0.35 and 0.65, probed at 0.5 */
    for (j = 0; j < 4; j++)
        for (i = 0; i < 6; i++) dep[j][i] = (i + j) & 1 ? 0.2f : 0.8f;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(1, 1, 0);
    glPixelZoom(3, 3);
    glRasterPos2i(4, 60);
    glDrawPixels(6, 4, GL_DEPTH_COMPONENT, GL_FLOAT, dep);
    glReadPixels(4, 60, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, rf);
    printf("depth read with the transfer: %.3f %.3f %.3f %.3f\n", rf[0], rf[1], rf[2], rf[3]);
    glPixelZoom(1, 1);
    glDepthFunc(GL_LESS);
    glColor3f(0, 0.5f, 1);
    quad(0, 56, 40, 80, 0);
    glDisable(GL_DEPTH_TEST);
    glPopAttrib();
    gt_geti("map color, popped", GL_MAP_COLOR, 1);
    gt_getf("depth scale, popped", GL_DEPTH_SCALE, 1);
    gt_getf("red scale, popped", GL_RED_SCALE, 1);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_BLUE_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelTransferf(GL_ZOOM_X, 1);
    gt_err("glPixelTransfer bad pname");
    /* pixel maps: GL_MAP_COLOR through maps of sizes 4, 2, 3, 2 given as
     * floats, unsigned ints and shorts; read back; their errors */
    {
        static const GLfloat mr[4] = { 1, 0.5f, 0.25f, 0 }, mii[4] = { 3, 1, 7, 1000.5f };
        static const GLuint mg[2] = { 858993459u, 4294967295u };   /* 0.2, 1 */
        static const GLushort mb[3] = { 65535, 13107, 0 }, ma[2] = { 32768, 65535 };
        GLfloat gf[4];
        GLuint gu[4];
        GLushort gs[4];
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, mr);
        glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 2, mg);
        glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 3, mb);
        glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 2, ma);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, mii);
        gt_err("pixel maps");
        /* fastphong only: Mesa 22.3 (Gallium) looks the maps up at
         * floor(c * size) and maps R and G only (measured: B and A come
         * out unmapped); GL: index round(c * (size - 1)) into each map */
        if (gt_is_fastphong()) {
            static const unsigned char in[4] = { 60, 255, 128, 0 };
            unsigned char o[4], keep[4];
            glReadPixels(120, 120, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, keep);
            glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
            glRasterPos2i(120, 120);
            glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, in);
            glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
            glReadPixels(120, 120, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, o);
            /* R: 60/255 * 3 = 0.71 -> 1: 0.5; G: 1 -> 1: 1; B: 128/255 * 2
             * = 1.004 -> 1: 0.2; A: 0 -> 0: 32768/65535 */
            if (o[0] != 128 || o[1] != 255 || o[2] != 51 || o[3] != 128) {
                printf("FAIL: GL_MAP_COLOR %d %d %d %d, want 128 255 51 128\n",
                       o[0], o[1], o[2], o[3]);
                exit(1);
            }
            glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, keep);   /* the picture as before */
        }
        gt_geti("R_TO_R size", GL_PIXEL_MAP_R_TO_R_SIZE, 1);
        gt_geti("B_TO_B size", GL_PIXEL_MAP_B_TO_B_SIZE, 1);
        gt_geti("I_TO_R size", GL_PIXEL_MAP_I_TO_R_SIZE, 1);
        gt_geti("max pixel map", GL_MAX_PIXEL_MAP_TABLE, 1);
        glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, gf);
        printf("R_TO_R: %g %g %g %g\n", gf[0], gf[1], gf[2], gf[3]);
        glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, gf);
        printf("I_TO_I: %g %g %g %g\n", gf[0], gf[1], gf[2], gf[3]);
        glGetPixelMapuiv(GL_PIXEL_MAP_G_TO_G, gu);
        printf("G_TO_G as uint: %u %u\n", gu[0], gu[1]);
        glGetPixelMapusv(GL_PIXEL_MAP_B_TO_B, gs);
        printf("B_TO_B as ushort: %u %u %u\n", gs[0], gs[1], gs[2]);
        glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, gf);
        printf("A_TO_A: %.6g %.6g\n", gf[0], gf[1]);
        gt_err("pixel map queries");
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, mr);
        gt_err("pixel map size 0");
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, mr);
        gt_err("pixel map size 257");
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, mr);
        gt_err("I_TO_R size 3");   /* (Mesa does not check I_TO_I's) */
        glPixelMapfv(GL_ZOOM_X, 2, mr);
        gt_err("pixel map bad map");
        glGetPixelMapfv(GL_ZOOM_X, gf);
        gt_err("get pixel map bad map");
        gt_geti("R_TO_R size after the errors", GL_PIXEL_MAP_R_TO_R_SIZE, 1);
    }
    glDeleteLists(list, 1);
    gt_err("transfer");
    gt_save_read("transfer", W, H);
}

/* Bitmaps and pixel rectangles through the stencil test and operations
 * (a context with 8 stencil bits): they write the stencil, quads and a
 * bitmap are drawn where it holds 1 or 2. */
static void stencil(void)
{
    unsigned char *buf = (unsigned char *)calloc((size_t)W * H, 4), bits[32 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    int i;
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("no stencil context\n");
        exit(1);
    }
    for (i = 0; i < (int)sizeof bits; i++) bits[i] = (unsigned char)(i & 2 ? 0x0f : 0xf3);
    make_image();
    pixel_ortho();
    glClearColor(0, 0, 0.3f, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(1, 1, 1);
    glRasterPos2i(10, 10);
    glBitmap(32, 32, 0, 0, 0, 0, bits);
    glFlush();
    glStencilFunc(GL_ALWAYS, 2, 0xff);
    glPixelZoom(4, 4);
    glRasterPos2i(30, 30);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glColor3f(1, 0, 0);
    quad(0, 0, W, H, 0);
    glStencilFunc(GL_EQUAL, 2, 0xff);
    glColor3f(0, 1, 0);
    quad(0, 0, W, 50, 0);
    /* a bitmap where the stencil is not 0, incrementing it */
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(1, 1, 0);
    glRasterPos2i(20, 20);
    glBitmap(32, 32, 0, 0, 0, 0, bits);
    glFlush();
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 3, 0xff);
    glColor3f(1, 0, 1);
    quad(0, 0, W, H, 0);
    glDisable(GL_STENCIL_TEST);
    gt_err("stencil");
    gt_save_read("stencil", W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
}

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    raster_positions();
    bitmaps();
    bitmap_ops();
    draw_pixels();
    draw_depth();
    copy_pixels();
    transfer();
    OSMesaDestroyContext(ctx);
    free(buf);
    stencil();
    return 0;
}
