/* xmview.h - what the guide's xmview.c (section 4.2) takes from its
 * helper header: the window geometry, SQR, the rotation step, the limits
 * of its fixed arrays, the error macros, the .m record readers, and the
 * prototypes of its static functions.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Installed as <trim/test/xmview.h> so the guide's program compiles
 * unchanged against an installed libtrim.
 *
 * The record readers follow the guide's loops in read_surface_data():
 * the caller has read a 'V' (or 'F') and pushed it back, GET_VERTNO /
 * GET_FACENO read the keyword and the index, GET_VERTEX / GET_FACE the
 * values.  Each reader then skips the rest of the line (attributes
 * such as {normal=(...)}, extra vertices of a polygon: xmview keeps
 * triangles only) and every following line that is neither a Vertex nor
 * a Face record (comments, Corner and Edge records), so the guide's
 * loops run to the end of the file.  Any malformed record ends the
 * program with a message, as MEMORY_FAULT and GENERIC_FAULT do.
 *
 * GET_VERTEX also fills the vertex-index gaps that real .m files have:
 * the guide's program reads vertex n into pt[n] and takes npt as the
 * largest n, so a skipped index would leave an unset point inside
 * pt[1..npt] (and in the bounding box).  A gap takes a copy of the
 * vertex that follows it; no face names it, so nothing else changes.
 * To do so the macro uses the names of read_surface_data()'s locals
 * (pt, npt, n).  GET_FACE uses npt in its turn, to refuse a face that
 * names a vertex the file does not have (0, or past the last one): the
 * guide's program would read pt[] out of its bounds.
 */
#ifndef TRIM_TEST_XMVIEW_H
#define TRIM_TEST_XMVIEW_H

#include <stdio.h>
#include <stdlib.h>
#include <X11/Xlib.h>

#include <trim/trim.h>

/* Window position and size (pixels). */
#define XW 100
#define YW 100
#define WW 600
#define HW 600

/* The square of a number. */
#define SQR(x) ((x) * (x))

/* An arrow key rotates the centre of projection by M_PI / ROTSTEP. */
#define ROTSTEP 36

/* The guide's programs take M_PI from <math.h> through __USE_BSD, which
 * a strict ANSI or C99 compiler does not honour: pi is here then. */
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Sizes of the arrays read_surface_data() allocates ([1..MAX*]).  Pages
 * never written are never touched, so large limits cost address space
 * only.  Every face adds at most three edges: MAXSEG = 3 * MAXFACE keeps
 * the guide's edge list (which has no check of its own) in bounds. */
#define MAXVER 2000000
#define MAXFACE 4000000
#define MAXSEG (3 * MAXFACE)

/* End the program with a message when cond holds. */
#define MEMORY_FAULT(cond)                                                     \
	do {                                                                   \
		if (cond) {                                                    \
			fprintf(stderr, "xmview: out of memory\n");            \
			exit(1);                                               \
		}                                                              \
	} while (0)

#define GENERIC_FAULT(cond, msg)                                               \
	do {                                                                   \
		if (cond) {                                                    \
			fprintf(stderr, "%s\n", (msg));                        \
			exit(1);                                               \
		}                                                              \
	} while (0)

/* Plain static functions (ANSI C has no inline), which a program that
 * takes the header but not the readers does not use. */
#if defined(__GNUC__)
#define XMVIEW_MAYBE_UNUSED __attribute__((unused))
#else
#define XMVIEW_MAYBE_UNUSED
#endif

/* Skip the rest of the current line. */
static XMVIEW_MAYBE_UNUSED void
xmview_skip_line(FILE *f)
{
	int c;

	while ((c = fgetc(f)) != EOF && c != '\n')
		;
}

/* Skip lines up to the next Vertex or Face record (or the end). */
static XMVIEW_MAYBE_UNUSED void
xmview_remark(FILE *f)
{
	int c;

	while ((c = fgetc(f)) != EOF) {
		if (c == 'V' || c == 'F') {
			ungetc(c, f);
			return;
		}
		if (c != '\n')
			xmview_skip_line(f);
	}
}

#define REMARK(f) xmview_remark(f)

#define GET_VERTNO(f, n)                                                       \
	GENERIC_FAULT(fscanf((f), " Vertex %d", &(n)) != 1 || (n) < 1,         \
	    "xmview: bad Vertex record")

#define GET_FACENO(f, n)                                                       \
	GENERIC_FAULT(                                                         \
	    fscanf((f), " Face %d", &(n)) != 1, "xmview: bad Face record")

#define GET_VERTEX(f, vx, vy, vz)                                              \
	do {                                                                   \
		int xmview_k_;                                                 \
		GENERIC_FAULT(                                                 \
		    fscanf((f), "%lf %lf %lf", &(vx), &(vy), &(vz)) != 3,      \
		    "xmview: bad vertex coordinates");                         \
		for (xmview_k_ = npt + 1; xmview_k_ < n; xmview_k_++)          \
			pt[xmview_k_] = pt[n];                                 \
		xmview_skip_line(f);                                           \
		REMARK(f);                                                     \
	} while (0)

#define XMVIEW_NO_VERTEX(k) ((k) < 1 || (k) > npt)

#define GET_FACE(f, a, b, c)                                                   \
	do {                                                                   \
		GENERIC_FAULT(fscanf((f), "%d %d %d", &(a), &(b), &(c)) != 3,  \
		    "xmview: bad face");                                       \
		GENERIC_FAULT(XMVIEW_NO_VERTEX(a) || XMVIEW_NO_VERTEX(b) ||    \
		        XMVIEW_NO_VERTEX(c),                                   \
		    "xmview: a face names a vertex the file does not have");   \
		xmview_skip_line(f);                                           \
		REMARK(f);                                                     \
	} while (0)

static void init_X(Display **disp, Colormap *map);
static void new_window(Display *disp, TWin_t *win, GC *gc, Colormap cmap);
static Bool new(int v1, int v2, Poledge_t *seg, int nseg);
static BOOL read_surface_data(FILE *f, Trimmed_surface_t **data);
static BOOL new_cop(point_r3 *cop, point_r3 *cs, int dir);
static void visual_do(
    Display *disp, TWin_t *win, GC gc, Trimmed_surface_t **data);

#endif /* TRIM_TEST_XMVIEW_H */
