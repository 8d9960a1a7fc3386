/* mmc_png: RGB8 images to and from PNG files (libpng), and a blankness measure.
 *
 * Writing goes to a temporary file beside `path` (util/mmc_fs.h: DIR/.NAME.incomplete-PID), which
 * is renamed onto `path` only once complete, so a reader never sees half a PNG.
 * Every error message names the path and, for system errors, errno's text. */
#ifndef MMC_PNG_H
#define MMC_PNG_H

#include <stddef.h>

/* Write a width x height RGB8 image (3 bytes per pixel, rows packed).  If
 * rows_bottom_up is nonzero the first row in rgb is the image's bottom row
 * (OpenGL / mjr_readPixels order) and rows are flipped on output.
 * Returns 0, or -1 and err. */
int mmc_png_write_rgb(const char* path, const unsigned char* rgb, int width, int height,
                      int rows_bottom_up, char* err, size_t errsz);

/* Read a PNG of any bit depth / colour type, converted to RGB8 (top row first)
 * in a malloc'ed buffer *rgb_out (free() it).  Returns 0, or -1 and err (not a
 * PNG, truncated, unreadable). */
int mmc_png_read_rgb(const char* path, unsigned char** rgb_out, int* width, int* height, char* err,
                     size_t errsz);

/* Variance over all pixels of the luminance Y = (r + g + b) / 3, in squared
 * grey levels (0..255 scale).  0 for a frame of one colour. */
double mmc_png_luma_variance(const unsigned char* rgb, int width, int height);

#endif
