/*
 * traversal_chart.h - grouped bar charts as PNG through OpenImageIO's
 * ImageBufAlgo (render_box, render_line, render_text), for bench/traversal.
 */
#ifndef FP_BENCH_TRAVERSAL_CHART_H
#define FP_BENCH_TRAVERSAL_CHART_H

#ifdef __cplusplus
extern "C" {
#endif

/* One panel: values[g * nseries + s] for group g and series s; a dashed
 * reference line at ref when ref > 0. */
typedef struct fp_chart_panel {
    const char *title;
    const double *values;
    double ref;
    const char *ref_label;
} fp_chart_panel;

/* Writes the chart to png.  Group labels may hold one '\n' (two lines).
 * Text is drawn with the DejaVu Sans font when OpenImageIO finds it
 * (Debian: fonts-dejavu-core); without it the chart is drawn without text,
 * *text_ok is set to 0, and legend_path (if not NULL) receives a text file
 * naming the groups from left to right, the series colours and the axis
 * ranges.  Returns 0, or -1 with a message on stderr. */
int fp_chart_write(const char *png, const char *legend_path, const char *title,
                   int ngroups, const char *const *group_labels, int nseries,
                   const char *const *series_names, int npanels,
                   const fp_chart_panel *panels, int *text_ok);

#ifdef __cplusplus
}
#endif
#endif
