/* present.c - showing the renderer's 0xAARRGGBB buffer in an X drawable.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A target pairs the render buffer of one visualization with an XImage
 * covering the same area.  On 24-bit TrueColor with masks ff0000/ff00/ff
 * (32 bits per pixel, host byte order) the image wraps the buffer itself:
 * no conversion at all.  Elsewhere every frame is converted into the
 * image's own pixels (TrueColor channel tables, or the palette).  With
 * MIT-SHM the image memory is a shared segment and XShmPutImage sends
 * no pixels through the socket; the segment is marked for removal as soon
 * as the server has attached it, so it cannot outlive the process.
 *
 * Background: pixels the renderer leaves undrawn (alpha 0) show
 * TRIM_X11_BACKGROUND, the colour of _trim_grey[0] - the colour the
 * guide's programs clear their pixmaps with before Trim_visual_do().
 * Trim_visual_do() therefore repaints the whole viewport; draw overlays
 * (axes, text) after it, not before.
 */
#include "config.h"

#include <stdlib.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include "core/error.h"
#include "x11/x11.h"

void
trim_x11_target_init(struct trim_x11_target *t)
{
	memset(t, 0, sizeof *t);
	t->seg.shmid = -1;
}

void
trim_x11_target_free(struct trim_x11_target *t)
{
	Display *disp = trim_x11_state.disp;

	if (t->img && t->use_shm) {
		XShmDetach(disp, &t->seg);
		XSync(disp, False);
		shmdt(t->seg.shmaddr);
		free(t->shm_pb.depth);
		if (t->pb == &t->shm_pb)
			t->pb = NULL;
	}
	if (t->img) {
		/* A wrapped buffer belongs to pb; shared memory is gone. */
		if (t->use_shm
		    || (t->pb && t->img->data == (char *)t->pb->pixels))
			t->img->data = NULL;
		XDestroyImage(t->img);
	}
	trim_pixbuf_free(t->pb);
	trim_x11_target_init(t);
}

/* An image of w x h in shared memory; NULL if the server will not attach
 * it (then MIT-SHM is given up for good: a remote display, for one). */
static XImage *
shm_image(struct trim_x11_target *t, int w, int h)
{
	struct trim_x11 *x = &trim_x11_state;
	XImage *img = XShmCreateImage(x->disp, x->visual, (unsigned)x->depth,
	    ZPixmap, NULL, &t->seg, (unsigned)w, (unsigned)h);
	int failed;

	if (!img)
		return NULL;
	t->seg.shmid = shmget(IPC_PRIVATE,
	    (size_t)img->bytes_per_line * (size_t)h, IPC_CREAT | 0600);
	if (t->seg.shmid < 0)
		goto fail;
	t->seg.shmaddr = img->data = shmat(t->seg.shmid, NULL, 0);
	if (t->seg.shmaddr == (char *)-1) {
		shmctl(t->seg.shmid, IPC_RMID, NULL);
		goto fail;
	}
	t->seg.readOnly = False;
	trim_x11_trap_push(x->disp);
	XShmAttach(x->disp, &t->seg);
	failed = trim_x11_trap_pop(x->disp);
	shmctl(t->seg.shmid, IPC_RMID, NULL);
	if (!failed)
		return img;
	shmdt(t->seg.shmaddr);
fail:
	img->data = NULL;
	XDestroyImage(img);
	t->seg.shmid = -1;
	x->shm = FALSE;
	return NULL;
}

/* An ordinary client-side image of w x h: wrapping pb, or its own. */
static XImage *
plain_image(struct trim_x11_target *t, int w, int h)
{
	struct trim_x11 *x = &trim_x11_state;
	XImage *img;

	if (x->wrap)
		return XCreateImage(x->disp, x->visual, (unsigned)x->depth,
		    ZPixmap, 0, (char *)t->pb->pixels, (unsigned)w, (unsigned)h,
		    32, t->pb->stride);
	img = XCreateImage(x->disp, x->visual, (unsigned)x->depth, ZPixmap, 0,
	    NULL, (unsigned)w, (unsigned)h, 32, 0);
	if (!img)
		return NULL;
	img->data = malloc((size_t)img->bytes_per_line * (size_t)h);
	if (!img->data) {
		XDestroyImage(img);
		return NULL;
	}
	return img;
}

/* The render buffer inside the shared image (the zero-copy case). */
static int
wrap_shm(struct trim_x11_target *t, int w, int h)
{
	t->shm_pb.width = w;
	t->shm_pb.height = h;
	t->shm_pb.stride = t->img->bytes_per_line;
	t->shm_pb.pixels = (uint32_t *)(void *)t->img->data;
	t->shm_pb.depth = malloc((size_t)w * (size_t)h * sizeof(float));
	if (!t->shm_pb.depth)
		return -1;
	t->pb = &t->shm_pb;
	return 0;
}

int
trim_x11_target_size(struct trim_x11_target *t, int w, int h)
{
	struct trim_x11 *x = &trim_x11_state;

	if (t->img && t->width == w && t->height == h)
		return 0;
	trim_x11_target_free(t);
	if (w < 1 || h < 1 || w > 16384 || h > 16384)
		return trim_error_set(
		    _TRIM_ERR_VIS, "window of %d x %d pixels not valid", w, h);
	if (x->shm && (t->img = shm_image(t, w, h)) != NULL) {
		t->use_shm = TRUE;
		if (x->wrap ? wrap_shm(t, w, h)
		            : !(t->pb = trim_pixbuf_new(w, h)))
			goto nomem;
	} else {
		if (!(t->pb = trim_pixbuf_new(w, h))
		    || !(t->img = plain_image(t, w, h)))
			goto nomem;
	}
	t->width = w;
	t->height = h;
	return 0;
nomem:
	trim_x11_target_free(t);
	return trim_error_set(
	    _TRIM_ERR_GENERIC, "out of memory for a %d x %d image", w, h);
}

void
trim_x11_target_begin(struct trim_x11_target *t)
{
	if (t->pending) {
		XSync(trim_x11_state.disp, False);
		t->pending = FALSE;
	}
	trim_pixbuf_clear(t->pb, TRIM_X11_BACKGROUND);
}

/* TrueColor rows of 32 or 16 bits: the channel tables inline. */
static BOOL
convert_true_row(XImage *img, const uint32_t *src, char *row, int x0, int n)
{
	const struct trim_x11 *x = &trim_x11_state;
	int i;

	if (img->bits_per_pixel == 32) {
		uint32_t *d = (uint32_t *)(void *)row + x0;
		for (i = 0; i < n; i++) {
			uint32_t c = src[i];
			d[i] = (uint32_t)(x->red[(c >> 16) & 0xff]
			    | x->green[(c >> 8) & 0xff] | x->blue[c & 0xff]
			    | x->opaque);
		}
		return TRUE;
	}
	if (img->bits_per_pixel == 16) {
		uint16_t *d = (uint16_t *)(void *)row + x0;
		for (i = 0; i < n; i++) {
			uint32_t c = src[i];
			d[i] = (uint16_t)(x->red[(c >> 16) & 0xff]
			    | x->green[(c >> 8) & 0xff] | x->blue[c & 0xff]
			    | x->opaque);
		}
		return TRUE;
	}
	return FALSE;
}

/* Convert one row of n pixels into the image's format. */
static void
convert_row(XImage *img, const uint32_t *src, int x0, int y, int n, BOOL native)
{
	char *row = img->data + (size_t)y * (size_t)img->bytes_per_line;
	int i;

	if (native && !trim_x11_state.palette
	    && convert_true_row(img, src, row, x0, n))
		return;
	if (native && img->bits_per_pixel == 32) {
		uint32_t *d = (uint32_t *)(void *)row + x0;
		for (i = 0; i < n; i++)
			d[i] = (uint32_t)trim_x11_pixel(src[i]);
	} else if (native && img->bits_per_pixel == 16) {
		uint16_t *d = (uint16_t *)(void *)row + x0;
		for (i = 0; i < n; i++)
			d[i] = (uint16_t)trim_x11_pixel(src[i]);
	} else if (img->bits_per_pixel == 8) {
		unsigned char *d = (unsigned char *)row + x0;
		for (i = 0; i < n; i++)
			d[i] = (unsigned char)trim_x11_pixel(src[i]);
	} else {
		for (i = 0; i < n; i++)
			XPutPixel(img, x0 + i, y, trim_x11_pixel(src[i]));
	}
}

static void
convert(struct trim_x11_target *t, int x0, int y0, int w, int h)
{
	const uint32_t one = 1;
	unsigned char first;
	BOOL native;
	int y;

	memcpy(&first, &one, 1);
	native = t->img->byte_order == (first ? LSBFirst : MSBFirst);
	for (y = y0; y < y0 + h; y++)
		convert_row(t->img,
		    t->pb->pixels + (size_t)y * (size_t)(t->pb->stride / 4)
		        + x0,
		    x0, y, w, native);
}

int
trim_x11_target_show(struct trim_x11_target *t, Drawable d, int vxmin,
    int vymin, int width, int height)
{
	struct trim_x11 *x = &trim_x11_state;

	if (vxmin < 0 || vymin < 0 || vxmin + width > t->width
	    || vymin + height > t->height)
		return trim_error_set(_TRIM_ERR_VIS,
		    "viewport %d,%d %dx%d outside the image", vxmin, vymin,
		    width, height);
	if (!x->wrap)
		convert(t, vxmin, vymin, width, height);
	if (t->use_shm) {
		XShmPutImage(x->disp, d, x->gc, t->img, vxmin, vymin, vxmin,
		    vymin, (unsigned)width, (unsigned)height, False);
		t->pending = TRUE;
	} else {
		XPutImage(x->disp, d, x->gc, t->img, vxmin, vymin, vxmin, vymin,
		    (unsigned)width, (unsigned)height);
	}
	return 0;
}

int
trim_x11_present_pixbuf(const TWin_t *win, const trim_pixbuf *pb)
{
	struct trim_x11_target t;
	int xend, yend, y, rc;

	if ((rc = trim_x11_check_init("trim_x11_present_pixbuf")))
		return rc;
	xend = win->vxmin + (int)win->width;
	yend = win->vymin + (int)win->height;
	if (xend > pb->width || yend > pb->height)
		return trim_error_set(_TRIM_ERR_VIS, "buffer too small");
	trim_x11_target_init(&t);
	if ((rc = trim_x11_target_size(&t, xend, yend)))
		return rc;
	trim_x11_target_begin(&t);
	for (y = 0; y < yend; y++)
		memcpy(t.pb->pixels + (size_t)y * (size_t)(t.pb->stride / 4),
		    pb->pixels + (size_t)y * (size_t)(pb->stride / 4),
		    (size_t)xend * 4);
	rc = trim_x11_target_show(&t, win->id, win->vxmin, win->vymin,
	    (int)win->width, (int)win->height);
	trim_x11_target_free(&t);
	return rc;
}
