#include "mmc_png.h"

#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmc_err.h"
#include "mmc_fs.h"

/* libpng reports errors through a callback that must not return; we keep the
 * message and longjmp back via png_jmpbuf. */
typedef struct png_err_ctx {
  char msg[256];
} png_err_ctx;

static void on_png_error(png_structp png, png_const_charp msg) {
  png_err_ctx* ctx = (png_err_ctx*)png_get_error_ptr(png);
  if (ctx) snprintf(ctx->msg, sizeof ctx->msg, "%s", msg);
  png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp msg) {
  (void)png;
  (void)msg; /* warnings (e.g. an unknown chunk) do not make an image invalid */
}

/* The write itself, on an open stream; 0 or -1 with ctx->msg. Kept separate
 * so that no automatic variable changed after setjmp is read after longjmp. */
static int png_write_stream(FILE* fp, const unsigned char* rgb, int width, int height,
                            int rows_bottom_up, png_err_ctx* ctx) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, ctx, on_png_error, on_png_warning);
  if (!png) {
    snprintf(ctx->msg, sizeof ctx->msg, "libpng: cannot create write struct");
    return -1;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, NULL);
    snprintf(ctx->msg, sizeof ctx->msg, "libpng: cannot create info struct");
    return -1;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return -1;
  }
  png_init_io(png, fp);
  /* Level 3: frames are written during a simulation; higher levels cost several
   * times the time for a few percent of size on rendered images. */
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  size_t stride = 3u * (size_t)width;
  for (int y = 0; y < height; y++) {
    int src = rows_bottom_up ? height - 1 - y : y;
    png_write_row(png, (png_const_bytep)(rgb + (size_t)src * stride));
  }
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  return 0;
}

int mmc_png_write_rgb(const char* path, const unsigned char* rgb, int width, int height,
                      int rows_bottom_up, char* err, size_t errsz) {
  if (!path || !*path) {
    mmc_err_text(err, errsz, "png: empty output path");
    return -1;
  }
  if (!rgb || width <= 0 || height <= 0) {
    mmc_err_text(err, errsz, "png: %s: no image data (width and height must be positive)", path);
    return -1;
  }
  /* util/mmc_fs.h: written to DIR/.NAME.incomplete-PID and renamed, so a reader (ffmpeg, a
   * viewer) never sees half a frame and a failure leaves no temporary. */
  char ferr[1200];
  mmc_fs_file a;
  FILE* fp = mmc_fs_open(&a, path, ferr, sizeof ferr);
  if (!fp) {
    mmc_err_text(err, errsz, "png: %s", ferr);
    return -1;
  }
  png_err_ctx ctx = {{0}};
  if (png_write_stream(fp, rgb, width, height, rows_bottom_up, &ctx) != 0) {
    mmc_fs_abort(&a);
    if (a.err) { /* the system's reason (disk full), not libpng's "Write Error" */
      mmc_fs_write_error(&a, ferr, sizeof ferr);
      mmc_err_text(err, errsz, "png: %s", ferr);
    } else {
      mmc_err_text(err, errsz, "png: writing %s failed: %s", path, ctx.msg);
    }
    return -1;
  }
  if (mmc_fs_commit(&a, ferr, sizeof ferr) != 0) {
    mmc_err_text(err, errsz, "png: %s", ferr);
    return -1;
  }
  return 0;
}

static int png_read_stream(FILE* fp, unsigned char** rgb_out, int* width, int* height,
                           png_err_ctx* ctx) {
  unsigned char sig[8];
  if (fread(sig, 1, 8, fp) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    snprintf(ctx->msg, sizeof ctx->msg, "not a PNG file (bad signature)");
    return -1;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, ctx, on_png_error, on_png_warning);
  if (!png) {
    snprintf(ctx->msg, sizeof ctx->msg, "libpng: cannot create read struct");
    return -1;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, NULL, NULL);
    snprintf(ctx->msg, sizeof ctx->msg, "libpng: cannot create info struct");
    return -1;
  }
  /* volatile: assigned after setjmp and freed in the longjmp branch */
  unsigned char* volatile buf = NULL;
  png_bytep* volatile rows = NULL;
  if (setjmp(png_jmpbuf(png))) {
    free(buf);
    free(rows);
    png_destroy_read_struct(&png, &info, NULL);
    return -1;
  }
  png_init_io(png, fp);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_uint_32 w = png_get_image_width(png, info);
  png_uint_32 h = png_get_image_height(png, info);
  int color = png_get_color_type(png, info);
  int depth = png_get_bit_depth(png, info);
  /* Normalise every colour type to 8-bit RGB. */
  if (depth == 16) png_set_strip_16(png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (color & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != 3u * (size_t)w) {
    png_error(png, "unexpected row size after conversion to RGB8");
  }
  buf = malloc(3u * (size_t)w * (size_t)h);
  rows = malloc(sizeof(png_bytep) * (size_t)h);
  if (!buf || !rows) png_error(png, "out of memory");
  for (png_uint_32 y = 0; y < h; y++) rows[y] = buf + 3u * (size_t)w * y;
  png_read_image(png, rows);
  png_read_end(png, NULL);
  png_destroy_read_struct(&png, &info, NULL);
  free(rows);
  *rgb_out = buf;
  *width = (int)w;
  *height = (int)h;
  return 0;
}

int mmc_png_read_rgb(const char* path, unsigned char** rgb_out, int* width, int* height, char* err,
                     size_t errsz) {
  *rgb_out = NULL;
  *width = *height = 0;
  FILE* fp = fopen(path, "rb");
  if (!fp) {
    mmc_err_text(err, errsz, "png: cannot open %s: %s", path, strerror(errno));
    return -1;
  }
  png_err_ctx ctx = {{0}};
  int rc = png_read_stream(fp, rgb_out, width, height, &ctx);
  fclose(fp);
  if (rc != 0) mmc_err_text(err, errsz, "png: reading %s failed: %s", path, ctx.msg);
  return rc;
}

double mmc_png_luma_variance(const unsigned char* rgb, int width, int height) {
  size_t n = (size_t)width * (size_t)height;
  if (n == 0) return 0.0;
  double sum = 0.0, sum2 = 0.0;
  for (size_t i = 0; i < n; i++) {
    double y = (rgb[3 * i] + rgb[3 * i + 1] + rgb[3 * i + 2]) / 3.0;
    sum += y;
    sum2 += y * y;
  }
  double mean = sum / (double)n;
  double var = sum2 / (double)n - mean * mean;
  return var > 0.0 ? var : 0.0;
}
