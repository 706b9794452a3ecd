// xml_course_lighting_test.cpp — course-style CENG795 scenes of the lighting
// homeworks written here (object lights, area lights, path tracing), each
// rendered by the CPU reference from the XML as the course writes it and held
// to a reference computed independently in double precision:
//  - a closed furnace (a LightMesh box seen from inside, albedo ρ, radiance
//    Le): the path tracer's radiance is Le (1 + ρ + ... + ρ^K), K the
//    bounces the depth rule allows; exact per sample without NEE;
//  - a LightSphere and an AreaLight over a diffuse plane: the irradiance of a
//    uniform sphere, (R/d)² π L cos θ, and of a uniform polygon, Lambert's
//    formula (Arvo 1995, "Applications of Irradiance Tensors", eq. 1:
//    E = L/2 Σ Θ_i n·Γ_i), averaged over each pixel; Lo = kd/π E under the
//    path tracer and kd E under the course's ray tracer (whose diffuse
//    term is kd I cos θ / d², with no 1/π), which samples the LightSphere
//    and LightMesh as area lights.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "app/make_renderer.h"
#include "io/xml_scene.h"
#include "render/render_config.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

using dvec3 = glm::dvec3;

Scene parse(const std::string& text) {
  XmlSceneImport r = parse_xml_scene(text, "course.xml", ".");
  for (const std::string& w : r.warnings) ADD_FAILURE() << "unexpected warning: " << w;
  return std::move(r.scene);
}

/// The scene's own render on the CPU reference: the film's mean radiance per pixel.
Image render_cpu(const Scene& scene) {
  RenderConfig config = scene_render_config(scene);
  SceneBuffers buffers = compile_scene(scene, config);
  auto cpu = app::make_renderer(buffers, config, {"cpu", false, false});
  cpu->render_samples(config.settings.spp);
  return cpu->film().resolve();
}

double mean_red(const Image& image) {
  double sum = 0;
  for (const glm::vec4& p : image.pixels) sum += p.x;
  return sum / double(image.pixels.size());
}

// ---- The furnace: path-tracing depth ------------------------------------------------

/// A LightMesh cube [-1, 1]³ whose 12 triangles face inward, albedo `rho`,
/// radiance 1, seen from its centre; `renderer` goes into the camera.
std::string furnace_xml(double rho, int depth, const std::string& renderer, int spp) {
  std::string vertices, faces;
  int count = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      // the face at coordinate `side` along `axis`, its corners in the other two
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      dvec3 corner[4];
      const int uv[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = side;
        corner[k][a] = uv[k][0];
        corner[k][b] = uv[k][1];
      }
      // inward: the normal points to -side along axis
      const dvec3 n = glm::cross(corner[1] - corner[0], corner[2] - corner[0]);
      const bool flip = n[axis] * side > 0;
      for (const dvec3& c : corner)
        vertices += std::to_string(int(c.x)) + " " + std::to_string(int(c.y)) + " " +
                    std::to_string(int(c.z)) + "\n";
      auto index = [&](int k) { return std::to_string(count + k + 1); };
      faces += flip ? index(0) + " " + index(2) + " " + index(1) + " " + index(0) + " " + index(3) + " " +
                          index(2) + "\n"
                    : index(0) + " " + index(1) + " " + index(2) + " " + index(0) + " " + index(2) + " " +
                          index(3) + "\n";
      count += 4;
    }
  const std::string r = std::to_string(rho);
  return "<Scene>\n<MaxRecursionDepth>" + std::to_string(depth) +
         "</MaxRecursionDepth>\n<BackgroundColor>0 0 0</BackgroundColor>\n"
         "<Cameras><Camera id=\"1\"><Position>0 0 0</Position><Gaze>0.3 0.2 -1</Gaze><Up>0 1 0</Up>"
         "<NearPlane>-0.8 0.8 -0.8 0.8</NearPlane><NearDistance>1</NearDistance>"
         "<ImageResolution>12 12</ImageResolution><NumSamples>" +
         std::to_string(spp) + "</NumSamples><ImageName>furnace.exr</ImageName>" + renderer +
         "</Camera></Cameras>\n"
         "<Materials><Material id=\"1\"><DiffuseReflectance>" + r + " " + r + " " + r +
         "</DiffuseReflectance></Material></Materials>\n"
         "<VertexData>" + vertices + "</VertexData>\n"
         "<Objects><LightMesh id=\"1\"><Material>1</Material><Radiance>1 1 1</Radiance><Faces>" + faces +
         "</Faces></LightMesh></Objects>\n</Scene>\n";
}

/// Le (1 + ρ + ... + ρ^bounces), in double precision.
double furnace_radiance(double rho, int bounces) {
  double sum = 0, term = 1;
  for (int k = 0; k <= bounces; ++k, term *= rho) sum += term;
  return sum;
}

TEST(XmlCourseLighting, FurnaceWithoutNeeTakesMaxRecursionDepthBounces) {
  for (int depth : {0, 1, 3}) {
    Scene scene = parse(furnace_xml(0.5, depth, "<Renderer>PathTracing</Renderer>", 1));
    ASSERT_EQ(scene.settings.max_depth, uint32_t(depth + 1));
    Image image = render_cpu(scene);
    const double expected = furnace_radiance(0.5, depth); // every path: N bounces after the camera hit
    for (const glm::vec4& p : image.pixels) ASSERT_NEAR(p.x, expected, 1e-4 * expected) << "depth " << depth;
    std::printf("furnace, MaxRecursionDepth %d, no NEE: %.6f (exact %.6f)\n", depth, mean_red(image), expected);
  }
}

TEST(XmlCourseLighting, FurnaceWithNeeReachesTheLightFromTheLastVertex) {
  const int depth = 3;
  Scene scene = parse(furnace_xml(0.5, depth,
                                  "<Renderer>PathTracing</Renderer><RendererParams>NextEventEstimation "
                                  "ImportanceSampling</RendererParams>",
                                  256));
  ASSERT_EQ(scene.settings.max_depth, 5u);
  Image image = render_cpu(scene);
  const double expected = furnace_radiance(0.5, depth + 1), mean = mean_red(image);
  std::printf("furnace, MaxRecursionDepth 3, NEE: mean %.6f (exact %.6f, %+.3f%%; one bounce fewer: %.6f)\n",
              mean, expected, 100 * (mean / expected - 1), furnace_radiance(0.5, depth));
  EXPECT_NEAR(mean, expected, 1e-3 * expected);
}

// ---- A diffuse plane under a light object or an area light ------------------------

/// The lookAt camera of the plane scenes, its pixel rays in double precision.
struct PlaneCamera {
  dvec3 position{0, 1.5, 3}, target{0, 0, 0}, up{0, 1, 0};
  double fov_y = 30;
  int width = 16, height = 12;

  /// The point of y = 0 under film point (x, y) in pixels, y down.
  dvec3 plane_point(double x, double y) const {
    const dvec3 f = glm::normalize(target - position);
    const dvec3 r = glm::normalize(glm::cross(f, up));
    const dvec3 u = glm::cross(r, f);
    const double t = std::tan(fov_y * M_PI / 360), a = double(width) / height;
    const dvec3 d = f + (2 * x / width - 1) * t * a * r + (1 - 2 * y / height) * t * u;
    return position - (position.y / d.y) * d;
  }
};

/// Vertices 1-4: the plane; 5: the light sphere's centre; 6-9: the light square (facing down).
const char* plane_objects =
    "<VertexData>-5 0 5 5 0 5 5 0 -5 -5 0 -5 0 2 0 -0.5 2 -0.5 0.5 2 -0.5 0.5 2 0.5 -0.5 2 0.5</VertexData>\n"
    "<Objects><Mesh id=\"1\"><Material>1</Material><Faces>1 2 3 1 3 4</Faces></Mesh>\n";

std::string plane_xml(const std::string& renderer, const std::string& lights, const std::string& objects) {
  PlaneCamera c;
  return std::string("<Scene>\n<MaxRecursionDepth>0</MaxRecursionDepth>\n") +
         "<Cameras><Camera id=\"1\" type=\"lookAt\"><Position>0 1.5 3</Position><GazePoint>0 0 0</GazePoint>"
         "<Up>0 1 0</Up><FovY>30</FovY><NearDistance>1</NearDistance><ImageResolution>" +
         std::to_string(c.width) + " " + std::to_string(c.height) +
         "</ImageResolution><NumSamples>1024</NumSamples><ImageName>plane.exr</ImageName>" + renderer +
         "</Camera></Cameras>\n<Lights>" + lights + "</Lights>\n"
         "<Materials><Material id=\"1\"><DiffuseReflectance>0.5 0.5 0.5</DiffuseReflectance></Material>"
         "<Material id=\"2\"><DiffuseReflectance>0 0 0</DiffuseReflectance></Material></Materials>\n" +
         plane_objects + objects + "</Objects>\n</Scene>\n";
}

/// The mean over the image of `radiance(point)`, each pixel averaged over an 8 × 8 grid.
template <typename F> double image_mean(F radiance) {
  PlaneCamera c;
  double sum = 0;
  const int n = 8;
  for (int j = 0; j < c.height; ++j)
    for (int i = 0; i < c.width; ++i)
      for (int sj = 0; sj < n; ++sj)
        for (int si = 0; si < n; ++si)
          sum += radiance(c.plane_point(i + (si + 0.5) / n, j + (sj + 0.5) / n));
  return sum / (double(c.width) * c.height * n * n);
}

/// The irradiance at `p` (normal +y) from a uniform sphere of radiance L
/// (wholly above the horizon): π L (R/d)² cos θ.
double sphere_irradiance(dvec3 p, dvec3 centre, double radius, double radiance) {
  const dvec3 to = centre - p;
  const double d = glm::length(to);
  return M_PI * radiance * (radius * radius) / (d * d) * (to.y / d);
}

/// Lambert's formula for a uniform polygon of radiance L seen from `p`,
/// normal +y: E = L/2 |Σ Θ_i (n · Γ_i)| (Arvo 1995, eq. 1).
double polygon_irradiance(dvec3 p, const std::vector<dvec3>& polygon, double radiance) {
  double sum = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const dvec3 a = glm::normalize(polygon[i] - p), b = glm::normalize(polygon[(i + 1) % polygon.size()] - p);
    const double theta = std::acos(glm::clamp(glm::dot(a, b), -1.0, 1.0));
    sum += theta * glm::normalize(glm::cross(a, b)).y;
  }
  return radiance / 2 * std::fabs(sum);
}

const std::vector<dvec3> square_light = {{-0.5, 2, -0.5}, {0.5, 2, -0.5}, {0.5, 2, 0.5}, {-0.5, 2, 0.5}};

void expect_mean(const std::string& what, const Image& image, double expected, double tolerance) {
  const double mean = mean_red(image);
  std::printf("%s: mean %.6f, closed form %.6f (%+.3f%%)\n", what.c_str(), mean, expected,
              100 * (mean / expected - 1));
  EXPECT_NEAR(mean, expected, tolerance * expected) << what;
}

const std::string path_nee = "<Renderer>PathTracing</Renderer><RendererParams>NextEventEstimation "
                             "ImportanceSampling</RendererParams>";

TEST(XmlCourseLighting, LightSphereOverAPlaneUnderThePathTracer) {
  Scene scene = parse(plane_xml(path_nee, "",
                                "<LightSphere id=\"2\"><Material>2</Material><Center>5</Center>"
                                "<Radius>0.5</Radius><Radiance>10 10 10</Radiance></LightSphere>\n"));
  ASSERT_EQ(scene.settings.integrator, Integrator::path);
  const double expected =
      image_mean([](dvec3 p) { return 0.5 / M_PI * sphere_irradiance(p, {0, 2, 0}, 0.5, 10); });
  expect_mean("LightSphere, path tracer", render_cpu(scene), expected, 1e-3);
}

TEST(XmlCourseLighting, LightMeshOverAPlaneUnderThePathTracer) {
  // the square's triangles wound to face down (-y), toward the plane
  Scene scene = parse(plane_xml(path_nee, "",
                                "<LightMesh id=\"2\"><Material>2</Material><Radiance>10 10 10</Radiance>"
                                "<Faces>6 7 8 6 8 9</Faces></LightMesh>\n"));
  const double expected =
      image_mean([](dvec3 p) { return 0.5 / M_PI * polygon_irradiance(p, square_light, 10); });
  expect_mean("LightMesh, path tracer", render_cpu(scene), expected, 1e-3);
}

const std::string area_light = "<AreaLight id=\"1\"><Position>0 2 0</Position><Normal>0 -1 0</Normal>"
                               "<Size>1</Size><Radiance>10 10 10</Radiance></AreaLight>";

TEST(XmlCourseLighting, AreaLightOverAPlaneUnderThePathTracer) {
  Scene scene = parse(plane_xml(path_nee, area_light, ""));
  const double expected =
      image_mean([](dvec3 p) { return 0.5 / M_PI * polygon_irradiance(p, square_light, 10); });
  expect_mean("AreaLight, path tracer", render_cpu(scene), expected, 1e-3);
}

TEST(XmlCourseLighting, AreaLightOverAPlaneUnderTheRayTracer) {
  Scene scene = parse(plane_xml("", area_light, ""));
  ASSERT_EQ(scene.settings.integrator, Integrator::whitted);
  const double expected = image_mean([](dvec3 p) { return 0.5 * polygon_irradiance(p, square_light, 10); });
  expect_mean("AreaLight, ray tracer", render_cpu(scene), expected, 1e-3);
}

} // namespace

// ---- Light objects under the ray tracer ---------------------------------------------
// The course's ray tracer lights with its LightSphere and LightMesh objects
// as with area lights (shaders/lib/whitted_emitters.glsl): kd E, no 1/π.

TEST(XmlCourseLighting, LightSphereOverAPlaneUnderTheRayTracer) {
  Scene scene = parse(plane_xml("", "",
                                "<LightSphere id=\"2\"><Material>2</Material><Center>5</Center>"
                                "<Radius>0.5</Radius><Radiance>10 10 10</Radiance></LightSphere>\n"));
  ASSERT_EQ(scene.settings.integrator, Integrator::whitted);
  const Image image = render_cpu(scene);
  for (const glm::vec4& p : image.pixels) ASSERT_GT(p.x, 0.05f) << "every pixel of the plane is lit (the dimmest, far corner: 0.077)";
  const double expected = image_mean([](dvec3 p) { return 0.5 * sphere_irradiance(p, {0, 2, 0}, 0.5, 10); });
  expect_mean("LightSphere, ray tracer", image, expected, 1e-3);
}

TEST(XmlCourseLighting, LightMeshOverAPlaneUnderTheRayTracer) {
  Scene scene = parse(plane_xml("", "",
                                "<LightMesh id=\"2\"><Material>2</Material><Radiance>10 10 10</Radiance>"
                                "<Faces>6 7 8 6 8 9</Faces></LightMesh>\n"));
  ASSERT_EQ(scene.settings.integrator, Integrator::whitted);
  const double expected = image_mean([](dvec3 p) { return 0.5 * polygon_irradiance(p, square_light, 10); });
  expect_mean("LightMesh, ray tracer", render_cpu(scene), expected, 1e-3);
}
