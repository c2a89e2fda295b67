// libFuzzer target for the project reader (io::parseProject: the strict JSON parse, the
// sections, validation, and the canonical round trip of what it accepts). Built and run by
// `scripts/fuzz project` (clang, -fsanitize=fuzzer,address,undefined); not part of the CMake
// build. The corpus (tests/fuzz/corpus/project/) is also replayed by
// tests/core/io/project_corpus_test.cpp in every ctest run.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz/project_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string problem = flexteach::test::checkProjectText(bytes);
  if (!problem.empty()) {
    std::fprintf(stderr, "project reader invariant violated: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
