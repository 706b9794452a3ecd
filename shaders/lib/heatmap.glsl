// heatmap.glsl — a colour ramp for counts. C++ twin: host/cpu/heatmap.h.
#ifndef VKRAY_LIB_HEATMAP_GLSL
#define VKRAY_LIB_HEATMAP_GLSL

/// Black, blue, cyan, green, yellow, red, white for x = 0, 1/6, ... 1 (clamped).
vec3 heatmap(float x) {
  x = clamp(x, 0.0, 1.0) * 6.0;
  if (x < 1.0) return vec3(0.0, 0.0, x);
  if (x < 2.0) return vec3(0.0, x - 1.0, 1.0);
  if (x < 3.0) return vec3(0.0, 1.0, 3.0 - x);
  if (x < 4.0) return vec3(x - 3.0, 1.0, 0.0);
  if (x < 5.0) return vec3(1.0, 5.0 - x, 0.0);
  return vec3(1.0, x - 5.0, x - 5.0);
}

#endif
