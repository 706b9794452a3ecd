// whitted_course_glass_test.cpp — the glass of the CENG795 homework-1 scenes
// (2019 form: an untyped material with <Transparency> and <RefractionIndex>)
// as the importer reads it, on lavapipe and on the CPU reference, against an
// independent single-ray reference in double precision. The rules:
//  - a Fresnel dielectric (the exact equations for unpolarized light) at
//    entry and at exit, total internal reflection included;
//  - <Transparency> T is what a unit length of glass transmits: T^d;
//  - every hit is shaded, those of rays leaving the glass too (the course's
//    ray tracer shades every hit; RenderSettings::shade_exits, which the
//    importer sets): ambient here. Without it (vkray's own rule for points
//    inside a medium) the exits are unshaded; both are held to the reference.
// The scene: a slab of thickness d, tilted by θ about y, before a camera
// whose single pixel's ray runs along its gaze, a constant background B, an
// ambient light Ia and glass of ambient ka. All rays that leave the slab
// miss, and every path stays inside one plane, so the ray tree is a
// recursion of two functions (see slab_radiance) truncated where the
// course's MaxRecursionDepth N stops it (N + 1 rays a path).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "io/xml_scene.h"

using namespace vkray;

namespace {

constexpr double background = 100, ambient_light = 50, ka = 0.1, transparency = 0.8, ior = 1.5;
constexpr double thickness = 2, epsilon = 1e-3; // ShadowRayEpsilon
constexpr int max_recursion = 6;

/// The exact Fresnel reflectance of unpolarized light at cosine cos_i, eta = n_t / n_i.
double fresnel(double cos_i, double eta) {
  double sin_t2 = (1 - cos_i * cos_i) / (eta * eta);
  if (sin_t2 >= 1) return 1;
  double cos_t = std::sqrt(1 - sin_t2);
  double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return (rs * rs + rp * rp) / 2;
}

/// The camera ray's radiance through the slab tilted by `degrees`: ray k (1
/// the camera's) at the entry face gets A = ka Ia, and below the depth cap
/// F B (its reflection escapes) + (1 - F) inside(k + 1); a ray inside reaches
/// the far face attenuated by a = T^(d / cos θt) and gets, below the cap,
/// a (A' + (1 - F) B + F inside(k + 1)), A' = A when exits are shaded (and
/// a A' alone at the cap). F is the same at both faces (cos θi
/// outside, cos θt inside). Each ray inside starts ε along the normal from the
/// point it leaves (ShadowRayEpsilon), and Beer's law runs from that point to
/// its hit: |ε m + s t| with s = (d - ε) / cos θt, m the inward normal.
double slab_radiance(double degrees, bool shade_exits) {
  const double cos_i = std::cos(degrees * M_PI / 180);
  const double f = fresnel(cos_i, ior);
  const double sin_t = std::sqrt(1 - cos_i * cos_i) / ior, cos_t = std::sqrt(1 - sin_t * sin_t);
  const double s = (thickness - epsilon) / cos_t;
  const double length = std::sqrt(epsilon * epsilon + s * s + 2 * epsilon * s * cos_t);
  const double a = std::pow(transparency, length);
  const double shade = ka * ambient_light; // the entry hit's ambient
  const int rays = max_recursion + 1;
  // inside(k) from the deepest ray up
  const double exit_shade = shade_exits ? shade : 0;
  double inside = a * exit_shade; // k = rays: no children
  for (int k = rays - 1; k >= 2; --k) inside = a * (exit_shade + (1 - f) * background + f * inside);
  return shade + f * background + (1 - f) * inside;
}

std::string glass_xml(double degrees) {
  const double h = thickness / 2;
  std::string z0 = std::to_string(-h), z1 = std::to_string(h);
  std::string v;
  for (const char* z : {"-", "+"})
    for (const char* corner : {"-50 -50 ", "50 -50 ", "50 50 ", "-50 50 "})
      v += std::string(corner) + (z[0] == '-' ? z0 : z1) + "\n";
  // a closed box: the faces wound outward (vertices 1-4 at -h, 5-8 at +h)
  const char* faces = "1 3 2 1 4 3  5 6 7 5 7 8  1 2 6 1 6 5  2 3 7 2 7 6  3 4 8 3 8 7  4 1 5 4 5 8";
  return "<Scene>\n<MaxRecursionDepth>" + std::to_string(max_recursion) +
         "</MaxRecursionDepth>\n<ShadowRayEpsilon>0.001</ShadowRayEpsilon>\n"
         "<BackgroundColor>100 100 100</BackgroundColor>\n"
         "<Cameras><Camera id=\"1\"><Position>0 0 0</Position><Gaze>0 0 -1</Gaze><Up>0 1 0</Up>"
         "<NearPlane>-0.01 0.01 -0.01 0.01</NearPlane><NearDistance>1</NearDistance>"
         "<ImageResolution>1 1</ImageResolution><ImageName>glass.png</ImageName></Camera></Cameras>\n"
         "<Lights><AmbientLight>50 50 50</AmbientLight></Lights>\n"
         "<Materials><Material id=\"1\"><AmbientReflectance>0.1 0.1 0.1</AmbientReflectance>"
         "<DiffuseReflectance>0 0 0</DiffuseReflectance><SpecularReflectance>0 0 0</SpecularReflectance>"
         "<Transparency>0.8 0.8 0.8</Transparency><RefractionIndex>1.5</RefractionIndex></Material>"
         "</Materials>\n<Transformations><Rotation id=\"1\">" + std::to_string(degrees) +
         " 0 1 0</Rotation><Translation id=\"1\">0 0 -5</Translation></Transformations>\n"
         "<VertexData>" + v + "</VertexData>\n"
         "<Objects><Mesh id=\"1\"><Material>1</Material><Transformations>r1 t1</Transformations>"
         "<Faces>" + faces + "</Faces></Mesh></Objects>\n</Scene>\n";
}

double render_pixel(const Scene& scene, const std::string& device) {
  Image image = test::render_scene(scene, test::config_for(scene, Integrator::whitted), device, 1).image();
  return image.at(0, 0).x;
}

class CourseGlass : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(CourseGlass, SlabMatchesTheDoublePrecisionRayTree) {
  for (double degrees : {0.0, 30.0, 60.0}) {
    SCOPED_TRACE(degrees);
    XmlSceneImport r = parse_xml_scene(glass_xml(degrees), "glass.xml", ".");
    for (const std::string& w : r.warnings) ADD_FAILURE() << "unexpected warning: " << w;
    Scene scene = std::move(r.scene);
    ASSERT_EQ(scene.materials.size(), 1u);
    ASSERT_EQ(scene.materials[0].type, MaterialType::dielectric);
    ASSERT_TRUE(scene.settings.shade_exits) << "the course shades every hit";
    for (bool exits : {true, false}) {
      scene.settings.shade_exits = exits;
      const double expected = slab_radiance(degrees, exits), got = render_pixel(scene, GetParam());
      std::printf("glass slab at %2.0f degrees, exits %s: %.5f, reference %.5f (%+.4f%%)\n", degrees,
                  exits ? "shaded  " : "unshaded", got, expected, 100 * (got / expected - 1));
      EXPECT_NEAR(got, expected, 2e-6 * background) << (exits ? "exits shaded" : "exits unshaded");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Devices, CourseGlass, ::testing::Values("lavapipe", "cpu"));
