/*===- ilk_batch.h - Options of the batch entry points -------------------===*
 *
 * Part of the ILK C99 runtime: the options of the generated <solver>_batch
 * functions (docs/C99.md, "Batches").
 *
 * Layout: every argument and output is an array of doubles over the batch,
 * one entry per element of its type in the order of the single call's
 * struct (row-major; a pose its top three rows, data[0..11]; a Jacobian
 * 6 x N). In the structure-of-arrays layout (the default) element e of
 * configuration k is at [e * stride + k]; in the array-of-structures layout
 * at [k * E + e], E the type's element count.
 *
 *===---------------------------------------------------------------------===*/
#ifndef ILK_C99_BATCH_H
#define ILK_C99_BATCH_H

#include <stddef.h>

typedef enum {
  ILK_BATCH_SOA = 0, /* element e of configuration k at [e * stride + k] */
  ILK_BATCH_AOS = 1  /* at [k * E + e] */
} ilk_batch_layout;

typedef struct {
  /* Threads to share the batch between, in chunks of 256 configurations
   * (OpenMP, when the package is compiled with it; otherwise the calling
   * thread does all): results do not depend on it. 0 or 1: the calling
   * thread only. */
  unsigned int threads;
  ilk_batch_layout layout;
  /* The structure-of-arrays element stride, >= count; 0: count. */
  size_t stride;
} ilk_batch_options;

#endif /* ILK_C99_BATCH_H */
