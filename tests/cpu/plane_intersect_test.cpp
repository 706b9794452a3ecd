// plane_intersect_test.cpp — the infinite plane on the CPU reference:
// intersect_plane (cpu/intersect.h) at known t, its surface (normal, uv and
// tangent frame, cpu/shape_surface.h), and the scene queries
// (cpu/scene_intersect.h) with planes kept out of the TLAS: the BVH finds
// what brute force finds on random rays through a scene of shapes and planes,
// a plane hit far beyond the TLAS's bounds, occlusion, a transformed plane,
// and a quad lying in a plane winning the tie in both traversals.
#include <cmath>
#include <random>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "bvh/shape_bounds.h"
#include "cpu/autofocus.h"
#include "cpu/intersect.h"
#include "cpu/scene_intersect.h"
#include "cpu/shape_surface.h"
#include "render/scene_buffers.h"

using namespace vkray;
using glm::vec3;
using glm::vec4;

namespace {

constexpr float inf = 1e30f;

cpu::Ray ray(vec3 o, vec3 d) { return {o, d}; }

Shape plane_shape(vec3 point, vec3 normal) {
  Shape s;
  s.type = ShapeType::plane;
  s.point = point;
  s.normal = normal;
  s.material = 0;
  return s;
}

Shape sphere_shape(vec3 centre, float radius) {
  Shape s;
  s.center = centre;
  s.radius = radius;
  s.material = 0;
  return s;
}

SceneBuffers compile(std::vector<Shape> shapes) {
  Scene s;
  s.materials.push_back({});
  s.shapes = std::move(shapes);
  return compile_scene(s, s.settings);
}

const cpu::TraversalOptions with_bvh{true, false}, brute{false, false};

} // namespace

// ---- intersect_plane ----------------------------------------------------------------

TEST(IntersectPlane, HitsAtTheRayPlaneDistance) {
  float t;
  // the plane 2x + y = 4 (through (1, 2, 0)); from (0, 0, 0) along +x: x = 2
  ASSERT_TRUE(cpu::intersect_plane(ray({0, 0, 0}, {1, 0, 0}), {1, 2, 0}, {2, 1, 0}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2);
  // the normal's length and sign do not count
  ASSERT_TRUE(cpu::intersect_plane(ray({0, 0, 0}, {1, 0, 0}), {1, 2, 0}, {-6, -3, 0}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 2);
}

TEST(IntersectPlane, FromBehindParallelAndOutsideTheInterval) {
  float t;
  EXPECT_TRUE(cpu::intersect_plane(ray({0, -3, 0}, {0, 1, 0}), {0, 0, 0}, {0, 1, 0}, 0, inf, t));
  EXPECT_FLOAT_EQ(t, 3) << "seen from below: two-sided";
  EXPECT_FALSE(cpu::intersect_plane(ray({0, 1, 0}, {0, 1, 0}), {0, 0, 0}, {0, 1, 0}, 0, inf, t))
      << "behind the origin";
  EXPECT_FALSE(cpu::intersect_plane(ray({0, 1, 0}, {1, 0, 0}), {0, 0, 0}, {0, 1, 0}, 0, inf, t))
      << "parallel";
  EXPECT_FALSE(cpu::intersect_plane(ray({0, 1, 0}, {0, -1, 0}), {0, 0, 0}, {0, 1, 0}, 0, 1, t))
      << "t = 1 is not inside (0, 1)";
  EXPECT_FALSE(cpu::intersect_plane(ray({0, 1, 0}, {0, -1, 0}), {0, 0, 0}, {0, 1, 0}, 1, inf, t))
      << "t = 1 is not inside (1, inf)";
}

TEST(IntersectPlane, FarBelowTheHorizon) {
  // 1 unit above the plane, 1e-4 down per unit: the plane at t = 1e4
  float t;
  vec3 d = glm::normalize(vec3(0, -1e-4f, -1));
  ASSERT_TRUE(cpu::intersect_plane(ray({0, 1, 0}, d), {0, 0, 0}, {0, 1, 0}, 0, inf, t));
  EXPECT_NEAR(t, 1.0 / std::sin(std::atan(1e-4)), 1.0);
}

// ---- surface ----------------------------------------------------------------------

TEST(PlaneSurface, UvAreDistancesInTheTangentFrame) {
  // a floor through (1, 0, 2): compile_scene gives tangent +x, so uv = (x, -z) from the point
  SceneBuffers b = compile({plane_shape({1, 0, 2}, {0, 3, 0})});
  const ShapeData& s = b.shapes.at(0);
  EXPECT_EQ(s.type, SHAPE_PLANE);
  EXPECT_EQ(vec3(s.p1), vec3(0, 1, 0)) << "the normal is stored unit";
  EXPECT_EQ(vec3(s.p2), vec3(1, 0, 0));
  vec3 n, dpdu, dpdv;
  glm::vec2 uv;
  cpu::shape_surface(s.type, s.p0, s.p1, s.p2, {3.5f, 0, -1}, n, uv, dpdu, dpdv);
  EXPECT_EQ(n, vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(uv.x, 2.5f);
  EXPECT_FLOAT_EQ(uv.y, 3);
  EXPECT_EQ(dpdu, vec3(1, 0, 0));
  EXPECT_EQ(dpdv, vec3(0, 0, -1));
}

TEST(PlaneSurface, TangentFramesFollowTheBoxFaces) {
  // (normal, tangent, bitangent): u across and v up on walls, as the box's faces
  const vec3 cases[][3] = {{{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                           {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                           {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c[0].x + 2 * c[0].y + 3 * c[0].z);
    SceneBuffers b = compile({plane_shape({0, 0, 0}, c[0])});
    const ShapeData& s = b.shapes.at(0);
    EXPECT_NEAR(glm::distance(vec3(s.p2), c[1]), 0, 1e-6f);
    EXPECT_NEAR(glm::distance(glm::cross(vec3(s.p1), vec3(s.p2)), c[2]), 0, 1e-6f);
  }
  // any normal: a unit, orthogonal, right-handed frame
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    vec3 normal(u(rng), u(rng), u(rng));
    if (i % 10 == 0) normal = vec3(1e-4f * u(rng), 1, 1e-4f * u(rng)); // near the pole
    SceneBuffers b = compile({plane_shape({0, 0, 0}, normal)});
    vec3 n(b.shapes[0].p1), t(b.shapes[0].p2);
    EXPECT_NEAR(glm::length(n), 1, 1e-6f);
    EXPECT_NEAR(glm::length(t), 1, 1e-6f);
    EXPECT_NEAR(glm::dot(n, t), 0, 1e-6f);
    EXPECT_GT(glm::dot(n, glm::normalize(normal)), 0.999999f);
  }
}

// ---- scene queries ------------------------------------------------------------------

TEST(PlaneScene, PlanesGoAfterTheTlasInstances) {
  SceneBuffers b = compile({plane_shape({0, 0, 0}, {0, 1, 0}), sphere_shape({0, 1, 0}, 1),
                            plane_shape({0, 0, -5}, {0, 0, 1}), sphere_shape({3, 1, 0}, 1)});
  EXPECT_EQ(b.globals.instance_count, 2u) << "the spheres";
  EXPECT_EQ(b.globals.unbounded_count, 2u) << "the planes";
  ASSERT_EQ(b.instances.size(), 4u);
  ASSERT_EQ(b.instance_shapes.size(), 4u);
  EXPECT_EQ(b.instance_shapes[2], 0u) << "the planes in scene order after the TLAS's";
  EXPECT_EQ(b.instance_shapes[3], 2u);
  for (uint32_t i : {2u, 3u}) EXPECT_EQ(b.shapes[b.instances[i].index].type, SHAPE_PLANE);
  // the TLAS's root bounds the spheres alone: finite
  ASSERT_FALSE(b.tlas.empty());
  EXPECT_EQ(b.tlas[0].left_count + b.tlas[0].right_count, 2u);
  for (const BvhNode& n : b.tlas)
    for (vec3 v : {vec3(n.left_min), vec3(n.left_max), vec3(n.right_min), vec3(n.right_max)})
      EXPECT_LT(glm::length(v), 10.0f);
}

TEST(PlaneScene, FarHitsAndOcclusionBeyondTheTlas) {
  for (bool only_planes : {false, true}) {
    SCOPED_TRACE(only_planes ? "planes alone: an empty TLAS" : "with a sphere");
    std::vector<Shape> shapes = {plane_shape({0, 0, 0}, {0, 1, 0})};
    if (!only_planes) shapes.push_back(sphere_shape({0, 1, -3}, 0.5f));
    SceneBuffers b = compile(shapes);
    vec3 d = glm::normalize(vec3(0.3f, -1e-4f, -1));
    for (const cpu::TraversalOptions& options : {with_bvh, brute}) {
      cpu::Hit hit;
      ASSERT_TRUE(cpu::intersect_scene(b, options, ray({0, 1, 0}, d), 0, inf, 0, false, hit));
      EXPECT_NEAR(hit.t, 1.0f / -d.y, 2.0f);
      EXPECT_EQ(hit.instance, b.globals.instance_count) << "the plane";
      EXPECT_TRUE(cpu::occluded(b, options, ray({0, 1, 0}, d), 0, inf, 0));
      EXPECT_FALSE(cpu::occluded(b, options, ray({0, 1, 0}, d), 0, 9000.0f, 0)) << "short of it";
      EXPECT_FALSE(cpu::intersect_scene(b, options, ray({0, 1, 0}, -d), 0, inf, 0, false, hit))
          << "above the horizon";
      ASSERT_TRUE(cpu::trace_scene(b, options, ray({0, 1, 0}, d), 0, inf, true, 0, false, hit));
    }
  }
}

TEST(PlaneScene, ATransformPlacesThePlane) {
  // the plane z = 0 facing +z, turned to face +y and lifted to y = 2
  Shape s = plane_shape({0, 0, 0}, {0, 0, 1});
  s.transform = glm::rotate(glm::translate(glm::mat4(1), vec3(0, 2, 0)), glm::radians(-90.0f), vec3(1, 0, 0));
  SceneBuffers b = compile({s});
  cpu::Hit hit;
  ASSERT_TRUE(cpu::intersect_scene(b, with_bvh, ray({5, 7, -4}, {0, -1, 0}), 0, inf, 0, false, hit));
  EXPECT_NEAR(hit.t, 5, 1e-5f);
  EXPECT_FALSE(cpu::intersect_scene(b, with_bvh, ray({5, 7, -4}, {1, 0, 0}), 0, inf, 0, false, hit));
}

TEST(PlaneScene, AQuadInThePlaneWinsTheTie) {
  // a floor quad lying exactly in the plane y = 0: both traversals pick the quad
  Shape quad;
  quad.type = ShapeType::quad;
  quad.corner = {-1, 0, 1};
  quad.edge_u = {2, 0, 0};
  quad.edge_v = {0, 0, -2};
  quad.material = 0;
  SceneBuffers b = compile({plane_shape({0, 0, 0}, {0, 1, 0}), quad});
  for (const cpu::TraversalOptions& options : {with_bvh, brute}) {
    cpu::Hit hit;
    ASSERT_TRUE(cpu::intersect_scene(b, options, ray({0.25f, 3, 0.5f}, {0, -1, 0}), 0, inf, 0, false, hit));
    EXPECT_EQ(hit.instance, 0u) << "the quad, the TLAS's one instance";
    ASSERT_TRUE(cpu::intersect_scene(b, options, ray({4, 3, 0}, {0, -1, 0}), 0, inf, 0, false, hit));
    EXPECT_EQ(hit.instance, 1u) << "beside the quad: the plane";
  }
}

TEST(PlaneScene, BvhFindsWhatBruteForceFinds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<Shape> shapes;
  for (int i = 0; i < 60; ++i) shapes.push_back(sphere_shape(5.0f * vec3(u(rng), u(rng), u(rng)), 0.4f));
  shapes.push_back(plane_shape({0, -4, 0}, {0, 1, 0}));
  shapes.push_back(plane_shape({0, 0, -6}, {0.2f, 0.1f, 1}));
  shapes.push_back(plane_shape({2, 0, 0}, {1, 0, 0})); // through the spheres
  SceneBuffers b = compile(shapes);
  uint32_t plane_hits = 0, sphere_hits = 0;
  for (int i = 0; i < 4000; ++i) {
    cpu::Ray r = ray(6.0f * vec3(u(rng), u(rng), u(rng)), glm::normalize(vec3(u(rng), u(rng), u(rng))));
    cpu::Hit a, c;
    bool found_a = cpu::intersect_scene(b, with_bvh, r, 0, inf, 0, false, a);
    bool found_c = cpu::intersect_scene(b, brute, r, 0, inf, 0, false, c);
    ASSERT_EQ(found_a, found_c) << i;
    if (!found_a) continue;
    EXPECT_EQ(a.t, c.t) << i;
    EXPECT_EQ(a.instance, c.instance) << i;
    (a.instance >= b.globals.instance_count ? plane_hits : sphere_hits) += 1;
    EXPECT_EQ(cpu::occluded(b, with_bvh, r, 0, inf, 0), cpu::occluded(b, brute, r, 0, inf, 0)) << i;
  }
  EXPECT_GT(plane_hits, 1000u);
  EXPECT_GT(sphere_hits, 100u);
}

TEST(PlaneScene, CompileRefusesAnEmissivePlane) {
  // the JSON reader names the path (json_shapes_test.cpp); compile_scene guards every other road in
  Scene s;
  Material lamp;
  lamp.emission = {1, 1, 1};
  s.materials = {lamp};
  s.shapes = {plane_shape({0, 0, 0}, {0, 1, 0})};
  try {
    compile_scene(s, s.settings);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "shape 0 is a plane with the emissive material 0: an infinite plane cannot be an emitter");
  }
}

TEST(PlaneScene, AutofocusFindsThePlaneAndTheHorizonStaysFinite) {
  Scene s;
  s.materials.push_back({});
  s.shapes = {plane_shape({0, 0, 0}, {0, 1, 0})};
  s.camera.position = {0, 2, 0};
  s.camera.forward = {0, -1, 0};
  s.camera.up = {0, 0, -1};
  SceneBuffers down = compile_scene(s, s.settings);
  EXPECT_FLOAT_EQ(cpu::autofocus_distance(down), 2) << "the plane below the lens";
  s.camera.forward = glm::normalize(vec3(0, -1e-4f, -1));
  s.camera.up = {0, 1, 0};
  float far = cpu::autofocus_distance(compile_scene(s, s.settings));
  EXPECT_TRUE(std::isfinite(far));
  EXPECT_NEAR(far, 2e4f, 4.0f) << "the plane near the horizon, 20 km away";
  s.camera.forward = {0, 0, -1};
  EXPECT_FLOAT_EQ(cpu::autofocus_distance(compile_scene(s, s.settings)), 1e3f)
      << "parallel to the plane: nothing hit, the default distance";
}

TEST(PlaneScene, HasNoObjectBounds) {
  SceneBuffers b = compile({plane_shape({0, 0, 0}, {0, 1, 0})});
  EXPECT_THROW(bvh::shape_object_bounds(b.shapes.at(0)), std::invalid_argument);
  EXPECT_TRUE(b.tlas.empty()) << "no TLAS for a scene of planes alone";
  EXPECT_EQ(b.globals.instance_count, 0u);
  EXPECT_EQ(b.globals.unbounded_count, 1u);
}

TEST(PlaneScene, ADirectionalLightOverPlanesAloneIsSampled) {
  // the directional light's power is its irradiance over the scene's disk;
  // planes have no extent, so a scene of planes alone takes radius 1
  Scene s;
  s.materials.push_back({});
  s.shapes = {plane_shape({0, 0, 0}, {0, 1, 0})};
  Light sun;
  sun.type = LightType::directional;
  sun.direction = {0, -1, 0};
  s.lights = {sun};
  s.settings.integrator = Integrator::path;
  SceneBuffers b = compile_scene(s, s.settings);
  ASSERT_EQ(b.emitters.size(), 1u);
  EXPECT_EQ(b.emitters[0].probability, 1.0f);
}
