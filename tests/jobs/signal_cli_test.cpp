// signal_cli_test.cpp — SIGINT and SIGTERM finish the batch in flight, write
// the image reached and exit 130 / 143; a second SIGINT exits at once without
// writing. The signals go to a child vkray once its render loop runs.
#include "jobs/jobs_fixture.h"

#include <nlohmann/json.hpp>

namespace vkray::jobs {
namespace {

// far more samples than the test waits for; the info lines say when the loop starts
const std::vector<std::string> long_render = {"--log-level", "info", "-o", "out.exr", "--film", "out.film.exr",
                                              "--json"};

class Signals : public JobsDeviceTest {
protected:
  std::vector<std::string> args() const { return box_args(GetParam(), 64, 100000) + long_render; }
};

TEST_P(Signals, SigintWritesTheImageReachedAndExits130) {
  SignalledRun run = run_and_signal(args(), dir, {SIGINT}, 0.5);
  ASSERT_TRUE(run.sent) << run.outcome.describe();
  EXPECT_EQ(run.outcome.status, 130) << run.outcome.describe();
  const nlohmann::json summary = nlohmann::json::parse(run.outcome.out);
  EXPECT_EQ(summary.at("signal"), SIGINT);
  const uint32_t reached = summary.at("spp");
  EXPECT_GT(reached, 0u);
  EXPECT_EQ(header_attribute(dir / "out.exr", "vkray:spp"), std::to_string(reached));
  EXPECT_EQ(header_attribute(dir / "out.exr", "vkray:interrupted"), "1");
  EXPECT_EQ(read_film_part(dir / "out.film.exr").sample_count, reached);
  EXPECT_NE(run.outcome.err.find("vkray: interrupted after " + std::to_string(reached) + " of 100000 spp"),
            std::string::npos) << run.outcome.err;
}

TEST_P(Signals, SigtermWritesTheImageReachedAndExits143) {
  SignalledRun run = run_and_signal(args(), dir, {SIGTERM}, 0.5);
  ASSERT_TRUE(run.sent) << run.outcome.describe();
  EXPECT_EQ(run.outcome.status, 143) << run.outcome.describe();
  EXPECT_TRUE(fs::exists(dir / "out.exr"));
  EXPECT_GT(std::stoul(header_attribute(dir / "out.exr", "vkray:spp")), 0u);
}

TEST_P(Signals, ASecondSigintExitsAtOnceWritingNothing) {
  SignalledRun run = run_and_signal(args(), dir, {SIGINT, SIGINT}, 0.5);
  ASSERT_TRUE(run.sent) << run.outcome.describe();
  EXPECT_EQ(run.outcome.status, 130) << run.outcome.describe();
  EXPECT_EQ(run.outcome.out, "");
  EXPECT_FALSE(fs::exists(dir / "out.exr"));
  EXPECT_FALSE(fs::exists(dir / "out.film.exr"));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
        << "a temporary file is left: " << entry.path();
}

// 768 x 768 at two spp of the path tracer: its first pass runs in
// pieces (app/pass_pieces.h), and a signal stops between two; the film file keeps
// the last whole spp, and resumed it gives the uninterrupted render
class SignalsMidPass : public JobsTest {};

TEST_F(SignalsMidPass, AStopBetweenPiecesWritesAFilmOfWholeSppThatResumesExactly) {
  const std::vector<std::string> render = box_args("cpu", 768, 2);
  SignalledRun run = run_and_signal(render + std::vector<std::string>{"--log-level", "info", "-o", "out.exr",
                                                                      "--film", "out.film.exr", "--json"},
                                    dir, {SIGINT}, 0.2);
  ASSERT_TRUE(run.sent) << run.outcome.describe();
  ASSERT_EQ(run.outcome.status, 130) << run.outcome.describe();
  const nlohmann::json summary = nlohmann::json::parse(run.outcome.out);
  const FilmPart film = read_film_part(dir / "out.film.exr");
  EXPECT_EQ(film.sample_count, summary.at("spp").get<uint32_t>());
  for (const glm::vec4& s : film.film.sums) ASSERT_EQ(s.w, float(film.sample_count)) << "a film of whole spp";
  Outcome resumed = vkray(render + std::vector<std::string>{"--resume", "out.film.exr", "-o", "r.exr", "--film", "r.film.exr"});
  ASSERT_EQ(resumed.status, 0) << resumed.describe();
  Outcome whole = vkray(render + std::vector<std::string>{"-o", "w.exr", "--film", "w.film.exr"});
  ASSERT_EQ(whole.status, 0) << whole.describe();
  EXPECT_TRUE(same_bits(read_film_part(dir / "r.film.exr").film, read_film_part(dir / "w.film.exr").film));
  std::printf("stopped after %u spp and %llu pixels of the next\n", film.sample_count,
              static_cast<unsigned long long>(summary.at("partial_pixels").get<uint64_t>()));
}

// issue 16's case: a 2000 x 2000 path render took 8 s to stop, its batches
// counted in samples; now a pass of that size runs in pieces sized by
// time (about a third of a second each), so a stop lands within about a
// second: the bound here (3 s from the signal to the exit, the image written
// in between) leaves room for a loaded machine
TEST_P(Signals, ALargePathRenderStopsWithinSeconds) {
  SignalledRun run = run_and_signal(box_args(GetParam(), 2000, 1000) +
                                        std::vector<std::string>{"--integrator", "path", "--log-level",
                                                                 "info", "-o", "big.exr", "--json"},
                                    dir, {SIGINT}, 1.0);
  ASSERT_TRUE(run.sent) << run.outcome.describe();
  EXPECT_EQ(run.outcome.status, 130) << run.outcome.describe();
  EXPECT_TRUE(fs::exists(dir / "big.exr"));
  EXPECT_LT(run.stop_seconds, 3.0) << run.outcome.err;
  std::printf("%s: stopped %.2f s after SIGINT\n", GetParam().c_str(), run.stop_seconds);
}

INSTANTIATE_TEST_SUITE_P(Devices, Signals, ::testing::Values("cpu", "lavapipe"));

} // namespace
} // namespace vkray::jobs
