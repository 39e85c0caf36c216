/*
 * viewer_io.h - the viewer's OpenImageIO parts: HUD text and screenshots.
 */
#ifndef FASTPHONG_VIEWER_IO_H
#define FASTPHONG_VIEWER_IO_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Draws text ('\n' separated lines) on a dark panel at the top left of the
 * bottom-up RGBA8 image (stride bytes per row), in DejaVu Sans through
 * OpenImageIO.  The panel is rendered again only when the text changes.
 * Returns 0, or -1 when no font can be loaded (nothing is drawn).        */
int fpv_draw_hud(uint8_t *rgba, int w, int h, int stride, const char *text);

/* Writes the bottom-up RGBA8 image as a PNG (or any format OpenImageIO
 * knows from path's extension), atomically (cli.h).  Returns 0 or -1
 * (message on stderr).                                                   */
int fpv_save_image(const char *path, const uint8_t *rgba, int w, int h, int stride);

#ifdef __cplusplus
}
#endif
#endif
