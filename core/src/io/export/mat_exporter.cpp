#include <matio.h>

#include <cerrno>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "flexteach/common/atomic_file.hpp"
#include "flexteach/io/export/formats.hpp"
#include "mat_verify.hpp"
#include "text_common.hpp"

namespace flexteach::io::exporting {

namespace {
struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

// A MATLAB identifier: letters, digits and '_', starting with a letter, at most 63 characters.
std::string matlabName(const std::string& name, const std::string& fallback) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = fallback + out;
  return out.substr(0, 63);
}

MatVar column(const char* name, const double* data, std::size_t n) {
  size_t dims[2] = {n, 1};
  return MatVar(
      Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(data), 0));
}

MatVar text(const std::string& s) {
  size_t dims[2] = {1, s.size()};
  return MatVar(
      Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(s.data()), 0));
}

// A 1×1 double (libmatio copies the value: MAT_F_DONT_COPY_DATA is not set).
MatVar scalar(double v) {
  size_t dims[2] = {1, 1};
  return MatVar(Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &v, 0));
}

// A field of the struct meta: a number (double) or a text.
struct MetaField {
  std::string name;
  std::string text;
  std::optional<double> number;
};

// The common metadata with its numbers as doubles (no str2double needed in MATLAB).
std::vector<MetaField> metaFields(const detail::KeyValues& kv, double scale,
                                  const std::string& unit) {
  static const std::vector<std::string> kNumeric{
      "format_version",  "sign", "counts_per_rev", "gear_ratio",
      "pulley_radius_m", "T_s",  "cycle_s",        "samples"};
  std::vector<MetaField> out;
  for (const auto& [k, v] : kv) {
    if (k == "scale") {
      out.push_back({"scale", "", scale});
      out.push_back({"scale_unit", unit + "/rad", std::nullopt});
    } else if (std::find(kNumeric.begin(), kNumeric.end(), k) != kNumeric.end()) {
      out.push_back({k, "", std::strtod(v.c_str(), nullptr)});
    } else {
      out.push_back({k, v, std::nullopt});
    }
  }
  return out;
}

// libmatio does not set errno itself; what the C library left there is the best cause known.
int lastError() { return errno != 0 ? errno : EIO; }

// Writes one variable and records its name for the check of the closed file.
class MatWriter {
 public:
  explicit MatWriter(common::TempFile& file) : file_(file) {}

  Result<void> create() {
    errno = 0;
    mat_.reset(Mat_CreateVer(file_.path().c_str(), nullptr, MAT_FT_MAT5));
    if (!mat_) return fail(common::fileError(file_.target(), "create the .mat file", lastError()));
    return {};
  }
  Result<void> put(MatVar var, const std::string& name) {
    if (!var) return fail(ErrorCode::kInternal, "cannot build the MATLAB variable " + name);
    if (Mat_VarWrite(mat_.get(), var.get(), MAT_COMPRESSION_NONE) != 0) {
      return fail(
          common::fileError(file_.target(), "write the MATLAB variable " + name, lastError()));
    }
    names_.push_back(name);
    return {};
  }
  [[nodiscard]] std::size_t count() const { return names_.size(); }
  // Closes the file (its result checked), flushes it to the disk and checks what is there.
  Result<void> finish() {
    if (Mat_Close(mat_.release()) != 0) {
      return fail(common::fileError(file_.target(), "close the .mat file", lastError()));
    }
    if (auto r = file_.sync(); !r) return r;
    return detail::verifyMatFile(file_.path(), file_.target(), names_);
  }

 private:
  common::TempFile& file_;
  MatFile mat_;
  std::vector<std::string> names_;
};
}  // namespace

Result<Rendered> MatExporter::render(const ExportData&, const ExportParams&) const {
  return fail(ErrorCode::kUnsupported, "a .mat file is binary: it has no text preview");
}

Result<ExportSummary> MatExporter::write(const ExportData& data, const ExportParams& params_in,
                                         const std::filesystem::path& path) const {
  ExportParams params = params_in;
  params.format = format();
  const bool velocity =
      static_cast<bool>(data.signal.exact_position) || data.signal.velocity.size() != 0;
  auto p = prepareSignal(data, params, params.cycle.value_or(data.signal.T), velocity, false);
  if (!p) return fail(p.error());
  const auto n = static_cast<std::size_t>(p->size());
  const std::string name = matlabName(data.meta.signal_name, "value");
  detail::KeyValues kv =
      detail::metadata(data, params, p->source_T, p->cycle, n, p->resampling, p->velocity_source);
  kv.emplace_back("variables", "t [s], " + name + " [" + std::string(unitName(params.unit)) +
                                   "], run_* series of the run in SI on run_t [s]");

  const std::string unit(unitName(params.unit));
  std::vector<MetaField> fields = metaFields(kv, params.scale(), unit);
  fields.push_back({"final_value", "", p->value[p->size() - 1]});
  if (p->counts) {
    fields.push_back({"final_count", "", static_cast<double>(p->counts->finalCount())});
    fields.push_back({"peak_increment", "", static_cast<double>(p->counts->peak_increment)});
    fields.push_back({"max_remainder", "", p->counts->max_remainder});
  }
  std::size_t written = 0;

  auto produce = [&](common::TempFile& file) -> Result<void> {
    MatWriter mat(file);
    std::vector<MetaField> meta_fields = fields;
    // Writes a variable and records its unit as meta.unit_<name>.
    auto put = [&](MatVar var, const std::string& v, const std::string& u) -> Result<void> {
      if (auto r = mat.put(std::move(var), v); !r) return r;
      meta_fields.push_back({"unit_" + v, u, std::nullopt});
      return {};
    };
    if (auto r = mat.create(); !r) return r;
    if (auto r = put(column("t", p->t.data(), n), "t", "s"); !r) return r;
    if (auto r = put(column(name.c_str(), p->value.data(), n), name, unit); !r) return r;
    if (velocity) {
      const std::string v = name + "_vel";
      if (auto r = put(column(v.c_str(), p->velocity.data(), n), v, unit + "/s"); !r) return r;
    }
    if (p->counts) {
      const std::string c = name + "_counts";
      size_t dims[2] = {n, 1};
      MatVar var(Mat_VarCreate(c.c_str(), MAT_C_INT32, MAT_T_INT32, 2, dims,
                               p->counts->positions.data(), 0));
      if (auto r = put(std::move(var), c, "counts"); !r) return r;
    }
    const auto nrun = static_cast<std::size_t>(data.signal.values.size());
    Eigen::VectorXd t_run(static_cast<Eigen::Index>(nrun));
    for (std::size_t k = 0; k < nrun; ++k) {
      t_run[static_cast<Eigen::Index>(k)] = static_cast<double>(k) * data.signal.T;
    }
    if (auto r = put(column("run_t", t_run.data(), nrun), "run_t", "s"); !r) return r;
    for (const auto& s : data.series) {
      const std::string v = "run_" + matlabName(s.name, "s");
      if (auto r = put(column(v.c_str(), s.values.data(), nrun), v, s.unit); !r) return r;
    }
    std::vector<const char*> cfields;
    for (const auto& f : meta_fields) cfields.push_back(f.name.c_str());
    size_t dims[2] = {1, 1};
    MatVar meta(Mat_VarCreateStruct("meta", 2, dims, cfields.data(),
                                    static_cast<unsigned>(cfields.size())));
    if (!meta) return fail(ErrorCode::kIo, "cannot create the MATLAB struct meta");
    for (const auto& f : meta_fields) {
      MatVar value = f.number ? scalar(*f.number) : text(f.text);
      Mat_VarSetStructFieldByName(meta.get(), f.name.c_str(), 0, value.release());
    }
    if (auto r = mat.put(std::move(meta), "meta"); !r) return r;
    written = mat.count();
    return mat.finish();
  };
  if (auto w = common::writeFileAtomically(path, produce); !w) return fail(w.error());
  ExportSummary s = detail::summaryOf(params, *p);
  s.file = path.string();
  s.details = {{"variables", written}};  // meta included
  return s;
}

}  // namespace flexteach::io::exporting
