/* test-api.c - the public API has the guide's names, types and signatures.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Most of this test runs in the compiler: each function of chapter 2 must
 * have exactly the type the guide prints, each structure of chapter 3 the
 * fields it lists, so a program written against the guide compiles
 * unchanged.  It does not link against the functions (typeof does not use
 * them), so it checks the contract even before every layer is complete.
 */
#include "config.h"

#include <stddef.h>

#include <trim/trim.h>

#include "testlib.h"

#define SAME_TYPE(expr, type) \
	_Static_assert(__builtin_types_compatible_p(__typeof__(expr), type), \
	               #expr " must have type " #type)

/* 2.1 Read surfaces */
SAME_TYPE(&Trim_read_nurbs, int (*)(FILE *, nurbs_surface **));
SAME_TYPE(&Trim_read_trimmed_nurbs, int (*)(FILE *, Trimmed_nurbs_t **));
SAME_TYPE(&Trim_free_nurbs, void (*)(nurbs_surface *));
SAME_TYPE(&Trim_free_trimmed_nurbs, void (*)(Trimmed_nurbs_t *));
/* 2.2 Tessellation */
SAME_TYPE(&Trim_set_params,
          void (*)(Sub_type_t, int, int, REAL, REAL, Trim_par_t *));
SAME_TYPE(&Trim_get_params, void (*)(Trim_par_t *, Sub_type_t *, int *,
                                     int *, REAL *, REAL *));
SAME_TYPE(&Trim_nurbs_triangulation,
          int (*)(nurbs_surface *, Trim_par_t *, Trimmed_surface_t **));
SAME_TYPE(&Trim_triangulation,
          int (*)(Trimmed_nurbs_t *, Trim_par_t *, Trimmed_surface_t **));
SAME_TYPE(&Trim_new_surface, void (*)(nurbs_surface *, Trimmed_surface_t *));
SAME_TYPE(&Trim_save_mbj, void (*)(Trimmed_surface_t *, char *));
SAME_TYPE(&Trim_delete_surface, void (*)(Trimmed_surface_t *));
/* 2.3 Information */
SAME_TYPE(&Trim_nurbs_bbox, void (*)(nurbs_surface *, Bbox_t *));
SAME_TYPE(&Trim_surface_bbox, void (*)(Trimmed_surface_t *, Bbox_t *));
SAME_TYPE(&Trim_surface_list_bbox,
          void (*)(Trimmed_surface_t **, int, Bbox_t *));
/* 2.4.1 Initialization */
SAME_TYPE(&Trim_init, void (*)(Display *, Colormap));
SAME_TYPE(&Trim_close, void (*)(void));
/* 2.4.2 Parametric domain */
SAME_TYPE(&Trim_draw_domain, void (*)(TWin_t *, BOOL));
SAME_TYPE(&Trim_draw_curve, void (*)(TWin_t *, Trimming_curve_t *, BOOL, BOOL));
SAME_TYPE(&Trim_draw_tree, void (*)(TWin_t *, Trimmed_nurbs_t *, BOOL));
SAME_TYPE(&Trim_draw_grid, void (*)(TWin_t *, Grid_par_t *));
SAME_TYPE(&Trim_draw_triangulation, void (*)(TWin_t *, Trimmed_surface_t *));
SAME_TYPE(&Trim_draw_trimmed_domain,
          void (*)(TWin_t *, Trimmed_nurbs_t *, Trimmed_surface_t *));
/* 2.4.3 Tessellated surfaces */
SAME_TYPE(&Trim_default_visual, void (*)(Visual_par_t *));
SAME_TYPE(&Trim_persp3_par, void (*)(View_par_t *, int, int, unsigned int,
                                     unsigned int));
SAME_TYPE(&Trim_persp3, void (*)(point_r3 *, int *, int *, REAL *));
SAME_TYPE(&Trim_default_attrib, void (*)(Obj_attrib_t *));
SAME_TYPE(&Trim_draw_axes, void (*)(TWin_t *, Visual_par_t *, View_par_t *));
SAME_TYPE(&Trim_visual_create,
          int (*)(TWin_t *, Visual_par_t *, Obj_attrib_t *,
                  Trimmed_surface_t **, int, int *));
SAME_TYPE(&Trim_visual_do, int (*)(int, View_par_t *));
SAME_TYPE(&Trim_visual_destroy, void (*)(int));
/* 2.5 Error functions */
SAME_TYPE(&Trim_error_number, int (*)(void));
SAME_TYPE(&Trim_error_msg, char *(*)(void));
SAME_TYPE(&Trim_error_clear, void (*)(void));
/* Globals the guide's programs read */
SAME_TYPE(_trim_grey, unsigned long[_TRIM_NGREY]);

/* Chapter 3: field types. */
SAME_TYPE(((Poledge_t *)0)[0], int[2]);
SAME_TYPE(((Polvert_t *)0)[0], int[4]);
SAME_TYPE(((Color_t *)0)->c, BYTE[3]);
SAME_TYPE(((Grid_par_t *)0)->u, REAL *);
SAME_TYPE(((Trim_par_t *)0)->sub_type, Sub_type_t);
SAME_TYPE(((Trim_par_t *)0)->sub_par.niso.nu, int);
SAME_TYPE(((Trim_par_t *)0)->sub_par.srt, REAL);
SAME_TYPE(((Trim_par_t *)0)->crt, REAL);
SAME_TYPE(((Trimmed_surface_t *)0)->domain.pt, point_r2 *);
SAME_TYPE(((Trimmed_surface_t *)0)->surface.pt, point_r3 *);
SAME_TYPE(((Trimmed_surface_t *)0)->surface.seg, Poledge_t *);
SAME_TYPE(((Trimmed_surface_t *)0)->surface.pol, Polvert_t *);
SAME_TYPE(((Trimmed_surface_t *)0)->grid, Grid_par_t *);
SAME_TYPE(((Trimmed_surface_t *)0)->par, Trim_par_t);
SAME_TYPE(((Obj_attrib_t *)0)->Gloss, REAL);
SAME_TYPE(((View_par_t *)0)->cop, point_r3);
SAME_TYPE(((Visual_par_t *)0)->persp_par,
          void (*)(View_par_t *, int, int, unsigned int, unsigned int));
SAME_TYPE(((Visual_par_t *)0)->persp_pro,
          void (*)(point_r3 *, int *, int *, REAL *));
SAME_TYPE(((TWin_t *)0)->winid, Window);
SAME_TYPE(((TWin_t *)0)->id, Drawable);
SAME_TYPE(((TWin_t *)0)->flag, BOOL);
SAME_TYPE(((TWin_t *)0)->width, unsigned int);
SAME_TYPE(((Trimmed_nurbs_t *)0)->nurbs, nurbs_surface *);
SAME_TYPE(((Bbox_t *)0)->zmax, REAL);
SAME_TYPE(REAL, double);

static void
constants_have_the_guide_values(void)
{
	CHECK_INT(_TRIM_MINISO, 1);
	CHECK_INT(_TRIM_MAXISO, 300);
	CHECK_INT(_TRIM_NGREY, 101);
	CHECK_INT(_TRIM_ERR_NONE, 0);
	CHECK(_TRIM_UNIFORM != _TRIM_ADAPTIVE);
	CHECK(_TRIM_DEFWIN != _TRIM_DEFPIX);
	CHECK(_TRIM_OBJSYS != _TRIM_COPSYS);
}

static void
drawing_modes_are_distinct(void)
{
	int modes[] = {_TRIM_WIREFRAME, _TRIM_DEPTHCUEING, _TRIM_HIDDENLINE,
	               _TRIM_FLAT,      _TRIM_GOURAUD,     _TRIM_PHONG};
	size_t i, j;
	for (i = 0; i < 6; i++)
		for (j = i + 1; j < 6; j++)
			CHECK(modes[i] != modes[j]);
}

static void
error_codes_are_distinct(void)
{
	int codes[] = {_TRIM_ERR_NONE, _TRIM_ERR_FREAD, _TRIM_ERR_FWRITE,
	               _TRIM_ERR_GENERIC, _TRIM_ERR_SRT, _TRIM_ERR_CRT,
	               _TRIM_ERR_GRID, _TRIM_ERR_VIS, _TRIM_ERR_ATTR,
	               _TRIM_ERR_VIEW, _TRIM_ERR_INIT, _TRIM_ERR_DISP};
	size_t i, j, n = sizeof codes / sizeof codes[0];
	for (i = 0; i < n; i++)
		for (j = i + 1; j < n; j++)
			CHECK(codes[i] != codes[j]);
}

static void
polygon_has_room_for_a_zero_fourth_index(void)
{
	/* A triangle is stored with a 0 fourth index (chapter 3). */
	Polvert_t tri = {1, 2, 3, 0};
	CHECK_INT(sizeof tri / sizeof tri[0], 4);
	CHECK_INT(tri[3], 0);
}

int
main(void)
{
	TL_RUN(constants_have_the_guide_values);
	TL_RUN(drawing_modes_are_distinct);
	TL_RUN(error_codes_are_distinct);
	TL_RUN(polygon_has_room_for_a_zero_fourth_index);
	return tl_done();
}
