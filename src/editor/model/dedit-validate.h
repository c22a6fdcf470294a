/* dedit-validate.h - problems of a document's geometry, for showing.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The editor keeps working with invalid geometry (a person drags a point
 * through another curve on the way to where it belongs); it shows what is
 * wrong and warns before saving.  dedit_model_validate() lists every
 * problem with the loop(s) concerned, a point to highlight and a message
 * in plain words.  It is meant to run after every drag update: segments
 * are bucketed in a grid so that only nearby pairs are tested, and the
 * tests are exact (dedit-geom.h).
 */
#ifndef DEDIT_MODEL_VALIDATE_H
#define DEDIT_MODEL_VALIDATE_H

#include <glib.h>

#include <trim/trim-types.h>

#include "dedit-model.h"

G_BEGIN_DECLS

typedef enum {
	DEDIT_PROBLEM_TOO_FEW_POINTS, /* fewer than 3 distinct points */
	DEDIT_PROBLEM_NOT_CLOSED, /* a NURBS curve whose ends differ */
	DEDIT_PROBLEM_OUTSIDE_SQUARE, /* leaves [0,1] x [0,1] */
	DEDIT_PROBLEM_SELF_INTERSECTION, /* a loop crosses or touches itself */
	DEDIT_PROBLEM_LOOPS_CROSS /* two loops cross or touch */
} DeditProblemKind;

typedef struct {
	DeditProblemKind kind;
	guint loop; /* the loop's id */
	guint other; /* the second loop (LOOPS_CROSS), else 0 */
	int index; /* a point of loop next to the problem (an index
	              into its pts), or -1 */
	int other_index; /* the same in other, or -1 */
	point_r2 where; /* where to draw the marker */
	char *message; /* translated, one sentence */
} DeditProblem;

/* Intersections reported at most, per pair of loops and in all. */
#define DEDIT_VALIDATE_MAX_PER_PAIR 32
#define DEDIT_VALIDATE_MAX_CROSSINGS 1000

/* Every problem of the document, sorted by kind, then loop id.  A new
 * array of DeditProblem that frees its elements (g_ptr_array_unref()). */
GPtrArray *dedit_model_validate(const DeditModel *model);

/* Does the document have problems? (The GUI's "warn before saving".) */
gboolean dedit_model_is_valid(const DeditModel *model);

/* What saving the document may do: OK (no problem), WARN (loops that
 * cross or touch, which the .tree format holds but tessellations refuse:
 * the user decides) or REFUSED (a point outside the unit square, a loop
 * of fewer than 3 points, an open NURBS curve: the format, and so the
 * library's writer, cannot hold them).  *why is the message of the first
 * refusing problem (newly allocated), else NULL.  One validation. */
typedef enum {
	DEDIT_SAVE_OK,
	DEDIT_SAVE_WARN,
	DEDIT_SAVE_REFUSED
} DeditSaveVerdict;
DeditSaveVerdict dedit_model_save_verdict(const DeditModel *model,
    char **why);

G_END_DECLS

#endif /* DEDIT_MODEL_VALIDATE_H */
