/* gl_osmesa: the OSMesa API: formats RGBA, BGRA, ARGB and RGB_565, RGBA
 * images of GL_UNSIGNED_SHORT and GL_FLOAT, OSMESA_Y_UP and OSMESA_ROW_LENGTH, OSMesaGetIntegerv,
 * OSMesaGetColorBuffer, OSMesaGetDepthBuffer, OSMesaGetProcAddress,
 * OSMesaCreateContextAttribs, two contexts switched with MakeCurrent,
 * glReadPixels formats and pack alignment, and
 * bad MakeCurrent arguments.  (Mesa 22.3 accepts a 2^20 x 2^20 image,
 * returns a function for any gl* name, refuses OSMESA_BGR and corrupts
 * memory when a context is bound to an image of another size:
 * gl_fastphong_only checks fastphong there.) */
#include "gltest.h"

#define W 64
#define H 48

static void draw(float shift)
{
    glClearColor(0.2f, 0.3f, 0.4f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f + shift, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.7f);
    glColor3f(0, 0, 1); glVertex2f(-0.2f, 0.9f);
    glEnd();
    glColor3f(1, 1, 0);
    glRectf(-1, 0.7f, -0.7f, 1);   /* marks the top-left corner */
}

static const struct { GLenum f; const char *name; int bpp; GLenum type; } formats[] = {
    { OSMESA_RGBA, "rgba", 4, GL_UNSIGNED_BYTE }, { OSMESA_BGRA, "bgra", 4, GL_UNSIGNED_BYTE },
    { OSMESA_ARGB, "argb", 4, GL_UNSIGNED_BYTE },
    /* 16-bit and float channels (saved rounded to 8 bits) */
    { OSMESA_RGBA, "rgba16", 8, GL_UNSIGNED_SHORT }, { OSMESA_RGBA, "rgbaf", 16, GL_FLOAT },
    /* OSMESA_RGB and OSMESA_BGR: Mesa 22.3 scrambles 3-byte pixels (RGB)
     * or refuses them (BGR); gl_fastphong_only checks that fastphong's
     * equal its RGBA image byte for byte */
    { OSMESA_RGB_565, "rgb565", 2, GL_UNSIGNED_SHORT_5_6_5 },
};

/* 16-bit or float RGBA rounded to 8 bits, for the image file */
static void save_wide(const char *name, const void *p, GLenum type, int w, int h, int rowlen, int yup)
{
    unsigned char *o = (unsigned char *)malloc((size_t)w * h * 4);
    size_t i, n = (size_t)w * 4;
    int y;
    for (y = 0; y < h; y++)
        for (i = 0; i < n; i++) {
            size_t k = (size_t)y * rowlen * 4 + i;
            double v = type == GL_FLOAT ? ((const float *)p)[k] : ((const unsigned short *)p)[k] / 65535.0;
            o[(size_t)y * n + i] = (unsigned char)(v <= 0 ? 0 : v >= 1 ? 255 : (int)(v * 255 + 0.5));
        }
    gt_save_buffer(name, o, w, h, 4, n, yup);
    free(o);
}

/* RGB_565 as 3 bytes per pixel, for the image file */
static void save_565(const char *name, const unsigned short *p, int w, int h, int rowlen)
{
    unsigned char *o = (unsigned char *)malloc((size_t)w * h * 3);
    int x, y;
    for (y = 0; y < h; y++)
        for (x = 0; x < w; x++) {
            unsigned v = p[(size_t)y * rowlen + x];
            unsigned char *d = o + ((size_t)y * w + x) * 3;
            d[0] = (unsigned char)((v >> 11) << 3 | (v >> 13));
            d[1] = (unsigned char)(((v >> 5) & 63) << 2 | ((v >> 9) & 3));
            d[2] = (unsigned char)((v & 31) << 3 | ((v & 31) >> 2));
        }
    gt_save_buffer(name, o, w, h, 3, (size_t)w * 3, 1);
    free(o);
}

int main(int argc, char **argv)
{
    size_t k;
    GLint v;
    gt_init(argc, argv);
    for (k = 0; k < sizeof formats / sizeof formats[0]; k++) {
        int rowlen = W + 7;
        OSMesaContext c = OSMesaCreateContextExt(formats[k].f, 16, 0, 0, NULL);
        unsigned char *b = (unsigned char *)calloc((size_t)rowlen * H, (size_t)formats[k].bpp);
        GLenum type = formats[k].type;
        char name[64];
        int yup;
        printf("%s create: %d\n", formats[k].name, c != NULL);
        if (!OSMesaMakeCurrent(c, b, type, W, H)) {
            printf("%s make current: refused\n", formats[k].name);
            OSMesaDestroyContext(c);
            free(b);
            continue;
        }
        for (yup = 1; yup >= 0; yup--) {
            OSMesaPixelStore(OSMESA_ROW_LENGTH, yup ? 0 : rowlen);
            OSMesaPixelStore(OSMESA_Y_UP, yup);
            draw(0.1f * yup);
            glFinish();
            snprintf(name, sizeof name, "%s_%s", formats[k].name, yup ? "yup" : "ydown_rowlen");
            if (formats[k].f == OSMESA_RGB_565)
                save_565(name, (const unsigned short *)b, W, H, yup ? W : rowlen);
            else if (type != GL_UNSIGNED_BYTE)
                save_wide(name, b, type, W, H, yup ? W : rowlen, yup);
            else
                gt_save_buffer(name, b, W, H, formats[k].bpp,
                               (size_t)(yup ? W : rowlen) * formats[k].bpp, yup);
        }
        OSMesaGetIntegerv(OSMESA_WIDTH, &v); printf("%s width: %d\n", formats[k].name, v);
        OSMesaGetIntegerv(OSMESA_HEIGHT, &v); printf("%s height: %d\n", formats[k].name, v);
        OSMesaGetIntegerv(OSMESA_FORMAT, &v); printf("%s format: %d\n", formats[k].name, v);
        OSMesaGetIntegerv(OSMESA_TYPE, &v); printf("%s type: %d\n", formats[k].name, v);
        OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v); printf("%s row length: %d\n", formats[k].name, v);
        OSMesaGetIntegerv(OSMESA_Y_UP, &v); printf("%s y up: %d\n", formats[k].name, v);
        gt_geti("red bits", GL_RED_BITS, 1);
        gt_geti("green bits", GL_GREEN_BITS, 1);
        gt_geti("alpha bits", GL_ALPHA_BITS, 1);
        gt_geti("depth bits", GL_DEPTH_BITS, 1);
        gt_err(formats[k].name);
        OSMesaDestroyContext(c);
        free(b);
    }
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v); printf("max width: %d\n", v);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v); printf("max height: %d\n", v);

    /* two contexts with their own state, switched; a rebinding to a new size */
    {
        static const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                                       OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0 };
        OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
        OSMesaContext b = OSMesaCreateContextAttribs(attribs, NULL);
        unsigned char *ba = (unsigned char *)calloc(W * H, 4), *bb = (unsigned char *)calloc(W * H, 4);
        unsigned char *big = (unsigned char *)calloc(2 * W * 2 * H, 16);
        GLint w, h, f, bpv;
        void *p;
        printf("attribs context: %d\n", b != NULL);
        OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H);
        glShadeModel(GL_FLAT);
        printf("current is a: %d\n", OSMesaGetCurrentContext() == a);
        OSMesaMakeCurrent(b, bb, GL_UNSIGNED_BYTE, W, H);
        printf("current is b: %d\n", OSMesaGetCurrentContext() == b);
        gt_geti("b shade model", GL_SHADE_MODEL, 1);
        draw(0);
        glFinish();
        OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H);
        gt_geti("a shade model", GL_SHADE_MODEL, 1);
        draw(0.3f);
        glFinish();
        gt_save_buffer("ctx_a", ba, W, H, 4, W * 4, 1);
        gt_save_buffer("ctx_b", bb, W, H, 4, W * 4, 1);
        printf("color buffer: %d", OSMesaGetColorBuffer(a, &w, &h, &f, &p));
        printf(" %d %d %d %d\n", w, h, f, p == ba);
        printf("depth buffer: %d", OSMesaGetDepthBuffer(a, &w, &h, &bpv, &p));
        printf(" %d %d %d\n", w, h, p != NULL);
        /* glReadPixels formats and pack alignment */
        {
            unsigned char px[4 * 3 * 5 + 64];
            GLfloat z[4];
            int i;
            memset(px, 0xab, sizeof px);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(10, 20, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, px);
            printf("rgb align 1:");
            for (i = 0; i < 20; i++) printf(" %d", px[i]);
            printf("\n");
            memset(px, 0xab, sizeof px);
            glPixelStorei(GL_PACK_ALIGNMENT, 8);
            glReadPixels(10, 20, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, px);
            printf("rgb align 8:");
            for (i = 0; i < 28; i++) printf(" %d", px[i]);
            printf("\n");
            glReadPixels(50, 40, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, px);
            printf("bgra: %d %d %d %d\n", px[0], px[1], px[2], px[3]);
            gt_geti("pack alignment", GL_PACK_ALIGNMENT, 1);
            /* colour types: the exact conversions of the 8-bit values */
            {
                GLfloat fv[2 * 4 * 2];
                GLushort us[4 * 3];
                GLuint ui[4 * 4];
                glPixelStorei(GL_PACK_ALIGNMENT, 4);
                glReadPixels(49, 40, 2, 2, GL_RGBA, GL_FLOAT, fv);
                printf("rgba float:");
                for (i = 0; i < 16; i++) printf(" %.9g", fv[i]);
                printf("\n");
                glReadPixels(50, 40, 1, 3, GL_RGB, GL_UNSIGNED_SHORT, us);
                printf("rgb ushort:");
                for (i = 0; i < 12; i++) if (i % 4 != 3) printf(" %u", us[i]);   /* rows: 6 bytes + 2 of padding */
                printf("\n");
                glReadPixels(50, 40, 2, 2, GL_BGRA, GL_UNSIGNED_INT, ui);
                printf("bgra uint:");
                for (i = 0; i < 16; i++) printf(" %u", ui[i]);
                printf("\n");
            }
            glClearDepth(0.25);
            glClear(GL_DEPTH_BUFFER_BIT);
            glReadPixels(3, 3, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, z);
            printf("depth: %.4f %.4f %.4f %.4f\n", z[0], z[1], z[2], z[3]);
        }
        gt_err("contexts");
        /* bad MakeCurrent arguments */
        printf("negative size: %d\n", OSMesaMakeCurrent(a, big, GL_UNSIGNED_BYTE, -5, 10));
        printf("zero size: %d\n", OSMesaMakeCurrent(a, big, GL_UNSIGNED_BYTE, 0, 10));
        printf("null buffer: %d\n", OSMesaMakeCurrent(a, NULL, GL_UNSIGNED_BYTE, 10, 10));
        printf("null context: %d\n", OSMesaMakeCurrent(NULL, big, GL_UNSIGNED_BYTE, 10, 10));
        printf("release: %d\n", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
        printf("current after release: %d\n", OSMesaGetCurrentContext() != NULL);
        printf("proc glBegin: %d\n", OSMesaGetProcAddress("glBegin") != NULL);
        printf("proc glVertex3f: %d\n", OSMesaGetProcAddress("glVertex3f") != NULL);
        printf("proc OSMesaMakeCurrent: %d\n", OSMesaGetProcAddress("OSMesaMakeCurrent") != NULL);
        OSMesaDestroyContext(a);
        OSMesaDestroyContext(b);
        free(ba); free(bb); free(big);
    }
    return 0;
}
