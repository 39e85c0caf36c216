/* gl_readpix: glReadPixels under the pack state (GL 1.1 sec. 4.3.2).
 *   A picture of flat rectangles of exact byte colours (bit-exact on
 *   both libraries) is read back as a sub-rectangle in every colour
 *   format GL 1.1 has for the 8-bit buffer (RGBA, RGB, BGRA, BGR, RED,
 *   GREEN, BLUE, ALPHA, LUMINANCE, LUMINANCE_ALPHA) and the types
 *   GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT (not
 *   luminance: Mesa 22.3 converts the float sum to 32 bits in float,
 *   1.0 to 0) and GL_FLOAT, under four pack states: the defaults;
 *   alignment 8 with a row length and skipped rows and pixels; alignment
 *   1 with swapped bytes; alignment 2 with a row length under the width
 *   (rows overlap: the later row's bytes win); a row length and swapped
 *   bytes.  (Not overlapping rows with swapped bytes: Mesa 22.3 swaps
 *   GL_FLOAT rows after writing them all, so a float two rows share is
 *   swapped twice.)  The depth buffer cleared
 *   to 0 and to 1 is read as GL_DEPTH_COMPONENT in each type the same way.
 *   Each read goes into a buffer filled with 0xcd first; what is printed
 *   is a hash of the whole buffer (so a byte written outside the pixels,
 *   or one left out, changes it) and its first bytes; then glGet of the
 *   pack state, the client attribute stack's copy, and the error.  Errors:
 *   a negative row length or skip, alignment 3, GL_BITMAP with a colour
 *   format.  (Not an unknown format: GL gives GL_INVALID_ENUM, Mesa 22.3
 *   GL_INVALID_OPERATION.) */
#include "gltest.h"

#define W 40
#define H 30
#define BUFSZ 65536

static unsigned char out[BUFSZ];

static unsigned long hash(const unsigned char *p, size_t n)
{
    unsigned long h = 2166136261ul;
    size_t i;
    for (i = 0; i < n; i++) h = ((h ^ p[i]) * 16777619ul) & 0xfffffffful;
    return h;
}

static void picture(void)
{
    static const unsigned char cols[6][4] = {
        { 10, 20, 30, 40 }, { 200, 100, 0, 255 }, { 1, 1, 1, 1 },
        { 85, 85, 86, 128 }, { 77, 33, 201, 7 }, { 255, 255, 255, 0 } };
    int k;
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (k = 0; k < 6; k++) {
        glColor4ubv(cols[k]);
        glRecti(3 + 6 * k, 2 + 3 * k, 9 + 6 * k, 20 + k);
    }
}

typedef struct pack { const char *name; int align, row, skip_rows, skip_pixels, swap; } pack;

static const pack packs[] = {
    { "defaults", 4, 0, 0, 0, 0 },
    { "align8 row37 skip2,3", 8, 37, 2, 3, 0 },
    { "align1 swap", 1, 0, 0, 0, 1 },
    { "align2 row9 skip1,1", 2, 9, 1, 1, 0 },
    { "align4 row20 skip3,0 swap", 4, 20, 3, 0, 1 },
};

static void set_pack(const pack *p)
{
    glPixelStorei(GL_PACK_ALIGNMENT, p->align);
    glPixelStorei(GL_PACK_ROW_LENGTH, p->row);
    glPixelStorei(GL_PACK_SKIP_ROWS, p->skip_rows);
    glPixelStorei(GL_PACK_SKIP_PIXELS, p->skip_pixels);
    glPixelStorei(GL_PACK_SWAP_BYTES, p->swap);
}

static void read_one(const char *what, const pack *p, GLenum format, GLenum type)
{
    char tag[160];
    int i;
    memset(out, 0xcd, sizeof out);
    set_pack(p);
    glReadPixels(5, 3, 13, 7, format, type, out);
    printf("%s %s 0x%04x 0x%04x: hash %08lx first", what, p->name, format, type,
           hash(out, sizeof out));
    for (i = 0; i < 12; i++) printf(" %02x", out[i]);
    printf("\n");
    snprintf(tag, sizeof tag, "%s %s 0x%04x 0x%04x", what, p->name, format, type);
    gt_err(tag);
}

int main(int argc, char **argv)
{
    static const GLenum formats[] = { GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN,
                                      GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT,
                                    GL_FLOAT };
    unsigned char *buf;
    size_t f, t, k;
    gt_init(argc, argv);
    gt_context(W, H, &buf);
    picture();
    for (k = 0; k < sizeof packs / sizeof packs[0]; k++)
        for (f = 0; f < sizeof formats / sizeof formats[0]; f++)
            for (t = 0; t < sizeof types / sizeof types[0]; t++) {
                int lum = formats[f] == GL_LUMINANCE || formats[f] == GL_LUMINANCE_ALPHA;
                if (lum && types[t] == GL_UNSIGNED_INT) continue;
                read_one("colour", &packs[k], formats[f], types[t]);
            }
    for (k = 0; k < sizeof packs / sizeof packs[0]; k++)
        for (t = 1; t < sizeof types / sizeof types[0]; t++) {
            glClearDepth(k & 1 ? 0.0 : 1.0);
            glClear(GL_DEPTH_BUFFER_BIT);
            read_one(k & 1 ? "depth 0" : "depth 1", &packs[k], GL_DEPTH_COMPONENT, types[t]);
        }
    set_pack(&packs[4]);
    gt_geti("pack alignment", GL_PACK_ALIGNMENT, 1);
    gt_geti("pack row length", GL_PACK_ROW_LENGTH, 1);
    gt_geti("pack skip rows", GL_PACK_SKIP_ROWS, 1);
    gt_geti("pack skip pixels", GL_PACK_SKIP_PIXELS, 1);
    gt_geti("pack swap bytes", GL_PACK_SWAP_BYTES, 1);
    /* the pack state on the client attribute stack */
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    set_pack(&packs[0]);
    glPopClientAttrib();
    gt_geti("popped swap bytes", GL_PACK_SWAP_BYTES, 1);
    gt_geti("popped row length", GL_PACK_ROW_LENGTH, 1);
    gt_err("state");
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    gt_err("negative row length");
    glPixelStorei(GL_PACK_SKIP_PIXELS, -2);
    gt_err("negative skip pixels");
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    gt_err("alignment 3");
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_BITMAP, out);
    gt_err("GL_BITMAP with GL_RGBA");
    gt_save_read("picture", W, H);
    return 0;
}
