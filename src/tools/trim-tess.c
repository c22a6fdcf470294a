/* trim-tess.c - tessellate a (trimmed) NURBS surface and write OBJ.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Usage: trim-tess [--uniform=NU,NV | --srt=SRT] [--crt=CRT] [-o OUT.obj]
 *                  [--domain=DOMAIN.obj] [--stats] [--precision=N] INPUT
 * INPUT is a .db (untrimmed) or .tree (trimmed) file.  The defaults are
 * the guide's estimates: SRT = bounding-box radius / 200 (adaptive grid),
 * CRT = bounding-box diagonal / 30.  Exit status 0 on success, 1 when
 * reading, tessellating or writing fails, 2 for a usage error.
 */
#include "config.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

#include "tools/tool-input.h"

struct options {
	int uniform;   /* 1 when --uniform was given */
	int nu, nv;
	REAL srt, crt; /* <= 0: the default */
	const char *out, *domain, *input;
	int stats;
	int precision; /* 1..17 */
};

static void
usage(FILE *out)
{
	fprintf(out,
	        "Usage: trim-tess [--uniform=NU,NV | --srt=SRT] [--crt=CRT]\n"
	        "                 [-o OUT.obj] [--domain=DOMAIN.obj] [--stats]\n"
	        "                 [--precision=N] INPUT\n"
	        "Tessellate the NURBS surface (.db) or trimmed NURBS surface\n"
	        "(.tree) INPUT with a certified deviation bound.\n"
	        "\n"
	        "  --uniform=NU,NV   uniform grid of NU x NV iso-lines (at most\n"
	        "                    300 each), through every knot; lines are\n"
	        "                    added where a grid edge would cross the\n"
	        "                    trims twice\n"
	        "  --srt=SRT         adaptive grid within surface tolerance SRT\n"
	        "                    (default: bounding-box radius / 200)\n"
	        "  --crt=CRT         trimming-curve tolerance (default:\n"
	        "                    bounding-box diagonal / 30)\n"
	        "  -o OUT.obj        write the surface mesh: v, vt (domain u v),\n"
	        "                    vn (unit normal) per vertex, faces\n"
	        "  --domain=FILE     write the domain triangulation (v u v 0)\n"
	        "  --stats           print one line of key=value statistics\n"
	        "  --precision=N     significant digits in the OBJ files\n"
	        "                    (1-17, default 17: reads back exactly)\n"
	        "  -h, --help        show this help and exit\n"
	        "  -V, --version     show the version and exit\n"
	        "\n"
	        "Exit status: 0 on success, 1 on failure, 2 for a usage "
	        "error.\n");
}

static int usage_error(const char *fmt, ...)
	__attribute__((format(printf, 1, 2)));

static int
usage_error(const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "trim-tess: ");
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry 'trim-tess --help'.\n");
	return 2;
}

/* A positive finite number, all of arg. */
static int
parse_positive(const char *arg, REAL *x)
{
	char *end;
	errno = 0;
	*x = strtod(arg, &end);
	return errno == 0 && end != arg && *end == '\0' && isfinite(*x) &&
	       *x > 0.0;
}

static int
parse_int(const char *arg, int lo, int hi, int *v, char **rest)
{
	long n;
	char *end;
	errno = 0;
	n = strtol(arg, &end, 10);
	if (errno || end == arg || n < lo || n > hi)
		return 0;
	*v = (int)n;
	if (rest)
		*rest = end;
	else if (*end != '\0')
		return 0;
	return 1;
}

static int
parse_uniform(const char *arg, struct options *o)
{
	char *rest;
	if (!parse_int(arg, 1, 1000000, &o->nu, &rest) || *rest != ',')
		return 0;
	return parse_int(rest + 1, 1, 1000000, &o->nv, NULL);
}

enum { OPT_UNIFORM = 256, OPT_SRT, OPT_CRT, OPT_DOMAIN, OPT_STATS,
       OPT_PRECISION };

/* Returns -1 to go on, else the exit status. */
static int
parse_args(int argc, char **argv, struct options *o)
{
	static const struct option longopts[] = {
		{ "uniform", required_argument, NULL, OPT_UNIFORM },
		{ "srt", required_argument, NULL, OPT_SRT },
		{ "crt", required_argument, NULL, OPT_CRT },
		{ "domain", required_argument, NULL, OPT_DOMAIN },
		{ "stats", no_argument, NULL, OPT_STATS },
		{ "precision", required_argument, NULL, OPT_PRECISION },
		{ "output", required_argument, NULL, 'o' },
		{ "help", no_argument, NULL, 'h' },
		{ "version", no_argument, NULL, 'V' },
		{ NULL, 0, NULL, 0 }
	};
	int c, have_srt = 0;
	memset(o, 0, sizeof *o);
	o->precision = 17;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":o:hV", longopts, NULL)) != -1) {
		switch (c) {
		case OPT_UNIFORM:
			if (!parse_uniform(optarg, o))
				return usage_error("--uniform wants NU,NV "
				                   "(positive integers), not "
				                   "'%s'", optarg);
			o->uniform = 1;
			break;
		case OPT_SRT:
			if (!parse_positive(optarg, &o->srt))
				return usage_error("--srt wants a positive "
				                   "number, not '%s'", optarg);
			have_srt = 1;
			break;
		case OPT_CRT:
			if (!parse_positive(optarg, &o->crt))
				return usage_error("--crt wants a positive "
				                   "number, not '%s'", optarg);
			break;
		case OPT_PRECISION:
			if (!parse_int(optarg, 1, 17, &o->precision, NULL))
				return usage_error("--precision wants 1 to 17, "
				                   "not '%s'", optarg);
			break;
		case 'o': o->out = optarg; break;
		case OPT_DOMAIN: o->domain = optarg; break;
		case OPT_STATS: o->stats = 1; break;
		case 'h': usage(stdout); return 0;
		case 'V':
			printf("trim-tess (%s) %s\n", PACKAGE_NAME,
			       PACKAGE_VERSION);
			return 0;
		case ':':
			return usage_error("option '%s' needs an argument",
			                   argv[optind - 1]);
		default:
			return usage_error("unknown option '%s'",
			                   argv[optind - 1]);
		}
	}
	if ((o->out && !*o->out) || (o->domain && !*o->domain))
		return usage_error("%s needs a file name",
		                   o->out && !*o->out ? "-o" : "--domain");
	if (o->uniform && (o->nu > _TRIM_MAXISO || o->nv > _TRIM_MAXISO))
		fprintf(stderr, "trim-tess: warning: a grid has at most %d "
		        "iso-lines in each direction; --uniform=%d,%d "
		        "asks for more\n", _TRIM_MAXISO, o->nu, o->nv);
	if (o->uniform && have_srt)
		return usage_error("%s", "--uniform and --srt exclude each "
		                         "other");
	if (optind != argc - 1)
		return usage_error("%s", optind >= argc ? "no INPUT file"
		                                        : "one INPUT file only");
	o->input = argv[optind];
	return -1;
}

static int
fail(const char *what)
{
	fprintf(stderr, "trim-tess: %s: %s\n", what, Trim_error_msg());
	return 1;
}

/* Read INPUT into *tn (a .tree) or *nurbs (a .db), as its content says
 * (Trim_file_kind), whatever its name. */
static int
read_input(const char *path, Trimmed_nurbs_t **tn, nurbs_surface **nurbs)
{
	Trim_file_kind_t k = Trim_file_kind(path);
	*tn = NULL;
	*nurbs = NULL;
	if (k == TRIM_FILE_UNREADABLE) {
		fprintf(stderr, "trim-tess: %s\n", Trim_error_msg());
		return 1;
	}
	if (k == TRIM_FILE_MESH) {
		fprintf(stderr, "trim-tess: %s: a mesh (.m) has no surface to "
		        "tessellate: INPUT must be a .db or .tree file\n",
		        path);
		return 1;
	}
	tool_note_kind("trim-tess", path, k);
	if (k == TRIM_FILE_TREE) {
		if (Trim_read_trimmed_nurbs_file(path, tn))
			return fail("cannot read the trimmed surface");
		*nurbs = (*tn)->nurbs;
		return 0;
	}
	if (Trim_read_nurbs_file(path, nurbs))
		return fail("cannot read the surface");
	return 0;
}

static void
print_stats(const Trim_tess_report *r)
{
	printf("points=%d segments=%d polygons=%d iso_u=%d iso_v=%d "
	       "ms=%.3f bound=%.17g trim_points=%d iso_added=%d "
	       "sample_crt=%.17g\n",
	       r->npt, r->nseg, r->npol, r->iso_u, r->iso_v, r->ms, r->bound,
	       r->ntrim_points, r->iso_added, r->sample_crt);
}

static int
write_outputs(const struct options *o, nurbs_surface *nurbs,
              Trimmed_surface_t *ts)
{
	if (o->out) {
		Trim_new_surface(nurbs, ts);
		if (Trim_error_number())
			return fail("mapping onto the surface failed");
		if (Trim_save_obj_ex(ts, o->out,
		                     TRIM_OBJ_TEXCOORDS | TRIM_OBJ_NORMALS,
		                     o->precision))
			return fail("cannot write the surface mesh");
	}
	if (o->domain &&
	    Trim_save_obj_ex(ts, o->domain, TRIM_OBJ_DOMAIN, o->precision))
		return fail("cannot write the domain triangulation");
	return 0;
}

/* The guide's estimates where no tolerance was given: SRT = bbox radius
 * / 200, CRT = bbox diagonal / 30.  Returns 1 (said why) when one is
 * needed and the bounding box gives none: a surface collapsed to a
 * point, or coordinates so large that the diagonal overflows. */
static int
default_tolerances(const struct options *o, nurbs_surface *nurbs,
                   int trimmed, REAL *srt, REAL *crt)
{
	REAL diag = tool_nurbs_diagonal(nurbs);
	int need = (!o->uniform && !(o->srt > 0.0)) ||
	           (trimmed && !(o->crt > 0.0));
	if (need && !(diag > 0.0 && isfinite(diag))) {
		fprintf(stderr, "trim-tess: %s: the bounding box of the control "
		        "points has diagonal %g, which gives no default "
		        "tolerance; give --srt%s\n", o->input, diag,
		        trimmed ? " and --crt" : "");
		return 1;
	}
	*srt = o->srt > 0.0 ? o->srt : diag / 2.0 / 200.0;
	*crt = o->crt > 0.0 ? o->crt : diag / 30.0;
	return 0;
}

static int
tessellate(const struct options *o, Trimmed_nurbs_t *tn, nurbs_surface *nurbs)
{
	Trim_par_t par;
	Trim_tess_report rep;
	Trimmed_surface_t *ts = NULL;
	REAL srt, crt;
	int rc;
	if (default_tolerances(o, nurbs, tn != NULL, &srt, &crt))
		return 1;
	Trim_set_params(o->uniform ? _TRIM_UNIFORM : _TRIM_ADAPTIVE, o->nu,
	                o->nv, srt, crt, &par);
	Trim_error_clear();
	rc = tn ? Trim_triangulation_ex(tn, &par, &ts, &rep)
	        : Trim_nurbs_triangulation_ex(nurbs, &par, &ts, &rep);
	if (rc) {
		fail("tessellation failed");
		if (rep.nbad > 0)
			fprintf(stderr, "trim-tess: first offending grid edge: "
			        "(%.17g, %.17g)-(%.17g, %.17g)\n",
			        rep.bad[0][0].x, rep.bad[0][0].y,
			        rep.bad[0][1].x, rep.bad[0][1].y);
		Trim_tess_report_free(&rep);
		return 1;
	}
	if (ts->npol == 0)
		fprintf(stderr, "trim-tess: %s: warning: the trimming tree "
		        "leaves no active region: the mesh is empty\n",
		        o->input);
	rc = write_outputs(o, nurbs, ts);
	if (rc == 0 && o->stats)
		print_stats(&rep);
	Trim_tess_report_free(&rep);
	Trim_delete_surface(ts);
	return rc;
}

int
main(int argc, char **argv)
{
	struct options o;
	Trimmed_nurbs_t *tn;
	nurbs_surface *nurbs;
	int rc = parse_args(argc, argv, &o);
	if (rc >= 0)
		return rc;
	if (read_input(o.input, &tn, &nurbs))
		return 1;
	rc = tessellate(&o, tn, nurbs);
	if (tn)
		Trim_free_trimmed_nurbs(tn);
	else
		Trim_free_nurbs(nurbs);
	if (fflush(stdout) != 0) {
		fprintf(stderr, "trim-tess: cannot write the statistics\n");
		rc = 1;
	}
	return rc;
}
