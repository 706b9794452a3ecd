// scene_types.glsl — which types of shape, BSDF, light and emitter the scene
// holds, as specialization constants (SPEC_*_TYPES of shared/scene_layout.h),
// so that lavapipe compiles only the code the scene uses: it runs each
// invocation as one lane of an 8-wide vector and JIT-compiles every branch
// that NIR's inlining leaves, whether a lane takes it or not. A family of one
// type reads its tag as a constant (live_type), so every test of it folds;
// a type that is absent has its branches removed (type_present). Kernels
// that leave the constants at their defaults (ALL_TYPES) compile everything.
// No C++ twin: it chooses code and computes nothing.
#ifndef VKRAY_LIB_SCENE_TYPES_GLSL
#define VKRAY_LIB_SCENE_TYPES_GLSL

#include "shared/scene_layout.h"

layout(constant_id = SPEC_SHAPE_TYPES) const uint shape_types = ALL_TYPES;
layout(constant_id = SPEC_BSDF_TYPES) const uint bsdf_types = ALL_TYPES;
layout(constant_id = SPEC_LIGHT_TYPES) const uint light_types = ALL_TYPES;
layout(constant_id = SPEC_EMITTER_TYPES) const uint emitter_types = ALL_TYPES;
layout(constant_id = SPEC_MESHES) const uint meshes_present = 1u;

/// Whether tag `type` may occur in a family whose present types are `types`.
bool type_present(uint types, uint type) {
  return (types & (1u << type)) != 0u;
}

/// A tag read from a buffer, as the kernel may know it: the family's only
/// type when it has one (a constant after specialization), else `type`.
uint live_type(uint types, uint type) {
  return bitCount(types) == 1 ? uint(findLSB(types)) : type;
}

#endif
