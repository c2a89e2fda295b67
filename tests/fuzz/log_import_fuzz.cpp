// libFuzzer target for the measured-log importer (io::parseLog + storage::makeMeasurement with the
// guessed channel map). Built and run by scripts/fuzz (clang, -fsanitize=fuzzer,address,undefined);
// not part of the CMake build. The corpus (tests/fuzz/corpus/log_import/) is also replayed by
// tests/core/io/log_import_corpus_test.cpp in every ctest run.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "fuzz/log_import_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string problem = flexteach::test::checkLogImport(bytes);
  if (!problem.empty()) {
    std::fprintf(stderr, "log import invariant violated: %s\n", problem.c_str());
    std::abort();
  }
  return 0;
}
