// Measurements imported onto runs, and the export journal.

#include "log_impl.hpp"

#include <nlohmann/json.hpp>

namespace flexteach::storage {

Result<std::int64_t> ExperimentLog::addMeasurement(const MeasurementRecord& m) {
  if (auto r = m.validate(); !r) return fail(r.error());
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginImmediate(db);
  if (!txn) return fail(txn.error());
  if (auto r = detail::requireRun(db, m.run_id); !r) return fail(r.error());
  auto st = sql::Stmt::prepare(
      db, std::string("INSERT INTO measurements (run_id, imported_at, source_name, source_hash, "
                      "format, channel_map, notes) VALUES (?, ") +
              detail::kNowSql + ", ?, ?, ?, ?, ?)");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, m.run_id); !r) return fail(r.error());
  if (auto r = st->bind(2, std::string_view(m.source_name)); !r) return fail(r.error());
  if (auto r = st->bind(3, std::string_view(m.source_hash)); !r) return fail(r.error());
  if (auto r = st->bind(4, std::string_view(m.format)); !r) return fail(r.error());
  if (auto r = st->bind(5, std::string_view(m.channel_map.dump())); !r) return fail(r.error());
  if (auto r = st->bind(6, std::string_view(m.notes)); !r) return fail(r.error());
  if (auto r = st->run(); !r) return fail(r.error().withContext("add measurement"));
  const std::int64_t id = db.lastInsertId();
  for (const auto& s : m.series) {
    if (auto r = detail::writeSeries(db, m.run_id, id, s); !r) return fail(r.error());
  }
  if (auto r = txn->commit(); !r) return fail(r.error());
  return id;
}

namespace {
constexpr const char* kMeasurementColumns =
    "SELECT id, run_id, imported_at, source_name, source_hash, format, channel_map, notes, "
    "(SELECT ifnull(group_concat(name, char(31)), '') FROM "
    "  (SELECT name FROM series s WHERE s.measurement_id = m.id ORDER BY s.id)) "
    "FROM measurements m ";

std::vector<std::string> split31(const std::string& joined) {
  std::vector<std::string> out;
  if (joined.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = joined.find('\x1f', start);
    out.push_back(joined.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

MeasurementSummary readMeasurementSummary(const sql::Stmt& st) {
  return MeasurementSummary{st.columnInt(0),          st.columnInt(1),  st.columnText(2),
                            st.columnText(3),         st.columnText(4), st.columnText(5),
                            split31(st.columnText(8))};
}
}  // namespace

Result<std::vector<MeasurementSummary>> ExperimentLog::listMeasurements(std::int64_t run_id) const {
  const sql::Db& db = impl_->db;
  if (auto r = detail::requireRun(db, run_id); !r) return fail(r.error());
  auto st =
      sql::Stmt::prepare(db, std::string(kMeasurementColumns) + "WHERE run_id = ? ORDER BY id");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, run_id); !r) return fail(r.error());
  std::vector<MeasurementSummary> out;
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    out.push_back(readMeasurementSummary(*st));
  }
  return out;
}

Result<std::optional<MeasurementRecord>> ExperimentLog::loadLatestMeasurement(
    std::int64_t run_id) const {
  auto list = listMeasurements(run_id);
  if (!list) return fail(list.error());
  if (list->empty()) return std::optional<MeasurementRecord>{};
  auto m = loadMeasurement(list->back().id);  // listed by id: the last is the latest
  if (!m) return fail(m.error());
  return std::optional<MeasurementRecord>(std::move(*m));
}

Result<MeasurementRecord> ExperimentLog::loadMeasurement(std::int64_t measurement_id) const {
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginDeferred(db);
  if (!txn) return fail(txn.error());
  auto st = sql::Stmt::prepare(db, std::string(kMeasurementColumns) + "WHERE id = ?");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, measurement_id); !r) return fail(r.error());
  auto row = st->step();
  if (!row) return fail(row.error());
  if (!*row) return fail(detail::notFound("measurement", measurement_id));
  MeasurementRecord m;
  m.id = st->columnInt(0);
  m.run_id = st->columnInt(1);
  m.imported_at = st->columnText(2);
  m.source_name = st->columnText(3);
  m.source_hash = st->columnText(4);
  m.format = st->columnText(5);
  m.channel_map = nlohmann::json::parse(st->columnText(6), nullptr, false);
  if (m.channel_map.is_discarded()) {
    return fail(ErrorCode::kCorrupt,
                "measurement " + std::to_string(measurement_id) + ": unreadable channel map");
  }
  m.notes = st->columnText(7);
  auto infos = detail::listSeriesInfo(db, m.run_id, m.id);
  if (!infos) return fail(infos.error());
  for (const auto& info : *infos) {
    auto values = detail::readSeriesValues(
        db, info, "measurement " + std::to_string(m.id) + ", series \"" + info.name + "\"");
    if (!values) return fail(values.error());
    m.series.push_back(detail::toSeries(info, std::move(*values)));
  }
  return m;
}

Result<std::int64_t> ExperimentLog::recordExport(const ExportRecord& e) {
  if (auto r = e.validate(); !r) return fail(r.error());
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginImmediate(db);
  if (!txn) return fail(txn.error());
  if (e.run_id) {
    if (auto r = detail::requireRun(db, *e.run_id); !r) return fail(r.error());
  }
  auto st = sql::Stmt::prepare(
      db, std::string("INSERT INTO exports (run_id, created_at, what, destination, settings) "
                      "VALUES (?, ") +
              detail::kNowSql + ", ?, ?, ?)");
  if (!st) return fail(st.error());
  if (auto r = e.run_id ? st->bind(1, *e.run_id) : st->bindNull(1); !r) return fail(r.error());
  if (auto r = st->bind(2, std::string_view(e.what)); !r) return fail(r.error());
  if (auto r = st->bind(3, std::string_view(e.destination)); !r) return fail(r.error());
  if (auto r = st->bind(4, std::string_view(e.settings.dump())); !r) return fail(r.error());
  if (auto r = st->run(); !r) return fail(r.error());
  const std::int64_t id = db.lastInsertId();
  if (auto r = txn->commit(); !r) return fail(r.error());
  return id;
}

Result<std::vector<ExportRecord>> ExperimentLog::listExports(
    std::optional<std::int64_t> run_id) const {
  auto st = sql::Stmt::prepare(
      impl_->db, std::string("SELECT id, run_id, created_at, what, destination, settings FROM "
                             "exports ") +
                     (run_id ? "WHERE run_id = ? " : "") + "ORDER BY created_at DESC, id DESC");
  if (!st) return fail(st.error());
  if (run_id) {
    if (auto r = st->bind(1, *run_id); !r) return fail(r.error());
  }
  std::vector<ExportRecord> out;
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    ExportRecord e;
    e.id = st->columnInt(0);
    if (!st->isNull(1)) e.run_id = st->columnInt(1);
    e.created_at = st->columnText(2);
    e.what = st->columnText(3);
    e.destination = st->columnText(4);
    e.settings = nlohmann::json::parse(st->columnText(5), nullptr, false);
    if (e.settings.is_discarded()) e.settings = nlohmann::json::object();
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace flexteach::storage
