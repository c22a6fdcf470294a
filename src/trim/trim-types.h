/* trim-types.h - data types and constants of the trim library 2.0.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every name here is the one the "trim library Programming Guide 2.0"
 * (Casciola, Bologna 2007) uses, chapter 3 and tables 2.1-2.5.  Types the
 * guide uses without listing them (REAL, point_r2, nurbs_surface,
 * Trimmed_nurbs_t, ...) are defined here in the way its text and example
 * programs use them.  This header needs no X11: the X-dependent part of the
 * API lives in <trim/trim.h>.
 *
 * ARRAYS ARE 1-BASED, as in the guide: an array documented as [1..n] has
 * n + 1 elements and element 0 is unused.
 */
#ifndef TRIM_TRIM_TYPES_H
#define TRIM_TRIM_TYPES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------
 * Export marker.  The library is built with -fvisibility=hidden; only what
 * carries TRIM_API is exported.
 * ------------------------------------------------------------------- */
#if defined(TRIM_BUILDING_LIBRARY) && defined(__GNUC__)
#define TRIM_API __attribute__((visibility("default")))
#else
#define TRIM_API
#endif

/* ---------------------------------------------------------------------
 * Scalars
 * ------------------------------------------------------------------- */
typedef double REAL;          /* every real number of the library */
typedef unsigned char BYTE;   /* a colour component, 0..255 */
typedef int BOOL;             /* TRUE or FALSE */

#ifndef TRUE
#define TRUE 1
#endif
#ifndef FALSE
#define FALSE 0
#endif

/* ---------------------------------------------------------------------
 * Constants (tables 2.1-2.5)
 * ------------------------------------------------------------------- */
#define _TRIM_MINISO 1   /* fewest iso-lines in a direction */
#define _TRIM_MAXISO 300 /* most iso-lines in a direction */
#define _TRIM_NGREY 101  /* entries of the grey ramp _trim_grey */

/* Error codes (table 2.5).  Trim_error_number() returns one of them. */
#define _TRIM_ERR_NONE 0    /* no error */
#define _TRIM_ERR_FREAD 1   /* reading error */
#define _TRIM_ERR_FWRITE 2  /* writing error */
#define _TRIM_ERR_GENERIC 3 /* generic error (memory, bad argument) */
#define _TRIM_ERR_SRT 4     /* SRT value too small */
#define _TRIM_ERR_CRT 5     /* CRT value too small */
#define _TRIM_ERR_GRID 6    /* grid not valid */
#define _TRIM_ERR_VIS 7     /* visualization parameters not valid */
#define _TRIM_ERR_ATTR 8    /* object attributes not valid */
#define _TRIM_ERR_VIEW 9    /* view parameters not valid */
#define _TRIM_ERR_INIT 10   /* visual not initialized */
#define _TRIM_ERR_DISP 11   /* display depth not supported */

/* Grid type (table 2.1). */
typedef enum {
	_TRIM_UNIFORM = 0, /* nu x nv iso-lines, always including the knots */
	_TRIM_ADAPTIVE = 1 /* iso-lines placed from the surface tolerance SRT */
} Sub_type_t;

/* Visualization method (table 2.2). */
typedef enum {
	_TRIM_WIREFRAME = 0,
	_TRIM_DEPTHCUEING = 1, /* the default */
	_TRIM_HIDDENLINE = 2,
	_TRIM_FLAT = 3,
	_TRIM_GOURAUD = 4,
	_TRIM_PHONG = 5
} Drawing_mode_t;

/* Coordinate system the light position is given in (table 2.2). */
typedef enum {
	_TRIM_OBJSYS = 0, /* fixed to the object (the default) */
	_TRIM_COPSYS = 1  /* fixed to the viewer (centre of projection) */
} Light_sys_t;

/* Defaults of tables 2.2 and 2.3. */
#define _TRIM_DEF_MODE _TRIM_DEPTHCUEING
#define _TRIM_DEF_SYS _TRIM_OBJSYS
#define _TRIM_DEF_TETA (-30.0)
#define _TRIM_DEF_FI (-15.0)
#define _TRIM_DEF_COLOR 239
#define _TRIM_DEF_AMBIENT 0.3
#define _TRIM_DEF_DIFFUSE 0.5
#define _TRIM_DEF_SPECULAR 0.2
#define _TRIM_DEF_GLOSS 10.0

/* ---------------------------------------------------------------------
 * Geometry
 * ------------------------------------------------------------------- */
typedef struct {
	REAL x, y; /* in the domain: x = s (u direction), y = t (v direction) */
} point_r2;

typedef struct {
	REAL x, y, z;
} point_r3;

typedef struct {
	REAL x, y, z, w; /* Euclidean x y z (not premultiplied) and weight */
} point_r4;

typedef struct {
	REAL xmin, xmax;
	REAL ymin, ymax;
	REAL zmin, zmax;
} Bbox_t;

/* A tensor-product NURBS surface, as read from a .db file.
 * Control point (i, j), 1 <= i <= ncpu, 1 <= j <= ncpv, is
 * cp[(i - 1) * ncpv + j] (u is the outer index, as in the file).
 * Knots: ku[1..nku], kv[1..nkv], nku = ncpu + degu + 1.
 * Its parameter range is [ku[degu+1], ku[ncpu+1]] x [kv[degv+1], kv[ncpv+1]];
 * the library's domain is the unit square mapped linearly onto it. */
typedef struct {
	char *name;   /* the FILENAME line's text (may be ""), owned */
	int degu;     /* degree in u, >= 1 */
	int degv;     /* degree in v, >= 1 */
	int ncpu;     /* control points in u, > degu */
	int ncpv;     /* control points in v, > degv */
	int nku;      /* knots in u, = ncpu + degu + 1 */
	int nkv;      /* knots in v, = ncpv + degv + 1 */
	REAL *ku;     /* knots in u [1..nku], non-decreasing */
	REAL *kv;     /* knots in v [1..nkv], non-decreasing */
	point_r4 *cp; /* control points [1..ncpu*ncpv], weights > 0 */
} nurbs_surface;

/* A NURBS trimming curve in the unit square (our extension, FORMATS.md):
 * control point i is (cp[i].x, cp[i].y) = (s, t) with weight cp[i].z. */
typedef struct {
	int deg;      /* degree, >= 1 */
	int ncp;      /* control points, > deg */
	int nk;       /* knots, = ncp + deg + 1 */
	point_r3 *cp; /* [1..ncp]: x = s, y = t, z = weight > 0 */
	REAL *knot;   /* [1..nk], non-decreasing */
} nurbs_curve;

struct Trimming_curve_s;

/* One level of the trimming tree: a flag and a list of closed loops.
 * holes == FALSE: the loops bound active regions (outside them is removed);
 * holes == TRUE: the loops bound holes.  A curve's subtree (the loops
 * directly inside it) always has the opposite flag. */
typedef struct {
	BOOL holes;
	int ncurves;
	struct Trimming_curve_s *curves; /* [1..ncurves] */
} Trimming_tree_t;

/* A closed trimming loop and the loops nested inside it.
 * A polyline keeps its points in vertices[1..num_vertices] (closed whether
 * or not the last point repeats the first) and has nurbs == NULL.
 * A NURBS trim has nurbs != NULL; its vertices then hold the control
 * polygon's (s, t) points, for drawing only. */
typedef struct Trimming_curve_s {
	int num_vertices;
	point_r2 *vertices;  /* [1..num_vertices] */
	nurbs_curve *nurbs;  /* NULL for a polyline */
	Trimming_tree_t sub; /* loops directly inside this one */
} Trimming_curve_t;

/* A trimmed NURBS surface, as read from a .tree file. */
typedef struct {
	nurbs_surface *nurbs; /* the surface, owned */
	Trimming_tree_t tree; /* the trimming tree, owned */
} Trimmed_nurbs_t;

/* ---------------------------------------------------------------------
 * Tessellation (chapter 3)
 * ------------------------------------------------------------------- */
typedef int Poledge_t[2]; /* a segment: two point indices */
typedef int Polvert_t[4]; /* a polygon: 3 or 4 point indices, [3] == 0
                             for a triangle */

typedef struct {
	BYTE c[3]; /* R G B */
} Color_t;

typedef struct {
	REAL *u; /* U iso-lines [1..nu], in [0, 1], increasing */
	REAL *v; /* V iso-lines [1..nv] */
	int nu;  /* U num. iso. */
	int nv;  /* V num. iso. */
} Grid_par_t;

typedef struct {
	Sub_type_t sub_type; /* grid type */
	union {
		struct {
			int nu; /* U num. iso (uniform grid) */
			int nv; /* V num. iso (uniform grid) */
		} niso;
		REAL srt; /* SRT nurbs (adaptive grid) */
	} sub_par;    /* grid parameters */
	REAL crt;     /* CRT nurbs (tessellation) */
} Trim_par_t;

typedef struct {
	int npt;  /* num. of points */
	int nseg; /* num. of segments */
	int npol; /* num. of polygons */
	struct {
		point_r2 *pt;   /* tessellation points [1..npt] */
		Poledge_t *seg; /* tessellation segments [1..nseg] */
		Polvert_t *pol; /* tessellation polygons [1..npol] */
	} domain;
	struct {
		point_r3 *pt;   /* tessellation points [1..npt] */
		Poledge_t *seg; /* tessellation segments [1..nseg] */
		Polvert_t *pol; /* tessellation polygons [1..npol] */
	} surface;
	Grid_par_t *grid; /* grid parameters */
	Trim_par_t par;   /* trimming curve parameters */
} Trimmed_surface_t;

/* ---------------------------------------------------------------------
 * Visualization (chapter 3, tables 2.2-2.4)
 * ------------------------------------------------------------------- */
typedef struct {
	REAL teta; /* teta angle respect to XZ, degrees */
	REAL fi;   /* fi angle respect to XY, degrees */
} Light_pos_t;

typedef struct {
	Color_t color;     /* colour */
	REAL Ambient_rfl;  /* fraction of ambient reflected light */
	REAL Diffuse_rfl;  /* fraction of diffuse reflected light */
	REAL Specular_rfl; /* fraction of specular reflected light */
	REAL Gloss;        /* Phong exponent */
} Obj_attrib_t;

typedef struct {
	point_r3 cop; /* center of projection */
	point_r3 cs;  /* center of the sphere circumscribed */
	REAL r;       /* ray of the sphere */
	REAL di;      /* distance projection plane/COP (0.0 automatic) */
	REAL da;      /* half edge window (0.0 automatic) */
	REAL ox;      /* x coordinate window center */
	REAL oy;      /* y coordinate window center */
} View_par_t;

typedef struct {
	Drawing_mode_t mode; /* visualization method */
	Light_sys_t sys;     /* light system */
	Light_pos_t pos;     /* light position */
	/* parameters function for projection */
	void (*persp_par)(View_par_t *view, int vxmin, int vymin,
	                  unsigned int width, unsigned int height);
	/* function projection */
	void (*persp_pro)(point_r3 *pt, int *vx, int *vy, REAL *pz);
} Visual_par_t;

/* ---------------------------------------------------------------------
 * Errors (section 2.5)
 * ------------------------------------------------------------------- */
#define TRIM_ERROR_FILE_MAX 256
#define TRIM_ERROR_MSG_MAX 512

/* The error state.  Each thread has its own (the editor tessellates off
 * the main thread), so _trim_error names the calling thread's copy. */
typedef struct {
	int number;                    /* one of _TRIM_ERR_*, 0 if none */
	int code_line;                 /* library source line that set it */
	char file[TRIM_ERROR_FILE_MAX]; /* file being read/written, or "" */
	int line;                      /* 1-based line in that file, 0: n/a */
	int column;                    /* 1-based column, 0: n/a */
	char msg[TRIM_ERROR_MSG_MAX];  /* full message, ready to print */
} Trim_error_t;

TRIM_API Trim_error_t *Trim_error_state(void);
#define _trim_error (*Trim_error_state())

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_TYPES_H */
