/* dedit-tree.h - the trimming tree of the editor's model, rebuilt from
 * the loops' geometry, and the conversions to and from the library's
 * Trimmed_nurbs_t (internal to the model).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_MODEL_TREE_H
#define DEDIT_MODEL_TREE_H

#include <glib.h>

#include <trim/trim-types.h>

#include "dedit-loop.h"

G_BEGIN_DECLS

/* Containment of loops[0..n-1]: parent[i] is the index of the smallest
 * loop that contains loop i (-1 for none) and depth[i] the length of the
 * chain of parents.  A loop can only be inside a loop of larger area, so
 * the result is a tree even for crossing loops (where "inside" is judged
 * by the first point of the loop not on the other's boundary). */
void dedit_tree_build(DeditLoop *const *loops, int n, int *parent, int *depth);

/* TRUE when loop b lies inside loop a (see above). */
gboolean dedit_tree_loop_inside(const DeditLoop *a, const DeditLoop *b);

/* A Trimmed_nurbs_t (1-based, every array its own allocation) with a copy
 * of surface and the tree given by parent[] (children in list order). */
Trimmed_nurbs_t *dedit_tree_export(const nurbs_surface *surface,
    DeditLoop *const *loops, int n, const int *parent, gboolean outside_active);
void dedit_tree_free_trimmed(Trimmed_nurbs_t *tnurbs);

/* Loops of tree in depth-first order (a curve, then its subtree), ids
 * from *next_id on, and the index of each one's parent in the file (-1
 * for a root), appended to loops (DeditLoop, owned) and file_parent
 * (int).  FALSE with *error set on a curve that is not valid. */
gboolean dedit_tree_import(const Trimming_tree_t *tree, guint *next_id,
    GPtrArray *loops, GArray *file_parent, GError **error);

/* Surfaces: check, copy (each array its own allocation), free, compare. */
gboolean dedit_surface_check(const nurbs_surface *s, GError **error);
nurbs_surface *dedit_surface_copy(const nurbs_surface *s);
void dedit_surface_free(nurbs_surface *s);
gboolean dedit_surface_equal(const nurbs_surface *a, const nurbs_surface *b);

G_END_DECLS

#endif /* DEDIT_MODEL_TREE_H */
