#pragma once
// Internal: the configuration-dependent load-inertia study of run_multi (multi_inertia.cpp).

#include <vector>

#include "flexteach/common/error.hpp"
#include "flexteach/common/warning.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/pipeline/run_belt.hpp"
#include "flexteach/pipeline/run_multi.hpp"

namespace flexteach::pipeline::detail {

// The InertiaStudy (run_multi.hpp) of a belt axis: `project` is the synchronised single-axis
// project, `run` its runBelt result. Warnings are appended without the axis prefix.
Result<InertiaStudy> inertiaStudy(const io::Project& project, const BeltRun& run,
                                  const io::LoadInertiaTable& table, const MultiRunOptions& options,
                                  std::vector<Warning>& warnings);

}  // namespace flexteach::pipeline::detail
