// The loader against real shared objects: each failure names the file and why.
#include "bcse/framework/loader.hpp"

#include <gtest/gtest.h>

using namespace bcse;
namespace fs = std::filesystem;

namespace {
fs::path fixture(const std::string& name) { return fs::path(BCSE_FIXTURE_DIR) / name / (name + ".so"); }

std::string load_error(const std::string& name, Registry& reg) {
  PluginLoadError err;
  EXPECT_FALSE(load_plugin(fixture(name), reg, err)) << name << " should not load";
  EXPECT_EQ(err.path, fixture(name));
  return err.str();
}
}  // namespace

TEST(Loader, GoodPluginRegistersItsStagesWithLibraryInfo) {
  Registry reg;
  PluginLoadError err;
  ASSERT_TRUE(load_plugin(fixture("good"), reg, err)) << err.str();
  const StageType* t = reg.find("fixture.scale");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->spec.role, "generic");
  ASSERT_NE(t->library, nullptr);
  EXPECT_EQ(t->library->name, "fixture_good");
  EXPECT_EQ(t->library->version, "1.2.3");
  EXPECT_EQ(t->library->fingerprint, BCSE_BUILD_FINGERPRINT);
  EXPECT_EQ(t->library->path, fixture("good"));
  EXPECT_NE(reg.find("fixture.source"), nullptr);
  auto stage = t->factory();
  EXPECT_NE(stage, nullptr);
}

TEST(Loader, WrongAbiVersionIsRejectedBeforeAnyCall) {
  Registry reg;
  std::string e = load_error("wrong_abi", reg);
  EXPECT_NE(e.find("plugin ABI version " + std::to_string(BCSE_ABI_VERSION + 41) + ", but this core speaks version " +
                   std::to_string(BCSE_ABI_VERSION)),
            std::string::npos)
      << e;
  EXPECT_TRUE(reg.types().empty());
}

TEST(Loader, PluginBuiltAgainstAbi3IsRejected) {
  static_assert(BCSE_ABI_VERSION == 4u, "ABI 4: ParamSpec::length (list params of a fixed length)");
  Registry reg;
  std::string e = load_error("abi_3", reg);
  EXPECT_NE(e.find("plugin ABI version 3, but this core speaks version 4; rebuild the plugin against this SDK"),
            std::string::npos)
      << e;
  EXPECT_TRUE(reg.types().empty());
}

TEST(Loader, WrongFingerprintIsRejected) {
  Registry reg;
  std::string e = load_error("wrong_fingerprint", reg);
  EXPECT_NE(e.find("build fingerprint 'sdk=9.9;libstdc++=1' does not match the core's"), std::string::npos) << e;
}

TEST(Loader, MissingEntrySymbolIsNamed) {
  Registry reg;
  std::string e = load_error("no_entry", reg);
  EXPECT_NE(e.find("no_entry.so: not a BeyondCSe plugin: no symbol 'bcse_plugin_entry'"), std::string::npos) << e;
}

TEST(Loader, FileThatIsNotAnElfLibrary) {
  Registry reg;
  std::string e = load_error("not_elf", reg);
  EXPECT_NE(e.find("not_elf.so: cannot open: "), std::string::npos) << e;
}

TEST(Loader, DuplicateTypeNamesBothLibrariesAndAddsNothing) {
  Registry reg;
  PluginLoadError err;
  ASSERT_TRUE(load_plugin(fixture("good"), reg, err));
  std::string e = load_error("duplicate", reg);
  EXPECT_NE(e.find(fixture("duplicate").string()), std::string::npos) << e;
  EXPECT_NE(e.find("stage type 'fixture.scale' is already registered by " + fixture("good").string()), std::string::npos)
      << e;
  // All or nothing: the duplicate's other stage did not sneak in.
  EXPECT_EQ(reg.find("fixture.extra"), nullptr);
}

TEST(Loader, ThrowingRegistrationIsReported) {
  Registry reg;
  std::string e = load_error("throwing_register", reg);
  EXPECT_NE(e.find("registering stages threw: missing calibration table"), std::string::npos) << e;
}

TEST(Loader, ALibraryWithOneBrokenSpecRegistersNothing) {
  Registry reg;
  std::string e = load_error("half_bad", reg);
  EXPECT_TRUE(e.find("declares op 'go' twice") != std::string::npos || e.find("min > max") != std::string::npos) << e;
  EXPECT_EQ(reg.find("fixture.half_ok"), nullptr) << "the valid first stage must not stay registered";
  EXPECT_TRUE(reg.libraries().empty());
}

TEST(Loader, SpecChecksNameDuplicateOpsAndImpossibleRanges) {
  const StageFactory f = [] { return std::unique_ptr<Stage>(); };
  StageSpec s{.type = "t", .description = "", .ops = {{"go", "", {}}, {"go", "", {}}}};
  EXPECT_THROW(Registry::check_spec(s, f), std::invalid_argument);
  s.ops.pop_back();
  EXPECT_NO_THROW(Registry::check_spec(s, f));
  s.params = {param_double("gain", 1.0, 2.0, 0.5, "")};
  try {
    Registry::check_spec(s, f);
    ADD_FAILURE() << "min > max accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("param 'gain' has min > max"), std::string::npos) << e.what();
  }
  s.params = {param_int("n", 50, 0, 10, "")};
  EXPECT_THROW(Registry::check_spec(s, f), std::invalid_argument);
  // A declared list length the default does not have, or a length on a scalar.
  s.params = {param_list_fixed("home", {0, 0, 0}, "")};
  EXPECT_NO_THROW(Registry::check_spec(s, f));
  s.params[0].length = 6;
  try {
    Registry::check_spec(s, f);
    ADD_FAILURE() << "a 3-value default of a 6-value list accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("param 'home' has a default of 3 values but declares length 6"), std::string::npos)
        << e.what();
  }
  s.params = {param_double("gain", 1.0, {}, {}, "")};
  s.params[0].length = 1;
  EXPECT_THROW(Registry::check_spec(s, f), std::invalid_argument);
  s.params = {};
  s.ops = {{"go", "", {out_port("x", "int", ""), out_port("x", "bool", "")}}};
  EXPECT_THROW(Registry::check_spec(s, f), std::invalid_argument);
}

TEST(Loader, LoadPluginsScansFoldersSortedAndReportsEachFailure) {
  Registry reg;
  auto errors = load_plugins({fs::path(BCSE_FIXTURE_DIR) / "good", fs::path(BCSE_FIXTURE_DIR) / "no_entry",
                              fs::path(BCSE_FIXTURE_DIR) / "does_not_exist"},
                             reg);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].path, fixture("no_entry"));
  // Loading the same folder again does not load (or duplicate) it twice.
  EXPECT_TRUE(load_plugins({fs::path(BCSE_FIXTURE_DIR) / "good"}, reg).empty());
}

TEST(Loader, DefaultPathHonoursEnvironment) {
  setenv("BCSE_PLUGIN_PATH", "/tmp/a:/tmp/b", 1);
  auto dirs = default_plugin_path();
  unsetenv("BCSE_PLUGIN_PATH");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[dirs.size() - 2], fs::path("/tmp/a"));
  EXPECT_EQ(dirs.back(), fs::path("/tmp/b"));
}
