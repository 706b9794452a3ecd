// scene_names_test.cpp — the scene model's names (host/scene/scene.cpp): each
// integrator's name reads back as that integrator, and nothing else does.
#include <optional>

#include <gtest/gtest.h>

#include "scene/scene.h"

namespace vkray {
namespace {

// ---- Integrator names ---------------------------------------------------------------

TEST(SceneNames, IntegratorRoundTrip) {
  for (Integrator integrator :
       {Integrator::whitted, Integrator::path, Integrator::normals, Integrator::heatmap,
        Integrator::bounds})
    EXPECT_EQ(integrator_from_name(integrator_name(integrator)), integrator);
  EXPECT_STREQ(integrator_name(Integrator::whitted), "whitted");
  EXPECT_STREQ(integrator_name(Integrator::normals), "normals");
  EXPECT_STREQ(integrator_name(Integrator::heatmap), "heatmap");
  EXPECT_STREQ(integrator_name(Integrator::bounds), "bounds");
  EXPECT_STREQ(integrator_name(Integrator::path), "path");
  EXPECT_EQ(integrator_from_name("photon-mapping"), std::nullopt);
  EXPECT_EQ(integrator_from_name("Whitted"), std::nullopt);
}

} // namespace
} // namespace vkray
