#pragma once
// Projects and runs several GUI tests start from (one definition each).
#include <gtest/gtest.h>

#include <QString>
#include <memory>
#include <utility>

#include "flexteach/common/validate.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/ui/presenters/run_presenter.hpp"

namespace flexteach::ui::test {

// The default (paper) project run through pipeline::runBelt, as the run presenter delivers it.
inline RunOutcome paperRun() {
  auto run = pipeline::runBelt(io::defaultProject());
  EXPECT_TRUE(run) << run.error().message;
  RunOutcome out;
  out.project = std::make_shared<const io::Project>(io::defaultProject());
  if (run) out.belt = std::make_shared<pipeline::BeltRun>(std::move(*run));
  return out;
}

// The embedded example soft-belt-excitation.json.
inline io::Project softBeltExcitation() {
  for (const auto& e : io::embeddedExamples()) {
    if (e.file_name == "soft-belt-excitation.json") return *io::parseProject(e.json);
  }
  ADD_FAILURE() << "soft-belt-excitation.json is not embedded";
  return io::defaultProject();
}

// A number as the UI's tables show it (formatNumber).
inline QString numberText(double x) { return QString::fromStdString(formatNumber(x)); }

}  // namespace flexteach::ui::test
