/* dedit-error.h - the GError domain of the editor's model.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_MODEL_ERROR_H
#define DEDIT_MODEL_ERROR_H

#include <glib.h>

G_BEGIN_DECLS

#define DEDIT_MODEL_ERROR (dedit_model_error_quark())

typedef enum {
	DEDIT_MODEL_ERROR_INVALID, /* a bad argument (count, index, value) */
	DEDIT_MODEL_ERROR_NOT_FOUND, /* no loop with that id */
	DEDIT_MODEL_ERROR_IO /* reading or writing a file failed */
} DeditModelError;

GQuark dedit_model_error_quark(void);

G_END_DECLS

#endif /* DEDIT_MODEL_ERROR_H */
