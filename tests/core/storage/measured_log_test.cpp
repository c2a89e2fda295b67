// The import use case shared by the GUI's Import Measurement and `log import`: the file is read
// once with readLog's caps, the measurement's source is the file's name and the hash of its bytes,
// and errors name the file.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "flexteach/storage/measurement_import.hpp"
#include "storage_test_util.hpp"

namespace flexteach::storage {
namespace {

// FNV-1a, 64 bit, as its specification gives it (offset basis 14695981039346656037, prime
// 1099511628211), written here independently of the code under test.
std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + text;
}

TEST(MeasuredLog, TheMeasurementCarriesTheFileNameTheHashOfItsBytesAndItsValuesInSi) {
  test::TempDir dir;
  const std::string text = "time [ms];load [deg]\n0;0\n1;90\n2;180\n";
  const auto file = dir.file("scope.csv");
  std::ofstream(file, std::ios::binary) << text;
  auto log = readMeasuredLog(file);
  ASSERT_TRUE(log) << log.error().message;
  EXPECT_EQ(log->name, "scope.csv");
  EXPECT_EQ(log->bytes, text);
  auto m = measurementOf(7, *log, guessChannelMap(log->table));
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->run_id, 7);
  EXPECT_EQ(m->source_name, "scope.csv");
  EXPECT_EQ(m->source_hash, fnv1a64(text));
  ASSERT_EQ(m->series.size(), 2u);                               // t, load_pos
  EXPECT_DOUBLE_EQ(m->series[0].values[2], 0.002);               // 2 ms
  EXPECT_NEAR(m->series[1].values[2], 3.14159265358979, 1e-12);  // 180°
}

TEST(MeasuredLog, TheCapsApplyAndErrorsNameTheFile) {
  test::TempDir dir;
  const auto file = dir.file("big.csv");
  std::ofstream(file, std::ios::binary) << "t [s],load [rad]\n0,0\n0.001,1\n0.002,2\n";
  io::LogParseOptions small;
  small.max_file_bytes = 16;
  auto capped = readMeasuredLog(file, small);
  ASSERT_FALSE(capped);
  EXPECT_NE(capped.error().message.find("big.csv"), std::string::npos) << capped.error().message;

  auto folder = readMeasuredLog(dir.path());
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().code, ErrorCode::kIo) << folder.error().message;

  const auto repeated = dir.file("repeated.csv");
  std::ofstream(repeated, std::ios::binary) << "t [s],load [rad]\n0,0\n0.001,1\n0.001,2\n";
  auto log = readMeasuredLog(repeated);
  ASSERT_TRUE(log) << log.error().message;
  auto m = measurementOf(1, *log, guessChannelMap(log->table));
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().message.rfind("repeated.csv: ", 0), 0u) << m.error().message;
}

}  // namespace
}  // namespace flexteach::storage
