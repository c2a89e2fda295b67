// The CSV writer (io/csv_writer.hpp) writes every value in its shortest round-trip form: a time
// column k·T at T = 0.25 ms reads 0.00025, not %.17g's 0.00025000000000000001.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "flexteach/io/csv_writer.hpp"

namespace flexteach {
namespace {

TEST(CsvWriter, CsvTimeColumnHasNoNoiseDigits) {
  const std::filesystem::path dir = ::testing::TempDir();
  const auto file = dir / "round_trip_number.csv";
  Eigen::VectorXd t(4);
  for (Eigen::Index k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) * 0.00025;
  ASSERT_TRUE(io::writeCsv(file, {{"t", &t}}));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "t\n0\n0.00025\n0.0005\n0.00075\n");
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace flexteach
