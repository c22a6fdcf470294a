/* test-render.c - properties of the software renderer: fill rule,
 * clipping, projection, two-sided lighting, normals, errors.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>

#include <trim/trim-core.h>
#include <trim/trim-render.h>

#include "core/surface.h"
#include "render/persp.h"
#include "render/raster.h"
#include "render/render.h"
#include "render/meshes.h"
#include "testlib.h"

#define W 160
#define H 120

/* Pixels the last render drew (alpha set). */
static long
covered(const trim_pixbuf *pb)
{
	long n = 0, i;
	for (i = 0; i < (long)pb->width * pb->height; i++)
		n += (pb->pixels[i] >> 24) != 0;
	return n;
}

/* Render vt with mode into a cleared pb; returns the render's result. */
static int
render(Trimmed_surface_t **vt, int n, Visual_par_t *vis, Obj_attrib_t *attr,
       View_par_t *view, trim_pixbuf *pb)
{
	trim_scene *sc = NULL;
	int err = trim_scene_new(vis, attr, vt, n, &sc);
	if (err)
		return err;
	trim_pixbuf_clear(pb, 0);
	err = trim_scene_render(sc, view, pb, 0, 0, pb->width, pb->height);
	trim_scene_free(sc);
	return err;
}

static void
defaults(Visual_par_t *vis, Obj_attrib_t *attr, int mode)
{
	Trim_default_visual(vis);
	Trim_default_attrib(attr);
	vis->mode = (Drawing_mode_t)mode;
}

/* A view looking straight down the z axis onto the plane z = 0. */
static void
top_view(View_par_t *view, double r)
{
	memset(view, 0, sizeof *view);
	view->cop.z = 3.0 * r;
	view->r = r;
}

/* A view of the unit sphere at the origin from +x, 3 away. */
static void
side_view(View_par_t *view)
{
	memset(view, 0, sizeof *view);
	view->cop.x = 3.0;
	view->r = 1.0;
}

/* ------------------------------------------------------------------ */

/* Rasterise a jittered grid of triangles that tiles more than the whole
 * viewport, one triangle at a time, and count how often each pixel is
 * drawn: exactly once everywhere means no crack and no double pixel. */
static void
fill_rule_tiles_exactly(void)
{
	enum { N = 13 }; /* 14 N > W + 20, 11 N > H + 20 */
	static struct trim_rvert v[N + 1][N + 1];
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	static unsigned char count[W * H];
	struct trim_shade *sh = calloc(1, sizeof *sh);
	struct trim_raster rs;
	uint32_t flat[2] = { 0xff00ff00u, 0xffff0000u };
	unsigned seed = 12345;
	int i, j, k, bad = 0, twice = 0;
	memset(count, 0, sizeof count);
	for (j = 0; j <= N; j++)
		for (i = 0; i <= N; i++) {
			float jx = 0, jy = 0;
			if (i > 0 && i < N && j > 0 && j < N) {
				seed = seed * 1103515245u + 12345u;
				jx = (float)((seed >> 16) % 1000) / 1000.0f - 0.5f;
				seed = seed * 1103515245u + 12345u;
				jy = (float)((seed >> 16) % 1000) / 1000.0f - 0.5f;
			}
			/* Every third row and column on pixel centres, so
			 * that edges run exactly through centres. */
			v[j][i].x = -9.5f + 14.0f * i + ((i % 3) ? jx * 8 : 0.0f);
			v[j][i].y = -9.5f + 11.0f * j + ((j % 3) ? jy * 8 : 0.0f);
			v[j][i].q = 1.0f;
		}
	rs = (struct trim_raster){ pb->pixels, pb->depth, W, 0, 0, W, H, 0, 1, sh };
	for (j = 0; j < N; j++)
		for (i = 0; i < N; i++) {
			const struct trim_rvert *t[2][3] = {
				{ &v[j][i], &v[j][i + 1], &v[j + 1][i + 1] },
				{ &v[j][i], &v[j + 1][i + 1], &v[j + 1][i] }
			};
			for (k = 0; k < 2; k++) {
				int p;
				trim_pixbuf_clear(pb, 0);
				/* Alternate windings: both sides must tile. */
				if ((i + j + k) % 2)
					trim_raster_triangle(&rs, TRIM_RK_FLAT, t[k][0],
					                     t[k][1], t[k][2], flat);
				else
					trim_raster_triangle(&rs, TRIM_RK_FLAT, t[k][0],
					                     t[k][2], t[k][1], flat);
				for (p = 0; p < W * H; p++)
					count[p] += (pb->pixels[p] >> 24) != 0;
			}
		}
	for (i = 0; i < W * H; i++) {
		bad += count[i] == 0;
		twice += count[i] > 1;
	}
	CHECK_INT(bad, 0);
	CHECK_INT(twice, 0);
	free(sh);
	trim_pixbuf_free(pb);
}

/* The same through the whole pipeline: a plane mesh drawn one triangle
 * at a time covers each pixel at most once, and together exactly what
 * the mesh drawn at once covers. */
static void
check_drawn_once(Trimmed_surface_t *mesh, const View_par_t *view)
{
	Trimmed_surface_t *one;
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	static unsigned char count[W * H];
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t v = *view;
	long whole, sum = 0;
	int t, p, twice = 0;
	defaults(&vis, &attr, _TRIM_FLAT);
	CHECK_INT(render(&mesh, 1, &vis, &attr, &v, pb), 0);
	whole = covered(pb);
	CHECK_MSG(whole > W * H / 4, "only %ld pixels", whole);
	one = mesh_alloc(mesh->npt, 1);
	memcpy(one->surface.pt, mesh->surface.pt,
	       (size_t)(mesh->npt + 1) * sizeof *one->surface.pt);
	memset(count, 0, sizeof count);
	for (t = 1; t <= mesh->npol; t++) {
		v = *view;
		memcpy(one->surface.pol[1], mesh->surface.pol[t], sizeof(Polvert_t));
		CHECK_INT(render(&one, 1, &vis, &attr, &v, pb), 0);
		for (p = 0; p < W * H; p++)
			count[p] += (pb->pixels[p] >> 24) != 0;
	}
	for (p = 0; p < W * H; p++) {
		twice += count[p] > 1;
		sum += count[p] > 0;
	}
	CHECK_INT(twice, 0);
	CHECK_INT(sum, whole);
	mesh_free(one);
	trim_pixbuf_free(pb);
}

static void
shared_edges_draw_each_pixel_once(void)
{
	Trimmed_surface_t *mesh = mesh_wave(8, 0.0, 1.0, 0);
	Trimmed_surface_t *quads = mesh_wave(8, 0.0, 1.0, 1);
	View_par_t view;
	/* Straight down, 60 pixels per unit, shifted half a pixel: every
	 * vertex on a pixel centre, so many centres lie exactly on edges
	 * and only the fill rule decides them. */
	top_view(&view, 1.5);
	view.di = 4.5; /* the plane's own depth */
	view.da = 1.0;
	view.ox = -0.5 / 60.0;
	view.oy = 0.5 / 60.0;
	check_drawn_once(mesh, &view);
	check_drawn_once(quads, &view);
	/* An oblique perspective view. */
	memset(&view, 0, sizeof view);
	view.cop = (point_r3){ 1.3, -0.4, 2.0 };
	view.r = 1.5;
	view.da = 0.8;
	check_drawn_once(mesh, &view);
	mesh_free(mesh);
	mesh_free(quads);
}

/* A triangle behind the viewer draws nothing; a ground plane reaching
 * behind the viewer draws only below the horizon (no wrap-around). */
static void
near_plane_clips(void)
{
	Trimmed_surface_t *tri = mesh_alloc(3, 1), *ground;
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	int mode, x, y, above;
	memset(&view, 0, sizeof view);
	view.cop.z = 1.0;
	view.cs.x = 1.0;
	view.cs.z = 1.0;
	view.r = 1.0;
	tri->surface.pt[1] = (point_r3){ -1.0, -1.0, 0.5 };
	tri->surface.pt[2] = (point_r3){ -1.0, 1.0, 0.5 };
	tri->surface.pt[3] = (point_r3){ -3.0, 0.0, 1.5 };
	tri->surface.pol[1][0] = 1, tri->surface.pol[1][1] = 2,
	tri->surface.pol[1][2] = 3;
	ground = mesh_wave(4, 0.0, 1.0, 0);
	for (x = 1; x <= ground->npt; x++) {
		ground->surface.pt[x].x *= 50.0;
		ground->surface.pt[x].y *= 50.0;
	}
	for (mode = _TRIM_WIREFRAME; mode <= _TRIM_PHONG; mode++) {
		View_par_t v = view;
		defaults(&vis, &attr, mode);
		CHECK_INT(render(&tri, 1, &vis, &attr, &v, pb), 0);
		CHECK_MSG(covered(pb) == 0, "mode %d drew %ld pixels", mode,
		          covered(pb));
		v = view;
		CHECK_INT(render(&ground, 1, &vis, &attr, &v, pb), 0);
		CHECK_MSG(covered(pb) > (mode <= _TRIM_HIDDENLINE ? 50 : W * H / 3),
		          "mode %d drew only %ld pixels", mode, covered(pb));
		above = 0;
		for (y = 0; y < H / 2 - 1; y++)
			for (x = 0; x < W; x++)
				above += (pb->pixels[y * W + x] >> 24) != 0;
		CHECK_MSG(above == 0, "mode %d: %d pixels above the horizon",
		          mode, above);
	}
	mesh_free(tri);
	mesh_free(ground);
	trim_pixbuf_free(pb);
}

/* ------------------------------------------------------------------ */

static int custom_calls, custom_par_calls;

static void
mirror_par(View_par_t *view, int vxmin, int vymin, unsigned int w,
           unsigned int h)
{
	custom_par_calls++;
	Trim_persp3_par(view, vxmin, vymin, w, h);
}

/* Trim_persp3 mirrored left to right. */
static void
mirror_pro(point_r3 *pt, int *vx, int *vy, REAL *pz)
{
	custom_calls++;
	Trim_persp3(pt, vx, vy, pz);
	*vx = W - 1 - *vx;
}

static void
custom_projection_is_called(void)
{
	Trimmed_surface_t *s = mesh_sphere(8, 12, 1.0);
	trim_pixbuf *a = trim_pixbuf_new(W, H), *b = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view, v;
	int x, y, same = 0, lit = 0;
	defaults(&vis, &attr, _TRIM_FLAT);
	memset(&view, 0, sizeof view);
	view.cop = (point_r3){ 3.0, 1.0, 1.0 };
	view.cs = (point_r3){ 0.0, 0.5, 0.0 }; /* off-centre: not symmetric */
	view.r = 1.0;
	v = view;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, a), 0);
	vis.persp_par = mirror_par;
	vis.persp_pro = mirror_pro;
	v = view;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, b), 0);
	CHECK_INT(custom_par_calls, 1);
	CHECK(custom_calls >= s->npt);
	/* Coverage mirrors (pixel snapping may move an edge pixel). */
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++) {
			int pa = (a->pixels[y * W + x] >> 24) != 0;
			int pb = (b->pixels[y * W + W - 1 - x] >> 24) != 0;
			same += pa == pb;
			lit += pa;
		}
	CHECK(lit > 500);
	CHECK_MSG(same > W * H - 200, "%d of %d pixels mirror", same, W * H);
	mesh_free(s);
	trim_pixbuf_free(a);
	trim_pixbuf_free(b);
}

/* Trim_persp3: the scene centre projects to the window centre, ox/oy
 * move it, di and da are filled in when automatic, depth grows away. */
static void
persp3_projects(void)
{
	View_par_t view;
	point_r3 p;
	int vx, vy;
	REAL z1, z2;
	memset(&view, 0, sizeof view);
	view.cop = (point_r3){ 4.0, 0.0, 0.0 };
	view.r = 1.0;
	Trim_persp3_par(&view, 10, 20, 200, 100);
	CHECK_NEAR(view.di, 1.0, 1e-12); /* r */
	CHECK_NEAR(view.da, 1.0 / sqrt(15.0), 1e-12); /* holds the sphere */
	p = (point_r3){ 0, 0, 0 };
	Trim_persp3(&p, &vx, &vy, &z1);
	CHECK_INT(vx, 110);
	CHECK_INT(vy, 70);
	CHECK_NEAR(z1, 4.0, 1e-12);
	p = (point_r3){ 0, 0.5, 0.5 }; /* right and up */
	Trim_persp3(&p, &vx, &vy, NULL);
	CHECK(vx > 110 && vy < 70);
	p = (point_r3){ -1, 0, 0 };
	Trim_persp3(&p, &vx, &vy, &z2);
	CHECK(z2 > z1);
	view.ox = 0.5;
	view.da = 1.0;
	Trim_persp3_par(&view, 0, 0, 200, 100);
	p = (point_r3){ 0, 0, 0 };
	Trim_persp3(&p, &vx, &vy, NULL);
	CHECK_INT(vx, 100 - 25); /* 50 pixels per unit */
	/* The guide's view: da = r / 2 holds the sphere, touching the
	 * window's top and bottom. */
	memset(&view, 0, sizeof view);
	view.cop = (point_r3){ 2.0, 0.0, 1.0 };
	view.r = 1.0;
	view.da = 0.5;
	Trim_persp3_par(&view, 0, 0, 100, 100);
	CHECK_NEAR(trim_persp_current()->scale * view.di * 0.5 / 1.0, 50.0,
	           1e-9);
	/* No point to project: an error, and the pixel 0, 0 behind. */
	Trim_error_clear();
	Trim_persp3(NULL, &vx, &vy, &z1);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_VIS);
	CHECK(vx == 0 && vy == 0 && z1 < 0.0);
}

/* The void set-up functions report a NULL argument. */
static void
defaults_report_null(void)
{
	Trim_error_clear();
	Trim_default_visual(NULL);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "vis is NULL");
	Trim_error_clear();
	Trim_default_attrib(NULL);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "attr is NULL");
	Trim_error_clear();
}

/* ------------------------------------------------------------------ */

/* Mean colour of the drawn pixels, in grey levels. */
static double
mean_drawn(const trim_pixbuf *pb)
{
	double s = 0;
	long n = 0, i;
	for (i = 0; i < (long)W * H; i++)
		if (pb->pixels[i] >> 24) {
			s += (pb->pixels[i] >> 8) & 0xff;
			n++;
		}
	return n ? s / n : -1;
}

/* A plane seen from above, lit from above: its brightness must not
 * depend on which way its triangles are wound, in each shading mode. */
static void
back_faces_are_lit(void)
{
	Trimmed_surface_t *up = mesh_wave(4, 0.0, 1.0, 0);
	Trimmed_surface_t *down = mesh_wave(4, 0.0, 1.0, 0);
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view, v;
	int mode, i;
	for (i = 1; i <= down->npol; i++) {
		int x = down->surface.pol[i][1];
		down->surface.pol[i][1] = down->surface.pol[i][2];
		down->surface.pol[i][2] = x;
	}
	top_view(&view, 1.5);
	for (mode = _TRIM_FLAT; mode <= _TRIM_PHONG; mode++) {
		double mu, md, ambient_only;
		defaults(&vis, &attr, mode);
		vis.pos.fi = -60.0; /* well above the plane */
		v = view;
		CHECK_INT(render(&up, 1, &vis, &attr, &v, pb), 0);
		mu = mean_drawn(pb);
		v = view;
		CHECK_INT(render(&down, 1, &vis, &attr, &v, pb), 0);
		md = mean_drawn(pb);
		ambient_only = 239 * attr.Ambient_rfl;
		CHECK_MSG(mu > ambient_only + 50, "mode %d: %g", mode, mu);
		CHECK_MSG(fabs(mu - md) < 1.0, "mode %d: %g vs %g", mode, mu, md);
		/* Lit from below, the side the viewer sees is dark. */
		vis.pos.fi = 60.0;
		v = view;
		CHECK_INT(render(&down, 1, &vis, &attr, &v, pb), 0);
		CHECK_MSG(fabs(mean_drawn(pb) - ambient_only) < 2.0, "mode %d: %g",
		          mode, mean_drawn(pb));
	}
	mesh_free(up);
	mesh_free(down);
	trim_pixbuf_free(pb);
}

/* A library-made surface's exact normals are used as they are: normals
 * all towards the light make a curved mesh evenly bright in Gouraud. */
static void
library_normals_are_used(void)
{
	Trimmed_surface_t *wave = mesh_wave(8, 0.3, 1.0, 0);
	Trimmed_surface_t *ts = trim_surface_new();
	trim_surface_ext *ext = trim_surface_ext_of(ts);
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	int i, lo = 255, hi = 0;
	CHECK(ext != NULL);
	ts->npt = wave->npt;
	ts->npol = wave->npol;
	ts->surface.pt = wave->surface.pt;
	ts->surface.pol = wave->surface.pol;
	wave->surface.pt = NULL;
	wave->surface.pol = NULL;
	ext->normal = calloc((size_t)ts->npt + 1, sizeof *ext->normal);
	for (i = 1; i <= ts->npt; i++)
		ext->normal[i] = (point_r3){ 0.0, 0.0, 1.0 };
	defaults(&vis, &attr, _TRIM_GOURAUD);
	vis.pos.fi = -90.0; /* straight above */
	top_view(&view, 1.5);
	view.cop.x = 1.0;
	CHECK_INT(render(&ts, 1, &vis, &attr, &view, pb), 0);
	for (i = 0; i < W * H; i++)
		if (pb->pixels[i] >> 24) {
			int g = (pb->pixels[i] >> 8) & 0xff;
			lo = g < lo ? g : lo;
			hi = g > hi ? g : hi;
		}
	CHECK_MSG(hi - lo <= 1, "grey from %d to %d", lo, hi);
	CHECK_NEAR(lo, 239 * 0.8, 1.5);
	trim_surface_free(ts);
	mesh_free(wave);
	trim_pixbuf_free(pb);
}

/* Gouraud on a ground plane running away from the viewer: the intensity
 * along the screen's centre column must follow the world position (it is
 * linear in x there), not the screen position. */
static void
gouraud_is_perspective_correct(void)
{
	static const point_r3 pts[5] = { { 0, 0, 0 }, { 1.2, -5, 0 }, { 20, -5, 0 },
		                         { 20, 5, 0 }, { 1.2, 5, 0 } };
	Trimmed_surface_t *ts = trim_surface_new();
	trim_surface_ext *ext = trim_surface_ext_of(ts);
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	int i, py, checked = 0, worst = 0;
	ts->npt = 4;
	ts->npol = 2;
	ts->surface.pt = malloc(5 * sizeof *ts->surface.pt);
	ts->surface.pol = calloc(3, sizeof *ts->surface.pol);
	ext->normal = malloc(5 * sizeof *ext->normal);
	for (i = 1; i <= 4; i++) {
		ts->surface.pt[i] = pts[i];
		/* Near edge faces the light, far edge is edge-on to it. */
		ext->normal[i] = pts[i].x < 2 ? (point_r3){ 0, 0, 1 }
		                              : (point_r3){ 1, 0, 0 };
	}
	ts->surface.pol[1][0] = 1, ts->surface.pol[1][1] = 2,
	ts->surface.pol[1][2] = 3;
	ts->surface.pol[2][0] = 1, ts->surface.pol[2][1] = 3,
	ts->surface.pol[2][2] = 4;
	defaults(&vis, &attr, _TRIM_GOURAUD);
	vis.pos.fi = -90.0;
	memset(&view, 0, sizeof view);
	view.cop = (point_r3){ 0, 0, 1 };
	view.cs = (point_r3){ 1, 0, 1 };
	view.r = 1.0; /* di = 1, da = 1: 60 pixels per unit */
	CHECK_INT(render(&ts, 1, &vis, &attr, &view, pb), 0);
	for (py = 64; py < 110; py++) {
		double ze = 60.0 / (py + 0.5 - 60.0), I, want;
		int g = (pb->pixels[py * W + W / 2] >> 8) & 0xff;
		if (ze < 1.25 || ze > 19.5)
			continue;
		I = 0.8 + (0.3 - 0.8) * (ze - 1.2) / (20 - 1.2);
		want = 239 * I;
		worst = fabs(g - want) > worst ? (int)fabs(g - want) : worst;
		checked++;
	}
	CHECK(checked > 30);
	CHECK_MSG(worst <= 2, "off by %d grey levels", worst);
	trim_surface_free(ts);
	trim_pixbuf_free(pb);
}

/* The guide's view of a box: xtreeview's numbers, worked by hand for a
 * 6 x 4 x 12 box (diagonal 14, so r = 7). */
static void
guide_view_is_the_examples_view(void)
{
	Bbox_t bb = { -1.0, 5.0, 2.0, 6.0, -3.0, 9.0 };
	View_par_t v;
	memset(&v, 0x55, sizeof v);
	Trim_guide_view(&bb, &v);
	CHECK_NEAR(v.cs.x, 2.0, 1e-12);
	CHECK_NEAR(v.cs.y, 4.0, 1e-12);
	CHECK_NEAR(v.cs.z, 3.0, 1e-12);
	CHECK_NEAR(v.r, 7.0, 1e-12);
	CHECK_NEAR(v.cop.x, 16.0, 1e-12);
	CHECK_NEAR(v.cop.y, 4.0, 1e-12);
	CHECK_NEAR(v.cop.z, 10.0, 1e-12);
	CHECK_NEAR(v.da, 3.5, 1e-12);
	CHECK(v.di == 0.0 && v.ox == 0.0 && v.oy == 0.0);
	{
		/* The same box at 1e160 and 1e-160 (squares out of range),
		 * one reaching 1e300, and a single point: views all. */
		static const double k[3] = { 1e160, 1e-160, 1.0 };
		int i;
		for (i = 0; i < 3; i++) {
			Bbox_t b = { -k[i], 5 * k[i], 2 * k[i], 6 * k[i],
				     -3 * k[i], 9 * k[i] };
			if (i == 2)
				b.xmax = 1e300;
			Trim_guide_view(&b, &v);
			CHECK_INT(trim_persp_check_view(&v), 0);
			if (i < 2)
				CHECK_NEAR(v.r / k[i], 7.0, 1e-12);
		}
		bb.xmin = bb.xmax = bb.ymin = bb.ymax = bb.zmin = bb.zmax = 2.0;
		Trim_guide_view(&bb, &v);
		CHECK_INT(trim_persp_check_view(&v), 0);
		CHECK(v.r > 0.0 && v.r < 1e-3);
	}
}

/* A user-made surface with a NaN or infinite point: the primitives on
 * it are dropped, the rest is drawn, nothing crashes. */
static void
bad_points_are_dropped(void)
{
	Trimmed_surface_t *s = mesh_wave(8, 0.2, 1.0, 0);
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view, v;
	int mode;
	mesh_guide_view(&s, 1, &view);
	s->surface.pt[20].z = NAN;
	s->surface.pt[30].x = INFINITY;
	for (mode = _TRIM_WIREFRAME; mode <= _TRIM_PHONG; mode++) {
		defaults(&vis, &attr, mode);
		v = view;
		CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), 0);
		CHECK_MSG(covered(pb) > 100, "mode %d: %ld", mode, covered(pb));
	}
	mesh_free(s);
	trim_pixbuf_free(pb);
}

/* The image does not depend on the number of threads. */
static void
threads_draw_the_same_image(void)
{
	Trimmed_surface_t *s = mesh_wave(60, 0.2, 1.5, 0);
	trim_pixbuf *a = trim_pixbuf_new(W, H), *b = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view, v;
	int mode;
	mesh_guide_view(&s, 1, &view);
	for (mode = _TRIM_WIREFRAME; mode <= _TRIM_PHONG; mode++) {
		defaults(&vis, &attr, mode);
		trim_render_set_threads(1);
		v = view;
		CHECK_INT(render(&s, 1, &vis, &attr, &v, a), 0);
		trim_render_set_threads(3);
		v = view;
		CHECK_INT(render(&s, 1, &vis, &attr, &v, b), 0);
		CHECK_MSG(memcmp(a->pixels, b->pixels, sizeof(uint32_t) * W * H) == 0,
		          "mode %d differs", mode);
	}
	trim_render_set_threads(0);
	mesh_free(s);
	trim_pixbuf_free(a);
	trim_pixbuf_free(b);
}

/* Render s seen from vs into a and t seen from vt into b, in mode: how
 * many pixels differ (-1 when a render fails). */
static long
pictures_differ(Trimmed_surface_t *s, const View_par_t *vs,
                Trimmed_surface_t *t, const View_par_t *vt, int mode,
                trim_pixbuf *a, trim_pixbuf *b)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t v = *vs;
	long i, diff = 0;
	defaults(&vis, &attr, mode);
	if (render(&s, 1, &vis, &attr, &v, a))
		return -1;
	v = *vt;
	if (render(&t, 1, &vis, &attr, &v, b))
		return -1;
	for (i = 0; i < (long)W * H; i++)
		diff += a->pixels[i] != b->pixels[i];
	return diff;
}

/* The mesh and its view moved far from the origin (3e7: a float keeps
 * 2 units there), or scaled by 1e20 or 1e-16 (a face's normal then
 * underflowed or overflowed in float), or by 1e154 or 1e-165 (squared
 * distances overflow or underflow a double), draw as at home: the
 * scene keeps its points relative to its own box. */
static void
moved(Trimmed_surface_t *s, View_par_t *v, double k, double d)
{
	int i;
	for (i = 1; i <= s->npt; i++) {
		s->surface.pt[i].x = k * s->surface.pt[i].x + d;
		s->surface.pt[i].y = k * s->surface.pt[i].y - d;
		s->surface.pt[i].z = k * s->surface.pt[i].z + d;
	}
	v->cop.x = k * v->cop.x + d, v->cs.x = k * v->cs.x + d;
	v->cop.y = k * v->cop.y - d, v->cs.y = k * v->cs.y - d;
	v->cop.z = k * v->cop.z + d, v->cs.z = k * v->cs.z + d;
	v->r *= k, v->di *= k, v->da *= k, v->ox *= k, v->oy *= k;
}

static void
far_and_scaled_meshes_draw_alike(void)
{
	static const double how[5][2] = { { 1.0, 3e7 }, { 1e20, 0.0 },
		                          { 1e-16, 0.0 }, { 1e154, 0.0 },
		                          { 1e-165, 0.0 } };
	Trimmed_surface_t *s = mesh_wave(60, 0.2, 1.5, 0), *t;
	trim_pixbuf *a = trim_pixbuf_new(W, H), *b = trim_pixbuf_new(W, H);
	View_par_t view, w;
	int mode, k;
	mesh_guide_view(&s, 1, &view);
	for (k = 0; k < 5; k++) {
		t = mesh_wave(60, 0.2, 1.5, 0);
		w = view;
		moved(t, &w, how[k][0], how[k][1]);
		for (mode = _TRIM_WIREFRAME; mode <= _TRIM_PHONG; mode++) {
			long diff = pictures_differ(s, &view, t, &w, mode, a, b);
			CHECK(covered(a) > W * H / 10);
			CHECK_MSG(diff >= 0 && diff <= W * H / 200,
			          "x %g + %g, mode %d: %ld pixels differ",
			          how[k][0], how[k][1], mode, diff);
		}
		mesh_free(t);
	}
	mesh_free(s);
	trim_pixbuf_free(a);
	trim_pixbuf_free(b);
}

/* A vertex no polygon uses, far away (a mesh file's leftover), changes
 * neither the guide's view of the mesh nor its picture: the box and the
 * scene's frame count the points the surface uses. */
static void
stray_vertices_change_nothing(void)
{
	static const double far[3] = { 1e6, 1e300, -1e300 };
	Trimmed_surface_t *s = mesh_wave(30, 0.2, 1.5, 0);
	trim_pixbuf *a = trim_pixbuf_new(W, H), *b = trim_pixbuf_new(W, H);
	View_par_t view, v;
	int mode, k;
	mesh_guide_view(&s, 1, &view);
	for (k = 0; k < 3; k++) {
		Trimmed_surface_t *t = mesh_wave(30, 0.2, 1.5, 0);
		point_r3 *pt = realloc(t->surface.pt,
		                       ((size_t)t->npt + 2) * sizeof *pt);
		CHECK(pt != NULL);
		if (!pt) {
			mesh_free(t);
			break;
		}
		t->surface.pt = pt;
		t->npt++;
		pt[t->npt].x = far[k], pt[t->npt].y = -far[k];
		pt[t->npt].z = far[k];
		mesh_guide_view(&t, 1, &v);
		CHECK(memcmp(&v, &view, sizeof v) == 0);
		for (mode = _TRIM_WIREFRAME; mode <= _TRIM_PHONG; mode++) {
			long diff = pictures_differ(s, &view, t, &view, mode, a,
			                            b);
			CHECK(covered(a) > W * H / 10);
			CHECK_MSG(diff == 0, "stray vertex at %g, mode %d: %ld "
			          "pixels differ", far[k], mode, diff);
		}
		mesh_free(t);
	}
	mesh_free(s);
	trim_pixbuf_free(a);
	trim_pixbuf_free(b);
}

/* A viewport draws inside itself only. */
static void
viewport_is_respected(void)
{
	Trimmed_surface_t *s = mesh_sphere(10, 16, 1.0);
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	trim_scene *sc;
	int x, y, outside = 0, inside = 0;
	defaults(&vis, &attr, _TRIM_PHONG);
	memset(&view, 0, sizeof view);
	view.cop.x = 2.5;
	view.r = 1.0;
	view.di = 2.5;
	view.da = 0.6; /* zoomed: the sphere overflows the viewport */
	CHECK_INT(trim_scene_new(&vis, &attr, &s, 1, &sc), 0);
	trim_pixbuf_clear(pb, 0);
	CHECK_INT(trim_scene_render(sc, &view, pb, 40, 30, 60, 50), 0);
	for (y = 0; y < H; y++)
		for (x = 0; x < W; x++) {
			int in = x >= 40 && x < 100 && y >= 30 && y < 80;
			int d = (pb->pixels[y * W + x] >> 24) != 0;
			outside += d && !in;
			inside += d && in;
		}
	CHECK_INT(outside, 0);
	CHECK_INT(inside, 60 * 50);
	trim_scene_free(sc);
	mesh_free(s);
	trim_pixbuf_free(pb);
}

/* ------------------------------------------------------------------ */

static void
bad_views_are_refused(void)
{
	Trimmed_surface_t *s = mesh_sphere(4, 6, 1.0);
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t good, v;
	defaults(&vis, &attr, _TRIM_GOURAUD);
	side_view(&good);
	v = good;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), 0);
	v = good;
	v.cop = v.cs;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), _TRIM_ERR_VIEW);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_VIEW);
	CHECK_CONTAINS(Trim_error_msg(), "centre of projection");
	v = good;
	v.r = 0.0;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), _TRIM_ERR_VIEW);
	v = good;
	v.r = -1.0;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), _TRIM_ERR_VIEW);
	v = good;
	v.cop.y = NAN;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), _TRIM_ERR_VIEW);
	v = good;
	v.da = -2.0;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), _TRIM_ERR_VIEW);
	v = good;
	v.ox = INFINITY;
	CHECK_INT(render(&s, 1, &vis, &attr, &v, pb), _TRIM_ERR_VIEW);
	CHECK_INT(covered(pb), 0);
	mesh_free(s);
	trim_pixbuf_free(pb);
}

/* Views that are valid but absurd (a plane at 1e300, a window of
 * 1e-300, a centre or a sphere of 1e300) send vertices to NaN or far
 * beyond the guard band: every mode draws what it can, with no
 * undefined conversion (the sanitizer build checks) and no error. */
static void
absurd_views_draw_safely(void)
{
	Trimmed_surface_t *s = mesh_sphere(4, 6, 1.0);
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t good, v;
	int mode, k;
	side_view(&good);
	for (mode = _TRIM_WIREFRAME; mode <= _TRIM_PHONG; mode++)
		for (k = 0; k < 4; k++) {
			defaults(&vis, &attr, mode);
			v = good;
			if (k == 0)
				v.di = 1e300;
			else if (k == 1)
				v.da = 1e-300;
			else if (k == 2)
				v.ox = 1e300;
			else
				v.r = 1e300;
			CHECK_MSG(render(&s, 1, &vis, &attr, &v, pb) == 0,
			          "mode %d, view %d: %s", mode, k,
			          Trim_error_msg());
		}
	mesh_free(s);
	trim_pixbuf_free(pb);
}

static void
bad_visuals_and_attributes_are_refused(void)
{
	Trimmed_surface_t *s = mesh_sphere(4, 6, 1.0);
	Visual_par_t vis, good_vis;
	Obj_attrib_t attr, good_attr;
	trim_scene *sc = (trim_scene *)&sc;
	defaults(&good_vis, &good_attr, _TRIM_PHONG);
	CHECK_INT(trim_scene_new(&good_vis, &good_attr, &s, 1, &sc), 0);
	trim_scene_free(sc);
#define VIS_BAD(field, value)                                             \
	do {                                                              \
		vis = good_vis;                                           \
		vis.field = value;                                        \
		CHECK_INT(trim_scene_new(&vis, &good_attr, &s, 1, &sc),   \
		          _TRIM_ERR_VIS);                                 \
		CHECK(sc == NULL);                                        \
	} while (0)
#define ATTR_BAD(field, value)                                            \
	do {                                                              \
		attr = good_attr;                                         \
		attr.field = value;                                       \
		CHECK_INT(trim_scene_new(&good_vis, &attr, &s, 1, &sc),   \
		          _TRIM_ERR_ATTR);                                \
		CHECK_INT(Trim_error_number(), _TRIM_ERR_ATTR);           \
	} while (0)
	VIS_BAD(mode, (Drawing_mode_t)6);
	VIS_BAD(mode, (Drawing_mode_t)-1);
	VIS_BAD(sys, (Light_sys_t)2);
	VIS_BAD(pos.teta, 361.0);
	VIS_BAD(pos.fi, -180.5);
	VIS_BAD(pos.fi, NAN);
	VIS_BAD(persp_pro, NULL);
	CHECK_INT(trim_scene_new(NULL, &good_attr, &s, 1, &sc), _TRIM_ERR_VIS);
	ATTR_BAD(Ambient_rfl, 1.01);
	ATTR_BAD(Diffuse_rfl, -0.1);
	ATTR_BAD(Specular_rfl, 2.0);
	ATTR_BAD(Specular_rfl, NAN);
	ATTR_BAD(Gloss, -1.0);
	ATTR_BAD(Gloss, INFINITY);
	CHECK_CONTAINS(Trim_error_msg(), "Phong exponent");
	/* Bad surfaces: out-of-range index, missing arrays. */
	s->surface.pol[2][1] = s->npt + 1;
	CHECK_INT(trim_scene_new(&good_vis, &good_attr, &s, 1, &sc),
	          _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "polygon 2");
	CHECK_INT(trim_scene_new(&good_vis, &good_attr, NULL, 1, &sc),
	          _TRIM_ERR_GENERIC);
	mesh_free(s);
}

/* The public off-screen API renders and reports errors. */
static void
offscreen_api_works(void)
{
	Trimmed_surface_t *s = mesh_sphere(10, 16, 1.0);
	Trim_offscreen_t *off = Trim_offscreen_new(W, H);
	unsigned char *rgba = malloc((size_t)W * H * 4);
	const BYTE bg[3] = { 10, 20, 30 };
	Visual_par_t vis;
	View_par_t view;
	const unsigned int *px;
	int w = 0, h = 0, stride = 0;
	Trim_default_visual(&vis);
	vis.mode = _TRIM_GOURAUD;
	memset(&view, 0, sizeof view);
	view.cop.x = 3.0;
	view.r = 1.0;
	CHECK(off != NULL);
	Trim_offscreen_clear(off, 10, 20, 30);
	CHECK_INT(Trim_offscreen_render(off, &vis, NULL, &s, 1, &view), 0);
	CHECK(view.da > 0.0); /* filled in */
	px = Trim_offscreen_pixels(off, &w, &h, &stride);
	CHECK_INT(w, W);
	CHECK_INT(h, H);
	CHECK_INT(stride, 4 * W);
	CHECK_INT(px[0], 0x000a141eu);
	CHECK(px[(H / 2) * W + W / 2] >> 24 == 0xff);
	CHECK_INT(Trim_render_to_rgba(&vis, NULL, &s, 1, &view, W, H, bg, rgba), 0);
	CHECK_INT(rgba[0], 10);
	CHECK_INT(rgba[3], 255);
	vis.mode = (Drawing_mode_t)9;
	CHECK_INT(Trim_offscreen_render(off, &vis, NULL, &s, 1, &view),
	          _TRIM_ERR_VIS);
	CHECK(Trim_offscreen_new(0, 10) == NULL);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	Trim_offscreen_free(off);
	Trim_offscreen_free(NULL);
	free(rgba);
	mesh_free(s);
}

int
main(void)
{
	TL_RUN(fill_rule_tiles_exactly);
	TL_RUN(shared_edges_draw_each_pixel_once);
	TL_RUN(near_plane_clips);
	TL_RUN(custom_projection_is_called);
	TL_RUN(persp3_projects);
	TL_RUN(defaults_report_null);
	TL_RUN(back_faces_are_lit);
	TL_RUN(library_normals_are_used);
	TL_RUN(gouraud_is_perspective_correct);
	TL_RUN(guide_view_is_the_examples_view);
	TL_RUN(bad_points_are_dropped);
	TL_RUN(threads_draw_the_same_image);
	TL_RUN(far_and_scaled_meshes_draw_alike);
	TL_RUN(stray_vertices_change_nothing);
	TL_RUN(absurd_views_draw_safely);
	TL_RUN(viewport_is_respected);
	TL_RUN(bad_views_are_refused);
	TL_RUN(bad_visuals_and_attributes_are_refused);
	TL_RUN(offscreen_api_works);
	return tl_done();
}
