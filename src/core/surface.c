/* surface.c - allocation and registry of library-made tessellations.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The registry is a small open-addressing hash set of pointers guarded by
 * a mutex: lookups happen once per visualization or save, not per
 * triangle, so a lock is cheap enough and keeps the editor's worker
 * thread safe.
 */
#include "config.h"

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>

#include <trim/trim-core.h>

#include "core/error.h"
#include "core/surface.h"

/* The block behind every library-made surface: the public part first, so
 * a Trimmed_surface_t * and a struct surface_block * are the same
 * address. */
struct surface_block {
	Trimmed_surface_t pub;
	trim_surface_ext ext;
};

static pthread_mutex_t registry_lock = PTHREAD_MUTEX_INITIALIZER;
static const void **registry; /* slots: NULL empty, TOMBSTONE deleted */
static size_t registry_size;  /* a power of two, or 0 */
static size_t registry_used;  /* live + tombstones */
static const char tombstone_mark;
#define TOMBSTONE ((const void *)&tombstone_mark)

static size_t
hash_pointer(const void *p, size_t size)
{
	uint64_t x = (uint64_t)(uintptr_t)p;
	x ^= x >> 33;
	x *= 0xff51afd7ed558ccdULL;
	x ^= x >> 33;
	return (size_t)x & (size - 1);
}

/* Slot holding p, or the first free slot of p's probe sequence when p is
 * absent and want_free is set; (size_t)-1 otherwise. */
static size_t
find_slot(const void *p, int want_free)
{
	size_t i, n, first_free = (size_t)-1;
	if (registry_size == 0)
		return (size_t)-1;
	i = hash_pointer(p, registry_size);
	for (n = 0; n < registry_size; n++) {
		const void *slot = registry[i];
		if (slot == p)
			return i;
		if (slot == TOMBSTONE && first_free == (size_t)-1)
			first_free = i;
		if (slot == NULL) {
			if (first_free == (size_t)-1)
				first_free = i;
			break;
		}
		i = (i + 1) & (registry_size - 1);
	}
	return want_free ? first_free : (size_t)-1;
}

/* Rebuild the table at twice the live count (at least 64 slots), which
 * also clears the tombstones. */
static int
grow_registry(void)
{
	const void **old = registry;
	size_t old_size = registry_size, i, size = 64;
	while (size < 4 * (registry_used + 1))
		size *= 2;
	registry = calloc(size, sizeof *registry);
	if (!registry) {
		registry = old;
		return -1;
	}
	registry_size = size;
	registry_used = 0;
	for (i = 0; i < old_size; i++)
		if (old[i] && old[i] != TOMBSTONE) {
			registry[find_slot(old[i], 1)] = old[i];
			registry_used++;
		}
	free(old);
	return 0;
}

static int
register_surface(const void *p)
{
	int status = 0;
	pthread_mutex_lock(&registry_lock);
	if (2 * (registry_used + 1) > registry_size)
		status = grow_registry();
	if (status == 0) {
		registry[find_slot(p, 1)] = p;
		registry_used++;
	}
	pthread_mutex_unlock(&registry_lock);
	return status;
}

/* Remove p; returns whether it was registered. */
static int
unregister_surface(const void *p)
{
	size_t i;
	pthread_mutex_lock(&registry_lock);
	i = find_slot(p, 0);
	if (i != (size_t)-1)
		registry[i] = TOMBSTONE;
	pthread_mutex_unlock(&registry_lock);
	return i != (size_t)-1;
}

Trimmed_surface_t *
trim_surface_new(void)
{
	struct surface_block *b = calloc(1, sizeof *b);
	if (!b || register_surface(b) != 0) {
		free(b);
		trim_error_set(_TRIM_ERR_GENERIC,
		               "out of memory for a tessellation");
		return NULL;
	}
	b->ext.bound = -1.0;
	return &b->pub;
}

trim_surface_ext *
trim_surface_ext_of(const Trimmed_surface_t *tsurf)
{
	size_t i;
	if (!tsurf)
		return NULL;
	pthread_mutex_lock(&registry_lock);
	i = find_slot(tsurf, 0);
	pthread_mutex_unlock(&registry_lock);
	if (i == (size_t)-1)
		return NULL;
	return &((struct surface_block *)(void *)(uintptr_t)tsurf)->ext;
}

static void
free_arrays(Trimmed_surface_t *s)
{
	free(s->domain.pt);
	free(s->domain.seg);
	free(s->domain.pol);
	free(s->surface.pt);
	free(s->surface.seg);
	free(s->surface.pol);
	if (s->grid) {
		free(s->grid->u);
		free(s->grid->v);
		free(s->grid);
	}
}

void
trim_surface_free(Trimmed_surface_t *tsurf)
{
	trim_surface_ext *ext;
	if (!tsurf)
		return;
	ext = trim_surface_ext_of(tsurf);
	if (ext) {
		free(ext->normal);
		if (ext->tess_free)
			ext->tess_free(ext->tess_data);
	}
	free_arrays(tsurf);
	if (ext && unregister_surface(tsurf))
		free(tsurf);
}

void
Trim_delete_surface(Trimmed_surface_t *tsurf)
{
	trim_surface_free(tsurf);
}
