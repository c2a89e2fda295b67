// The series checks of `log check` and `log show`: checksums and time axes
// (ExperimentLog::check states the rules).
#include <cmath>
#include <map>

#include "flexteach/common/sampled_series.hpp"
#include "flexteach/common/validate.hpp"
#include "log_impl.hpp"

namespace flexteach::storage {

namespace {

// Runs whose series are simulated on the servo period: each needs dt > 0.
bool isTimeSeriesKind(const std::string& kind) {
  return kind == "belt" || kind == "arm" || kind == "multi" || kind == "excitation";
}

struct Row {
  SeriesInfo info;
  std::int64_t run_id = 0;
  std::optional<std::int64_t> measurement_id;
  std::string kind;
};

std::string owner(const Row& r) {
  return "run " + std::to_string(r.run_id) +
         (r.measurement_id ? ", measurement " + std::to_string(*r.measurement_id) : "") +
         ", series \"" + r.info.name + "\"";
}

// What is wrong with the axis of one series ("" when nothing); t_count: the length of the
// measurement's "t" series, if it has one.
std::string axisProblem(const Row& r, std::optional<std::int64_t> t_count) {
  const SeriesInfo& s = r.info;
  if (!std::isfinite(s.dt) || s.dt < 0.0) {
    return "dt = " + formatNumber(s.dt) + " s; dt must be finite and >= 0";
  }
  if (!std::isfinite(s.t0)) return "t0 = " + formatNumber(s.t0) + " s; t0 must be finite";
  if (s.dt > 0.0) return "";
  if (r.measurement_id) {
    if (!t_count) {
      return "dt = 0 s and the measurement has no series \"t\"; a measured series needs dt > 0 "
             "or sample times";
    }
    if (*t_count != s.count) {
      return "dt = 0 s and " + std::to_string(s.count) + " samples, but the series \"t\" has " +
             std::to_string(*t_count);
    }
    return "";
  }
  if (isTimeSeriesKind(r.kind)) {
    return "dt = 0 s; the series of a " + r.kind + " run must be sampled uniformly (dt > 0)";
  }
  return "";
}

std::string timeProblem(const std::vector<double>& t) {
  const common::SampleCheck c = common::checkSampledSeries(t, {}, 1);
  if (c.ok()) return "";
  const common::SampleIssue& e = c.issues.front();
  const std::string at = "t[" + std::to_string(e.index) + "] = " + formatNumber(e.value) + " s";
  if (e.kind == common::SampleIssueKind::kTimeNotFinite) return at + " is not finite";
  return at + " is not after t[" + std::to_string(e.index - 1) + "] = " + formatNumber(e.previous) +
         " s; sample times must increase strictly";
}

}  // namespace

Result<void> detail::checkSeries(const sql::Db& db, std::optional<std::int64_t> run_id,
                                 CheckReport& report) {
  auto st = sql::Stmt::prepare(
      db, std::string("SELECT s.id, s.run_id, s.measurement_id, s.name, s.unit, s.dt, s.t0, "
                      "s.count, s.checksum, ifnull(r.kind, '') FROM series s "
                      "LEFT JOIN runs r ON r.id = s.run_id ") +
              (run_id ? "WHERE s.run_id = ? " : "") + "ORDER BY s.id");
  if (!st) return fail(st.error());
  if (run_id) {
    if (auto r = st->bind(1, *run_id); !r) return fail(r.error());
  }
  std::vector<Row> rows;
  std::map<std::int64_t, std::int64_t> t_count;  // measurement → length of its "t"
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    Row r{{st->columnInt(0), st->columnText(3), st->columnText(4), st->columnDouble(5),
           st->columnDouble(6), st->columnInt(7), st->columnText(8)},
          st->columnInt(1),
          std::nullopt,
          st->columnText(9)};
    if (!st->isNull(2)) r.measurement_id = st->columnInt(2);
    if (r.measurement_id && r.info.name == "t") t_count[*r.measurement_id] = r.info.count;
    rows.push_back(std::move(r));
  }
  for (const Row& r : rows) {
    ++report.series_checked;
    CorruptSeries c{r.info.id, r.run_id, r.measurement_id, r.info.name, ""};
    auto values = detail::readSeriesValues(db, r.info, owner(r));
    std::optional<std::int64_t> tc;
    if (r.measurement_id) {
      if (auto it = t_count.find(*r.measurement_id); it != t_count.end()) tc = it->second;
    }
    if (!values) {
      c.message = values.error().message;
    } else if (const std::string a = axisProblem(r, tc); !a.empty()) {
      c.message = owner(r) + ": " + a;
    } else if (r.measurement_id && r.info.name == "t") {
      if (const std::string t = timeProblem(*values); !t.empty()) c.message = owner(r) + ": " + t;
    }
    if (!c.message.empty()) report.corrupt.push_back(std::move(c));
  }
  return {};
}

Result<CheckReport> ExperimentLog::checkRun(std::int64_t run_id) const {
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginDeferred(db);  // one snapshot
  if (!txn) return fail(txn.error());
  if (auto r = detail::requireRun(db, run_id); !r) return fail(r.error());
  CheckReport report;
  report.integrity = {"ok"};  // not run here
  if (auto r = detail::checkSeries(db, run_id, report); !r) return fail(r.error());
  report.ok = report.corrupt.empty();
  return report;
}

}  // namespace flexteach::storage
