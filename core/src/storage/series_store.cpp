// Series rows and their BLOB chunks.

#include <algorithm>

#include "flexteach/storage/series_codec.hpp"
#include "log_impl.hpp"

namespace flexteach::storage::detail {

Error notFound(const std::string& what, std::int64_t id) {
  return Error{ErrorCode::kInvalidArgument, "no " + what + " with id " + std::to_string(id)};
}

Result<void> requireRun(const sql::Db& db, std::int64_t run_id) {
  auto st = sql::Stmt::prepare(db, "SELECT 1 FROM runs WHERE id = ?");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, run_id); !r) return r;
  auto row = st->step();
  if (!row) return fail(row.error());
  if (!*row) return fail(notFound("run", run_id));
  return {};
}

Result<void> writeSeries(const sql::Db& db, std::int64_t run_id,
                         std::optional<std::int64_t> measurement_id, const Series& series) {
  const std::vector<unsigned char> bytes = encodeFloat64Le(series.values);
  auto st = sql::Stmt::prepare(
      db,
      "INSERT INTO series (run_id, measurement_id, name, unit, dtype, dt, t0, count, checksum) "
      "VALUES (?, ?, ?, ?, 'f64le', ?, ?, ?, ?)");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, run_id); !r) return r;
  if (auto r = measurement_id ? st->bind(2, *measurement_id) : st->bindNull(2); !r) return r;
  if (auto r = st->bind(3, std::string_view(series.name)); !r) return r;
  if (auto r = st->bind(4, std::string_view(series.unit)); !r) return r;
  if (auto r = st->bind(5, series.dt); !r) return r;
  if (auto r = st->bind(6, series.t0); !r) return r;
  if (auto r = st->bind(7, static_cast<std::int64_t>(series.values.size())); !r) return r;
  if (auto r = st->bind(8, std::string_view(checksumString(fnv1a64(bytes)))); !r) return r;
  if (auto r = st->run(); !r) return fail(r.error().withContext("series \"" + series.name + "\""));
  const std::int64_t series_id = db.lastInsertId();
  auto chunk =
      sql::Stmt::prepare(db, "INSERT INTO series_chunks (series_id, seq, data) VALUES (?, ?, ?)");
  if (!chunk) return fail(chunk.error());
  const std::span<const unsigned char> all(bytes);
  std::int64_t seq = 0;
  for (std::size_t off = 0; off < bytes.size(); off += kMaxChunkBytes, ++seq) {
    const std::size_t n = std::min(kMaxChunkBytes, bytes.size() - off);
    if (auto r = chunk->bind(1, series_id); !r) return r;
    if (auto r = chunk->bind(2, seq); !r) return r;
    if (auto r = chunk->bind(3, all.subspan(off, n)); !r) return r;
    if (auto r = chunk->run(); !r) return r;
  }
  return {};
}

Result<std::vector<SeriesInfo>> listSeriesInfo(const sql::Db& db, std::int64_t run_id,
                                               std::optional<std::int64_t> measurement_id) {
  auto st = sql::Stmt::prepare(
      db, measurement_id ? "SELECT id, name, unit, dt, t0, count, checksum FROM series "
                           "WHERE run_id = ? AND measurement_id = ? ORDER BY id"
                         : "SELECT id, name, unit, dt, t0, count, checksum FROM series "
                           "WHERE run_id = ? AND measurement_id IS NULL ORDER BY id");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, run_id); !r) return fail(r.error());
  if (measurement_id) {
    if (auto r = st->bind(2, *measurement_id); !r) return fail(r.error());
  }
  std::vector<SeriesInfo> out;
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error());
    if (!*row) break;
    out.push_back(SeriesInfo{st->columnInt(0), st->columnText(1), st->columnText(2),
                             st->columnDouble(3), st->columnDouble(4), st->columnInt(5),
                             st->columnText(6)});
  }
  return out;
}

Result<std::vector<double>> readSeriesValues(const sql::Db& db, const SeriesInfo& info,
                                             const std::string& context) {
  auto corrupt = [&](const std::string& what) {
    return fail(ErrorCode::kCorrupt, context + ": " + what +
                                         " — the experiment log is damaged; run `log check` "
                                         "and restore a backup");
  };
  if (info.count < 0) return corrupt("negative sample count");
  auto st = sql::Stmt::prepare(
      db, "SELECT seq, data FROM series_chunks WHERE series_id = ? ORDER BY seq");
  if (!st) return fail(st.error());
  if (auto r = st->bind(1, info.id); !r) return fail(r.error());
  const std::size_t expected = static_cast<std::size_t>(info.count) * sizeof(double);
  std::vector<unsigned char> bytes;
  bytes.reserve(expected);
  std::int64_t next = 0;
  std::uint64_t h = kFnvOffset;
  while (true) {
    auto row = st->step();
    if (!row) return fail(row.error().withContext(context));
    if (!*row) break;
    if (st->columnInt(0) != next) {
      return corrupt("chunk " + std::to_string(next) + " is missing");
    }
    const auto blob = st->columnBlob(1);
    if (blob.size() > kMaxChunkBytes || blob.size() % sizeof(double) != 0 ||
        bytes.size() + blob.size() > expected) {
      return corrupt("chunk " + std::to_string(next) + " has a wrong size (" +
                     std::to_string(blob.size()) + " bytes)");
    }
    h = fnv1a64(blob, h);
    bytes.insert(bytes.end(), blob.begin(), blob.end());
    ++next;
  }
  if (bytes.size() != expected) {
    return corrupt("holds " + std::to_string(bytes.size() / sizeof(double)) + " samples, " +
                   std::to_string(info.count) + " expected");
  }
  const std::string actual = checksumString(h);
  if (actual != info.checksum) {
    return corrupt("checksum mismatch (stored " + info.checksum + ", computed " + actual + ")");
  }
  return decodeFloat64Le(bytes);
}

Series toSeries(const SeriesInfo& info, std::vector<double> values) {
  return Series{info.name, info.unit, info.dt, info.t0, std::move(values)};
}

}  // namespace flexteach::storage::detail
