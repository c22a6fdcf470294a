/* trim-info.c - read, validate and describe .db, .tree and .m files.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Usage: trim-info [-v] [-q] FILE...  The kind of each file comes from
 * its content (Trim_file_kind), whatever its name.  Exit status 0 when every file
 * was read and is valid, 1 otherwise, 2 for a usage error.  It uses the
 * public API only, like any program built on libtrim.
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

enum kind { KIND_DB, KIND_TREE, KIND_MESH };

static int verbose, quiet;

/* Lists longer than this are cut unless -v. */
#define SHORT_LIST 12

static void
usage(FILE *out)
{
	fprintf(out,
	        "Usage: trim-info [OPTION]... FILE...\n"
	        "Read NURBS surfaces (.db), trimmed NURBS surfaces (.tree)\n"
	        "and meshes (.m), check them and print what they hold.\n"
	        "\n"
	        "  -v, --verbose  print every control point, knot and loop\n"
	        "  -q, --quiet    print nothing but errors\n"
	        "  -h, --help     show this help and exit\n"
	        "  -V, --version  show the version and exit\n"
	        "\n"
	        "The kind of file comes from its content, whatever its name.\n"
	        "Exit status: 0 if every file is valid, 1 if not,\n"
	        "2 for a usage error.\n");
}

/* ---------------------------------------------------------------------
 * What kind of file
 * ------------------------------------------------------------------- */

/* The kind of file path, from its content (Trim_file_kind); an
 * unreadable one is given to the .db reader, which says why. */
static enum kind
sniff(const char *path)
{
	switch (Trim_file_kind(path)) {
	case TRIM_FILE_TREE: return KIND_TREE;
	case TRIM_FILE_MESH: return KIND_MESH;
	default: return KIND_DB;
	}
}

/* ---------------------------------------------------------------------
 * Surfaces
 * ------------------------------------------------------------------- */

static void
print_knots(const char *dir, const REAL *k, int nk)
{
	int i, n = verbose || nk <= 2 * SHORT_LIST ? nk : SHORT_LIST;
	printf("  knots %s:", dir);
	for (i = 1; i <= n; i++)
		printf(" %.10g", k[i]);
	if (n < nk)
		printf(" ... (%d more) ... %.10g", nk - n - 1, k[nk]);
	printf("\n");
}

static void
print_nurbs(const nurbs_surface *s)
{
	int i, n = s->ncpu * s->ncpv, shown;
	REAL wmin = s->cp[1].w, wmax = s->cp[1].w;
	Bbox_t bb;

	for (i = 2; i <= n; i++) {
		if (s->cp[i].w < wmin)
			wmin = s->cp[i].w;
		if (s->cp[i].w > wmax)
			wmax = s->cp[i].w;
	}
	Trim_nurbs_bbox((nurbs_surface *)s, &bb);
	printf("  surface: \"%s\"\n", s->name ? s->name : "");
	printf("  degree: %d x %d\n", s->degu, s->degv);
	printf("  control points: %d x %d = %d\n", s->ncpu, s->ncpv, n);
	printf("  weights: %s [%.10g, %.10g]\n",
	       wmin == wmax ? "polynomial, all" : "rational, in", wmin, wmax);
	print_knots("u", s->ku, s->nku);
	print_knots("v", s->kv, s->nkv);
	printf("  parameter range: u [%.10g, %.10g], v [%.10g, %.10g]\n",
	       s->ku[s->degu + 1], s->ku[s->ncpu + 1], s->kv[s->degv + 1],
	       s->kv[s->ncpv + 1]);
	printf("  bounding box: x [%.10g, %.10g], y [%.10g, %.10g], "
	       "z [%.10g, %.10g]\n", bb.xmin, bb.xmax, bb.ymin, bb.ymax,
	       bb.zmin, bb.zmax);
	shown = verbose || n <= SHORT_LIST ? n : SHORT_LIST;
	printf("  control points (i, j: x y z w)%s:\n",
	       shown < n ? " (the first few; -v shows all)" : "");
	for (i = 1; i <= shown; i++)
		printf("    %d, %d: %.10g %.10g %.10g %.10g\n",
		       (i - 1) / s->ncpv + 1, (i - 1) % s->ncpv + 1,
		       s->cp[i].x, s->cp[i].y, s->cp[i].z, s->cp[i].w);
}

/* ---------------------------------------------------------------------
 * Trees
 * ------------------------------------------------------------------- */

#define MAX_LEVELS 256

struct tree_stats {
	int loops[MAX_LEVELS + 1]; /* per level, 1-based */
	int depth, polylines, nurbs, points, printed;
};

/* What the loops of a level bound; root_holes is the root's flag. */
static const char *
role(BOOL holes, int depth, BOOL root_holes)
{
	if (holes)
		return depth <= (root_holes ? 1 : 2) ? "holes"
		                                     : "holes in islands";
	return depth <= 1 ? "active regions" : "islands";
}

static void
walk(const Trimming_tree_t *t, int depth, const char *path,
     struct tree_stats *st)
{
	char sub[256];
	int i;
	if (depth > MAX_LEVELS)
		return;
	if (depth > st->depth)
		st->depth = depth;
	st->loops[depth] += t->ncurves;
	for (i = 1; i <= t->ncurves; i++) {
		const Trimming_curve_t *c = &t->curves[i];
		snprintf(sub, sizeof sub, "%s%s%d", path, *path ? "." : "", i);
		if (c->nurbs) {
			st->nurbs++;
			st->points += c->nurbs->ncp;
		} else {
			st->polylines++;
			st->points += c->num_vertices;
		}
		if (!quiet && (verbose || st->printed < 2 * SHORT_LIST)) {
			if (c->nurbs)
				printf("    %*s%s: NURBS degree %d, %d control "
				       "points (%s)\n", 2 * (depth - 1), "",
				       sub, c->nurbs->deg, c->nurbs->ncp,
				       t->holes ? "hole" : "active");
			else
				printf("    %*s%s: polyline, %d points (%s)\n",
				       2 * (depth - 1), "", sub,
				       c->num_vertices,
				       t->holes ? "hole" : "active");
		} else if (!quiet && st->printed == 2 * SHORT_LIST)
			printf("    ... (-v shows every loop)\n");
		st->printed++;
		walk(&c->sub, depth + 1, sub, st);
	}
}

static void
print_tree(const Trimmed_nurbs_t *t)
{
	struct tree_stats st;
	int d;
	memset(&st, 0, sizeof st);
	printf("  trimming tree: root HOLES %d: %s\n", t->tree.holes ? 1 : 0,
	       t->tree.holes ? "the whole square is active, root loops "
	                       "bound holes"
	                     : "root loops bound the active regions");
	printf("  loops:\n");
	walk(&t->tree, 1, "", &st);
	if (st.polylines + st.nurbs == 0)
		printf("    (none)\n");
	for (d = 1; d <= st.depth; d++)
		if (st.loops[d])
			printf("  level %d: %d loop%s, %s\n", d, st.loops[d],
			       st.loops[d] == 1 ? "" : "s",
			       role((t->tree.holes + d + 1) % 2 == 1, d,
			            t->tree.holes));
	printf("  total: %d polyline%s and %d NURBS loop%s, %d points\n",
	       st.polylines, st.polylines == 1 ? "" : "s", st.nurbs,
	       st.nurbs == 1 ? "" : "s", st.points);
}

/* ---------------------------------------------------------------------
 * Meshes
 * ------------------------------------------------------------------- */

static void
print_mesh(const Trimmed_surface_t *m)
{
	int i, quads = 0;
	point_r3 lo = m->surface.pt[1], hi = m->surface.pt[1];
	for (i = 1; i <= m->npol; i++)
		quads += m->surface.pol[i][3] != 0;
	for (i = 2; i <= m->npt; i++) {
		const point_r3 *p = &m->surface.pt[i];
		lo.x = p->x < lo.x ? p->x : lo.x;
		lo.y = p->y < lo.y ? p->y : lo.y;
		lo.z = p->z < lo.z ? p->z : lo.z;
		hi.x = p->x > hi.x ? p->x : hi.x;
		hi.y = p->y > hi.y ? p->y : hi.y;
		hi.z = p->z > hi.z ? p->z : hi.z;
	}
	printf("  mesh: %d vertices, %d edges, %d faces (%d triangles, "
	       "%d quads)\n", m->npt, m->nseg, m->npol, m->npol - quads,
	       quads);
	printf("  Euler characteristic V - E + F: %d\n",
	       m->npt - m->nseg + m->npol);
	printf("  bounding box: x [%.10g, %.10g], y [%.10g, %.10g], "
	       "z [%.10g, %.10g]\n", lo.x, hi.x, lo.y, hi.y, lo.z, hi.z);
}

/* ---------------------------------------------------------------------
 * Main
 * ------------------------------------------------------------------- */

static int
info(const char *path)
{
	enum kind k = sniff(path);
	nurbs_surface *s = NULL;
	Trimmed_nurbs_t *t = NULL;
	Trimmed_surface_t *m = NULL;
	int r;

	if (k == KIND_MESH)
		r = Trim_read_mesh_file(path, &m);
	else if (k == KIND_TREE)
		r = Trim_read_trimmed_nurbs_file(path, &t);
	else
		r = Trim_read_nurbs_file(path, &s);
	if (r) {
		fprintf(stderr, "trim-info: %s\n", Trim_error_msg());
		return 1;
	}
	if (!quiet) {
		static const char *const what[] = {
			[KIND_DB] = "NURBS surface (.db)",
			[KIND_TREE] = "trimmed NURBS surface (.tree)",
			[KIND_MESH] = "mesh (.m)",
		};
		printf("%s: %s\n", path, what[k]);
		if (s)
			print_nurbs(s);
		if (t) {
			print_nurbs(t->nurbs);
			print_tree(t);
		}
		if (m)
			print_mesh(m);
	}
	Trim_free_nurbs(s);
	Trim_free_trimmed_nurbs(t);
	Trim_delete_surface(m);
	return 0;
}

int
main(int argc, char **argv)
{
	int i, files = 0, failed = 0, options = 1;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (options && a[0] == '-' && a[1]) {
			if (!strcmp(a, "--")) {
				options = 0;
			} else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
				usage(stdout);
				return 0;
			} else if (!strcmp(a, "-V")
			           || !strcmp(a, "--version")) {
				printf("trim-info (%s) %s\n", PACKAGE_NAME,
				       PACKAGE_VERSION);
				return 0;
			} else if (!strcmp(a, "-v") || !strcmp(a, "--verbose"))
				verbose = 1;
			else if (!strcmp(a, "-q") || !strcmp(a, "--quiet"))
				quiet = 1;
			else {
				fprintf(stderr, "trim-info: unknown option "
				        "'%s'\n", a);
				usage(stderr);
				return 2;
			}
			continue;
		}
		files++;
		if (files > 1 && !quiet)
			printf("\n");
		failed |= info(a);
	}
	if (!files) {
		fprintf(stderr, "trim-info: no file given\n");
		usage(stderr);
		return 2;
	}
	return failed ? 1 : 0;
}
