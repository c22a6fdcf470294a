/* trim-render.c - render a .db, .tree or .m file to PNG without any X
 * display.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Usage: trim-render [--mode=M] [--size=WxH] [--view=AZ,EL] [--srt=S]
 * [--crt=C] [-o OUT.png] INPUT.  The view is the one of the guide's
 * example programs: scene centre at the centre of the bounding box,
 * centre of projection at +2r in x and +r in z from it, half window r/2
 * (r: half the bounding box diagonal), light at teta 0; --view moves
 * the centre of projection round the scene centre at that distance.
 * Exit status 0 when the picture was written, 1 when something failed,
 * 2 for a usage error.
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

#include "tools/tool-input.h"

static const char *mode_names[] = { "wireframe", "depthcueing", "hiddenline",
	                            "flat", "gouraud", "phong" };

struct options {
	int mode;
	int width, height;
	int view;          /* --view given: az, el (degrees) */
	double az, el;
	double srt, crt; /* 0: from the size of the surface */
	const char *out;
	const char *in;
};

static void
usage(FILE *out)
{
	fprintf(out,
	        "Usage: trim-render [OPTION]... INPUT\n"
	        "Render a NURBS surface (.db), a trimmed NURBS surface (.tree)\n"
	        "or a mesh (.m) to a PNG picture, without an X display.\n"
	        "\n"
	        "  --mode=MODE   wireframe, depthcueing (the default),\n"
	        "                hiddenline, flat, gouraud or phong\n"
	        "  --size=WxH    picture size in pixels (default 800x600)\n"
	        "  --view=AZ,EL  look from azimuth AZ (round z, from +x) and\n"
	        "                elevation EL (-90 to 90) degrees (default:\n"
	        "                the guide's view, 0,26.57)\n"
	        "  --srt=S       surface tolerance of the adaptive grid\n"
	        "                (default: 1/500 of the bounding box diagonal)\n"
	        "  --crt=C       trimming curve tolerance (default as --srt)\n"
	        "  -o FILE       output PNG (default: INPUT with .png, in the\n"
	        "                current directory)\n"
	        "  -h, --help    show this help and exit\n"
	        "  -V, --version show the version and exit\n"
	        "\n"
	        "Exit status: 0 if the picture was written, 1 on an error,\n"
	        "2 for a usage error.\n");
}

/* ---------------------------------------------------------------------
 * Options
 * ------------------------------------------------------------------- */

static int
parse_mode(const char *s, int *mode)
{
	int i;
	for (i = 0; i < 6; i++)
		if (strcasecmp(s, mode_names[i]) == 0) {
			*mode = i;
			return 0;
		}
	fprintf(stderr, "trim-render: unknown mode '%s' (wireframe, "
	                "depthcueing, hiddenline, flat, gouraud, phong)\n", s);
	return -1;
}

static int
parse_size(const char *arg, int *w, int *h)
{
	const char *s;
	char *end;
	long a, b;
	errno = 0;
	a = strtol(arg, &end, 10);
	if (end == arg || (*end != 'x' && *end != 'X'))
		goto bad;
	s = end + 1;
	b = strtol(s, &end, 10);
	if (end == s || *end != '\0' || errno || a < 1 || b < 1 || a > 16384 ||
	    b > 16384)
		goto bad;
	*w = (int)a;
	*h = (int)b;
	return 0;
bad:
	fprintf(stderr, "trim-render: bad size '%s' (WxH, 1 to 16384 each)\n",
	        arg);
	return -1;
}

/* "AZ,EL" in degrees, EL within [-90, 90]. */
static int
parse_view(const char *arg, double *az, double *el)
{
	char *end;
	errno = 0;
	*az = strtod(arg, &end);
	if (end == arg || *end != ',' || !isfinite(*az))
		goto bad;
	*el = strtod(end + 1, &end);
	if (*end != '\0' || errno || !isfinite(*el) || !(*el >= -90.0) ||
	    !(*el <= 90.0))
		goto bad;
	/* Any azimuth is a direction: fmod is exact, and the view's
	 * sines and cosines then see no huge angle. */
	*az = fmod(*az, 360.0);
	return 0;
bad:
	fprintf(stderr, "trim-render: bad view '%s' (AZ,EL in degrees, EL "
	        "from -90 to 90)\n", arg);
	return -1;
}

static int
parse_tolerance(const char *name, const char *s, double *v)
{
	char *end;
	errno = 0;
	*v = strtod(s, &end);
	if (end == s || *end != '\0' || errno || !(*v > 0.0) || !isfinite(*v)) {
		fprintf(stderr, "trim-render: bad %s '%s' (a number > 0)\n",
		        name, s);
		return -1;
	}
	return 0;
}

enum { OPT_MODE = 256, OPT_SIZE, OPT_SRT, OPT_CRT, OPT_VIEW };

/* 0 to go on, 1 to exit with success (--help), 2 on a usage error.
 * getopt_long: "--size=WxH" and "--size WxH", "-oFILE" and "-o FILE",
 * unambiguous abbreviations, as trim-tess takes them. */
static int
parse_options(int argc, char **argv, struct options *o)
{
	static const struct option longopts[] = {
		{ "mode", required_argument, NULL, OPT_MODE },
		{ "size", required_argument, NULL, OPT_SIZE },
		{ "srt", required_argument, NULL, OPT_SRT },
		{ "crt", required_argument, NULL, OPT_CRT },
		{ "view", required_argument, NULL, OPT_VIEW },
		{ "output", required_argument, NULL, 'o' },
		{ "help", no_argument, NULL, 'h' },
		{ "version", no_argument, NULL, 'V' },
		{ NULL, 0, NULL, 0 }
	};
	int c, err = 0;
	opterr = 0;
	while (!err &&
	       (c = getopt_long(argc, argv, ":o:hV", longopts, NULL)) != -1) {
		switch (c) {
		case OPT_MODE: err = parse_mode(optarg, &o->mode); break;
		case OPT_SIZE:
			err = parse_size(optarg, &o->width, &o->height);
			break;
		case OPT_SRT: err = parse_tolerance("--srt", optarg, &o->srt); break;
		case OPT_CRT: err = parse_tolerance("--crt", optarg, &o->crt); break;
		case OPT_VIEW:
			err = parse_view(optarg, &o->az, &o->el);
			o->view = 1;
			break;
		case 'o':
			if (!*optarg) {
				fprintf(stderr, "trim-render: -o needs a file "
				        "name\n");
				return 2;
			}
			o->out = optarg;
			break;
		case 'h': usage(stdout); return 1;
		case 'V':
			printf("trim-render (trim) %s\n", PACKAGE_VERSION);
			return 1;
		case ':':
			fprintf(stderr, "trim-render: option '%s' needs a "
			        "value\n", argv[optind - 1]);
			return 2;
		default:
			fprintf(stderr, "trim-render: unknown option '%s'\n",
			        argv[optind - 1]);
			usage(stderr);
			return 2;
		}
	}
	if (err)
		return 2;
	if (optind >= argc) {
		fprintf(stderr, "trim-render: no input file given\n");
		usage(stderr);
		return 2;
	}
	if (optind + 1 < argc) {
		fprintf(stderr, "trim-render: one input only ('%s' and "
		        "'%s')\n", argv[optind], argv[optind + 1]);
		return 2;
	}
	o->in = argv[optind];
	return 0;
}

/* ---------------------------------------------------------------------
 * Input
 * ------------------------------------------------------------------- */

/* Tessellate a NURBS surface (tnurbs NULL) or a trimmed one with an
 * adaptive grid; tolerances default to a fraction of its size. */
static int
tessellate(nurbs_surface *nurbs, Trimmed_nurbs_t *tnurbs,
           const struct options *o, Trimmed_surface_t **ts)
{
	Trim_par_t par;
	double diag, srt, crt;
	int err;
	diag = tool_nurbs_diagonal(nurbs);
	srt = o->srt > 0 ? o->srt : (diag > 0 ? diag / 500.0 : 1e-3);
	crt = o->crt > 0 ? o->crt : srt;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, srt, crt, &par);
	err = tnurbs ? Trim_triangulation(tnurbs, &par, ts)
	             : Trim_nurbs_triangulation(nurbs, &par, ts);
	if (err)
		return err;
	Trim_new_surface(nurbs, *ts);
	if (Trim_error_number() != _TRIM_ERR_NONE) {
		Trim_delete_surface(*ts);
		*ts = NULL;
		return Trim_error_number();
	}
	return 0;
}

/* Read INPUT as what its content says it is (Trim_file_kind), whatever
 * its name: a mesh, or a surface to tessellate. */
static int
read_input(const struct options *o, Trimmed_surface_t **ts)
{
	nurbs_surface *nurbs = NULL;
	Trimmed_nurbs_t *tnurbs = NULL;
	Trim_file_kind_t k = Trim_file_kind(o->in);
	int err;
	if (k == TRIM_FILE_UNREADABLE)
		return Trim_error_number();
	tool_note_kind("trim-render", o->in, k);
	if (k == TRIM_FILE_MESH)
		return Trim_read_mesh_file(o->in, ts);
	if (k == TRIM_FILE_TREE) {
		if ((err = Trim_read_trimmed_nurbs_file(o->in, &tnurbs)) != 0)
			return err;
		err = tessellate(tnurbs->nurbs, tnurbs, o, ts);
		Trim_free_trimmed_nurbs(tnurbs);
		return err;
	}
	if ((err = Trim_read_nurbs_file(o->in, &nurbs)) != 0)
		return err;
	err = tessellate(nurbs, NULL, o, ts);
	Trim_free_nurbs(nurbs);
	return err;
}

/* ---------------------------------------------------------------------
 * Output
 * ------------------------------------------------------------------- */

/* INPUT's base name with its extension replaced by .png. */
static char *
default_output(const char *in)
{
	const char *base = strrchr(in, '/'), *dot;
	char *out;
	size_t n;
	base = base ? base + 1 : in;
	dot = strrchr(base, '.');
	n = dot && dot != base ? (size_t)(dot - base) : strlen(base);
	out = malloc(n + 5);
	if (out) {
		memcpy(out, base, n);
		memcpy(out + n, ".png", 5);
	}
	return out;
}

/* Write rgba (opaque) as an RGB PNG, atomically (the library's save:
 * a regular file is replaced only once the new one is on disk; a device
 * or a pipe, such as /dev/stdout, is written in place). */
static int
write_png(const char *path, const unsigned char *rgba, int w, int h)
{
	png_image img;
	Trim_save_t *s = Trim_save_open(path, "wb");
	int ok;
	if (!s) {
		fprintf(stderr, "trim-render: %s\n", Trim_error_msg());
		return -1;
	}
	memset(&img, 0, sizeof img);
	img.version = PNG_IMAGE_VERSION;
	img.width = (png_uint_32)w;
	img.height = (png_uint_32)h;
	img.format = PNG_FORMAT_RGBA;
	errno = 0;
	ok = png_image_write_to_stdio(&img, Trim_save_stream(s), 0, rgba, 0,
	                              NULL);
	/* libpng says "Write Error" where the stream failed: the stream's
	 * errno (a full disk, say) tells the user more. */
	if (!ok && ferror(Trim_save_stream(s)) && errno)
		fprintf(stderr, "trim-render: %s: cannot write: %s\n", path,
		        strerror(errno));
	else if (!ok)
		fprintf(stderr, "trim-render: %s: cannot write: %s\n", path,
		        img.message[0] ? img.message : "libpng failed");
	if (Trim_save_close(s, ok)) {
		if (ok)
			fprintf(stderr, "trim-render: %s\n", Trim_error_msg());
		return -1;
	}
	return 0;
}

/* ---------------------------------------------------------------------
 * Rendering
 * ------------------------------------------------------------------- */

/* The view v moved round its centre to azimuth az, elevation el
 * (degrees), at the distance it has. */
static void
turn_view(View_par_t *v, double az, double el)
{
	double d = sqrt((v->cop.x - v->cs.x) * (v->cop.x - v->cs.x) +
	                (v->cop.y - v->cs.y) * (v->cop.y - v->cs.y) +
	                (v->cop.z - v->cs.z) * (v->cop.z - v->cs.z));
	double a = az * M_PI / 180.0;
	double e = el * M_PI / 180.0;
	v->cop.x = v->cs.x + d * cos(e) * cos(a);
	v->cop.y = v->cs.y + d * cos(e) * sin(a);
	v->cop.z = v->cs.z + d * sin(e);
}

static int
render(const struct options *o, Trimmed_surface_t *ts)
{
	static const BYTE black[3] = { 0, 0, 0 };
	Visual_par_t vis;
	View_par_t view;
	Bbox_t bb;
	unsigned char *rgba;
	char *out = NULL;
	int err;
	if (ts->npt == 0 || ts->npol == 0) {
		fprintf(stderr, "trim-render: %s: nothing to draw\n", o->in);
		return -1;
	}
	Trim_surface_bbox(ts, &bb);
	Trim_guide_view(&bb, &view);
	if (o->view)
		turn_view(&view, o->az, o->el);
	Trim_default_visual(&vis);
	vis.mode = (Drawing_mode_t)o->mode;
	vis.pos.teta = 0.0;
	rgba = malloc((size_t)o->width * (size_t)o->height * 4);
	if (!rgba) {
		fprintf(stderr, "trim-render: out of memory\n");
		return -1;
	}
	err = Trim_render_to_rgba(&vis, NULL, &ts, 1, &view, o->width,
	                          o->height, black, rgba);
	if (err) {
		fprintf(stderr, "trim-render: %s: %s\n", o->in, Trim_error_msg());
	} else {
		const char *path = o->out ? o->out : (out = default_output(o->in));
		err = !path || write_png(path, rgba, o->width, o->height) != 0;
	}
	free(out);
	free(rgba);
	return err ? -1 : 0;
}

int
main(int argc, char **argv)
{
	struct options o = { _TRIM_DEPTHCUEING, 800, 600, 0, 0.0, 0.0, 0.0,
		             0.0, NULL, NULL };
	Trimmed_surface_t *ts = NULL;
	int r = parse_options(argc, argv, &o);
	if (r)
		return r == 1 ? 0 : 2;
	if (read_input(&o, &ts) != 0) {
		if (Trim_error_number() != _TRIM_ERR_NONE)
			fprintf(stderr, "trim-render: %s\n", Trim_error_msg());
		return 1;
	}
	r = render(&o, ts);
	Trim_delete_surface(ts);
	return r ? 1 : 0;
}
