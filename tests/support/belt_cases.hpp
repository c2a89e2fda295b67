#pragma once
// The belt projects that take runBelt's different paths, for the tests that compare two ways of
// running it (stored vs streamed metrics, stored vs streamed CSV): every belt example, three
// chunks with a partial last one, method none on them, and zoh (a discrete method: stored).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flexteach/io/project.hpp"

namespace flexteach::test {

struct BeltCase {
  std::string name;
  io::Project project;
};

inline std::vector<BeltCase> beltPathCases() {
  std::vector<BeltCase> out;
  const std::filesystem::path examples =
      std::filesystem::path(FLEXTEACH_SOURCE_DIR) / "resources/examples";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(examples)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto p = io::loadProject(f);
    EXPECT_TRUE(p.has_value()) << f;
    if (p && p->kind == io::ProjectKind::kBelt) out.push_back({f.filename().string(), *p});
  }
  EXPECT_GE(out.size(), 4U) << "the belt examples";
  io::Project p = io::defaultProject();
  p.belt.motion.T = 1.37e-5;  // 41,000 samples: three chunks, the last one partial
  out.push_back({"T = 13.7 µs", p});
  io::Project none = p;
  none.belt.compensation.method = compensation::Method::kNone;
  out.push_back({"none", none});
  io::Project zoh = io::defaultProject();
  zoh.belt.compensation.method = compensation::Method::kZoh;
  out.push_back({"zoh (stored)", zoh});
  return out;
}

}  // namespace flexteach::test
