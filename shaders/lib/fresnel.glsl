// fresnel.glsl — reflection and refraction at a smooth interface.
// C++ twin: host/cpu/fresnel.cpp.
#ifndef VKRAY_LIB_FRESNEL_GLSL
#define VKRAY_LIB_FRESNEL_GLSL

/// Unpolarized reflectance of a dielectric interface (the Fresnel equations;
/// Pharr, Jakob, Humphreys, "Physically Based Rendering", 4th ed., 9.3).
/// cos_i > 0 on the incident side; eta = n_transmitted / n_incident.
/// Total internal reflection gives 1.
float fresnel_dielectric(float cos_i, float eta) {
  float sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.0) return 1.0;
  float cos_t = sqrt(1.0 - sin2_t);
  float r_parallel = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  float r_perpendicular = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5 * (r_parallel * r_parallel + r_perpendicular * r_perpendicular);
}

/// Schlick's approximation (Schlick, "An Inexpensive BRDF Model for
/// Physically-based Rendering", 1994), with total internal reflection.
float fresnel_schlick(float cos_i, float eta) {
  float sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.0) return 1.0;
  float r0 = (eta - 1.0) / (eta + 1.0);
  r0 *= r0;
  // going into the denser side the angle is the incident one, else the transmitted one
  float c = eta >= 1.0 ? cos_i : sqrt(1.0 - sin2_t);
  float m = 1.0 - c;
  return r0 + (1.0 - r0) * m * m * m * m * m;
}

/// Schlick's approximation from the reflectance f0 at normal incidence, per
/// channel (Schlick 1994, eq. 15; glTF 2.0's metallic-roughness model):
/// f0 + (1 - f0) (1 - cos_i)^5.
vec3 fresnel_schlick_rgb(float cos_i, vec3 f0) {
  float m = clamp(1.0 - cos_i, 0.0, 1.0);
  float m5 = m * m * m * m * m;
  return f0 + (vec3(1.0) - f0) * m5;
}

/// Unpolarized reflectance of a conductor with complex index eta + i k, per
/// channel (the exact equations as in pbrt-v3's FrConductor).
vec3 fresnel_conductor(float cos_i, vec3 eta, vec3 k) {
  float cos2 = cos_i * cos_i;
  float sin2 = 1.0 - cos2;
  vec3 eta2 = eta * eta, k2 = k * k;
  vec3 t0 = eta2 - k2 - vec3(sin2);
  vec3 a2b2 = sqrt(t0 * t0 + 4.0 * eta2 * k2);
  vec3 t1 = a2b2 + vec3(cos2);
  vec3 a = sqrt(0.5 * (a2b2 + t0));
  vec3 t2 = 2.0 * cos_i * a;
  vec3 rs = (t1 - t2) / (t1 + t2);
  vec3 t3 = cos2 * a2b2 + vec3(sin2 * sin2);
  vec3 t4 = t2 * sin2;
  vec3 rp = rs * (t3 - t4) / (t3 + t4);
  return 0.5 * (rp + rs);
}

/// Refracts unit `d` through unit normal `n` (facing the incident side) with
/// eta = n_incident / n_transmitted; false on total internal reflection.
bool refract_direction(vec3 d, vec3 n, float eta, out vec3 refracted) {
  float cos_i = -dot(n, d);
  float sin2_t = eta * eta * (1.0 - cos_i * cos_i);
  refracted = vec3(0.0);
  if (sin2_t >= 1.0) return false;
  float cos_t = sqrt(1.0 - sin2_t);
  refracted = normalize(eta * d + (eta * cos_i - cos_t) * n);
  return true;
}

#endif
