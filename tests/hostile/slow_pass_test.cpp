// slow_pass_test.cpp — issue 16's last case: Ctrl-C within about a second
// even when one sample per pixel takes far longer. 50,000 spheres at one
// place (a CS488 script of gr.nh_sphere in a loop) make a blob where each
// ray meets them all, filling the middle of the view: one spp of 256 x 256
// takes about a minute on lavapipe with two cores (a few times less on
// sixteen), where a pixel beside the blob costs nothing (200,000 spheres
// and the blob a third as large took 71-85 s to stop before). The pass is
// cut into pieces of about a third of a second (app/pass_pieces.h); a stop
// waits for the piece in flight, then writes the pixels reached, each the
// mean of its own samples, the others black.
#include <cmath>
#include <cstdio>

#include "core/image_io.h"
#include "hostile/hostile_fixture.h"
#include "jobs/jobs_fixture.h"

namespace vkray::hostile {
namespace {

using SlowPass = Hostile;

/// A 256 x 256 script of `spheres` unit spheres at the origin, lit, on a
/// grey background (every pixel that got a sample is not black).
std::string blob_script(int spheres) {
  return "root = gr.node('root')\n"
         "m = gr.material({0.7, 0.7, 0.7}, {0.2, 0.2, 0.2}, 10)\n"
         "for i = 1, " + std::to_string(spheres) + " do\n"
         "  local s = gr.nh_sphere('s' .. i, {0, 0, 0}, 1)\n"
         "  s:set_material(m)\n"
         "  root:add_child(s)\n"
         "end\n"
         "gr.render(root, 'blob.png', 256, 256, {0, 0, 3}, {0, 0, -1}, {0, 1, 0}, 50, {0.1, 0.1, 0.1},\n"
         "          {gr.light({0, 5, 5}, {1, 1, 1}, {1, 0, 0})})\n";
}

const std::vector<std::string> blob_render = {"render", "blob.lua", "--device", "lavapipe", "--spp", "64",
                                              "--log-level", "info", "-o", "blob.exr", "--json"};

/// What the written EXR holds: its size, and how many pixels are not black
/// (those that got a sample; the others have none and are black).
struct Written {
  uint32_t width = 0, height = 0;
  uint64_t lit = 0;
  bool finite = true;
};

Written read_written(const fs::path& path) {
  const Image image = read_image(path);
  Written w{image.width, image.height};
  for (const glm::vec4& p : image.pixels) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) w.finite = false;
    if (p.x > 0 || p.y > 0 || p.z > 0) ++w.lit;
  }
  return w;
}

/// The checks both stops share: the summary says a stop came mid-pass, and
/// the EXR holds exactly the pixels it says were reached.
void expect_the_pixels_reached(const fs::path& dir, const nlohmann::json& summary) {
  EXPECT_EQ(summary.at("spp"), 0) << "the first pass is far longer than the test waits";
  const uint64_t partial = summary.at("partial_pixels");
  EXPECT_GT(partial, 0u);
  EXPECT_LT(partial, 256u * 256u);
  EXPECT_EQ(jobs::header_attribute(dir / "blob.exr", "vkray:partial_pixels"), std::to_string(partial));
  EXPECT_EQ(jobs::header_attribute(dir / "blob.exr", "vkray:interrupted"), "1");
  const Written w = read_written(dir / "blob.exr");
  EXPECT_EQ(w.width, 256u);
  EXPECT_EQ(w.height, 256u);
  EXPECT_TRUE(w.finite);
  EXPECT_EQ(w.lit, partial) << "a pixel with a sample is lit, one without is black";
  const double seconds = summary.at("render_seconds");
  std::printf("%llu of 65536 pixels in %.2f s (%u pieces, the longest %.2f s): a pass of about %.0f s\n",
              static_cast<unsigned long long>(partial), seconds, summary.at("pieces").get<uint32_t>(),
              summary.at("longest_piece_seconds").get<double>(), seconds * 65536.0 / double(partial));
}

TEST_F(SlowPass, SigintStopsAPassOfManySecondsWithinASecondAndWritesThePixelsReached) {
  write_file(dir / "blob.lua", blob_script(50000));
  const jobs::SignalledRun run = jobs::run_and_signal(blob_render, dir, {SIGINT}, 2.0, 60);
  ASSERT_TRUE(run.sent) << run.outcome.describe();
  EXPECT_EQ(run.outcome.status, 130) << run.outcome.describe();
  EXPECT_EQ(run.outcome.signal, 0);
  EXPECT_NE(run.outcome.err.find("vkray: interrupted after 0 of 64 spp (and "), std::string::npos)
      << run.outcome.err;
  EXPECT_LT(run.stop_seconds, 2.0) << run.outcome.err;
  std::printf("stopped %.2f s after SIGINT\n", run.stop_seconds);
  expect_the_pixels_reached(dir, nlohmann::json::parse(run.outcome.out));
}

TEST_F(SlowPass, ATimeLimitStopsAPassOfManySecondsWithinASecondOfIt) {
  write_file(dir / "blob.lua", blob_script(50000));
  std::vector<std::string> args = blob_render;
  args.insert(args.end(), {"--time-limit", "2"});
  Limits limits;
  limits.address_space = 0; // lavapipe maps much more than it uses
  limits.timeout_s = 60;
  const Outcome run = vkray(args, limits);
  EXPECT_EQ(run.status, 0) << run.describe();
  EXPECT_EQ(run.signal, 0);
  EXPECT_NE(run.err.find("vkray: time limit reached after 0 of 64 spp (and "), std::string::npos) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(run.out);
  EXPECT_TRUE(summary.at("time_limit_reached").get<bool>());
  // the loop ends within a piece of the limit (the whole run adds the
  // script, the BVH and the kernel's set-up before it and the write after)
  EXPECT_LT(summary.at("render_seconds").get<double>(), 2.0 + 1.0) << run.err;
  expect_the_pixels_reached(dir, summary);
}

} // namespace
} // namespace vkray::hostile
