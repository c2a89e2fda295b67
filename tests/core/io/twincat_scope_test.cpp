// The TwinCAT Scope reader against files written by tests/support/twincat_scope_writer.hpp from
// the documented export layout: both time layouts, every separator and decimal mark, EOF tag,
// German header dates, (None) units, names with spaces and umlauts, mixed sample times with
// channels of different lengths, scale attributes; times and values checked against the
// channels' definitions, and the import (storage::makeMeasurement) in SI.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "flexteach/io/log_import.hpp"
#include "flexteach/storage/measurement_import.hpp"
#include "support/twincat_scope_writer.hpp"

namespace flexteach::io {
namespace {

using test::ScopeGenChannel;
using test::ScopeGenOptions;
using test::writeScopeCsv;

LogTable scopeOk(const std::string& text) {
  auto t = parseLog(text);
  EXPECT_TRUE(t) << (t ? "" : t.error().message) << "\n" << text.substr(0, 600);
  return t ? *t : LogTable{};
}

std::size_t columnIndex(const LogTable& t, const std::string& name) {
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i].name == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// Three channels: two at 1 ms with 40 samples, a fast one at 0.2 ms with 200 samples.
std::vector<ScopeGenChannel> mixedChannels() {
  ScopeGenChannel motor{"Motor Position", "° (Degree)", 1.0, 40,
                        [](std::size_t k) { return 0.5 * static_cast<double>(k) - 3.25; }};
  ScopeGenChannel fast{"Strom Phase U", "mrad (Milliradiant)", 0.2, 200,
                       [](std::size_t k) { return 0.125 * static_cast<double>(k % 16); }};
  ScopeGenChannel load{"Last Größe äöü", "(None)", 1.0, 40,
                       [](std::size_t k) { return -2.0 * static_cast<double>(k); }};
  load.scale_factor = -1.0;
  load.offset = 1.5;
  load.unit_scale_factor = -10.0;
  load.unit_offset = 10.0;
  return {motor, load, fast};
}

void expectChannel(const LogTable& t, const ScopeGenChannel& c, const std::string& unit) {
  const std::size_t i = columnIndex(t, c.name);
  const LogColumn& col = t.columns[i];
  EXPECT_EQ(col.unit, unit) << c.name;
  ASSERT_TRUE(col.time_column) << c.name;
  const LogColumn& time = t.columns[*col.time_column];
  EXPECT_EQ(time.unit, "ms");
  EXPECT_DOUBLE_EQ(col.sample_time_s, c.sample_ms * 1e-3) << c.name;
  ASSERT_EQ(col.values.size(), c.samples) << c.name;
  ASSERT_EQ(time.values.size(), c.samples) << c.name;
  for (std::size_t k = 0; k < c.samples; ++k) {
    EXPECT_EQ(col.values[k], c.value(k)) << c.name << " sample " << k;
    EXPECT_NEAR(time.values[k], static_cast<double>(k) * c.sample_ms, 1e-9) << c.name;
  }
}

TEST(TwinCatScope, EveryLayoutSeparatorDecimalMarkAndEofTag) {
  const auto channels = mixedChannels();
  for (bool shared : {false, true}) {
    for (char sep : {'\t', ';', ',', '|'}) {
      for (bool dc : {false, true}) {
        if (sep == ',' && dc) continue;  // Scope cannot write that unambiguously either
        for (bool eof : {false, true}) {
          ScopeGenOptions o;
          o.shared_time = shared;
          o.separator = sep;
          o.decimal_comma = dc;
          o.eof = eof;
          SCOPED_TRACE(std::string("shared ") + (shared ? "1" : "0") + " sep '" + sep + "' dc " +
                       (dc ? "1" : "0") + " eof " + (eof ? "1" : "0"));
          const LogTable t = scopeOk(writeScopeCsv(channels, o));
          EXPECT_EQ(t.format, LogFormat::kTwinCatScope);
          EXPECT_EQ(t.delimiter, sep);
          EXPECT_EQ(t.decimal_comma, dc);
          // Two time bases: motor and load share one (written once when shared, else merged
          // because the times are the same), the fast channel has its own.
          EXPECT_EQ(t.columns.size(), 5u);
          expectChannel(t, channels[0], "°");
          expectChannel(t, channels[1], "");
          expectChannel(t, channels[2], "mrad");
          const auto& m = t.columns[columnIndex(t, "Motor Position")];
          const auto& l = t.columns[columnIndex(t, "Last Größe äöü")];
          EXPECT_EQ(m.time_column, l.time_column);
          EXPECT_EQ(t.columns[*m.time_column].name, "Motor Position time");
        }
      }
    }
  }
}

TEST(TwinCatScope, HeaderGermanDatesAndScaleAttributes) {
  ScopeGenOptions o;
  o.shared_time = true;
  o.decimal_comma = true;
  const LogTable t = scopeOk(writeScopeCsv(mixedChannels(), o));
  ASSERT_EQ(t.metadata.size(), 4u);
  EXPECT_EQ(t.metadata[0].first, "Name");
  EXPECT_EQ(t.metadata[0].second, "Prüfstand Achse 1");
  EXPECT_EQ(t.metadata[2].first, "Starttime of export");
  EXPECT_NE(t.metadata[2].second.find("Donnerstag, 3. März 2022"), std::string::npos);
  EXPECT_EQ(t.header_line, 7u);  // 4 header lines, 2 blank, then the Name row
  const LogColumn& load = t.columns[columnIndex(t, "Last Größe äöü")];
  auto attr = [&](const std::string& key) {
    for (const auto& [k, v] : load.attributes) {
      if (k == key) return v;
    }
    return std::string("missing");
  };
  EXPECT_EQ(attr("scale_factor"), "-1");
  EXPECT_EQ(attr("offset"), "1.5");
  EXPECT_EQ(attr("unit_scale_factor"), "-10");
  EXPECT_EQ(attr("unit_offset"), "10");
  EXPECT_EQ(attr("data_type"), "REAL64");
}

TEST(TwinCatScope, SortedExportWhoseRowsJustEnd) {
  // Sorted by sample time (the fast channel first): rows end after the fast group.
  auto ch = mixedChannels();
  std::rotate(ch.begin(), ch.begin() + 2, ch.end());
  for (bool shared : {false, true}) {
    ScopeGenOptions o;
    o.shared_time = shared;
    o.trailing_blanks = false;
    o.eof = true;
    const LogTable t = scopeOk(writeScopeCsv(ch, o));
    expectChannel(t, ch[0], "mrad");
    expectChannel(t, ch[1], "°");
    expectChannel(t, ch[2], "");
  }
}

TEST(TwinCatScope, SingleRateSharedTimeIsOneTimeColumnAndNoHeaderStillReads) {
  ScopeGenChannel a{"a", "rad (Angle)", 1.0, 5};
  ScopeGenChannel b{"b c", "(None)", 1.0, 5,
                    [](std::size_t k) { return 2.0 * static_cast<double>(k); }};
  for (bool shared : {false, true}) {
    ScopeGenOptions o;
    o.shared_time = shared;
    o.header = false;
    const LogTable t = scopeOk(writeScopeCsv({a, b}, o));
    ASSERT_EQ(t.columns.size(), 3u);
    EXPECT_EQ(t.columns[0].name, "time");
    EXPECT_EQ(t.columns[1].unit, "rad");
    EXPECT_EQ(t.columns[2].name, "b c");
    EXPECT_EQ(t.columns[2].values, (std::vector<double>{0, 2, 4, 6, 8}));
  }
}

TEST(TwinCatScope, FullTimestampTicksBecomeMsSinceTheFirst) {
  ScopeGenOptions o;
  o.full_timestamp = true;
  const LogTable t = scopeOk(writeScopeCsv(mixedChannels(), o));
  expectChannel(t, mixedChannels()[2], "mrad");
  ASSERT_FALSE(t.warnings.empty());
  EXPECT_EQ(t.warnings[0].code, "full_timestamp");
}

// ---- the import: ms → s, channel choice, refusals, resampling ----------------------------

storage::ChannelMap scopeMap(const std::string& time, const std::string& motor,
                             const std::string& load = "") {
  storage::ChannelMap m;
  m.time.column = time;
  m.motor = storage::ChannelSpec{motor, std::nullopt};
  if (!load.empty()) m.load = storage::ChannelSpec{load, std::nullopt};
  return m;
}

TEST(TwinCatScopeImport, TimesInSecondsValuesAndUnitsInSi) {
  ScopeGenOptions o;
  o.shared_time = true;
  o.separator = ';';
  o.decimal_comma = true;
  const LogTable t = scopeOk(writeScopeCsv(mixedChannels(), o));
  auto m = storage::makeMeasurement(1, t, scopeMap("Motor Position time", "Motor Position"),
                                    "s.csv", "");
  ASSERT_TRUE(m) << m.error().message;
  ASSERT_EQ(m->series.size(), 2u);
  ASSERT_EQ(m->series[0].values.size(), 40u);
  EXPECT_NEAR(m->series[0].dt, 1e-3, 1e-15);
  for (std::size_t k = 0; k < 40; ++k) {
    EXPECT_NEAR(m->series[0].values[k], 1e-3 * static_cast<double>(k), 1e-15);
    EXPECT_NEAR(m->series[1].values[k], (0.5 * static_cast<double>(k) - 3.25) * M_PI / 180.0,
                1e-15);
  }
  // The guess: motor and load by name, the motor's time column, never a time column as a channel.
  const auto guess = storage::guessChannelMap(t);
  EXPECT_EQ(guess.time.column, "#1");
  EXPECT_EQ(guess.motor->column, "#2");
  EXPECT_EQ(guess.load->column, "#3");
  auto g = storage::makeMeasurement(1, t, guess, "s.csv", "");
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_EQ(g->series[2].values[3], -6.0);
}

TEST(TwinCatScopeImport, MisChosenTimeColumnIsRefusedNamingBoth) {
  const LogTable t = scopeOk(writeScopeCsv(mixedChannels(), {}));
  auto m =
      storage::makeMeasurement(1, t, scopeMap("Strom Phase U time", "Motor Position"), "s", "");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().code, ErrorCode::kInvalidArgument);
  const std::string& e = m.error().message;
  EXPECT_NE(e.find("\"Motor Position\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"Motor Position time\" (1 ms)"), std::string::npos) << e;
  EXPECT_NE(e.find("\"Strom Phase U time\" (0.2 ms)"), std::string::npos) << e;
  EXPECT_NE(e.find("allow resampling"), std::string::npos) << e;
  // Two channels on different bases without resampling: the one off the time column is named.
  auto two = storage::makeMeasurement(
      1, t, scopeMap("Motor Position time", "Motor Position", "Strom Phase U"), "s", "");
  ASSERT_FALSE(two);
  EXPECT_NE(two.error().message.find("\"Strom Phase U\" (load_pos)"), std::string::npos)
      << two.error().message;
  // A channel given as the time column.
  auto ch = storage::makeMeasurement(1, t, scopeMap("Motor Position", "Strom Phase U"), "s", "");
  ASSERT_FALSE(ch);
  EXPECT_NE(ch.error().message.find("is a channel, not a time column"), std::string::npos);
}

TEST(TwinCatScopeImport, ResamplingIsExactOntoTheSlowerBaseAndInterpolatesOntoTheFaster) {
  const auto channels = mixedChannels();
  const LogTable t = scopeOk(writeScopeCsv(channels, {}));
  // Onto 1 ms: every 5th fast sample, as measured.
  auto map = scopeMap("Motor Position time", "Motor Position", "Strom Phase U");
  map.resample = true;
  auto slow = storage::makeMeasurement(1, t, map, "s", "");
  ASSERT_TRUE(slow) << slow.error().message;
  ASSERT_EQ(slow->series[2].values.size(), 40u);
  for (std::size_t k = 0; k < 40; ++k) {
    EXPECT_DOUBLE_EQ(slow->series[2].values[k], channels[2].value(5 * k) * 1e-3) << k;  // exact
  }
  // Onto 0.2 ms: the 1 ms motor interpolated; the span ends at the motor's last sample (39 ms).
  map = scopeMap("Strom Phase U time", "Motor Position", "Strom Phase U");
  map.resample = true;
  auto fast = storage::makeMeasurement(1, t, map, "s", "");
  ASSERT_TRUE(fast) << fast.error().message;
  ASSERT_EQ(fast->series[0].values.size(), 196u);  // 0 … 39 ms in 0.2 ms steps
  EXPECT_NEAR(fast->series[0].values.back(), 0.039, 1e-12);
  const double deg = M_PI / 180.0;
  for (std::size_t i = 0; i < 196; ++i) {
    const double ms = 0.2 * static_cast<double>(i);
    EXPECT_NEAR(fast->series[1].values[i], (0.5 * ms - 3.25) * deg, 1e-12) << i;  // linear
    EXPECT_DOUBLE_EQ(fast->series[2].values[i], channels[2].value(i) * 1e-3);
  }
  EXPECT_EQ(fast->channel_map["channels"]["motor_pos"]["resampled_from"], "Motor Position time");
}

TEST(TwinCatScopeImport, ResamplingIsRefusedWhereRatesAreNoIntegerMultiples) {
  auto channels = mixedChannels();
  channels[2].sample_ms = 0.3;
  const LogTable t = scopeOk(writeScopeCsv(channels, {}));
  auto map = scopeMap("Motor Position time", "Motor Position", "Strom Phase U");
  map.resample = true;
  auto m = storage::makeMeasurement(1, t, map, "s", "");
  ASSERT_FALSE(m);
  const std::string& e = m.error().message;
  EXPECT_NE(e.find("no integer multiples"), std::string::npos) << e;
  EXPECT_NE(e.find("0.0003 s"), std::string::npos) << e;
  EXPECT_NE(e.find("0.001 s"), std::string::npos) << e;
  EXPECT_NE(e.find("\"Strom Phase U\""), std::string::npos) << e;
}

TEST(TwinCatScopeImport, ResampleChannelDirectly) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6}, v = {0, 10, 20, 30, 40, 50, 60};
  auto dec = storage::resampleChannel(t, v, {0, 2, 4, 6, 8});
  ASSERT_TRUE(dec);
  EXPECT_EQ(dec->first, 0u);
  EXPECT_EQ(dec->values, (std::vector<double>{0, 20, 40, 60}));
  auto up = storage::resampleChannel({0, 2, 4}, {0, 20, 40}, {1, 1.5, 2, 2.5, 3, 3.5});
  ASSERT_TRUE(up);
  EXPECT_EQ(up->values, (std::vector<double>{10, 15, 20, 25, 30, 35}));
  // Offset bases: the instants do not coincide.
  auto off = storage::resampleChannel(t, v, {0.5, 2.5, 4.5});
  ASSERT_FALSE(off);
  EXPECT_NE(off.error().message.find("offset"), std::string::npos);
}

// ---- malformed exports --------------------------------------------------------------------

std::string scopeErr(const std::string& text) {
  auto t = parseLog(text);
  EXPECT_FALSE(t) << text;
  return t ? "" : t.error().message;
}

TEST(TwinCatScope, MalformedExportsNameLineAndColumn) {
  const std::string head =
      "Name\tS\nFile\tx\n\nName\ta\tName\tb\nSampleTime[ms]\t1\tSampleTime[ms]\t1\n\n";
  // An attribute row shifted against the Name row.
  auto e = scopeErr("Name\ta\tb\tName\tc\nUnit\t(None)\tUnit\t(None)\t(None)\n0\t1\t2\t0\t3\n");
  EXPECT_NE(e.find("line 2, column"), std::string::npos) << e;
  EXPECT_NE(e.find("expected \"Unit\""), std::string::npos) << e;
  // A group's time resumes after it ended (interrupted rows).
  e = scopeErr(head + "0\t1\t0\t1\n \t \t1\t2\n2\t3\t2\t3\n");
  EXPECT_NE(e.find("line 9, column 1: the time column of \"a\""), std::string::npos) << e;
  // A value without a time.
  e = scopeErr(head + "0\t1\t0\t1\n \t5\t1\t2\n");
  EXPECT_NE(e.find("line 8, column 3: a value of \"a\" without a time"), std::string::npos) << e;
  // Non-numeric value, a wider row, EOF in the middle.
  e = scopeErr(head + "0\t1\t0\t1\n1\t1x\t1\t2\n");
  EXPECT_NE(e.find("line 8, column 3: field 2 (\"a\") \"1x\" is not a number"), std::string::npos)
      << e;
  e = scopeErr(head + "0\t1\t0\t1\t9\n");
  EXPECT_NE(e.find("line 7, column 9: 5 fields, expected at most 4"), std::string::npos) << e;
  e = scopeErr(head + "0\t1\t0\t1\nEOF\n1\t1\t1\t1\n");
  EXPECT_NE(e.find("line 8, column 1: \"EOF\" before the end"), std::string::npos) << e;
  // A channel without samples.
  e = scopeErr(head + "0\t1\t \t \n1\t2\t \t \n");
  EXPECT_NE(e.find("line 4: channel \"b\" (field 4) has no samples"), std::string::npos) << e;
  // A time group without channels.
  e = scopeErr("Name\ta\tName\nFile\tx\n0\t1\n");
  EXPECT_NE(e.find("starts a time group without channels"), std::string::npos) << e;
}

TEST(TwinCatScope, TablesHeadedNameAreNotTakenForScopeExports) {
  const auto t = scopeOk("Name;Position;Speed\n1;2;3\n2;3;4\n");
  EXPECT_EQ(t.format, LogFormat::kDelimited);
  EXPECT_EQ(t.columns[1].name, "Position");
}

}  // namespace
}  // namespace flexteach::io
