/* test-golden.c - every mode of table 2.2 on a few meshes built here,
 * compared with the reference images in tests/golden/.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A pixel matches when each channel is within TOL of the reference; an
 * image matches when at most MAX_BAD_PERMIL per mille of its pixels do
 * not (different compilers round the odd edge pixel differently).
 * TRIM_UPDATE_GOLDEN=1 writes the images into tests/golden/ instead: look
 * at each one before committing it.
 */
#include "config.h"

#include <stdio.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/surface.h"

#include "render/render.h"
#include "render/image.h"
#include "render/meshes.h"
#include "testlib.h"

#define W 200
#define H 150
#define TOL 6
#define MAX_BAD_PERMIL 5

static const char *mode_names[] = { "wireframe", "depthcueing", "hiddenline",
	                            "flat", "gouraud", "phong" };

struct scene_case {
	const char *name;
	Trimmed_surface_t *(*make)(void);
	int guide_view; /* the guide's view, else an automatic window */
	Light_sys_t sys;
};

static Trimmed_surface_t *
make_wave(void)
{
	return mesh_wave(12, 0.2, 0.75, 0);
}

static Trimmed_surface_t *
make_quads(void)
{
	return mesh_wave(10, 0.35, 0.5, 1);
}

static Trimmed_surface_t *
make_sphere(void)
{
	return mesh_sphere(12, 20, 1.0);
}

/* The bundled example mesh, through the .m reader (the library's
 * surface: normals come from it, here averaged as none are in the
 * file).  NULL if it cannot be read. */
static Trimmed_surface_t *
make_cube_file(void)
{
	Trimmed_surface_t *ts = NULL;
	if (Trim_read_mesh_file(tl_srcpath("data/cube.m"), &ts) != 0)
		return NULL;
	return ts;
}

static const struct scene_case cases[] = {
	{ "wave", make_wave, 1, _TRIM_OBJSYS },
	{ "quads", make_quads, 1, _TRIM_COPSYS },
	{ "sphere", make_sphere, 0, _TRIM_OBJSYS },
	{ "cube-file", make_cube_file, 1, _TRIM_OBJSYS },
};

static void
compare_or_update(const char *name, const trim_pixbuf *pb)
{
	char path[4096];
	unsigned char *ref;
	int w = 0, h = 0, max_diff;
	long bad;
	snprintf(path, sizeof path, "%s", tl_srcpath(name));
	if (getenv("TRIM_UPDATE_GOLDEN")) {
		CHECK_INT(image_write_png(path, pb->pixels, pb->width, pb->height,
		                          pb->stride), 0);
		return;
	}
	ref = image_read_png(path, &w, &h);
	CHECK_MSG(ref != NULL, "cannot read %s", path);
	if (!ref)
		return;
	CHECK_INT(w, pb->width);
	CHECK_INT(h, pb->height);
	if (w == pb->width && h == pb->height) {
		bad = image_count_differences(pb->pixels, pb->stride, ref, w, h,
		                              TOL, &max_diff);
		CHECK_MSG(bad * 1000 <= (long)w * h * MAX_BAD_PERMIL,
		          "%s: %ld pixels differ (max %d)", name, bad, max_diff);
	}
	free(ref);
}

static void
golden_case(const struct scene_case *c)
{
	Trimmed_surface_t *ts = c->make();
	trim_pixbuf *pb;
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	int mode;
	char name[256];
	CHECK_MSG(ts != NULL, "%s: %s", c->name, Trim_error_msg());
	if (!ts)
		return;
	pb = trim_pixbuf_new(W, H);
	mesh_guide_view(&ts, 1, &view);
	if (!c->guide_view)
		view.da = 0.0;
	for (mode = _TRIM_WIREFRAME; mode <= _TRIM_PHONG; mode++) {
		View_par_t v = view;
		trim_scene *sc;
		Trim_default_visual(&vis);
		Trim_default_attrib(&attr);
		vis.mode = (Drawing_mode_t)mode;
		vis.sys = c->sys;
		if (c->sys == _TRIM_OBJSYS)
			vis.pos.teta = 0.0; /* as the guide's examples */
		attr.color.c[0] = 230;
		attr.color.c[1] = 200;
		attr.color.c[2] = 120;
		CHECK_INT(trim_scene_new(&vis, &attr, &ts, 1, &sc), 0);
		trim_pixbuf_clear(pb, 0x102040);
		CHECK_INT(trim_scene_render(sc, &v, pb, 0, 0, W, H), 0);
		trim_scene_free(sc);
		snprintf(name, sizeof name, "tests/golden/%s-%s.png", c->name,
		         mode_names[mode]);
		compare_or_update(name, pb);
	}
	trim_pixbuf_free(pb);
	if (trim_surface_ext_of(ts))
		Trim_delete_surface(ts);
	else
		mesh_free(ts);
}

static void
golden_wave(void)
{
	golden_case(&cases[0]);
}

static void
golden_quads_light_on_viewer(void)
{
	golden_case(&cases[1]);
}

static void
golden_sphere_auto_window(void)
{
	golden_case(&cases[2]);
}

static void
golden_cube_from_file(void)
{
	golden_case(&cases[3]);
}

/* The comparison itself notices a changed picture. */
static void
golden_comparison_detects_a_change(void)
{
	trim_pixbuf *pb = trim_pixbuf_new(W, H);
	int w = 0, h = 0, max_diff, i;
	unsigned char *ref =
		image_read_png(tl_srcpath("tests/golden/sphere-phong.png"), &w, &h);
	CHECK(ref != NULL && w == W && h == H);
	if (!ref || w != W || h != H) {
		free(ref);
		trim_pixbuf_free(pb);
		return;
	}
	for (i = 0; i < W * H; i++)
		pb->pixels[i] = 0xff000000u | (uint32_t)ref[3 * i] << 16 |
		                (uint32_t)ref[3 * i + 1] << 8 | ref[3 * i + 2];
	CHECK_INT(image_count_differences(pb->pixels, pb->stride, ref, W, H, TOL,
	                                  &max_diff), 0);
	for (i = W * 70; i < W * 80; i++)
		pb->pixels[i] ^= 0x404040;
	CHECK(image_count_differences(pb->pixels, pb->stride, ref, W, H, TOL,
	                              &max_diff) * 1000 >
	      (long)W * H * MAX_BAD_PERMIL);
	free(ref);
	trim_pixbuf_free(pb);
}

int
main(void)
{
	TL_RUN(golden_wave);
	TL_RUN(golden_quads_light_on_viewer);
	TL_RUN(golden_sphere_auto_window);
	TL_RUN(golden_cube_from_file);
	TL_RUN(golden_comparison_detects_a_change);
	return tl_done();
}
