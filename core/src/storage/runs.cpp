// Runs: add, list, load, edit, trash.

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "flexteach/common/version.hpp"
#include "flexteach/io/project.hpp"
#include "flexteach/storage/series_codec.hpp"
#include "log_impl.hpp"

namespace flexteach::storage {

namespace {

constexpr char kTagSeparator = '\x1f';

Result<void> checkTags(const std::vector<std::string>& tags) {
  for (const auto& t : tags) {
    if (t.empty() || t.size() > 64) {
      return fail(ErrorCode::kInvalidArgument, "a tag must have 1…64 bytes, got \"" + t + "\"");
    }
    if (std::any_of(t.begin(), t.end(),
                    [](char c) { return static_cast<unsigned char>(c) < 32; })) {
      return fail(ErrorCode::kInvalidArgument, "a tag must not contain control characters");
    }
  }
  return {};
}

Result<std::optional<std::int64_t>> storeProject(const sql::Db& db,
                                                 const std::optional<std::string>& json) {
  if (!json) return std::optional<std::int64_t>{};
  const std::string hash = io::projectHashOfText(*json);
  auto ins = sql::Stmt::prepare(db, std::string("INSERT INTO projects (hash, json, created_at) "
                                                "VALUES (?, ?, ") +
                                        detail::kNowSql + ") ON CONFLICT(hash) DO NOTHING");
  if (!ins) return fail(ins.error());
  if (auto r = ins->bind(1, std::string_view(hash)); !r) return fail(r.error());
  if (auto r = ins->bind(2, std::string_view(*json)); !r) return fail(r.error());
  if (auto r = ins->run(); !r) return fail(r.error());
  auto sel = sql::Stmt::prepare(db, "SELECT id, json FROM projects WHERE hash = ?");
  if (!sel) return fail(sel.error());
  if (auto r = sel->bind(1, std::string_view(hash)); !r) return fail(r.error());
  auto row = sel->step();
  if (!row) return fail(row.error());
  if (!*row) return fail(ErrorCode::kInternal, "project " + hash + " vanished");
  if (sel->columnText(1) != *json) {
    return fail(ErrorCode::kCorrupt, "project hash " + hash + " collides with a stored project");
  }
  return std::optional<std::int64_t>(sel->columnInt(0));
}

Result<void> insertTags(const sql::Db& db, std::int64_t run_id,
                        const std::vector<std::string>& tags) {
  const std::set<std::string> unique(tags.begin(), tags.end());
  auto st = sql::Stmt::prepare(db, "INSERT INTO run_tags (run_id, tag) VALUES (?, ?)");
  if (!st) return fail(st.error());
  for (const auto& t : unique) {
    if (auto r = st->bind(1, run_id); !r) return r;
    if (auto r = st->bind(2, std::string_view(t)); !r) return r;
    if (auto r = st->run(); !r) return r;
  }
  return {};
}

std::vector<std::string> splitTags(const std::string& joined) {
  std::vector<std::string> tags;
  if (joined.empty()) return tags;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = joined.find(kTagSeparator, start);
    tags.push_back(joined.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return tags;
}

constexpr const char* kSummaryColumns =
    "SELECT r.id, r.created_at, r.kind, r.name, r.notes, r.status, ifnull(p.hash, ''), "
    "r.trashed_at, "
    "(SELECT count(*) FROM series s WHERE s.run_id = r.id AND s.measurement_id IS NULL), "
    "(SELECT count(*) FROM measurements m WHERE m.run_id = r.id), "
    "(SELECT ifnull(group_concat(tag, char(31)), '') FROM "
    "  (SELECT tag FROM run_tags t WHERE t.run_id = r.id ORDER BY tag)), "
    "r.software_version, r.parameters, r.metrics, p.json "
    "FROM runs r LEFT JOIN projects p ON p.id = r.project_id ";

RunSummary readSummary(const sql::Stmt& st) {
  RunSummary s;
  s.id = st.columnInt(0);
  s.created_at = st.columnText(1);
  s.kind = st.columnText(2);
  s.name = st.columnText(3);
  s.notes = st.columnText(4);
  s.status = parseRunStatus(st.columnText(5)).value_or(RunStatus::kFailed);
  s.project_hash = st.columnText(6);
  if (!st.isNull(7)) s.trashed_at = st.columnText(7);
  s.series_count = st.columnInt(8);
  s.measurement_count = st.columnInt(9);
  s.tags = splitTags(st.columnText(10));
  return s;
}

}  // namespace

Result<std::int64_t> ExperimentLog::addRun(const RunRecord& run) {
  if (auto r = run.validate(); !r) return fail(r.error());
  if (auto r = checkTags(run.tags); !r) return fail(r.error());
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginImmediate(db);
  if (!txn) return fail(txn.error());
  auto project_id = storeProject(db, run.project_json);
  if (!project_id) return fail(project_id.error());
  auto st = sql::Stmt::prepare(
      db, std::string("INSERT INTO runs (created_at, kind, name, notes, software_version, "
                      "project_id, parameters, metrics, status) VALUES (") +
              detail::kNowSql + ", ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st) return fail(st.error());
  const std::string version =
      run.software_version.empty() ? std::string(kVersionString) : run.software_version;
  if (auto r = st->bind(1, std::string_view(run.kind)); !r) return fail(r.error());
  if (auto r = st->bind(2, std::string_view(run.name)); !r) return fail(r.error());
  if (auto r = st->bind(3, std::string_view(run.notes)); !r) return fail(r.error());
  if (auto r = st->bind(4, std::string_view(version)); !r) return fail(r.error());
  if (auto r = *project_id ? st->bind(5, **project_id) : st->bindNull(5); !r) {
    return fail(r.error());
  }
  if (auto r = st->bind(6, std::string_view(run.parameters.dump())); !r) return fail(r.error());
  if (auto r = st->bind(7, std::string_view(run.metrics.dump())); !r) return fail(r.error());
  if (auto r = st->bind(8, runStatusName(run.status)); !r) return fail(r.error());
  if (auto r = st->run(); !r) return fail(r.error().withContext("add run"));
  const std::int64_t id = db.lastInsertId();
  if (auto r = insertTags(db, id, run.tags); !r) return fail(r.error());
  for (const auto& s : run.series) {
    if (auto r = detail::writeSeries(db, id, std::nullopt, s); !r) return fail(r.error());
  }
  if (auto r = txn->commit(); !r) return fail(r.error());
  return id;
}

Result<std::vector<RunSummary>> ExperimentLog::listRuns(const RunFilter& filter) const {
  if (auto r = filter.validate(); !r) return fail(r.error());
  std::string sql = std::string(kSummaryColumns) + "WHERE 1";
  std::vector<std::string> texts;
  if (!filter.text.empty()) {
    sql +=
        " AND (instr(lower(r.name), lower(?)) > 0 OR instr(lower(r.notes), lower(?)) > 0 OR "
        "EXISTS (SELECT 1 FROM run_tags t WHERE t.run_id = r.id AND "
        "instr(lower(t.tag), lower(?)) > 0))";
    texts.insert(texts.end(), 3, filter.text);
  }
  if (filter.tag) {
    sql += " AND EXISTS (SELECT 1 FROM run_tags t WHERE t.run_id = r.id AND t.tag = ?)";
    texts.push_back(*filter.tag);
  }
  if (filter.kind) {
    sql += " AND r.kind = ?";
    texts.push_back(*filter.kind);
  }
  if (filter.from) {
    sql += " AND r.created_at >= ?";
    texts.push_back(*filter.from);
  }
  if (filter.to) {
    sql += " AND r.created_at < ?";
    texts.push_back(*filter.to);
  }
  if (filter.trash == TrashFilter::kExclude) sql += " AND r.trashed_at IS NULL";
  if (filter.trash == TrashFilter::kOnly) sql += " AND r.trashed_at IS NOT NULL";
  sql += " ORDER BY r.created_at DESC, r.id DESC LIMIT ? OFFSET ?";
  auto st = sql::Stmt::prepare(impl_->db, sql);
  if (!st) return fail(st.error());
  int index = 1;
  for (const auto& t : texts) {
    if (auto r = st->bind(index++, std::string_view(t)); !r) return fail(r.error());
  }
  if (auto r = st->bind(index++, filter.limit > 0 ? filter.limit : std::int64_t{-1}); !r) {
    return fail(r.error());
  }
  if (auto r = st->bind(index, filter.offset); !r) return fail(r.error());
  std::vector<RunSummary> out;
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    out.push_back(readSummary(*st));
  }
  return out;
}

Result<RunRecord> ExperimentLog::loadRun(std::int64_t run_id, bool with_series) const {
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginDeferred(db);  // one snapshot for the run and its series
  if (!txn) return fail(txn.error());
  auto st = sql::Stmt::prepare(db, std::string(kSummaryColumns) + "WHERE r.id = ?");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, run_id); !r) return fail(r.error());
  auto row = st->step();
  if (!row) return fail(row.error());
  if (!*row) return fail(detail::notFound("run", run_id));
  const RunSummary s = readSummary(*st);
  RunRecord run;
  run.id = s.id;
  run.created_at = s.created_at;
  run.kind = s.kind;
  run.name = s.name;
  run.notes = s.notes;
  run.tags = s.tags;
  run.status = s.status;
  run.project_hash = s.project_hash;
  run.trashed_at = s.trashed_at;
  run.software_version = st->columnText(11);
  run.parameters = nlohmann::json::parse(st->columnText(12), nullptr, false);
  run.metrics = nlohmann::json::parse(st->columnText(13), nullptr, false);
  if (run.parameters.is_discarded() || run.metrics.is_discarded()) {
    return fail(ErrorCode::kCorrupt, "run " + std::to_string(run_id) + ": unreadable JSON");
  }
  if (!st->isNull(14)) run.project_json = st->columnText(14);
  auto infos = detail::listSeriesInfo(db, run_id, std::nullopt);
  if (!infos) return fail(infos.error());
  run.series_info = std::move(*infos);
  if (with_series) {
    for (const auto& info : run.series_info) {
      auto values = detail::readSeriesValues(
          db, info, "run " + std::to_string(run_id) + ", series \"" + info.name + "\"");
      if (!values) return fail(values.error());
      run.series.push_back(detail::toSeries(info, std::move(*values)));
    }
  }
  return run;
}

Result<Series> ExperimentLog::loadSeries(std::int64_t run_id, const std::string& name) const {
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginDeferred(db);
  if (!txn) return fail(txn.error());
  if (auto r = detail::requireRun(db, run_id); !r) return fail(r.error());
  auto infos = detail::listSeriesInfo(db, run_id, std::nullopt);
  if (!infos) return fail(infos.error());
  for (const auto& info : *infos) {
    if (info.name != name) continue;
    auto values = detail::readSeriesValues(
        db, info, "run " + std::to_string(run_id) + ", series \"" + name + "\"");
    if (!values) return fail(values.error());
    return detail::toSeries(info, std::move(*values));
  }
  std::string names;
  for (const auto& info : *infos) names += (names.empty() ? "" : ", ") + info.name;
  return fail(ErrorCode::kInvalidArgument, "run " + std::to_string(run_id) + " has no series \"" +
                                               name + "\" (it has: " + names + ")");
}

namespace {
Result<void> updateRun(const sql::Db& db, const std::string& sql, std::int64_t run_id,
                       const std::optional<std::string>& text) {
  auto st = sql::Stmt::prepare(db, sql);
  if (!st) return fail(st.error());
  int index = 1;
  if (text) {
    if (auto r = st->bind(index++, std::string_view(*text)); !r) return r;
  }
  if (auto r = st->bind(index, run_id); !r) return r;
  if (auto r = st->run(); !r) return r;
  if (db.changes() == 0) return detail::requireRun(db, run_id);
  return {};
}
}  // namespace

Result<void> ExperimentLog::setName(std::int64_t run_id, const std::string& name) {
  return updateRun(impl_->db, "UPDATE runs SET name = ? WHERE id = ?", run_id, name);
}

Result<void> ExperimentLog::setNotes(std::int64_t run_id, const std::string& notes) {
  return updateRun(impl_->db, "UPDATE runs SET notes = ? WHERE id = ?", run_id, notes);
}

Result<void> ExperimentLog::setTags(std::int64_t run_id, const std::vector<std::string>& tags) {
  if (auto r = checkTags(tags); !r) return r;
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginImmediate(db);
  if (!txn) return fail(txn.error());
  if (auto r = detail::requireRun(db, run_id); !r) return r;
  if (auto r = updateRun(db, "DELETE FROM run_tags WHERE run_id = ?", run_id, std::nullopt); !r) {
    return r;
  }
  if (auto r = insertTags(db, run_id, tags); !r) return r;
  return txn->commit();
}

Result<void> ExperimentLog::trashRun(std::int64_t run_id) {
  return updateRun(impl_->db,
                   std::string("UPDATE runs SET trashed_at = ifnull(trashed_at, ") +
                       detail::kNowSql + ") WHERE id = ?",
                   run_id, std::nullopt);
}

Result<void> ExperimentLog::restoreRun(std::int64_t run_id) {
  return updateRun(impl_->db, "UPDATE runs SET trashed_at = NULL WHERE id = ?", run_id,
                   std::nullopt);
}

Result<std::int64_t> ExperimentLog::emptyTrash() {
  const sql::Db& db = impl_->db;
  auto txn = sql::Transaction::beginImmediate(db);
  if (!txn) return fail(txn.error());
  if (auto r = db.exec("DELETE FROM runs WHERE trashed_at IS NOT NULL"); !r) return fail(r.error());
  const std::int64_t n = db.changes();
  if (auto r = db.exec("DELETE FROM projects WHERE id NOT IN "
                       "(SELECT project_id FROM runs WHERE project_id IS NOT NULL)");
      !r) {
    return fail(r.error());
  }
  if (auto r = txn->commit(); !r) return fail(r.error());
  return n;
}

}  // namespace flexteach::storage
