// lua_scene_test.cpp — CS488 Lua scripts (io/lua_scene.h) into the scene
// model: tests/io/lua/every_call.lua uses every gr function and node method,
// and the test checks what each one put where: instances, composed
// transforms in call order, shared meshes, materials, lights, camera.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/error.h"
#include "external_scenes.h"
#include "io/load_scene.h"
#include "io/lua_scene.h"

#ifndef VKRAY_SOURCE_DIR
#error "VKRAY_SOURCE_DIR must name the source tree"
#endif

using namespace vkray;

namespace {

const std::string lua_dir = VKRAY_SOURCE_DIR "/tests/io/lua/";

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1)); }

#define EXPECT_VEC3_NEAR(actual, expected)                                                    \
  do {                                                                                        \
    glm::vec3 a_ = (actual), e_ = (expected);                                                 \
    for (int k_ = 0; k_ < 3; ++k_) EXPECT_NEAR(a_[k_], e_[k_], 1e-5f) << "component " << k_; \
  } while (0)

/// The scene of a script given as text, with mesh paths from tests/io/lua/.
Scene run(const std::string& text) { return parse_lua_scene(text, lua_dir + "inline.lua"); }

const char* render_call = "gr.render(root, 'x.png', 8, 8, {0, 0, 10}, {0, 0, -1}, {0, 1, 0}, 50, "
                          "{0.1, 0.1, 0.1}, {})\n";

} // namespace

TEST(LuaScene, EveryCall) {
  Scene s = load_scene(lua_dir + "every_call.lua");

  // camera, image, output, ambient, background, integrator
  EXPECT_VEC3_NEAR(s.camera.position, glm::vec3(0, 2, 30));
  EXPECT_VEC3_NEAR(s.camera.forward, glm::vec3(0, 0, -1)); // view {0, 0, -2}, normalised
  EXPECT_VEC3_NEAR(s.camera.up, glm::normalize(glm::vec3(0, 1, 0.5f)));
  EXPECT_EQ(s.camera.model, CameraModel::fov);
  EXPECT_FLOAT_EQ(s.camera.fov_y_degrees, 50);
  EXPECT_EQ(s.settings.width, 64u);
  EXPECT_EQ(s.settings.height, 48u);
  EXPECT_EQ(s.output, "every_call.png");
  EXPECT_VEC3_NEAR(s.ambient_light, glm::vec3(0.3f));
  EXPECT_EQ(s.background.type, BackgroundType::gradient);
  EXPECT_EQ(s.settings.integrator, Integrator::whitted);

  // materials: red, blue, and the default the cube needs
  ASSERT_EQ(s.materials.size(), 3u);
  const Material& red = s.materials[0];
  EXPECT_VEC3_NEAR(red.diffuse, glm::vec3(0.8f, 0.1f, 0.1f));
  EXPECT_VEC3_NEAR(red.ambient, red.diffuse); // ambient x kd
  EXPECT_VEC3_NEAR(red.specular, glm::vec3(0.5f));
  EXPECT_FLOAT_EQ(red.shininess, 25);
  EXPECT_VEC3_NEAR(red.reflectivity, glm::vec3(0));
  EXPECT_FLOAT_EQ(s.materials[1].shininess, 0);
  EXPECT_VEC3_NEAR(s.materials[2].diffuse, glm::vec3(0.8f));

  // lights with their falloff
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, LightType::point);
  EXPECT_VEC3_NEAR(s.lights[0].position, glm::vec3(0, 10, 10));
  EXPECT_VEC3_NEAR(s.lights[0].intensity, glm::vec3(0.9f));
  EXPECT_VEC3_NEAR(s.lights[0].attenuation, glm::vec3(1, 0, 0));
  EXPECT_VEC3_NEAR(s.lights[1].intensity, glm::vec3(0.5f, 0.4f, 0.3f));
  EXPECT_VEC3_NEAR(s.lights[1].attenuation, glm::vec3(1, 0.1f, 0.01f));

  // one mesh for two gr.mesh calls of one file, with face normals
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions.size(), 12u);
  EXPECT_EQ(s.meshes[0].triangles.size(), 20u);
  EXPECT_TRUE(s.meshes[0].normals.empty());

  // seven shapes, depth first in add_child order
  ASSERT_EQ(s.shapes.size(), 7u);
  // s: scale 2, then rotate z 90, then translate x 10
  const Shape& sphere = s.shapes[0];
  EXPECT_EQ(sphere.type, ShapeType::sphere);
  EXPECT_FLOAT_EQ(sphere.radius, 1);
  EXPECT_VEC3_NEAR(sphere.center, glm::vec3(0));
  EXPECT_VEC3_NEAR(apply(sphere.transform, {1, 0, 0}), glm::vec3(10, 2, 0));
  EXPECT_VEC3_NEAR(apply(sphere.transform, {0, 1, 0}), glm::vec3(8, 0, 0));
  EXPECT_VEC3_NEAR(apply(sphere.transform, {0, 0, 1}), glm::vec3(10, 0, 2));
  EXPECT_EQ(sphere.material, 0);
  // nh_box: corner and edge length
  const Shape& box = s.shapes[1];
  EXPECT_EQ(box.type, ShapeType::box);
  EXPECT_VEC3_NEAR(box.min, glm::vec3(1, 2, 3));
  EXPECT_VEC3_NEAR(box.max, glm::vec3(5, 6, 7));
  EXPECT_EQ(box.transform, glm::mat4(1.0f));
  EXPECT_EQ(box.material, 1);
  // nh_sphere: centre and radius
  EXPECT_EQ(s.shapes[2].type, ShapeType::sphere);
  EXPECT_VEC3_NEAR(s.shapes[2].center, glm::vec3(0, 5, 0));
  EXPECT_FLOAT_EQ(s.shapes[2].radius, 1.5f);
  // cube: the unit cube, translated, default material
  const Shape& cube = s.shapes[3];
  EXPECT_EQ(cube.type, ShapeType::box);
  EXPECT_VEC3_NEAR(cube.min, glm::vec3(0));
  EXPECT_VEC3_NEAR(cube.max, glm::vec3(1));
  EXPECT_VEC3_NEAR(apply(cube.transform, {0, 0, 0}), glm::vec3(0, -1, 0));
  EXPECT_EQ(cube.material, 2);
  // the arm's mesh, once under 'left', once under the joint 'right' (x at 30 degrees)
  for (int i : {4, 5, 6}) {
    EXPECT_EQ(s.shapes[size_t(i)].type, ShapeType::mesh);
    EXPECT_EQ(s.shapes[size_t(i)].mesh, 0);
  }
  EXPECT_VEC3_NEAR(apply(s.shapes[4].transform, {0, 1, 0}), glm::vec3(-5, 1, 0));
  float c = std::cos(glm::radians(30.0f)), sn = std::sin(glm::radians(30.0f));
  EXPECT_VEC3_NEAR(apply(s.shapes[5].transform, {0, 1, 0}), glm::vec3(5, c, sn));
  EXPECT_VEC3_NEAR(apply(s.shapes[5].transform, {1, 0, 0}), glm::vec3(6, 0, 0));
  EXPECT_EQ(s.shapes[4].material, 1);
  EXPECT_EQ(s.shapes[5].material, 1);
  // ico2: rotate y 90 takes x to -z
  EXPECT_VEC3_NEAR(apply(s.shapes[6].transform, {1, 0, 0}), glm::vec3(0, 0, -1));
  EXPECT_EQ(s.shapes[6].material, 0);
}

TEST(LuaScene, ParentMatricesComposeOutsideChildren) {
  // child: translate x 1; parent: scale 2, then translate y 5 => P * C
  Scene s = run("root = gr.node('root')\n"
                "root:scale(2, 2, 2)\n"
                "root:translate(0, 5, 0)\n"
                "c = gr.cube('c')\n"
                "c:translate(1, 0, 0)\n"
                "root:add_child(c)\n" +
                std::string(render_call));
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_VEC3_NEAR(apply(s.shapes[0].transform, {0, 0, 0}), glm::vec3(2, 5, 0));
  EXPECT_VEC3_NEAR(apply(s.shapes[0].transform, {1, 1, 1}), glm::vec3(4, 7, 2));
}

TEST(LuaScene, InstancesMultiplyAlongPaths) {
  // a leaf under two parents, each under two grandparents: 4 instances
  Scene s = run("leaf = gr.sphere('leaf')\n"
                "a = gr.node('a') a:translate(1, 0, 0) a:add_child(leaf)\n"
                "b = gr.node('b') b:translate(2, 0, 0) b:add_child(leaf)\n"
                "root = gr.node('root')\n"
                "for i = 1, 2 do\n"
                "  g = gr.node('g' .. i) g:translate(0, i * 10, 0)\n"
                "  g:add_child(a) g:add_child(b) root:add_child(g)\n"
                "end\n" +
                std::string(render_call));
  ASSERT_EQ(s.shapes.size(), 4u);
  glm::vec3 expected[] = {{1, 10, 0}, {2, 10, 0}, {1, 20, 0}, {2, 20, 0}};
  for (int i = 0; i < 4; ++i)
    EXPECT_VEC3_NEAR(apply(s.shapes[size_t(i)].transform, {0, 0, 0}), expected[i]);
  ASSERT_EQ(s.materials.size(), 1u) << "one default material for all";
}

TEST(LuaScene, FirstRenderCallIsTheScene) {
  // the tree is taken when gr.render runs; later calls are checked, not rendered
  Scene s = run("root = gr.node('root')\n"
                "root:add_child(gr.sphere('a'))\n"
                "gr.render(root, 'first.png', 8, 8, {0, 0, 10}, {0, 0, -1}, {0, 1, 0}, 50, {0, 0, 0}, {})\n"
                "root:add_child(gr.sphere('b'))\n"
                "gr.render(root, 'second.png', 16, 16, {0, 0, 10}, {0, 0, -1}, {0, 1, 0}, 50, {0, 0, 0}, {})\n");
  EXPECT_EQ(s.output, "first.png");
  EXPECT_EQ(s.settings.width, 8u);
  EXPECT_EQ(s.shapes.size(), 1u);
}

TEST(LuaScene, SandboxAndPrint) {
  // the safe libraries are there, the unsafe ones are not
  Scene s = run("assert(math.sqrt(4) == 2 and string.format('%d', 3) == '3' and table.concat({1, 2}) == '12')\n"
                "assert(io == nil and os == nil and package == nil and debug == nil)\n"
                "assert(type(require) == 'function') -- the sandboxed one (io/lua_modules.h)\n"
                "assert(dofile == nil and loadfile == nil and load == nil)\n"
                "print('printed to stderr')\n"
                "root = gr.node('root')\n" +
                std::string(render_call));
  EXPECT_TRUE(s.shapes.empty());
}

TEST(LuaScene, AxisAnyCaseAndRotationSigns) {
  Scene s = run("root = gr.node('root')\n"
                "for _, axis in ipairs({'x', 'Y', 'z'}) do\n"
                "  c = gr.cube(axis) c:rotate(axis, 90) root:add_child(c)\n"
                "end\n" +
                std::string(render_call));
  ASSERT_EQ(s.shapes.size(), 3u);
  // right-handed: x takes y to z, y takes z to x, z takes x to y
  EXPECT_VEC3_NEAR(apply(s.shapes[0].transform, {0, 1, 0}), glm::vec3(0, 0, 1));
  EXPECT_VEC3_NEAR(apply(s.shapes[1].transform, {0, 0, 1}), glm::vec3(1, 0, 0));
  EXPECT_VEC3_NEAR(apply(s.shapes[2].transform, {1, 0, 0}), glm::vec3(0, 1, 0));
}

TEST(LuaScene, Cs488SampleSceneLoads) {
  // the shipped cow scene: three instances of one cow mesh, four meshes in all
  VKRAY_REQUIRE_SCENE_FILES("scenes/lua/cows.lua");
  Scene s = load_scene(VKRAY_SOURCE_DIR "/scenes/lua/cows.lua");
  EXPECT_EQ(s.meshes.size(), 3u); // plane, cow, buckyball
  std::size_t cows = 0;
  for (const Shape& shape : s.shapes) cows += shape.type == ShapeType::mesh && shape.mesh == 1;
  EXPECT_EQ(cows, 3u);
  EXPECT_EQ(s.output, "cows.png");
}

TEST(LuaScene, InlineMeshOfTheOlderCourseForm) {
  // gr.mesh(name, vertices, faces): 0-based polygons, fanned into triangles
  Scene s = run("root = gr.mesh('quad', {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}},\n"
                "                {{3, 2, 1, 0}})\n" +
                std::string(render_call));
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions.size(), 4u);
  ASSERT_EQ(s.meshes[0].triangles.size(), 2u);
  EXPECT_EQ(s.meshes[0].triangles[0], glm::uvec3(3, 2, 1));
  EXPECT_EQ(s.meshes[0].triangles[1], glm::uvec3(3, 1, 0));
  EXPECT_TRUE(s.meshes[0].normals.empty());
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].type, ShapeType::mesh);
}
