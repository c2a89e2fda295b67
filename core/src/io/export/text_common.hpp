#pragma once
// Private helpers of the text exporters: number formatting, metadata lines, summaries.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "flexteach/io/export/exporter.hpp"
#include "flexteach/io/export/prepare.hpp"

namespace flexteach::io::exporting::detail {

inline constexpr int kFileFormatVersion = 1;

using KeyValues = std::vector<std::pair<std::string, std::string>>;

// %.17g: the exact round trip of a double.
std::string g17(double value);
// The shortest of %.15g, %.16g, %.17g that reads back as the same double (for metadata).
std::string shortest(double value);
// Control characters (newlines, tabs, …) become spaces, so metadata stays on its line.
std::string oneLine(std::string_view text);
// Name of the value column: "<signal>_<unit>", e.g. "u_counts".
std::string valueColumn(const ExportData& data, const ExportParams& params);
// The metadata every file carries, in a fixed order (format_version first, created last).
KeyValues metadata(const ExportData& data, const ExportParams& params, double source_T,
                   double cycle, std::size_t samples, std::string_view resampling,
                   std::string_view velocity_source);
// Summary fields shared by all formats (counts fields when p.counts is set).
ExportSummary summaryOf(const ExportParams& params, const PreparedSignal& p);
// Lines "<prefix>key=value\n".
std::string metadataLines(const KeyValues& kv, std::string_view prefix);

}  // namespace flexteach::io::exporting::detail
