/* gl_points_lines: GL_POINTS, GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP at
 * width 1 and wider (points larger), a star of lines in every octant, smooth and flat colours,
 * strips and loops, lines and points clipped by the view volume, points
 * on a grid of sub-pixel offsets, depth-tested lines against a quad. */
#include "gltest.h"
#include <math.h>

#define W 128
#define H 128

int main(int argc, char **argv)
{
    unsigned char *buf;
    OSMesaContext ctx;
    int i, j;
    gt_init(argc, argv);
    ctx = gt_context(W, H, &buf);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* star: 24 directions from (40.3, 40.7), smooth colours */
    glBegin(GL_LINES);
    for (i = 0; i < 24; i++) {
        double a = i * 3.14159265358979 / 12;
        glColor3f(1, 1, 1);
        glVertex2f(40.3f, 40.7f);
        glColor3f((float)(0.5 + 0.5 * cos(a)), (float)(0.5 + 0.5 * sin(a)), 0.2f);
        glVertex2f((float)(40.3 + 35 * cos(a)), (float)(40.7 + 35 * sin(a)));
    }
    glEnd();
    /* strip and loop, flat */
    glShadeModel(GL_FLAT);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3f(i & 1 ? 1.0f : 0.2f, 0.5f, i & 2 ? 1.0f : 0.3f);
        glVertex2f(85.0f + 4.1f * i, 10.0f + (i & 1 ? 25.3f : 0.6f));
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0); glVertex2f(85.5f, 50.5f);
    glColor3f(0, 1, 0); glVertex2f(120.2f, 55.1f);
    glColor3f(0, 0, 1); glVertex2f(110.7f, 80.9f);
    glColor3f(1, 1, 0); glVertex2f(90.1f, 75.3f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    /* clipped by the view volume */
    glBegin(GL_LINES);
    glColor3f(0, 1, 1); glVertex2f(-20, 100); glColor3f(1, 0, 1); glVertex2f(150, 120);
    glColor3f(1, 1, 0); glVertex2f(60, -30); glVertex2f(75, 200);
    glEnd();
    /* points on sub-pixel offsets, some outside */
    glBegin(GL_POINTS);
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            glColor3f(i / 7.0f, j / 7.0f, 1);
            glVertex2f(5.0f + 3 * i + i * 0.13f, 85.0f + 3 * j + j * 0.11f);
        }
    glVertex2f(-3, 50);
    glVertex2f(64, 130);
    glEnd();
    gt_getf("line width", GL_LINE_WIDTH, 1);
    gt_getf("point size", GL_POINT_SIZE, 1);
    gt_geti("edge flag", GL_EDGE_FLAG, 1);
    {
        void *p = (void *)1;
        static const float arr[4] = { 0 };
        glVertexPointer(2, GL_FLOAT, 0, arr);
        glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
        printf("vertex pointer: %d\n", p == (const void *)arr);
    }
    gt_err("2d");
    gt_save_read("lines2d", W, H);

    /* depth: lines through a tilted quad */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(0.3f, 0.3f, 0.6f);
    glVertex3f(10, 10, -0.5f); glVertex3f(118, 10, -0.5f);
    glVertex3f(118, 118, 0.5f); glVertex3f(10, 118, 0.5f);
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 10; i++) {
        glColor3f(1, 0.8f, 0.2f);
        glVertex3f(5, 12.0f + 11 * i, -0.1f);
        glVertex3f(123, 12.0f + 11 * i + 3, -0.1f);
    }
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++) {
        glColor3f(0, 1, 0);
        glVertex3f(64.5f, 15.5f + 10 * i, 0.0f);
    }
    glEnd();
    glDisable(GL_DEPTH_TEST);
    gt_err("depth");
    gt_save_read("linesdepth", W, H);

    /* wide lines: widths 2 to 7 (and 2.4, 3.6: rounded) in every octant,
     * smooth and flat, a strip, and a polygon drawn as lines */
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 16; i++) {
        double a = i * 3.14159265 / 8 + 0.1;
        static const float widths[8] = { 2, 3, 4, 5, 7, 2.4f, 3.6f, 6 };
        glLineWidth(widths[i & 7]);
        glShadeModel(i & 1 ? GL_FLAT : GL_SMOOTH);
        glBegin(GL_LINES);
        glColor3f(1, 0.2f, 0.1f);
        glVertex2f(40 + 6 * (float)cos(a), 88 + 6 * (float)sin(a));
        glColor3f(0.1f, 0.5f, 1);
        glVertex2f(40 + 36 * (float)cos(a), 88 + 36 * (float)sin(a));
        glEnd();
    }
    glShadeModel(GL_SMOOTH);
    glLineWidth(3);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; i++) {
        glColor3f(0.15f * i, 1, 1 - 0.15f * i);
        glVertex2f(84.3f + 6 * i, (i & 1) ? 120.2f : 84.7f);
    }
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(4);
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0); glVertex2f(10.2f, 8.6f);
    glColor3f(0, 1, 1); glVertex2f(60.7f, 14.1f);
    glColor3f(1, 0, 1); glVertex2f(52.3f, 44.8f);
    glColor3f(1, 1, 1); glVertex2f(14.9f, 38.3f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    gt_getf("wide line width", GL_LINE_WIDTH, 1);
    glLineWidth(1);
    /* wide points: sizes 2 to 6 (2.5 rounds down, 2.6 up) on a grid of
     * sub-pixel offsets */
    for (i = 0; i < 7; i++) {
        static const float sizes[7] = { 2, 3, 4, 5, 6, 2.5f, 2.6f };
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        for (j = 0; j < 5; j++) {
            glColor3f(0.2f + 0.1f * i, 1 - 0.15f * j, 0.5f);
            glVertex2f(70.0f + 8 * j + 0.23f * j, 8.0f + 9 * i + 0.19f * (4 - j));
        }
        glEnd();
    }
    gt_getf("wide point size", GL_POINT_SIZE, 1);
    glPointSize(1);
    gt_err("wide");
    gt_save_read("lineswide", W, H);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
