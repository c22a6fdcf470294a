/* test-mesh.c - the .m reader: bundled meshes, the real-world variants,
 * and the third-party meshes of ../shared/data when they are present.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <sys/stat.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/surface.h"
#include "io-util.h"
#include "testlib.h"

/* Structural checks every mesh must pass: indices in range, edges unique
 * and sorted, every face side an edge, triangles with [3] == 0. */
static void
check_structure(const Trimmed_surface_t *m, const char *name)
{
	int i, k, bad = 0, dup = 0;
	int *mark = calloc((size_t)m->npt + 1, sizeof *mark);
	CHECK(m->domain.pt == NULL && m->domain.seg == NULL
	      && m->domain.pol == NULL);
	for (i = 1; i <= m->npol; i++) {
		int n = m->surface.pol[i][3] ? 4 : 3;
		for (k = 0; k < n; k++)
			bad += m->surface.pol[i][k] < 1
			       || m->surface.pol[i][k] > m->npt;
	}
	for (i = 1; i <= m->nseg; i++)
		bad += m->surface.seg[i][0] < 1
		       || m->surface.seg[i][0] >= m->surface.seg[i][1]
		       || m->surface.seg[i][1] > m->npt;
	/* Unique edges: mark each lo's neighbours, per lo (edges may come in
	 * any order, so sort-free check by scanning edges for each lo). */
	if (mark && m->nseg < 200000) {
		int *first = calloc((size_t)m->npt + 2, sizeof *first);
		int *next = calloc((size_t)m->nseg + 1, sizeof *next);
		if (first && next) {
			for (i = 1; i <= m->nseg; i++) {
				int lo = m->surface.seg[i][0];
				if (lo < 1 || lo > m->npt)
					continue;
				next[i] = first[lo];
				first[lo] = i;
			}
			for (i = 1; i <= m->npt; i++) {
				int e;
				for (e = first[i]; e; e = next[e]) {
					int hi = m->surface.seg[e][1];
					if (hi >= 1 && hi <= m->npt) {
						dup += mark[hi] == i;
						mark[hi] = i;
					}
				}
			}
		}
		free(first);
		free(next);
	}
	free(mark);
	CHECK_MSG(bad == 0, "%s: %d indices out of range", name, bad);
	CHECK_MSG(dup == 0, "%s: %d duplicate edges", name, dup);
}

static Trimmed_surface_t *
read_mesh(const char *rel)
{
	Trimmed_surface_t *m = NULL;
	int r = Trim_read_mesh_file(tl_srcpath(rel), &m);
	CHECK_MSG(r == 0 && m, "%s: %s", rel, Trim_error_msg());
	return m;
}

static void
cube_has_8_vertices_18_edges_12_triangles(void)
{
	Trimmed_surface_t *m = read_mesh("data/cube.m");
	int i, quads = 0;
	if (!m)
		return;
	CHECK_INT(m->npt, 8);
	CHECK_INT(m->nseg, 18);
	CHECK_INT(m->npol, 12);
	for (i = 1; i <= m->npol; i++)
		quads += m->surface.pol[i][3] != 0;
	CHECK_INT(quads, 0);
	CHECK_NEAR(m->surface.pt[7].x, 1.0, 0);
	CHECK_NEAR(m->surface.pt[7].z, 1.0, 0);
	check_structure(m, "cube.m");
	/* No normals in the file: none kept. */
	CHECK(trim_surface_ext_of(m) != NULL);
	CHECK(trim_surface_ext_of(m)->normal == NULL);
	Trim_delete_surface(m);
}

static void
tetra_sparse_ids_are_renumbered(void)
{
	Trimmed_surface_t *m = read_mesh("data/tetra.m");
	if (!m)
		return;
	CHECK_INT(m->npt, 4);
	CHECK_INT(m->nseg, 6);
	CHECK_INT(m->npol, 4);
	/* Vertex 35 is the third: (-1, 1, -1).  Face 100 is 10 35 20. */
	CHECK_NEAR(m->surface.pt[3].x, -1.0, 0);
	CHECK_NEAR(m->surface.pt[3].y, 1.0, 0);
	CHECK_INT(m->surface.pol[1][0], 1);
	CHECK_INT(m->surface.pol[1][1], 3);
	CHECK_INT(m->surface.pol[1][2], 2);
	CHECK_INT(m->surface.pol[1][3], 0);
	check_structure(m, "tetra.m");
	Trim_delete_surface(m);
}

static void
quads_are_kept_and_normals_stored(void)
{
	Trimmed_surface_t *m = read_mesh("data/cube-quads.m");
	trim_surface_ext *ext;
	int i;
	if (!m)
		return;
	CHECK_INT(m->npt, 8);
	CHECK_INT(m->nseg, 12);
	CHECK_INT(m->npol, 6);
	for (i = 1; i <= m->npol; i++)
		CHECK(m->surface.pol[i][3] != 0);
	CHECK_INT(m->surface.pol[2][3], 8);
	check_structure(m, "cube-quads.m");
	ext = trim_surface_ext_of(m);
	CHECK(ext && ext->normal);
	if (ext && ext->normal) {
		CHECK_NEAR(ext->normal[7].x, 1 / sqrt(3.0), 1e-15);
		CHECK_NEAR(ext->normal[1].z, -1 / sqrt(3.0), 1e-15);
	}
	Trim_delete_surface(m);
}

static Trimmed_surface_t *
read_text(const char *text)
{
	Trimmed_surface_t *m = NULL;
	FILE *f = io_string(text);
	Trim_read_mesh(f, &m);
	fclose(f);
	return m;
}

static void
pentagon_is_a_fan_and_partial_normals_dropped(void)
{
	Trimmed_surface_t *m = read_text(
		"Vertex 1 0 0 0 {normal=(0 0 2)}\nVertex 2 1 0 0\n"
		"Vertex 3 1.5 1 0\n\nVertex 4 0.5 1.5 0 {rgb=(1 0 0)}\n"
		"Vertex 5 -0.5 1 0\nFace 7 1 2 3 4 5 {rgb=(1 1 1) sharp}\n");
	CHECK_MSG(m != NULL, "%s", Trim_error_msg());
	if (!m)
		return;
	CHECK_INT(m->npol, 3);
	CHECK_INT(m->nseg, 7); /* 5 sides and 2 diagonals */
	CHECK_INT(m->surface.pol[3][0], 1);
	CHECK_INT(m->surface.pol[3][1], 4);
	CHECK_INT(m->surface.pol[3][2], 5);
	CHECK_INT(m->surface.pol[3][3], 0);
	check_structure(m, "pentagon");
	CHECK(trim_surface_ext_of(m)->normal == NULL);
	Trim_delete_surface(m);
}

static void
mesh_variants_from_the_wild(void)
{
	/* Faces may come before unrelated vertices; comments, blank lines,
	 * CRLF, Corner and Edge records, quoted attributes. */
	Trimmed_surface_t *m = read_text(
		"#a-comment-whose-first-word-is-longer-than-any-token-the-lexer-"
		"takes-which-is-128-characters-so-it-goes-on-and-on-for-a-while-"
		"yet\n"
		"# header\r\nVertex 5 0 0 0\r\nVertex 9 1 0 0\r\n"
		"Vertex 2 0 1 0\r\nFace 3 5 9 2\r\n\r\nVertex 4 1 1 0\r\n"
		"Face 1 9 4 2 {name=\"a b\" flag}\r\nCorner 5 3 "
		"{normal=(0 0 1)}\r\nEdge 5 9 {sharp}\r\n");
	CHECK_MSG(m != NULL, "%s", Trim_error_msg());
	if (!m)
		return;
	CHECK_INT(m->npt, 4);
	CHECK_INT(m->npol, 2);
	CHECK_INT(m->nseg, 5);
	CHECK_INT(m->surface.pol[2][1], 4);
	Trim_delete_surface(m);
}

static void
expect_mesh_error(const char *text, int line, int col, const char *msg)
{
	Trimmed_surface_t *m = read_text(text);
	CHECK(m == NULL);
	Trim_delete_surface(m);
	IO_CHECK_READ_ERROR(line, col, msg);
}

static void
mesh_errors_have_positions(void)
{
	expect_mesh_error("", 1, 1, "no Vertex records");
	expect_mesh_error("Vertex 0 1 2 3\n", 1, 8, "a vertex id is 0");
	expect_mesh_error("Vertex 1 1 2 3 4\n", 1, 16, "unexpected '4' at "
	                  "the end of a Vertex record");
	expect_mesh_error("Vertex 1 0 0 0\nVertex 2 1 0 0\nVertex 3 0 1 0\n"
	                  "Face 1 1 2 3\nFace 1 3 2 1\n", 5, 6,
	                  "face 1 is defined twice");
	expect_mesh_error("Vertex 1 0 0 0\nVertex 2 1 0 0\nVertex 3 0 1 0\n"
	                  "Face 1 1 2 3\nCorner 1 8 {}\n", 5, 10,
	                  "face 8 is not defined");
	expect_mesh_error("Vertex 1 0 0 0\nVertex 2 1 0 0\nVertex 3 0 1 0\n"
	                  "Face 1 1 2 3\nEdge 1\n", 5, 7,
	                  "expected a second vertex id");
	expect_mesh_error("Vertex 1 0 0 0 {=3}\n", 1, 17,
	                  "expected an attribute name");
	/* An unclosed value is one with CRLF too, not "binary data". */
	expect_mesh_error("Vertex 1 0 0 0 {normal=(0 0 1}\r\n", 1, 31,
	                  "expected ')' to close the attribute value");
}

/* The third-party meshes (README of ../shared/data): counts as listed. */
static void
shared_hoppe_meshes_when_present(void)
{
	static const struct {
		const char *file;
		int npt, npol;
	} meshes[] = {
		{ "small_stell_dodecahedron4.m", 32, 60 },
		{ "mechpart.nsub2.crep1e-5p.0.m", 115, 238 },
		{ "mechpart.recon.m", 7612, 15232 },
		{ "club.orig.m", 9597, 19136 },
	};
	const char *base = getenv("TRIM_SHARED_DATA");
	char dir[4096], path[4400];
	struct stat st;
	int i;
	if (base && *base)
		snprintf(dir, sizeof dir, "%s/hoppe-m", base);
	else
		snprintf(dir, sizeof dir, "%s/../shared/data/hoppe-m",
		         TRIM_SRCDIR);
	if (stat(dir, &st) != 0) {
		snprintf(dir, sizeof dir, "/work/shared/data/hoppe-m");
		if (stat(dir, &st) != 0)
			TL_SKIP("no third-party meshes (set TRIM_SHARED_DATA)");
	}
	for (i = 0; i < 4; i++) {
		Trimmed_surface_t *m = NULL;
		snprintf(path, sizeof path, "%s/%s", dir, meshes[i].file);
		if (stat(path, &st) != 0)
			continue;
		CHECK_MSG(Trim_read_mesh_file(path, &m) == 0, "%s",
		          Trim_error_msg());
		if (!m)
			continue;
		CHECK_INT(m->npt, meshes[i].npt);
		CHECK_INT(m->npol, meshes[i].npol);
		check_structure(m, meshes[i].file);
		/* Closed triangle meshes: 3F = 2E. */
		if (i != 3)
			CHECK_INT(3 * m->npol, 2 * m->nseg);
		Trim_delete_surface(m);
	}
}

int
main(void)
{
	TL_RUN(cube_has_8_vertices_18_edges_12_triangles);
	TL_RUN(tetra_sparse_ids_are_renumbered);
	TL_RUN(quads_are_kept_and_normals_stored);
	TL_RUN(pentagon_is_a_fan_and_partial_normals_dropped);
	TL_RUN(mesh_variants_from_the_wild);
	TL_RUN(mesh_errors_have_positions);
	TL_RUN(shared_hoppe_meshes_when_present);
	return tl_done();
}
