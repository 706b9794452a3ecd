// motion_test.cpp — moving instances on the host and in the CPU reference:
// the polar decomposition rebuilds random TRS matrices, slerp meets its
// endpoints and halves a quarter turn, the TLAS bounds of a moving box hold
// it at every time of the interval, compile_scene marks only moving shapes,
// and in a rendered scene a moving sphere is where its velocity puts it.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "cpu/cpu_renderer.h"
#include "core/fast_math.h"
#include "core/motion.h"
#include "cpu/scene_intersect.h"
#include "cpu/surface.h"
#include "core/transform.h"
#include "render/motion.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

float max_abs(const glm::mat4& a, const glm::mat4& b) {
  float d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

float max_abs(const glm::mat3& a, const glm::mat3& b) {
  return max_abs(glm::mat4(a), glm::mat4(b));
}

glm::vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<float> n;
  return glm::normalize(glm::vec3(n(rng), n(rng), n(rng)) + glm::vec3(1e-6f));
}

/// A random symmetric positive-definite stretch: Q diag(s) Q^T.
glm::mat3 random_stretch(std::mt19937& rng) {
  std::uniform_real_distribution<float> scale(0.3f, 3.0f), angle(-3.1f, 3.1f);
  glm::mat3 q(glm::rotate(glm::mat4(1), angle(rng), random_unit(rng)));
  glm::mat3 d(1);
  for (int i = 0; i < 3; ++i) d[i][i] = scale(rng);
  return q * d * glm::transpose(q);
}

glm::mat4 trs(glm::vec3 t, const glm::mat3& r, const glm::mat3& s) {
  glm::mat4 m(r * s);
  m[3] = glm::vec4(t, 1);
  return m;
}

/// Rows of an affine matrix, to compare with what the kernels get.
glm::mat4 from_rows(const vec4 rows[3]) {
  glm::mat4 m(1);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c];
  return m;
}

bool inside(const bvh::Bounds3& b, glm::vec3 p) {
  return glm::all(glm::greaterThanEqual(p, b.min)) && glm::all(glm::lessThanEqual(p, b.max));
}

} // namespace

// ---- Decomposition ------------------------------------------------------------------

TEST(MotionDecompose, RandomTrsRoundTrips) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-10, 10), angle(-3.1f, 3.1f);
  for (int i = 0; i < 500; ++i) {
    glm::vec3 t(u(rng), u(rng), u(rng));
    glm::mat3 r(glm::rotate(glm::mat4(1), angle(rng), random_unit(rng)));
    glm::mat3 s = random_stretch(rng);
    glm::mat4 m = trs(t, r, s);
    DecomposedTransform d = decompose_transform(m);
    SCOPED_TRACE(i);
    EXPECT_NEAR(glm::length(d.rotation), 1.0f, 1e-6f);
    EXPECT_LT(max_abs(compose_transform(d), m), 1e-5f * 10);
    EXPECT_LT(max_abs(glm::mat3(compose_transform({t, d.rotation, glm::mat3(1)})), r), 1e-5f)
        << "the rotation factor";
    EXPECT_LT(max_abs(d.stretch, s), 1e-5f * 3) << "the stretch factor";
    EXPECT_EQ(glm::vec3(d.translation), t);
  }
}

TEST(MotionDecompose, MirrorKeepsAProperRotation) {
  glm::mat4 m = glm::scale(glm::rotate(glm::mat4(1), 0.7f, glm::vec3(0, 1, 0)),
                           glm::vec3(-2, 1, 1));
  DecomposedTransform d = decompose_transform(m);
  glm::mat3 r(compose_transform({glm::vec3(0), d.rotation, glm::mat3(1)}));
  EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-5f);
  EXPECT_LT(max_abs(compose_transform(d), m), 1e-5f);
  EXPECT_LT(max_abs(d.stretch, glm::transpose(d.stretch)), 1e-6f) << "S is symmetric";
}

// ---- Interpolation ------------------------------------------------------------------

TEST(MotionSlerp, EndpointsAndMidpointOfAQuarterTurn) {
  float h = std::sqrt(0.5f);
  glm::vec4 q0(0, 0, 0, 1), q1(0, h, 0, h); // identity; 90 degrees about +y
  glm::vec4 a = cpu::motion_slerp(q0, q1, 0), b = cpu::motion_slerp(q0, q1, 1);
  glm::vec4 mid = cpu::motion_slerp(q0, q1, 0.5f);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(a[k], q0[k], 1e-6f);
    EXPECT_NEAR(b[k], q1[k], 1e-6f);
  }
  float s = std::sin(glm::radians(22.5f)), c = std::cos(glm::radians(22.5f));
  EXPECT_NEAR(mid.x, 0, 1e-6f);
  EXPECT_NEAR(mid.y, s, 1e-6f);
  EXPECT_NEAR(mid.z, 0, 1e-6f);
  EXPECT_NEAR(mid.w, c, 1e-6f);
  // the polynomial arctangent the angle is taken from
  for (int i = 0; i <= 1000; ++i) {
    float x = 0.01f * float(i);
    EXPECT_NEAR(cpu::fast_atan(x), std::atan(x), 2e-7f) << x;
  }
  // nearly parallel quaternions take the nlerp branch and stay unit
  glm::vec4 near = glm::normalize(glm::vec4(0, 1e-3f, 0, 1));
  glm::vec4 n = cpu::motion_slerp(q0, near, 0.5f);
  EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  EXPECT_NEAR(n.y, std::sin(0.5f * std::asin(near.y)), 1e-6f);
}

TEST(MotionTransform, QuarterTurnAndTranslationAtTheMidpoint) {
  glm::mat4 start(1);
  glm::mat4 end = glm::translate(glm::mat4(1), glm::vec3(2, 0, 0)) *
                  glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(0, 1, 0));
  MotionData m = make_motion(start, end);
  vec4 rows[3];
  cpu::motion_object_to_world(m, 0.5f, rows[0], rows[1], rows[2]);
  glm::mat4 expected = glm::translate(glm::mat4(1), glm::vec3(1, 0, 0)) *
                       glm::rotate(glm::mat4(1), glm::radians(45.0f), glm::vec3(0, 1, 0));
  EXPECT_LT(max_abs(from_rows(rows), expected), 1e-6f);
  // the ends, and times outside [0, 1] clamp to them
  cpu::motion_object_to_world(m, -3.0f, rows[0], rows[1], rows[2]);
  EXPECT_LT(max_abs(from_rows(rows), start), 1e-6f);
  cpu::motion_object_to_world(m, 1.5f, rows[0], rows[1], rows[2]);
  EXPECT_LT(max_abs(from_rows(rows), end), 1e-6f);
  // world to object is the inverse at every time
  for (float t : {0.0f, 0.3f, 0.5f, 1.0f}) {
    vec4 fwd[3], inv[3];
    cpu::motion_object_to_world(m, t, fwd[0], fwd[1], fwd[2]);
    cpu::motion_world_to_object(m, t, inv[0], inv[1], inv[2]);
    EXPECT_LT(max_abs(from_rows(inv) * from_rows(fwd), glm::mat4(1)), 1e-6f) << t;
  }
}

TEST(MotionTransform, EndQuaternionTakesTheShorterArc) {
  // 170 and -170 degrees about y: the short way is 20 degrees through 180
  glm::mat4 a = glm::rotate(glm::mat4(1), glm::radians(170.0f), glm::vec3(0, 1, 0));
  glm::mat4 b = glm::rotate(glm::mat4(1), glm::radians(-170.0f), glm::vec3(0, 1, 0));
  MotionData m = make_motion(a, b);
  EXPECT_GE(glm::dot(m.rotation[0], m.rotation[1]), 0.0f);
  vec4 rows[3];
  cpu::motion_object_to_world(m, 0.5f, rows[0], rows[1], rows[2]);
  glm::mat4 half = glm::rotate(glm::mat4(1), glm::radians(180.0f), glm::vec3(0, 1, 0));
  EXPECT_LT(max_abs(from_rows(rows), half), 1e-5f);
}

// ---- Bounds -------------------------------------------------------------------------

TEST(MotionBounds, ContainTheMovingBoxAtEveryTime) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  bvh::Bounds3 box;
  box.grow(glm::vec3(-0.5f, 0, -0.25f));
  box.grow(glm::vec3(1.5f, 1, 0.75f));
  // a turn of 60 degrees about a tilted axis, a move and a changing stretch
  glm::mat4 start = glm::translate(glm::mat4(1), glm::vec3(1, 0, -2));
  glm::mat4 end = glm::translate(glm::mat4(1), glm::vec3(-2, 1, 0)) *
                  glm::rotate(glm::mat4(1), glm::radians(60.0f), glm::normalize(glm::vec3(1, 3, 0.5f))) *
                  glm::scale(glm::mat4(1), glm::vec3(1.5f, 0.7f, 1));
  MotionData m = make_motion(start, end);
  for (auto [t0, t1] : {std::pair(0.0f, 1.0f), std::pair(0.2f, 0.65f), std::pair(-1.0f, 2.0f)}) {
    bvh::Bounds3 b = motion_bounds(m, box, t0, t1);
    size_t outside = 0;
    for (int i = 0; i < 1000; ++i) {
      float t = glm::mix(std::clamp(t0, 0.0f, 1.0f), std::clamp(t1, 0.0f, 1.0f), u(rng));
      vec4 rows[3];
      cpu::motion_object_to_world(m, t, rows[0], rows[1], rows[2]);
      // the corners, and random points of the box
      for (int k = 0; k < 16; ++k) {
        glm::vec3 p = k < 8 ? glm::vec3((k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                                        (k & 4) ? box.max.z : box.min.z)
                            : glm::mix(box.min, box.max, glm::vec3(u(rng), u(rng), u(rng)));
        outside += !inside(b, cpu::transform_point(rows[0], rows[1], rows[2], p));
      }
    }
    EXPECT_EQ(outside, 0u) << "interval [" << t0 << ", " << t1 << "]";
  }
  // and not much more: a pure translation's bounds are the two ends' union
  MotionData slide = make_motion(glm::mat4(1), glm::translate(glm::mat4(1), glm::vec3(3, 0, 0)));
  bvh::Bounds3 b = motion_bounds(slide, box, 0, 1);
  EXPECT_NEAR(b.min.x, box.min.x, 1e-4f);
  EXPECT_NEAR(b.max.x, box.max.x + 3, 1e-4f);
  EXPECT_NEAR(b.max.y, box.max.y, 1e-4f);
  // a single time: the box at that time
  bvh::Bounds3 at = motion_bounds(slide, box, 0.5f, 0.5f);
  EXPECT_NEAR(at.min.x, box.min.x + 1.5f, 1e-4f);
  EXPECT_NEAR(at.max.x, box.max.x + 1.5f, 1e-4f);
}

// ---- compile_scene ------------------------------------------------------------------

namespace {

/// A red sphere of radius 0.4 at the origin over a floor, lit, seen from +z;
/// the sphere moves by `velocity`.
Scene sphere_scene(glm::vec3 velocity) {
  Scene s;
  s.materials.push_back({});
  s.materials[0].diffuse = glm::vec3(0.8f, 0.2f, 0.1f);
  Light light;
  light.position = glm::vec3(2, 4, 3);
  light.intensity = glm::vec3(20);
  s.lights.push_back(light);
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = glm::vec3(-4, -0.4f, 4);
  floor.edge_u = glm::vec3(8, 0, 0);
  floor.edge_v = glm::vec3(0, 0, -8);
  floor.material = 0;
  s.shapes.push_back(floor);
  Shape sphere;
  sphere.type = ShapeType::sphere;
  sphere.radius = 0.4f;
  sphere.material = 0;
  sphere.velocity = velocity;
  s.shapes.push_back(sphere);
  s.camera.position = glm::vec3(0, 0.5f, 4);
  s.camera.forward = glm::normalize(glm::vec3(0, -0.5f, -4));
  s.settings.width = 64;
  s.settings.height = 48;
  s.settings.spp = 4;
  return s;
}

const InstanceData* find_sphere(const SceneBuffers& b) {
  for (const InstanceData& inst : b.instances)
    if (b.shapes[inst.index].type == SHAPE_SPHERE) return &inst;
  return nullptr;
}

Image render_cpu(const Scene& s) {
  cpu::CpuRenderer r(compile_scene(s, s.settings), scene_render_config(s), 2);
  r.render_samples(s.settings.spp);
  return r.film().resolve();
}

} // namespace

TEST(MotionScene, OnlyMovingShapesGetAMotion) {
  Scene s = sphere_scene(glm::vec3(1, 0, 0));
  SceneBuffers b = compile_scene(s, s.settings);
  ASSERT_EQ(b.motions.size(), 1u);
  size_t still = 0;
  for (const InstanceData& inst : b.instances) {
    bool sphere = b.shapes[inst.index].type == SHAPE_SPHERE;
    EXPECT_EQ(inst.motion, sphere ? 0u : MOTION_NONE);
    still += inst.motion == MOTION_NONE;
  }
  EXPECT_EQ(still, 1u);

  // a static scene has no motions at all
  SceneBuffers still_scene = compile_scene(sphere_scene(glm::vec3(0)), s.settings);
  EXPECT_TRUE(still_scene.motions.empty());
  for (const InstanceData& inst : still_scene.instances) EXPECT_EQ(inst.motion, MOTION_NONE);
}

TEST(MotionScene, StoredRowsAreTheTransformAtShutterOpen) {
  Scene s = sphere_scene(glm::vec3(2, 0, 0));
  s.settings.shutter_open = 0.25f;
  SceneBuffers b = compile_scene(s, s.settings);
  const InstanceData* sphere = find_sphere(b);
  ASSERT_NE(sphere, nullptr);
  EXPECT_NEAR(sphere->object_to_world[0].w, 0.5f, 1e-6f);
  EXPECT_NEAR(sphere->world_to_object[0].w, -0.5f, 1e-6f);
}

TEST(MotionScene, ARayAtTimeOneHitsTheMovedSphere) {
  Scene s = sphere_scene(glm::vec3(1, 0, 0));
  SceneBuffers b = compile_scene(s, s.settings);
  cpu::TraversalOptions bvh, brute{.use_bvh = false};
  for (const cpu::TraversalOptions& options : {bvh, brute}) {
    cpu::Ray ray{glm::vec3(1, 0, 5), glm::vec3(0, 0, -1), 1.0f};
    cpu::Hit hit;
    ASSERT_TRUE(cpu::intersect_scene(b, options, ray, 1e-4f, 1e9f, 0, false, hit));
    EXPECT_NEAR(hit.t, 4.6f, 1e-5f);
    cpu::SurfaceHit surface = cpu::surface_at(b, false, ray, hit);
    EXPECT_NEAR(surface.normal.z, 1.0f, 1e-5f) << "hit head on at the sphere's new centre";
    // the same ray at time 0 passes the sphere (and the floor below it)
    ray.time = 0;
    EXPECT_FALSE(cpu::intersect_scene(b, options, ray, 1e-4f, 1e9f, 0, false, hit));
    // halfway the sphere is at x = 0.5
    ray.time = 0.5f;
    ray.origin = glm::vec3(0.5f, 0, 5);
    ASSERT_TRUE(cpu::intersect_scene(b, options, ray, 1e-4f, 1e9f, 0, false, hit));
    EXPECT_NEAR(hit.t, 4.6f, 1e-5f);
    // shadow rays see the moved sphere too
    EXPECT_TRUE(cpu::occluded(b, options, {glm::vec3(1, 0, 5), glm::vec3(0, 0, -1), 1.0f}, 1e-4f, 10, 0));
    EXPECT_FALSE(cpu::occluded(b, options, {glm::vec3(1, 0, 5), glm::vec3(0, 0, -1), 0.0f}, 1e-4f, 10, 0));
  }
}

TEST(MotionScene, ClosedShutterRendersTheStillScene) {
  Scene still = sphere_scene(glm::vec3(0));
  Scene moving = sphere_scene(glm::vec3(1, 0, 0));
  moving.settings.shutter_open = moving.settings.shutter_close = 0;
  Image a = render_cpu(still), b = render_cpu(moving);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  float worst = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, glm::length(glm::vec3(a.pixels[i] - b.pixels[i])));
  EXPECT_LT(worst, 1e-4f);
  // motion_blur off renders at shutter open whatever the close
  moving.settings.shutter_close = 1;
  moving.settings.motion_blur = false;
  Image c = render_cpu(moving);
  worst = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, glm::length(glm::vec3(a.pixels[i] - c.pixels[i])));
  EXPECT_LT(worst, 1e-4f);
  // and with the shutter open the sphere smears: the picture differs
  moving.settings.motion_blur = true;
  Image d = render_cpu(moving);
  worst = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    worst = std::max(worst, glm::length(glm::vec3(a.pixels[i] - d.pixels[i])));
  EXPECT_GT(worst, 0.1f);
}

TEST(MotionScene, AMovingSphereCoversAPixelForItsShareOfTheShutter) {
  // an unlit sphere of ambient 1 on black, seen through one pixel at
  // x = -0.2: moving from x = -0.9 to 0.5, it covers that ray while its
  // centre is within 0.5 of it, 1 / 1.4 of the shutter
  Scene s;
  s.materials.push_back({});
  s.materials[0].ambient = glm::vec3(1);
  s.materials[0].diffuse = glm::vec3(0);
  s.materials[0].specular = glm::vec3(0);
  s.background.color = glm::vec3(0);
  Shape sphere;
  sphere.type = ShapeType::sphere;
  sphere.center = glm::vec3(-0.9f, 0, 0);
  sphere.radius = 0.5f;
  sphere.material = 0;
  sphere.velocity = glm::vec3(1.4f, 0, 0);
  s.shapes.push_back(sphere);
  s.camera.position = glm::vec3(-0.2f, 0, 5);
  s.camera.forward = glm::vec3(0, 0, -1);
  s.camera.fov_y_degrees = 1;
  s.settings.width = s.settings.height = 1;
  s.settings.spp = 2048;
  s.settings.aa = AaMode::none;
  Image image = render_cpu(s);
  EXPECT_NEAR(image.pixels[0].x, 1 / 1.4f, 0.03f);
  // a quarter of it: the centre goes from -0.9 to -0.55, covering it for 0.15 / 0.35
  s.settings.shutter_close = 0.25f;
  image = render_cpu(s);
  EXPECT_NEAR(image.pixels[0].x, 0.15f / 0.35f, 0.03f);
}

TEST(MotionScene, AMovingMeshIsEnteredAtTheRaysTime) {
  // a unit square of two triangles in z = 0, turned 90 degrees about y and
  // moved by +2 in x between time 0 and time 1
  Scene s;
  s.materials.push_back({});
  Mesh square;
  square.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back(square);
  Shape shape;
  shape.type = ShapeType::mesh;
  shape.mesh = 0;
  shape.material = 0;
  shape.transform_end = glm::translate(glm::mat4(1), glm::vec3(2, 0, 0)) *
                        glm::rotate(glm::mat4(1), glm::radians(90.0f), glm::vec3(0, 1, 0));
  s.shapes.push_back(shape);
  SceneBuffers b = compile_scene(s, s.settings);
  cpu::TraversalOptions bvh, brute{.use_bvh = false}, bounds{.mesh_bounds = true};
  for (const cpu::TraversalOptions& options : {bvh, brute, bounds}) {
    cpu::Hit hit;
    // time 0: facing +z at the origin
    cpu::Ray ray{glm::vec3(0.2f, 0.1f, 5), glm::vec3(0, 0, -1), 0.0f};
    ASSERT_TRUE(cpu::intersect_scene(b, options, ray, 1e-4f, 1e9f, 0, false, hit));
    EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
    // time 1: edge on to that ray, facing +x at x = 2
    ray.time = 1;
    EXPECT_FALSE(cpu::intersect_scene(b, options, ray, 1e-4f, 1e9f, 0, false, hit));
    cpu::Ray side{glm::vec3(7, 0.1f, 0.2f), glm::vec3(-1, 0, 0), 1.0f};
    ASSERT_TRUE(cpu::intersect_scene(b, options, side, 1e-4f, 1e9f, 0, false, hit));
    EXPECT_NEAR(hit.t, 5.0f, 1e-4f);
    if (!options.mesh_bounds) {
      cpu::SurfaceHit surface = cpu::surface_at(b, false, side, hit);
      EXPECT_NEAR(std::abs(surface.normal.x), 1.0f, 1e-5f) << "the normal turned with the mesh";
    }
  }
}
