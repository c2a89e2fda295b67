// C header (compiled and run with the system C compiler) and .mat (read back with libmatio).
#include <gtest/gtest.h>
#include <matio.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <regex>

#include "export_test_util.hpp"
#include "flexteach/io/export/formats.hpp"

namespace flexteach::io::exporting {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("flexteach_export_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string run(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

TEST(CHeaderExport, Int32ArrayCompilesAndHoldsTheCounts) {
  ExportData d = test::paperObjective();
  d.meta.project_name = "evil */ name";  // must not end the comment
  ExportParams p;
  p.format = Format::kCHeader;
  p.unit = Unit::kCounts;
  p.counts_per_rev = 10000.0;
  p.c_name = "belt_u";
  auto r = CHeaderExporter().render(d, p);
  ASSERT_TRUE(r) << r.error().message;
  const std::string n = std::to_string(d.signal.values.size());
  EXPECT_NE(r->text.find("static const int32_t belt_u[" + n + "] = {"), std::string::npos);
  EXPECT_NE(r->text.find("#define BELT_U_COUNT " + n + "u"), std::string::npos);
  EXPECT_NE(r->text.find(" * project_name=evil * / name"), std::string::npos);
  const fs::path dir = tempDir("c");
  { std::ofstream(dir / "belt_u.h") << r->text; }
  {
    std::ofstream(dir / "main.c")
        << "#include <stdio.h>\n#include \"belt_u.h\"\nint main(void) {\n  long long s = 0;\n"
           "  for (unsigned k = 1; k < BELT_U_COUNT; ++k) s += belt_u[k] - belt_u[k - 1];\n"
           "  printf(\"%u %lld %d %.17g\\n\", BELT_U_COUNT, s, belt_u[BELT_U_COUNT - 1],"
           " BELT_U_CYCLE_S);\n  return 0;\n}\n";
  }
  int st = -1;
  const std::string exe = (dir / "main").string();
  const std::string log =
      run("cc -std=c99 -Wall -Wextra -Werror -o " + exe + " " + (dir / "main.c").string() + " 2>&1",
          &st);
  if (st == 127) GTEST_SKIP() << "no C compiler";
  ASSERT_EQ(st, 0) << log;
  const std::string out = run(exe, &st);
  const long long total = std::llround(6.28 * 10000.0 / (2.0 * std::numbers::pi));
  EXPECT_EQ(out, n + " " + std::to_string(total) + " " + std::to_string(total) +
                     " 0.00025000000000000001\n");  // printf %.17g of the literal 0.00025
  fs::remove_all(dir);
}

TEST(CHeaderExport, DoubleArrayReadsBackExactly) {
  const ExportData d = test::paperObjective();
  ExportParams p;
  p.format = Format::kCHeader;
  auto r = CHeaderExporter().render(d, p);
  ASSERT_TRUE(r);
  const auto open = r->text.find("= {\n");
  const auto close = r->text.find("};");
  ASSERT_NE(open, std::string::npos);
  std::stringstream body(r->text.substr(open + 4, close - open - 4));
  std::vector<double> v;
  for (std::string cell; std::getline(body, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), static_cast<std::size_t>(d.signal.values.size()));
  for (std::size_t k = 0; k < v.size(); ++k)
    ASSERT_EQ(v[k], d.signal.values[static_cast<Eigen::Index>(k)]);
  p.c_name = "int";
  EXPECT_FALSE(CHeaderExporter().render(d, p));
  p.c_name = "9lives";
  EXPECT_FALSE(CHeaderExporter().render(d, p));
}

std::vector<double> readDoubles(mat_t* mat, const char* name) {
  matvar_t* v = Mat_VarRead(mat, name);
  if (!v) return {};
  std::vector<double> out;
  if (v->class_type == MAT_C_DOUBLE) {
    const auto* p = static_cast<const double*>(v->data);
    out.assign(p, p + v->nbytes / sizeof(double));
  } else if (v->class_type == MAT_C_INT32) {
    const auto* p = static_cast<const std::int32_t*>(v->data);
    for (std::size_t k = 0; k < v->nbytes / sizeof(std::int32_t); ++k) out.push_back(p[k]);
  }
  Mat_VarFree(v);
  return out;
}

std::string metaField(matvar_t* meta, const char* field) {
  matvar_t* f = Mat_VarGetStructFieldByName(meta, field, 0);
  if (!f || !f->data || f->class_type != MAT_C_CHAR) return {};
  return std::string(static_cast<const char*>(f->data), f->nbytes);
}

// A numeric field: a 1×1 double (what MATLAB/Octave read as a number, no str2double).
std::optional<double> metaNumber(matvar_t* meta, const char* field) {
  matvar_t* f = Mat_VarGetStructFieldByName(meta, field, 0);
  if (!f || !f->data || f->class_type != MAT_C_DOUBLE || f->nbytes != sizeof(double)) return {};
  return *static_cast<const double*>(f->data);
}

TEST(MatExport, ReadBackWithLibmatio) {
  const ExportData d = test::paperObjective();
  ExportParams p;
  p.format = Format::kMat;
  p.unit = Unit::kCounts;
  p.counts_per_rev = 10000.0;
  const fs::path dir = tempDir("mat");
  const fs::path file = dir / "run.mat";
  auto s = MatExporter().write(d, p, file);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_FALSE(MatExporter().render(d, p));  // binary: no text
  mat_t* mat = Mat_Open(file.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  EXPECT_EQ(Mat_GetVersion(mat), MAT_FT_MAT5);
  const auto t = readDoubles(mat, "t");
  const auto r = readDoubles(mat, "r");
  const auto rv = readDoubles(mat, "r_vel");
  const auto rc = readDoubles(mat, "r_counts");
  const auto run_t = readDoubles(mat, "run_t");
  const auto acc = readDoubles(mat, "run_r_acc");
  const auto n = static_cast<std::size_t>(d.signal.values.size());
  ASSERT_EQ(t.size(), n);
  ASSERT_EQ(r.size(), n);
  ASSERT_EQ(rv.size(), n);
  ASSERT_EQ(rc.size(), n);
  ASSERT_EQ(run_t.size(), n);
  ASSERT_EQ(acc.size(), n);
  const double scale = p.scale();
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    ASSERT_EQ(r[k], scale * d.signal.values[i]);
    ASSERT_EQ(rc[k], static_cast<double>(std::llround(r[k])));
    ASSERT_EQ(acc[k], d.series[1].values[i]);
    ASSERT_EQ(t[k], static_cast<double>(k) * d.signal.T);
  }
  matvar_t* meta = Mat_VarRead(mat, "meta");
  ASSERT_NE(meta, nullptr);
  EXPECT_EQ(metaField(meta, "project_name"), "paper-belt");
  EXPECT_EQ(metaField(meta, "project_hash"), "0123456789abcdef");
  EXPECT_EQ(metaField(meta, "unit"), "counts");
  EXPECT_EQ(metaNumber(meta, "T_s"), 0.00025);
  EXPECT_EQ(metaNumber(meta, "cycle_s"), 0.00025);
  EXPECT_EQ(metaNumber(meta, "samples"), static_cast<double>(n));
  EXPECT_EQ(metaNumber(meta, "format_version"), 1.0);
  EXPECT_EQ(metaNumber(meta, "counts_per_rev"), 10000.0);
  EXPECT_EQ(metaNumber(meta, "scale"), scale);
  EXPECT_EQ(metaField(meta, "scale_unit"), "counts/rad");
  EXPECT_EQ(metaNumber(meta, "sign"), 1.0);
  const double total = static_cast<double>(std::llround(6.28 * scale));
  EXPECT_EQ(metaNumber(meta, "final_count"), total);
  EXPECT_EQ(metaNumber(meta, "final_value"), r.back());
  ASSERT_TRUE(metaNumber(meta, "peak_increment"));
  EXPECT_EQ(*metaNumber(meta, "peak_increment"), static_cast<double>(*s->peak_increment));
  EXPECT_EQ(metaField(meta, "unit_t"), "s");
  EXPECT_EQ(metaField(meta, "unit_r"), "counts");
  EXPECT_EQ(metaField(meta, "unit_r_vel"), "counts/s");
  EXPECT_EQ(metaField(meta, "unit_r_counts"), "counts");
  EXPECT_EQ(metaField(meta, "unit_run_t"), "s");
  EXPECT_EQ(metaField(meta, "unit_run_r_acc"), "rad/s^2");
  // Every variable of the file has its unit in meta, and the summary counts them all.
  Mat_Rewind(mat);
  std::size_t variables = 0;
  while (matvar_t* v = Mat_VarReadNextInfo(mat)) {
    ++variables;
    const std::string vn = v->name;
    if (vn != "meta") {
      EXPECT_FALSE(metaField(meta, ("unit_" + vn).c_str()).empty()) << vn;
    }
    Mat_VarFree(v);
  }
  EXPECT_EQ(variables, 6u + d.series.size());  // t r r_vel r_counts run_t meta + run_*
  EXPECT_EQ(s->details["variables"], variables);
  Mat_VarFree(meta);
  Mat_Close(mat);
  EXPECT_EQ(s->final_count, std::llround(6.28 * scale));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace flexteach::io::exporting
