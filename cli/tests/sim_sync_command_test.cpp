// sim_sync_command_test.cpp — `rlw sim sync` and `rlw sim sync-sweep`: the exact output shape, the
// delay found within 0.1 ms of the truth and the residual within 40 µm at 1.5 Hz and 2 mm (thesis
// 6.5.2), another delay found, lost results counted, free-running worse, a seed repeats; the sweep
// and its plot; bad options as one-line usage errors.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "run_rlw.hpp"

namespace rlw::cli::test {
namespace {

google::protobuf::Struct sync(const std::vector<std::string>& options) {
  std::vector<std::string> args = {"sim", "sync"};
  args.insert(args.end(), options.begin(), options.end());
  const Outcome o = runRlw(args);
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(o.err.empty()) << o.err;
  EXPECT_EQ(lines(o.out).size(), 1U) << o.out;
  return parseJson(o.out);
}

TEST(SimSync, PrintsExactlyTheEightFiguresAndFindsTheDelay) {
  const Outcome o = runRlw({"sim", "sync", "--json"});
  ASSERT_EQ(o.code, 0) << o.err;
  // Exactly these keys, in this order.
  const std::string keys[] = {"true_delay_ms",   "estimated_delay_ms", "delay_standard_error_ms",
                              "mse_depth_to_noise", "residual_max_um", "residual_rms_um",
                              "results",         "dropped"};
  std::size_t at = 0;
  for (const std::string& k : keys) {
    const std::size_t found = o.out.find("\"" + k + "\":", at);
    ASSERT_NE(found, std::string::npos) << k << " in " << o.out;
    at = found;
  }
  const auto json = parseJson(o.out);
  EXPECT_EQ(json.fields().size(), 8U) << o.out;
  // How sure: over seeds 1-20 the error's spread is 0.021 ms (docs/sync.md); the estimate says so.
  EXPECT_GT(field(json, "delay_standard_error_ms"), 0.01);
  EXPECT_LT(field(json, "delay_standard_error_ms"), 0.04);
  EXPECT_GT(field(json, "mse_depth_to_noise"), 100.0);
  EXPECT_EQ(o.out.rfind("{\"true_delay_ms\":4.9,", 0), 0U) << o.out;
  EXPECT_NEAR(field(json, "estimated_delay_ms"), 4.9, 0.1);
  EXPECT_LE(field(json, "residual_max_um"), 40.0);
  EXPECT_GT(field(json, "residual_max_um"), 5.0);  // the sensor's noise is there
  EXPECT_LT(field(json, "residual_rms_um"), field(json, "residual_max_um"));
  EXPECT_EQ(field(json, "results"), 800.0);  // 4 s at 200 Hz
  EXPECT_EQ(field(json, "dropped"), 0.0);
}

TEST(SimSync, FindsAnotherDelayAndRepeatsWithASeed) {
  const auto a = sync({"--delay-ms", "7.3", "--seed", "5"});
  EXPECT_EQ(field(a, "true_delay_ms"), 7.3);
  EXPECT_NEAR(field(a, "estimated_delay_ms"), 7.3, 0.1);
  EXPECT_LE(field(a, "residual_max_um"), 40.0);
  const auto b = sync({"--delay-ms", "7.3", "--seed", "5"});
  EXPECT_EQ(field(a, "estimated_delay_ms"), field(b, "estimated_delay_ms"));
  EXPECT_EQ(field(a, "residual_max_um"), field(b, "residual_max_um"));
}

TEST(SimSync, LostResultsAreMissingNotMispaired) {
  const auto json = sync({"--loss", "0.05"});
  EXPECT_LT(field(json, "results"), 800.0 * 0.99);
  EXPECT_GT(field(json, "results"), 800.0 * 0.90);
  EXPECT_NEAR(field(json, "estimated_delay_ms"), 4.9, 0.1);
  EXPECT_LE(field(json, "residual_max_um"), 40.0);  // a mispaired result would stand out by ~90 µm
}

TEST(SimSync, MoreJitterKeepsTheMeanAndWidensTheResidual) {
  const auto calm = sync({});
  const auto jittery = sync({"--jitter-ms", "3"});
  EXPECT_EQ(field(jittery, "true_delay_ms"), 4.9);
  EXPECT_NEAR(field(jittery, "estimated_delay_ms"), 4.9, 0.1);
  EXPECT_GT(field(jittery, "residual_rms_um"), field(calm, "residual_rms_um"));
}

TEST(SimSync, FreeRunningIsWorse) {
  const auto triggered = sync({});
  const auto free_running = sync({"--free-running"});
  // The image precedes its arrival: the offset found is negative, and near the truth.
  EXPECT_LT(field(free_running, "true_delay_ms"), -4.0);
  EXPECT_NEAR(field(free_running, "estimated_delay_ms"), field(free_running, "true_delay_ms"), 0.5);
  EXPECT_GT(field(free_running, "residual_max_um"), 2.0 * field(triggered, "residual_max_um"));
  EXPECT_GT(field(free_running, "residual_rms_um"), field(triggered, "residual_rms_um"));
}

// Through a real UDP socket on loopback, in lockstep, the trigger's way is still the cell's model:
// the same eight figures to the last digit; what the link saw and the images' realised delay come
// on top.
TEST(SimSync, TheTriggerOnALoopbackSocketGivesTheSameNumbersInLockstep) {
  const Outcome cell = runRlw({"sim", "sync", "--seed", "2"});
  const Outcome udp = runRlw({"sim", "sync", "--seed", "2", "--trigger-path", "udp"});
  ASSERT_EQ(cell.code, 0) << cell.err;
  ASSERT_EQ(udp.code, 0) << udp.err;
  ASSERT_EQ(cell.out.back(), '\n');
  const std::string figures = cell.out.substr(0, cell.out.size() - 2);  // without "}\n"
  EXPECT_EQ(udp.out.rfind(figures + ",\"time\":\"lockstep\",\"trigger_path\":\"udp\",", 0), 0U) << udp.out;
  const auto json = parseJson(udp.out);
  EXPECT_EQ(field(json, "images"), 800.0);
  EXPECT_NEAR(field(json, "realised_delay_ms"), 4.9, 0.02);  // the images' own mean: the truth's 4.9
  EXPECT_LT(field(json, "realised_jitter_ms"), 0.6 + 1e-9);   // within the model's peak-to-peak
  const auto& link = json.fields().at("trigger_link").struct_value();
  EXPECT_EQ(field(link, "sent"), 800.0);
  EXPECT_EQ(field(link, "received"), 800.0);
  EXPECT_EQ(field(link, "missing"), 0.0);
  EXPECT_EQ(link.fields().count("latency"), 0U);  // lockstep: no reading is timed
}

TEST(SimSync, BadOptionsAreOneLineUsageErrors) {
  const std::vector<std::vector<std::string>> bad = {
      {"--freq-hz", "0"},     {"--freq-hz", "fast"}, {"--amplitude-mm", "-2"}, {"--amplitude-mm", "9"},
      {"--loss", "1"},        {"--loss", "-0.1"},    {"--jitter-ms", "0"},     {"--delay-ms", "-1"},
      {"--delay-ms", "1"},    {"--seed", "x"},       {"--colour", "red"},      {"--delay-ms"},
      {"--jitter-ms", "100"},  {"--trigger-path", "tcp"}, {"--time", "fast"}, {"--trigger-rate-hz", "250"},
      {"--trigger-rate-hz", "5"},
  };
  for (const std::vector<std::string>& options : bad) {
    std::vector<std::string> args = {"sim", "sync"};
    args.insert(args.end(), options.begin(), options.end());
    const Outcome o = runRlw(args);
    EXPECT_EQ(o.code, 2) << testing::PrintToString(options) << ": " << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
    ASSERT_EQ(lines(o.err).size(), 1U) << o.err;
    EXPECT_EQ(o.err.rfind("rlw sim sync: invalid_argument: ", 0), 0U) << o.err;
  }
  // The message says what is allowed.
  EXPECT_EQ(runRlw({"sim", "sync", "--loss", "1"}).err,
            "rlw sim sync: invalid_argument: --loss '1' is outside [0, 1): a fraction; when too few results are "
            "left the estimate says so and fails (exit 1)\n");
}

TEST(SimSync, ASineTheArmCannotFollowFails) {
  const Outcome o = runRlw({"sim", "sync", "--freq-hz", "20"});
  EXPECT_EQ(o.code, 1);
  EXPECT_TRUE(o.out.empty());
  ASSERT_EQ(lines(o.err).size(), 1U) << o.err;
  EXPECT_EQ(o.err.rfind("rlw sim sync: joint_limit: the sine experiment (20 Hz, 2 mm, triggered): ", 0), 0U)
      << o.err;
}

TEST(SimSyncSweep, TheDelayFoundIsTheTrueOneLessTheLinkLagAndThePlotIsWritten) {
  const std::string svg = ::testing::TempDir() + "rlw_sync_sweep.svg";
  const Outcome o = runRlw({"sim", "sync-sweep", "--frequencies-hz", "1.5,8,10", "--svg", svg});
  ASSERT_EQ(o.code, 0) << o.err;
  ASSERT_EQ(lines(o.out).size(), 1U);
  const auto json = parseJson(o.out);
  EXPECT_EQ(field(json, "true_delay_ms"), 4.9);
  const auto& points = json.fields().at("points").list_value().values();
  ASSERT_EQ(points.size(), 3);
  std::vector<double> found;
  for (const auto& p : points) {
    const auto& f = p.struct_value();
    found.push_back(field(f, "estimated_delay_ms"));
    // The links lag the encoders: the delay found is the true one minus that lag, within the
    // estimate's noise.
    EXPECT_NEAR(field(f, "estimated_delay_ms"), 4.9 + field(f, "link_shift_ms"), 0.06)
        << field(f, "frequency_hz");
    EXPECT_LE(field(f, "link_shift_ms"), 0.0);
  }
  EXPECT_EQ(field(points[0].struct_value(), "amplitude_mm"), 2.0);
  EXPECT_EQ(field(points[0].struct_value(), "periods"), 6.0);
  EXPECT_LT(field(points[2].struct_value(), "amplitude_mm"), 2.0);  // 2 mm at 10 Hz is beyond the arm
  // The link lag grows with the frequency (docs/emulator.md, "Joint elasticity").
  EXPECT_LT(field(points[1].struct_value(), "link_shift_ms"), field(points[0].struct_value(), "link_shift_ms"));
  EXPECT_LT(field(points[2].struct_value(), "link_shift_ms"), field(points[1].struct_value(), "link_shift_ms"));
  EXPECT_LT(field(points[2].struct_value(), "link_shift_ms"), -0.04);
  // One progress line per frequency on standard error.
  const std::vector<std::string> progress = lines(o.err);
  ASSERT_EQ(progress.size(), 3U) << o.err;
  EXPECT_EQ(progress[1].rfind("rlw sim sync-sweep: 2 of 3: 8 Hz, 32 periods ... 2 mm: delay ", 0), 0U)
      << progress[1];
  const std::string plot = readFile(svg);
  EXPECT_NE(plot.find("<svg"), std::string::npos);
  EXPECT_NE(plot.find("estimated delay (ms)"), std::string::npos);
  std::remove(svg.c_str());
}

TEST(SimSyncSweep, BadFrequenciesAreUsageErrors) {
  for (const std::string list : {"1,0", "1,,2", "x", "60"}) {
    const Outcome o = runRlw({"sim", "sync-sweep", "--frequencies-hz", list});
    EXPECT_EQ(o.code, 2) << list << ": " << o.err;
    ASSERT_EQ(lines(o.err).size(), 1U) << o.err;
    EXPECT_EQ(o.err.rfind("rlw sim sync-sweep: invalid_argument: --frequencies-hz", 0), 0U) << o.err;
  }
}

}  // namespace
}  // namespace rlw::cli::test
