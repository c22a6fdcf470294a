/* colors.c - from 0xRRGGBB to pixel values: the channel tables of
 * TrueColor, and the grey ramp, colour cube and nearest-colour table of
 * palette visuals.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * On a palette colormap the library asks for 101 greys and a small
 * colour cube with XAllocColor (shared, read-only cells).  A default
 * colormap is often nearly full (other clients, or the server's own
 * cells): every colour that cannot be allocated takes the nearest colour
 * the map already holds (XQueryColors), so Trim_init() never fails for
 * want of cells; the image just has fewer distinct colours.
 */
#include "config.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "x11/x11.h"

/* An entry of the palette: its pixel and the colour it really shows. */
struct entry {
	unsigned long pixel;
	int r, g, b; /* 0..255 */
};

#define NGREY _TRIM_NGREY
#define NCUBE (TRIM_X11_CUBE * TRIM_X11_CUBE * TRIM_X11_CUBE)

/* ---------------------------------------------------------------------
 * TrueColor
 * ------------------------------------------------------------------- */
static void
channel_table(unsigned long mask, unsigned long table[256])
{
	int shift = 0, bits = 0, c;
	unsigned long max;

	while (mask && !(mask & 1)) {
		mask >>= 1;
		shift++;
	}
	while (mask & 1) {
		mask >>= 1;
		bits++;
	}
	max = bits ? (1ul << bits) - 1 : 0;
	for (c = 0; c < 256; c++)
		table[c] = (((unsigned long)c * max + 127) / 255) << shift;
}

static void
truecolor_init(struct trim_x11 *x)
{
	unsigned long all;
	int i;

	channel_table(x->visual->red_mask, x->red);
	channel_table(x->visual->green_mask, x->green);
	channel_table(x->visual->blue_mask, x->blue);
	all = x->depth >= (int)(sizeof(long) * CHAR_BIT)
	    ? ~0ul
	    : (1ul << x->depth) - 1;
	/* Bits of no channel (the alpha byte of a depth-32 visual) are set,
	 * so such pixels are opaque. */
	x->opaque = all
	    & ~(x->visual->red_mask | x->visual->green_mask
	        | x->visual->blue_mask);
	for (i = 0; i < NGREY; i++) {
		int v = (i * 255 + 50) / 100;
		_trim_grey[i]
		    = x->red[v] | x->green[v] | x->blue[v] | x->opaque;
	}
}

/* ---------------------------------------------------------------------
 * Palette visuals
 * ------------------------------------------------------------------- */

/* The colour wanted for palette entry i: the greys, then the cube. */
static void
wanted(int i, int *r, int *g, int *b)
{
	if (i < NGREY) {
		*r = *g = *b = (i * 255 + 50) / 100;
		return;
	}
	i -= NGREY;
	*r = (i % TRIM_X11_CUBE) * 255 / (TRIM_X11_CUBE - 1);
	*g = (i / TRIM_X11_CUBE % TRIM_X11_CUBE) * 255 / (TRIM_X11_CUBE - 1);
	*b = (i / (TRIM_X11_CUBE * TRIM_X11_CUBE)) * 255 / (TRIM_X11_CUBE - 1);
}

static long
dist2(int r1, int g1, int b1, int r2, int g2, int b2)
{
	/* Weighted by the eye's sensitivity, so greys stay grey. */
	long dr = r1 - r2, dg = g1 - g2, db = b1 - b2;

	return 3 * dr * dr + 6 * dg * dg + db * db;
}

static int
nearest(const struct entry *e, int n, int r, int g, int b)
{
	long best = LONG_MAX;
	int i, k = 0;

	for (i = 0; i < n; i++) {
		long d = dist2(e[i].r, e[i].g, e[i].b, r, g, b);
		if (d < best) {
			best = d;
			k = i;
		}
	}
	return k;
}

/* What the colormap holds now: its cells and their colours. */
static struct entry *
query_map(struct trim_x11 *x, int *n)
{
	int size = x->visual->map_entries, i;
	XColor *xc;
	struct entry *e;

	if (size < 1 || size > 4096)
		return NULL;
	xc = calloc((size_t)size, sizeof *xc);
	e = calloc((size_t)size, sizeof *e);
	if (!xc || !e) {
		free(xc);
		free(e);
		return NULL;
	}
	for (i = 0; i < size; i++)
		xc[i].pixel = (unsigned long)i;
	XQueryColors(x->disp, x->map, xc, size);
	for (i = 0; i < size; i++) {
		e[i].pixel = xc[i].pixel;
		e[i].r = xc[i].red >> 8;
		e[i].g = xc[i].green >> 8;
		e[i].b = xc[i].blue >> 8;
	}
	free(xc);
	*n = size;
	return e;
}

/* Allocate every wanted colour; mark the ones that failed with r < 0. */
static void
alloc_palette(struct trim_x11 *x, struct entry *pal, int n)
{
	int i, r, g, b;

	for (i = 0; i < n; i++) {
		XColor xc;

		wanted(i, &r, &g, &b);
		xc.red = (unsigned short)(r * 257);
		xc.green = (unsigned short)(g * 257);
		xc.blue = (unsigned short)(b * 257);
		xc.flags = DoRed | DoGreen | DoBlue;
		if (!XAllocColor(x->disp, x->map, &xc)) {
			pal[i].r = -1;
			continue;
		}
		x->owned[x->nowned++] = xc.pixel;
		pal[i].pixel = xc.pixel;
		pal[i].r = xc.red >> 8;
		pal[i].g = xc.green >> 8;
		pal[i].b = xc.blue >> 8;
	}
}

/* Give each colour that could not be allocated the nearest cell of the
 * map.  0, or _TRIM_ERR_DISP when the map cannot even be read. */
static int
fill_missing(struct trim_x11 *x, struct entry *pal, int n)
{
	struct entry *cells = NULL;
	int i, ncells = 0;

	for (i = 0; i < n; i++) {
		int r, g, b, k;

		if (pal[i].r >= 0)
			continue;
		if (!cells && !(cells = query_map(x, &ncells)))
			return trim_error_set(_TRIM_ERR_DISP,
			    "Trim_init: cannot read the "
			    "colormap (%d entries)",
			    x->visual->map_entries);
		wanted(i, &r, &g, &b);
		k = nearest(cells, ncells, r, g, b);
		pal[i] = cells[k];
	}
	free(cells);
	return 0;
}

/* The nearest palette entry of every 15-bit colour. */
static void
fill_lut(struct trim_x11 *x, const struct entry *pal, int n)
{
	const int levels = 1 << TRIM_X11_LUT_BITS;
	int i;

	for (i = 0; i < TRIM_X11_LUT_SIZE; i++) {
		int r = i >> (2 * TRIM_X11_LUT_BITS);
		int g = (i >> TRIM_X11_LUT_BITS) & (levels - 1);
		int b = i & (levels - 1);

		r = r * 255 / (levels - 1);
		g = g * 255 / (levels - 1);
		b = b * 255 / (levels - 1);
		x->lut[i] = pal[nearest(pal, n, r, g, b)].pixel;
	}
}

static int
palette_init(struct trim_x11 *x)
{
	const int n = NGREY + NCUBE;
	struct entry *pal = calloc((size_t)n, sizeof *pal);
	int i, rc;

	x->palette = TRUE;
	x->owned = calloc((size_t)n, sizeof *x->owned);
	x->lut = calloc(TRIM_X11_LUT_SIZE, sizeof *x->lut);
	if (!pal || !x->owned || !x->lut) {
		free(pal);
		return trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_init: out of memory");
	}
	alloc_palette(x, pal, n);
	rc = fill_missing(x, pal, n);
	if (!rc) {
		for (i = 0; i < NGREY; i++)
			_trim_grey[i] = pal[i].pixel;
		fill_lut(x, pal, n);
	}
	free(pal);
	return rc;
}

int
trim_x11_colors_init(struct trim_x11 *x)
{
	if (x->klass == TrueColor) {
		truecolor_init(x);
		return 0;
	}
	return palette_init(x);
}

void
trim_x11_colors_free(struct trim_x11 *x)
{
	if (x->nowned)
		XFreeColors(x->disp, x->map, x->owned, x->nowned, 0);
	free(x->owned);
	free(x->lut);
	x->owned = NULL;
	x->lut = NULL;
	x->nowned = 0;
}

/* The LUT index of a channel: its nearest of the 2^LUT_BITS levels. */
static unsigned
level(unsigned c)
{
	return (c * ((1u << TRIM_X11_LUT_BITS) - 1) + 127) / 255;
}

unsigned long
trim_x11_pixel(uint32_t rgb)
{
	const struct trim_x11 *x = &trim_x11_state;
	unsigned r = (rgb >> 16) & 0xff, g = (rgb >> 8) & 0xff, b = rgb & 0xff;
	unsigned lo, hi;

	if (!x->palette)
		return x->red[r] | x->green[g] | x->blue[b] | x->opaque;
	/* Greys (give or take the renderer's rounding) take the finer ramp,
	 * so the shading of a grey surface stays smooth. */
	lo = r < g ? (r < b ? r : b) : (g < b ? g : b);
	hi = r > g ? (r > b ? r : b) : (g > b ? g : b);
	if (hi - lo <= 3)
		return _trim_grey[((r + g + b) * 100 + 382) / 765];
	return x->lut[(level(r) << (2 * TRIM_X11_LUT_BITS))
	    | (level(g) << TRIM_X11_LUT_BITS) | level(b)];
}
