/*
 * accuracy_chart.h - the C++ part of bench/accuracy (OpenImageIO): reading
 * fastphong-ref's PNG back into a fastphong buffer, and the PNG chart of
 * run time against error (drawn like traversal_chart.cpp, with the helpers
 * of chart_common.h).
 */
#ifndef FP_BENCH_ACCURACY_CHART_H
#define FP_BENCH_ACCURACY_CHART_H

#ifdef __cplusplus
extern "C" {
#endif

/* Reads an image file of exactly size x size pixels into rgba (size*size*4
 * bytes) bottom-up, as fastphong's colour buffer is laid out (image files
 * are top-down).  Without an alpha channel alpha is set to 255.  Returns 0,
 * or -1 with a message on stderr. */
int fp_acc_read_image(const char *path, int size, unsigned char *rgba);

/* One point of the chart: scene panel, mode (colour), x = error, y = ms. */
typedef struct fp_acc_point {
    int scene;
    int mode;
    double err;
    double ms;
} fp_acc_point;

/* Writes one panel per scene (x: error in 1/255 on a log2 axis, 0 drawn at
 * the left edge; y: ms/frame from 0), the points coloured by mode, and the
 * Pareto front of each scene (points no other point beats in both error
 * and time) connected and labelled with short_names.  Text as in
 * traversal_chart.h: without a font, *text_ok = 0 and legend_path gets the
 * labels.  Returns 0, or -1 with a message on stderr. */
int fp_acc_chart_write(const char *png, const char *legend_path, const char *title,
                       const char *x_label, int nscenes, const char *const *scene_names,
                       int nmodes, const char *const *mode_names,
                       const char *const *short_names, int npoints,
                       const fp_acc_point *points, int *text_ok);

#ifdef __cplusplus
}
#endif
#endif
