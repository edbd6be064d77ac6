// The bad-pipeline corpus: each file breaks one rule, and its .expected file
// holds "[file:]LINE:COL: message" that validation must report.
#include "bcse/framework/loader.hpp"
#include "bcse/framework/pipeline.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace bcse;
namespace fs = std::filesystem;

namespace {

Registry& registry() {
  static Registry reg = [] {
    Registry r;
    auto errors = load_plugins({fs::path(BCSE_FIXTURE_DIR) / "good", fs::path(BCSE_PLUGIN_DIR)}, r);
    EXPECT_TRUE(errors.empty());
    return r;
  }();
  return reg;
}

std::string errors_of(const fs::path& file) {
  try {
    load_pipeline(file, registry());
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(BCSE_TEST_PIPELINES) / "bad"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(BadPipelines, CorpusCoversEveryRule) { EXPECT_GE(corpus().size(), 25u); }

TEST(BadPipelines, EachIsRejectedWithItsLineAndMessage) {
  for (const auto& file : corpus()) {
    SCOPED_TRACE(file.filename().string());
    fs::path exp = file;
    exp.replace_extension(".expected");
    std::ifstream in(exp);
    ASSERT_TRUE(in) << "missing " << exp;
    std::string expected;
    std::getline(in, expected);
    // "LINE:COL: msg" refers to the file itself; "other.yaml:LINE:COL: msg" to a file beside it.
    const size_t sep = expected.find(": ");
    ASSERT_NE(sep, std::string::npos) << "malformed " << exp;
    std::string where = expected.substr(0, sep);
    if (std::isdigit(static_cast<unsigned char>(where[0]))) {
      where = file.string() + ":" + where;
    } else {
      const size_t colon = where.find(':');
      where = (file.parent_path() / where.substr(0, colon)).lexically_normal().string() + where.substr(colon);
    }
    const std::string want = where + ": error: " + expected.substr(sep + 2);
    const std::string got = errors_of(file);
    ASSERT_FALSE(got.empty()) << "accepted, but should be rejected";
    EXPECT_NE(got.find(want), std::string::npos)
        << "want: " << want << "\ngot:\n" << got;
  }
}

TEST(GoodPipelines, EveryProjectPipelineValidates) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(BCSE_PROJECT_PIPELINES)) {
    if (e.path().extension() != ".yaml") continue;
    // Experiment files (bcse bench) have their own schema and test (bench_tests).
    if (e.path().parent_path().filename() == "experiments") continue;
    ++n;
    EXPECT_EQ(errors_of(e.path()), "") << e.path();
  }
  EXPECT_GT(n, 0);
}

TEST(GoodPipelines, TestPipelinesValidate) {
  for (const auto& e : fs::directory_iterator(fs::path(BCSE_TEST_PIPELINES) / "good"))
    EXPECT_EQ(errors_of(e.path()), "") << e.path();
}
