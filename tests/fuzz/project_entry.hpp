// The project reader's fuzz entry point, shared by the libFuzzer target
// (tests/fuzz/project_fuzz.cpp, built by `scripts/fuzz project`) and the corpus replay in every
// ctest run (tests/core/io/project_corpus_test.cpp): parse the bytes as `loadProject` does and
// check what must hold for any input.
#pragma once

#include <string>
#include <string_view>

#include "flexteach/io/project.hpp"

namespace flexteach::test {

// Empty when every invariant holds; else what was violated. Never throws for any bytes.
inline std::string checkProjectText(std::string_view bytes) {
  auto p = io::parseProject(bytes);
  if (!p) {
    if (p.error().message.empty()) return "an error without a message";
    return {};
  }
  // An accepted project is valid, and its canonical text reads back to the same project.
  if (auto v = p->validate(); !v)
    return "an accepted project fails validate(): " + v.error().message;
  const std::string text = io::serializeProject(*p);
  auto back = io::parseProject(text);
  if (!back) return "the canonical text of an accepted project is refused: " + back.error().message;
  if (io::serializeProject(*back) != text) return "the canonical text does not round-trip";
  return {};
}

}  // namespace flexteach::test
