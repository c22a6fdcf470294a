/* visual.c - Trim_visual_create / Trim_visual_do / Trim_visual_destroy:
 * the table of live visualizations, and Trim_draw_axes.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A visualization is a renderer scene (render/render.h) bound to a
 * TWin_t and a target buffer (present.c).  Ids are small positive
 * integers, never reused while the library is initialized.  The guide's
 * programs change mode by calling Trim_visual_create() again with the
 * same &visid: when *id names a live visualization on the same TWin_t
 * it is replaced in place (its buffers are kept, its scene swapped), so
 * nothing leaks.  Any other *id value gets a new visualization.
 *
 * Surfaces are checked here before the renderer sees them, from the
 * guide's fields only (npt, nseg, npol, surface.*): programs such as the
 * guide's xmview fill nothing else.
 */
#include "config.h"

#include <stdlib.h>

#include "core/error.h"
#include "x11/x11.h"

struct trim_x11_view {
	int id;
	TWin_t *win; /* borrowed: followed on every Trim_visual_do */
	Visual_par_t vis; /* the projection functions */
	trim_scene *scene;
	struct trim_x11_target target;
};

static struct trim_x11_view *
find_view(int id)
{
	struct trim_x11 *x = &trim_x11_state;
	int i;

	for (i = 0; i < x->nviews; i++)
		if (x->views[i]->id == id)
			return x->views[i];
	return NULL;
}

static void
free_view(struct trim_x11_view *v)
{
	trim_scene_free(v->scene);
	trim_x11_target_free(&v->target);
	free(v);
}

void
trim_x11_views_free(struct trim_x11 *x)
{
	int i;

	for (i = 0; i < x->nviews; i++)
		free_view(x->views[i]);
	free(x->views);
	x->views = NULL;
	x->nviews = x->maxviews = 0;
}

int
trim_x11_nviews(void)
{
	return trim_x11_state.nviews;
}

/* ---------------------------------------------------------------------
 * Checking the arguments
 * ------------------------------------------------------------------- */
static int
check_index(int i, int npt)
{
	return i >= 1 && i <= npt;
}

/* Every index of tsurf's segments and polygons names one of its points. */
static int
check_surface(const Trimmed_surface_t *s, int k)
{
	int i, j;

	if (!s || s->npt < 0 || s->nseg < 0 || s->npol < 0
	    || (s->npt > 0 && !s->surface.pt)
	    || (s->nseg > 0 && !s->surface.seg)
	    || (s->npol > 0 && !s->surface.pol))
		return trim_error_set(_TRIM_ERR_VIS,
		    "Trim_visual_create: surface %d has no "
		    "or bad tessellation data",
		    k);
	for (i = 1; i <= s->nseg; i++)
		for (j = 0; j < 2; j++)
			if (!check_index(s->surface.seg[i][j], s->npt))
				return trim_error_set(_TRIM_ERR_VIS,
				    "Trim_visual_create: surface %d: segment "
				    "%d names point %d of %d",
				    k, i, s->surface.seg[i][j], s->npt);
	for (i = 1; i <= s->npol; i++)
		for (j = 0; j < 4; j++) {
			int p = s->surface.pol[i][j];
			if ((j < 3 || p != 0) && !check_index(p, s->npt))
				return trim_error_set(_TRIM_ERR_VIS,
				    "Trim_visual_create: surface %d: polygon "
				    "%d names point %d of %d",
				    k, i, p, s->npt);
		}
	return 0;
}

/* The ranges of tables 2.2 and 2.3. */
static int
check_vis_attr(const Visual_par_t *vis, const Obj_attrib_t *attr)
{
	if (vis->mode < _TRIM_WIREFRAME || vis->mode > _TRIM_PHONG
	    || (vis->sys != _TRIM_OBJSYS && vis->sys != _TRIM_COPSYS)
	    || !(vis->pos.teta >= -360.0 && vis->pos.teta <= 360.0)
	    || !(vis->pos.fi >= -180.0 && vis->pos.fi <= 180.0))
		return trim_error_set(_TRIM_ERR_VIS,
		    "Trim_visual_create: mode %d, light "
		    "system %d or position (%g, %g) not valid",
		    (int)vis->mode, (int)vis->sys, vis->pos.teta, vis->pos.fi);
	if (!(attr->Ambient_rfl >= 0.0 && attr->Ambient_rfl <= 1.0)
	    || !(attr->Diffuse_rfl >= 0.0 && attr->Diffuse_rfl <= 1.0)
	    || !(attr->Specular_rfl >= 0.0 && attr->Specular_rfl <= 1.0)
	    || !(attr->Gloss >= 0.0))
		return trim_error_set(_TRIM_ERR_ATTR,
		    "Trim_visual_create: reflections (%g, %g, "
		    "%g) or exponent %g not valid",
		    attr->Ambient_rfl, attr->Diffuse_rfl, attr->Specular_rfl,
		    attr->Gloss);
	return 0;
}

static int
check_args(TWin_t *win, Visual_par_t *vis, Obj_attrib_t *attr,
    Trimmed_surface_t **vtsurf, int nsurf, int *id)
{
	int i, rc;

	if ((rc = trim_x11_check_init("Trim_visual_create")))
		return rc;
	if (!id)
		return trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_visual_create: id is NULL");
	if (!vis || !vis->persp_par || !vis->persp_pro)
		return trim_error_set(_TRIM_ERR_VIS,
		    "Trim_visual_create: no visualization "
		    "parameters or projection functions");
	if (!attr)
		return trim_error_set(
		    _TRIM_ERR_ATTR, "Trim_visual_create: no object attributes");
	if ((rc = check_vis_attr(vis, attr)))
		return rc;
	if (!vtsurf || nsurf < 1)
		return trim_error_set(
		    _TRIM_ERR_VIS, "Trim_visual_create: %d surfaces", nsurf);
	for (i = 0; i < nsurf; i++)
		if ((rc = check_surface(vtsurf[i], i)))
			return rc;
	return trim_x11_check_drawable(win, "Trim_visual_create");
}

/* ---------------------------------------------------------------------
 * The public functions
 * ------------------------------------------------------------------- */
static struct trim_x11_view *
add_view(TWin_t *win)
{
	struct trim_x11 *x = &trim_x11_state;
	struct trim_x11_view *v;

	if (x->nviews == x->maxviews) {
		int n = x->maxviews ? 2 * x->maxviews : 8;
		void *p = realloc(x->views, (size_t)n * sizeof *x->views);
		if (!p)
			return NULL;
		x->views = p;
		x->maxviews = n;
	}
	if (!(v = calloc(1, sizeof *v)))
		return NULL;
	trim_x11_target_init(&v->target);
	v->id = x->next_id++;
	v->win = win;
	x->views[x->nviews++] = v;
	return v;
}

int
Trim_visual_create(TWin_t *win, Visual_par_t *vis, Obj_attrib_t *attr,
    Trimmed_surface_t **vtsurf, int nsurf, int *id)
{
	struct trim_x11_view *v;
	trim_scene *scene;
	int rc;

	if ((rc = check_args(win, vis, attr, vtsurf, nsurf, id)))
		return rc;
	if ((rc = trim_scene_new(vis, attr, vtsurf, nsurf, &scene)))
		return rc;
	v = find_view(*id);
	if (!v || v->win != win) {
		if (!(v = add_view(win))) {
			trim_scene_free(scene);
			return trim_error_set(_TRIM_ERR_GENERIC,
			    "Trim_visual_create: out of memory");
		}
	}
	trim_scene_free(v->scene);
	v->scene = scene;
	v->vis = *vis;
	*id = v->id;
	return 0;
}

int
Trim_visual_do(int id, View_par_t *view)
{
	struct trim_x11_view *v;
	TWin_t *w;
	int rc;

	if ((rc = trim_x11_check_init("Trim_visual_do")))
		return rc;
	if (!(v = find_view(id)))
		return trim_error_set(
		    _TRIM_ERR_VIS, "Trim_visual_do: no visualization %d", id);
	if (!view)
		return trim_error_set(
		    _TRIM_ERR_VIEW, "Trim_visual_do: no view parameters");
	w = v->win;
	if (w->width < 1 || w->height < 1 || w->vxmin < 0 || w->vymin < 0)
		return trim_error_set(
		    _TRIM_ERR_VIS, "Trim_visual_do: empty viewport");
	rc = trim_x11_target_size(
	    &v->target, w->vxmin + (int)w->width, w->vymin + (int)w->height);
	if (rc)
		return rc;
	trim_x11_target_begin(&v->target);
	rc = trim_scene_render(v->scene, view, v->target.pb, w->vxmin, w->vymin,
	    (int)w->width, (int)w->height);
	if (rc)
		return rc;
	return trim_x11_target_show(&v->target, w->id, w->vxmin, w->vymin,
	    (int)w->width, (int)w->height);
}

void
Trim_visual_destroy(int id)
{
	struct trim_x11 *x = &trim_x11_state;
	int i;

	for (i = 0; i < x->nviews; i++)
		if (x->views[i]->id == id) {
			free_view(x->views[i]);
			x->views[i] = x->views[--x->nviews];
			return;
		}
}
