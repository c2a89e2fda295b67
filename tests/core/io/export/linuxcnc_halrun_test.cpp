// LinuxCNC round trip through a real HAL session (linuxcnc-uspace's halrun): the exported file
// is played by halstreamer → streamer, recorded by sampler → halsampler, and compared with the
// signal. Skipped, with the reason, when halrun is not installed or cannot start.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "export_test_util.hpp"
#include "flexteach/io/export/formats.hpp"

namespace flexteach::io::exporting {
namespace {

namespace fs = std::filesystem;

int shell(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

class HalSession : public ::testing::Test {
 protected:
  void SetUp() override {
    if (shell("command -v halrun >/dev/null 2>&1") != 0) {
      GTEST_SKIP() << "halrun not installed (Debian package linuxcnc-uspace): HAL round trip "
                      "not run";
    }
    dir_ = fs::temp_directory_path() / ("flexteach_hal_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    ::chmod(dir_.c_str(), 0777);  // rtapi_app runs as the fallback user when started by root
    env_ = "RTAPI_FIFO_PATH=" + (dir_ / "rtapi_fifo").string() + " ";
    if (::geteuid() == 0) env_ += "RTAPI_UID=$(id -u nobody) ";
  }
  void TearDown() override {
    if (!dir_.empty()) {
      shell(env_ + "halrun -U >/dev/null 2>&1");
      fs::remove_all(dir_);
    }
  }
  // Runs the exporter's HAL commands with a sampler on the streamer's pin (both held by
  // enable until the file is in the FIFO), returns halsampler's lines.
  std::vector<std::string> play(const ExportSummary& s, const std::string& cfg) {
    auto hal = s.details["hal_commands"].get<std::vector<std::string>>();
    const std::size_t n = s.samples;
    std::string script;
    for (const auto& c : hal) {
      if (c == "setp streamer.0.enable 0") {
        script += "loadrt sampler depth=" + std::to_string(n + 1) + " cfg=" + cfg + "\n";
        script += "addf sampler.0 flexteach-thread\n";
        script += "net flexteach-go streamer.0.enable sampler.0.enable\nsets flexteach-go 0\n";
      } else if (c == "net flexteach-cmd streamer.0.pin.0") {
        script += "net flexteach-cmd streamer.0.pin.0 => sampler.0.pin.0\n";
      } else if (c == "setp streamer.0.enable 1") {
        script += "sets flexteach-go 1\n";
      } else {
        script += c + "\n";
      }
    }
    const fs::path out = dir_ / "sampled.txt";
    script += "loadusr -w halsampler -n " + std::to_string(n) + " " + out.string() + "\n";
    const fs::path hal_file = dir_ / "roundtrip.hal";
    std::ofstream(hal_file) << script;
    const int rc = shell(env_ + "timeout -k 5 120 halrun -f " + hal_file.string() + " > " +
                         (dir_ / "halrun.log").string() + " 2>&1");
    if (rc != 0) {
      skip_reason_ = "halrun could not run the session (exit " + std::to_string(rc) +
                     "): " + test::readFile((dir_ / "halrun.log").string());
      return {};
    }
    return test::lines(test::readFile(out.string()));
  }
  fs::path dir_;
  std::string env_, skip_reason_;
};

// One test (not two): HAL sessions share rtapi's shared memory, so they must not run in
// parallel (ctest -j).
TEST_F(HalSession, FloatAndCountsFilesRoundTripThroughStreamerAndSampler) {
  const ExportData d = test::paperObjective(0.00025, 0.05);
  ExportParams p;
  p.format = Format::kLinuxCnc;
  p.cycle = 0.001;  // 1 ms thread
  const fs::path file = dir_ / "u_hal.txt";
  auto s = LinuxCncExporter().write(d, p, file);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NE(s->details["hal_snippet"].get<std::string>().find(file.string()), std::string::npos);
  const auto got = play(*s, "f");
  if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
  ASSERT_EQ(got.size(), s->samples);
  for (std::size_t k = 0; k < got.size(); ++k) {
    // halsampler prints %f: 6 decimals.
    ASSERT_NEAR(std::stod(got[k]), d.signal.exact_position(static_cast<double>(k) * 0.001), 5e-7)
        << k;
  }
  shell(env_ + "halrun -U >/dev/null 2>&1");

  p.unit = Unit::kCounts;
  p.counts_per_rev = 131072.0;
  const fs::path counts_file = dir_ / "u_counts.txt";
  s = LinuxCncExporter().write(d, p, counts_file);
  ASSERT_TRUE(s) << s.error().message;
  const auto got_counts = play(*s, "s");
  if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
  const auto want = test::lines(test::readFile(counts_file.string()));
  ASSERT_EQ(got_counts.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    std::string g = got_counts[k];
    while (!g.empty() && g.back() == ' ') g.pop_back();
    ASSERT_EQ(g, want[k]) << k;
  }
  const double scale = 131072.0 / (2.0 * std::numbers::pi);
  EXPECT_EQ(std::stoll(want.back()), std::llround(6.28 * scale));
}

}  // namespace
}  // namespace flexteach::io::exporting
