/* read-mesh.c - the .m reader (Hugues Hoppe's mesh format).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * One record a line.  Vertex ids may be sparse: a hash map turns them
 * into 1..npt in file order.  Edges are collected from the faces in a
 * hash set keyed by the sorted index pair, in order of first use, so the
 * reader is linear in the size of the file (the guide's xmview searched
 * the edge list for every face edge, which is quadratic).  Arrays grow by
 * doubling up to TRIM_MAX_POINTS; a file cannot make the reader allocate
 * more than a small multiple of its own size.
 */
#include "config.h"

#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/c-locale.h"
#include "core/error.h"
#include "core/nurbs-alloc.h"
#include "core/read.h"
#include "core/surface.h"

#define MAX_FACE_VERTICES 1024

/* ---------------------------------------------------------------------
 * Hash map of positive int ids to indices, and set of edges
 * ------------------------------------------------------------------- */

struct idmap {
	uint64_t *slot; /* key << 32 | value; 0 = empty (keys are >= 1) */
	size_t size, used;
};

static size_t
hash64(uint64_t x, size_t size)
{
	x ^= x >> 33;
	x *= 0xff51afd7ed558ccdULL;
	x ^= x >> 33;
	return (size_t)x & (size - 1);
}

/* Slot of key k (matching, or the empty one where it would go). */
static size_t
find(const struct idmap *m, uint64_t k, int shift)
{
	size_t i = hash64(k, m->size);
	while (m->slot[i] && (m->slot[i] >> shift) != k)
		i = (i + 1) & (m->size - 1);
	return i;
}

static int
grow_map(struct idmap *m, int shift)
{
	size_t i, old = m->size, size = old ? old * 2 : 256;
	uint64_t *s = trim_mem_calloc(size, sizeof *s), *prev = m->slot;
	if (!s)
		return -1;
	m->slot = s;
	m->size = size;
	for (i = 0; i < old; i++)
		if (prev[i])
			m->slot[find(m, prev[i] >> shift, shift)] = prev[i];
	free(prev);
	return 0;
}

/* Value of key (int id), or 0 if absent. */
static int
map_get(const struct idmap *m, int key)
{
	size_t i;
	if (!m->size)
		return 0;
	i = find(m, (uint64_t)key, 32);
	return m->slot[i] ? (int)(m->slot[i] & 0xffffffffu) : 0;
}

static int
map_put(struct idmap *m, int key, int value)
{
	if (2 * (m->used + 1) > m->size && grow_map(m, 32))
		return -1;
	m->slot[find(m, (uint64_t)key, 32)] =
		(uint64_t)key << 32 | (uint32_t)value;
	m->used++;
	return 0;
}

/* The edge set stores lo << 32 | hi itself (shift 0 compares the whole
 * word).  Returns 1 if the edge is new, 0 if known, -1 out of memory. */
static int
edge_add(struct idmap *m, int a, int b)
{
	uint64_t k = a < b ? (uint64_t)a << 32 | (uint32_t)b
	                   : (uint64_t)b << 32 | (uint32_t)a;
	size_t i;
	if (2 * (m->used + 1) > m->size && grow_map(m, 0))
		return -1;
	i = find(m, k, 0);
	if (m->slot[i])
		return 0;
	m->slot[i] = k;
	m->used++;
	return 1;
}

/* ---------------------------------------------------------------------
 * The reader's state
 * ------------------------------------------------------------------- */

struct mesh {
	struct trim_lexer lx;
	point_r3 *pt, *nrm;      /* [1..npt] */
	unsigned char *has_nrm;  /* [1..npt] */
	Polvert_t *pol;          /* [1..npol] */
	Poledge_t *seg;          /* [1..nseg] */
	int npt, npol, nseg, nnrm, cap_pt, cap_pol, cap_seg, cap_nrm;
	struct idmap vid, fid, edges;
};

static void
mesh_free(struct mesh *m)
{
	free(m->pt);
	free(m->nrm);
	free(m->has_nrm);
	free(m->pol);
	free(m->seg);
	free(m->vid.slot);
	free(m->fid.slot);
	free(m->edges.slot);
}

static int
no_memory(void)
{
	return trim_error_set(_TRIM_ERR_GENERIC, "out of memory reading a "
	                      "mesh");
}

/* Make room for item n (1-based) in *p of *cap items of elem bytes. */
static int
room(struct mesh *m, void **p, int *cap, int n, size_t elem,
     const char *what)
{
	void *q;
	int c;
	if (n <= *cap)
		return 0;
	if (n > TRIM_MAX_POINTS)
		return trim_lex_error(&m->lx, "more than %d %s",
		                      TRIM_MAX_POINTS, what);
	c = *cap ? *cap : 64;
	while (c < n)
		c = c > TRIM_MAX_POINTS / 2 ? TRIM_MAX_POINTS : 2 * c;
	q = trim_mem_realloc(*p, (size_t)c + 1, elem);
	if (!q)
		return no_memory();
	*p = q;
	*cap = c;
	return 0;
}

/* ---------------------------------------------------------------------
 * Attributes: {key key=value key=(text) key="text"}
 * ------------------------------------------------------------------- */

/* Skip blanks on this line and peek at the next character. */
static int
peek_on_line(struct trim_lexer *lx)
{
	int c;
	while ((c = trim_lex_peek(lx)) == ' ' || c == '\t' || c == '\r'
	       || c == '\f' || c == '\v')
		trim_lex_getc(lx);
	return c;
}

/* Read a value up to the closing character `close` (or, for a bare
 * value, up to a blank or '}') into buf. */
static int
read_value(struct trim_lexer *lx, int close, char *buf, size_t n)
{
	size_t len = 0;
	int c;
	if (close)
		trim_lex_getc(lx);
	for (;;) {
		c = trim_lex_peek(lx);
		if (c == EOF || c == '\n' || c == '\r')
			return close ? trim_lex_error_here(lx, "expected '%c' "
			               "to close the attribute value", close)
			             : 0;
		if (close ? c == close : (isspace(c) || c == '}'))
			break;
		if (c < 0x20 && c != '\t')
			return trim_lex_error_here(lx, "binary data (byte "
			                           "0x%02x) in an attribute",
			                           (unsigned)c);
		if (len + 1 >= n)
			return trim_lex_error_here(lx, "an attribute value "
			                           "longer than %zu characters",
			                           n - 1);
		buf[len++] = (char)trim_lex_getc(lx);
	}
	if (close)
		trim_lex_getc(lx);
	buf[len] = '\0';
	return 0;
}

/* A "normal=(x y z)" value: three finite numbers. */
static int
parse_normal(struct trim_lexer *lx, const char *s, point_r3 *nrm)
{
	REAL v[3];
	char *end;
	int i;
	for (i = 0; i < 3; i++) {
		v[i] = trim_c_strtod(s, &end);
		if (end == s || !isfinite(v[i]))
			return trim_lex_error(lx, "expected three finite "
			                      "numbers in normal=(...), found "
			                      "'%s'", s);
		s = end;
	}
	nrm->x = v[0];
	nrm->y = v[1];
	nrm->z = v[2];
	return 0;
}

/* Parse {...} if present; *got_normal tells whether it held a normal. */
static int
read_attributes(struct trim_lexer *lx, point_r3 *nrm, int *got_normal)
{
	char key[64], val[512];
	size_t len;
	int c;
	*got_normal = 0;
	if (peek_on_line(lx) != '{')
		return 0;
	trim_lex_getc(lx);
	for (;;) {
		c = peek_on_line(lx);
		lx->tok_line = lx->line;
		lx->tok_col = lx->column;
		if (c == '}') {
			trim_lex_getc(lx);
			return 0;
		}
		for (len = 0; (c = trim_lex_peek(lx)) != EOF
		              && (isalnum(c) || c == '_' || c == '-'
		                  || c == '.') && len + 1 < sizeof key;)
			key[len++] = (char)trim_lex_getc(lx);
		key[len] = '\0';
		if (len == 0)
			return trim_lex_error(lx, "expected an attribute "
			                      "name or '}', found %s",
			                      c == EOF || c == '\n'
			                              ? "the end of the line"
			                              : "another character");
		val[0] = '\0';
		if (trim_lex_peek(lx) == '=') {
			trim_lex_getc(lx);
			c = trim_lex_peek(lx);
			if (read_value(lx, c == '(' ? ')' : c == '"' ? '"' : 0,
			               val, sizeof val))
				return _TRIM_ERR_FREAD;
			if (strcmp(key, "normal") == 0 && c == '(') {
				if (parse_normal(lx, val, nrm))
					return _TRIM_ERR_FREAD;
				*got_normal = 1;
			}
		}
	}
}

/* The record must end here. */
static int
end_of_record(struct trim_lexer *lx, const char *record)
{
	int r = trim_lex_next(lx, 1);
	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r > 0)
		return trim_lex_error(lx, "unexpected '%s' at the end of a %s "
		                      "record", lx->tok, record);
	return 0;
}

/* ---------------------------------------------------------------------
 * Records
 * ------------------------------------------------------------------- */

/* nrm and has_nrm follow pt's capacity. */
static int
grow_normals(struct mesh *m)
{
	void *a;
	if (m->cap_nrm == m->cap_pt)
		return 0;
	a = trim_mem_realloc(m->nrm, (size_t)m->cap_pt + 1, sizeof *m->nrm);
	if (!a)
		return -1;
	m->nrm = a;
	a = trim_mem_realloc(m->has_nrm, (size_t)m->cap_pt + 1, 1);
	if (!a)
		return -1;
	m->has_nrm = a;
	m->cap_nrm = m->cap_pt;
	return 0;
}

static int
read_vertex(struct mesh *m)
{
	struct trim_lexer *lx = &m->lx;
	point_r3 p, nrm = { 0, 0, 0 };
	int id, n = m->npt + 1, line, col, got;
	if (trim_lex_int(lx, 1, INT32_MAX, "a vertex id", &id))
		return _TRIM_ERR_FREAD;
	line = lx->tok_line;
	col = lx->tok_col;
	if (trim_lex_real(lx, "the vertex's x", &p.x)
	    || trim_lex_real(lx, "the vertex's y", &p.y)
	    || trim_lex_real(lx, "the vertex's z", &p.z)
	    || read_attributes(lx, &nrm, &got) || end_of_record(lx, "Vertex"))
		return _TRIM_ERR_FREAD;
	if (map_get(&m->vid, id))
		return trim_error_set_file(_TRIM_ERR_FREAD, lx->file, line, col,
		                           "vertex %d is defined twice", id);
	if (room(m, (void **)&m->pt, &m->cap_pt, n, sizeof *m->pt, "vertices"))
		return Trim_error_number();
	if (grow_normals(m))
		return no_memory();
	if (map_put(&m->vid, id, n))
		return no_memory();
	m->pt[n] = p;
	m->nrm[n] = nrm;
	m->has_nrm[n] = (unsigned char)got;
	m->nnrm += got;
	m->npt = n;
	return 0;
}

/* Add the polygon v[0..n-1] (indices): a triangle, a quad, or a fan of
 * triangles; and its edges. */
static int
add_face(struct mesh *m, const int *v, int n)
{
	int i, k, ntri = n <= 4 ? 1 : n - 2;
	for (k = 0; k < ntri; k++) {
		int p = m->npol + 1;
		if (room(m, (void **)&m->pol, &m->cap_pol, p, sizeof *m->pol,
		         "faces"))
			return Trim_error_number();
		m->pol[p][0] = v[0];
		m->pol[p][1] = v[n <= 4 ? 1 : k + 1];
		m->pol[p][2] = v[n <= 4 ? 2 : k + 2];
		m->pol[p][3] = n == 4 ? v[3] : 0;
		m->npol = p;
	}
	for (i = 0; i < n + (n > 4 ? n - 3 : 0); i++) {
		/* The n sides, then the fan's diagonals v0-v2 .. v0-v(n-2). */
		int a = i < n ? v[i] : v[0];
		int b = i < n ? v[(i + 1) % n] : v[i - n + 2];
		int r = edge_add(&m->edges, a, b);
		if (r < 0)
			return no_memory();
		if (r == 0)
			continue;
		if (room(m, (void **)&m->seg, &m->cap_seg, m->nseg + 1,
		         sizeof *m->seg, "edges"))
			return Trim_error_number();
		m->nseg++;
		m->seg[m->nseg][0] = a < b ? a : b;
		m->seg[m->nseg][1] = a < b ? b : a;
	}
	return 0;
}

/* A vertex id on the current line, which must be defined; *index gets
 * its number 1..npt.  Returns 1 at the end of the list, 0, or -1. */
static int
read_vertex_ref(struct mesh *m, int *index, const char *what)
{
	struct trim_lexer *lx = &m->lx;
	int c = peek_on_line(lx), id;
	if (c == '\n' || c == EOF || c == '{')
		return 1;
	if (trim_lex_int(lx, 1, INT32_MAX, what, &id))
		return -1;
	*index = map_get(&m->vid, id);
	if (!*index)
		return trim_lex_error(lx, "vertex %d is not defined (above)",
		                      id), -1;
	return 0;
}

static int
read_face(struct mesh *m, int kw_line, int kw_col)
{
	struct trim_lexer *lx = &m->lx;
	int v[MAX_FACE_VERTICES], n = 0, id, r, i, got;
	point_r3 nrm;
	if (trim_lex_int(lx, 1, INT32_MAX, "a face id", &id))
		return _TRIM_ERR_FREAD;
	if (map_get(&m->fid, id))
		return trim_lex_error(lx, "face %d is defined twice", id);
	while ((r = read_vertex_ref(m, &v[n], "a vertex id")) == 0) {
		for (i = 0; i < n; i++)
			if (v[i] == v[n])
				return trim_lex_error(lx, "face %d uses vertex "
				                      "%s twice", id, lx->tok);
		if (++n == MAX_FACE_VERTICES)
			return trim_lex_error(lx, "face %d has more than %d "
			                      "vertices", id,
			                      MAX_FACE_VERTICES - 1);
	}
	if (r < 0 || read_attributes(lx, &nrm, &got)
	    || end_of_record(lx, "Face"))
		return _TRIM_ERR_FREAD;
	if (n < 3)
		return trim_error_set_file(_TRIM_ERR_FREAD, lx->file, kw_line,
		                           kw_col, "face %d has %d vertices; a "
		                           "face needs at least 3", id, n);
	if (map_put(&m->fid, id, m->npol + 1))
		return no_memory();
	return add_face(m, v, n);
}

/* "Corner vid fid {..}" and "Edge v1 v2 {..}": checked, not kept. */
static int
read_corner_or_edge(struct mesh *m, int corner)
{
	struct trim_lexer *lx = &m->lx;
	int a, b, r, got;
	point_r3 nrm;
	r = read_vertex_ref(m, &a, "a vertex id");
	if (r == 1)
		return trim_lex_error_here(lx, "expected a vertex id, found "
		                           "the end of the record");
	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (corner) {
		if (trim_lex_int(lx, 1, INT32_MAX, "a face id", &b))
			return _TRIM_ERR_FREAD;
		if (!map_get(&m->fid, b))
			return trim_lex_error(lx, "face %d is not defined "
			                      "(above)", b);
	} else {
		r = read_vertex_ref(m, &b, "a vertex id");
		if (r == 1)
			return trim_lex_error_here(lx, "expected a second "
			                           "vertex id, found the end "
			                           "of the record");
		if (r < 0)
			return _TRIM_ERR_FREAD;
	}
	if (read_attributes(lx, &nrm, &got))
		return _TRIM_ERR_FREAD;
	return end_of_record(lx, corner ? "Corner" : "Edge");
}

static int
read_record(struct mesh *m)
{
	struct trim_lexer *lx = &m->lx;
	int line = lx->tok_line, col = lx->tok_col;
	if (lx->tok[0] == '#')
		return trim_lex_skip_line(lx) ? _TRIM_ERR_FREAD : 0;
	if (strcasecmp(lx->tok, "Vertex") == 0)
		return read_vertex(m);
	if (strcasecmp(lx->tok, "Face") == 0)
		return read_face(m, line, col);
	if (strcasecmp(lx->tok, "Corner") == 0)
		return read_corner_or_edge(m, 1);
	if (strcasecmp(lx->tok, "Edge") == 0)
		return read_corner_or_edge(m, 0);
	return trim_lex_error(lx, "expected a Vertex, Face, Corner or Edge "
	                      "record, found '%s'", lx->tok);
}

/* ---------------------------------------------------------------------
 * The result
 * ------------------------------------------------------------------- */

/* Keep the normals when every vertex has a usable one (unit length
 * after normalising); else none. */
static point_r3 *
take_normals(struct mesh *m)
{
	point_r3 *n = m->nrm;
	int i;
	if (m->nnrm != m->npt)
		return NULL;
	for (i = 1; i <= m->npt; i++) {
		REAL len = sqrt(n[i].x * n[i].x + n[i].y * n[i].y
		                + n[i].z * n[i].z);
		if (!(len > 0.0) || !isfinite(len))
			return NULL;
		n[i].x /= len;
		n[i].y /= len;
		n[i].z /= len;
	}
	m->nrm = NULL;
	return n;
}

static int
finish_mesh(struct mesh *m, Trimmed_surface_t **out)
{
	Trimmed_surface_t *t;
	trim_surface_ext *ext;
	if (m->npt == 0)
		return trim_lex_error_here(&m->lx, "no Vertex records: not a "
		                           ".m mesh");
	if (m->npol == 0)
		return trim_lex_error_here(&m->lx, "no Face records: a mesh "
		                           "needs at least one face");
	t = trim_surface_new();
	if (!t)
		return _TRIM_ERR_GENERIC;
	t->npt = m->npt;
	t->nseg = m->nseg;
	t->npol = m->npol;
	t->surface.pt = m->pt;
	t->surface.seg = m->seg;
	t->surface.pol = m->pol;
	m->pt = NULL;
	m->seg = NULL;
	m->pol = NULL;
	ext = trim_surface_ext_of(t);
	if (ext)
		ext->normal = take_normals(m);
	*out = t;
	return 0;
}

static int
read_mesh(FILE *f, const char *name, Trimmed_surface_t **tsurf)
{
	struct mesh m;
	int r, err = 0;
	if (!tsurf)
		return trim_error_set(_TRIM_ERR_GENERIC, "no place for the "
		                      "mesh (tsurf is NULL)");
	*tsurf = NULL;
	if (!f)
		return trim_error_set(_TRIM_ERR_FREAD, "no file to read");
	memset(&m, 0, sizeof m);
	trim_lex_init(&m.lx, f, name);
	m.lx.line_mode = 1;
	while ((r = trim_lex_next(&m.lx, 0)) > 0)
		if ((err = read_record(&m)) != 0)
			break;
	if (r < 0)
		err = _TRIM_ERR_FREAD;
	else if (!err && ferror(f))
		err = trim_error_set_file(_TRIM_ERR_FREAD, m.lx.file, 0, 0,
		                          "read error");
	else if (!err)
		err = finish_mesh(&m, tsurf);
	mesh_free(&m);
	return err;
}

int
Trim_read_mesh(FILE *f, Trimmed_surface_t **tsurf)
{
	return read_mesh(f, NULL, tsurf);
}

int
Trim_read_mesh_file(const char *path, Trimmed_surface_t **tsurf)
{
	FILE *f;
	int r;
	if (tsurf)
		*tsurf = NULL;
	f = trim_open_read(path);
	if (!f)
		return _TRIM_ERR_FREAD;
	r = read_mesh(f, path, tsurf);
	fclose(f);
	return r;
}
