/* image.h - PNG files and image comparison for the renderer's golden
 * tests (header only; libpng).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_TESTS_RENDER_IMAGE_H
#define TRIM_TESTS_RENDER_IMAGE_H

#include <png.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Write 0xAARRGGBB pixels as an RGB PNG.  0 on success. */
__attribute__((unused)) static int
image_write_png(const char *path, const uint32_t *px, int w, int h,
                int stride)
{
	png_image img;
	unsigned char *rgb = malloc((size_t)w * h * 3);
	int x, y, ok;
	if (!rgb)
		return -1;
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			uint32_t p = px[(size_t)y * (stride / 4) + x];
			unsigned char *o = rgb + 3 * ((size_t)y * w + x);
			o[0] = (unsigned char)(p >> 16);
			o[1] = (unsigned char)(p >> 8);
			o[2] = (unsigned char)p;
		}
	memset(&img, 0, sizeof img);
	img.version = PNG_IMAGE_VERSION;
	img.width = (png_uint_32)w;
	img.height = (png_uint_32)h;
	img.format = PNG_FORMAT_RGB;
	ok = png_image_write_to_file(&img, path, 0, rgb, 0, NULL);
	free(rgb);
	return ok ? 0 : -1;
}

/* Read a PNG as RGB bytes (caller frees), NULL when it cannot. */
__attribute__((unused)) static unsigned char *
image_read_png(const char *path, int *w, int *h)
{
	png_image img;
	unsigned char *rgb;
	memset(&img, 0, sizeof img);
	img.version = PNG_IMAGE_VERSION;
	if (!png_image_begin_read_from_file(&img, path))
		return NULL;
	img.format = PNG_FORMAT_RGB;
	rgb = malloc(PNG_IMAGE_SIZE(img));
	if (!rgb || !png_image_finish_read(&img, NULL, rgb, 0, NULL)) {
		free(rgb);
		png_image_free(&img);
		return NULL;
	}
	*w = (int)img.width;
	*h = (int)img.height;
	return rgb;
}

/* Pixels of px (0xAARRGGBB) whose colour differs from the reference by
 * more than tol in some channel. */
__attribute__((unused)) static long
image_count_differences(const uint32_t *px, int stride,
                        const unsigned char *ref, int w, int h, int tol,
                        int *max_diff)
{
	long n = 0;
	int x, y, k;
	*max_diff = 0;
	for (y = 0; y < h; y++)
		for (x = 0; x < w; x++) {
			uint32_t p = px[(size_t)y * (stride / 4) + x];
			const unsigned char *r = ref + 3 * ((size_t)y * w + x);
			int c[3] = { (int)(p >> 16 & 255), (int)(p >> 8 & 255),
				     (int)(p & 255) };
			int worst = 0;
			for (k = 0; k < 3; k++) {
				int d = abs(c[k] - r[k]);
				worst = d > worst ? d : worst;
			}
			*max_diff = worst > *max_diff ? worst : *max_diff;
			n += worst > tol;
		}
	return n;
}

#endif /* TRIM_TESTS_RENDER_IMAGE_H */
