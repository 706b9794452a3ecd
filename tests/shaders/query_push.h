// query_push.h — the push constants of the query kernels (tests/shaders/
// *_test.comp run by tests/gpu/query_kernel.h), read as GLSL and as C++ like
// the headers of shaders/shared/.
#ifndef VKRAY_TESTS_QUERY_PUSH_H
#define VKRAY_TESTS_QUERY_PUSH_H

#include "shared/glsl_cpp.h"

VKRAY_BEGIN_NAMESPACE

/// One invocation per query, in workgroups of 64.
struct QueryPush {
  uint query_count;
  uint unused0;
  uvec2 texel_address; ///< device address of the texel words (texture_test)
};

#ifdef __cplusplus
static_assert(sizeof(QueryPush) == 16 && alignof(QueryPush) == 4);
static_assert(offsetof(QueryPush, query_count) == 0);
static_assert(offsetof(QueryPush, unused0) == 4);
static_assert(offsetof(QueryPush, texel_address) == 8);
#endif

VKRAY_END_NAMESPACE

#endif
