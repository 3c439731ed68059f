// The conformance suite, generated from the registry: every type that the in-tree plugins
// and the framework register gets the five checks of conformance.hpp (README.md). Nothing
// here names a plugin: a new plugin gets the suite by being built, and fails it until its
// conformance.yaml gives a minimal configuration for each of its types.
#include <gtest/gtest.h>

#include <boost/filesystem.hpp>
#include <cctype>
#include <map>
#include <set>

#include "conformance.hpp"
#include "support/test_support.hpp"

namespace {

using helmsman_conformance::Subject;
using helmsman_conformance::TypeRef;
namespace fs = boost::filesystem;

// Every registered type of the plugin directory of this build and the built-in ones.
std::vector<TypeRef> RegisteredTypes() {
  return helmsman_conformance::TypesOf(helmsman_test::Host().registry());
}

// A temporary directory per test process for the generated scenario files. The name is never
// destroyed: RemoveWorkDir's destructor reads it at exit, after function-local statics
// constructed later than it are gone (ASan: heap-use-after-free).
const std::string& WorkDir() {
  static const std::string* const dir = new std::string([] {
    const fs::path p = fs::temp_directory_path() / fs::unique_path("helmsman-conformance-%%%%%%%%");
    fs::create_directories(p);
    return p.string();
  }());
  return *dir;
}
struct RemoveWorkDir {
  ~RemoveWorkDir() {
    boost::system::error_code ec;
    fs::remove_all(WorkDir(), ec);
  }
} remove_work_dir;

class Conformance : public ::testing::TestWithParam<TypeRef> {
 protected:
  Subject s;
  void SetUp() override {
    const std::string why =
        helmsman_conformance::Build(GetParam(), HELMSMAN_SOURCE_DIR, helmsman_test::Host(), WorkDir(), s);
    ASSERT_EQ(why, "") << "check 1 (builds from its minimal configuration) failed";
  }
};

TEST_P(Conformance, BuildsFromMinimalConfiguration) {
  // SetUp built it; the subject is a scenario using the type, an optimiser, or a type this
  // build refuses with the documented message.
  EXPECT_TRUE(s.scenario || s.optimizer || !s.refused.empty());
}
TEST_P(Conformance, FiniteAtRestAndPerturbed) { EXPECT_EQ(helmsman_conformance::FiniteDerivatives(s), ""); }
TEST_P(Conformance, TwoRunsIdentical) { EXPECT_EQ(helmsman_conformance::TwoRunsIdentical(s), ""); }
TEST_P(Conformance, ThreadsIdentical) { EXPECT_EQ(helmsman_conformance::ThreadsIdentical(s), ""); }
TEST_P(Conformance, NanInputNamesVesselComponentAndType) {
  EXPECT_EQ(helmsman_conformance::NanInputsNamed(s), "");
}

std::string TestName(const ::testing::TestParamInfo<TypeRef>& info) {
  std::string n = info.param.interface_name + "_" + info.param.type_name;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Registry, Conformance, ::testing::ValuesIn(RegisteredTypes()), TestName);

// Every plugin folder has a conformance.yaml that its README links, and every entry of it
// names a type the plugin registers (no stale entries).
TEST(ConformanceFiles, EveryPluginFolderHasOneLinkedFromItsReadme) {
  std::map<std::string, std::set<std::string>> registered;  // conformance file -> its types
  for (const TypeRef& t : RegisteredTypes())
    registered[helmsman_conformance::ConformanceFileOf(t, HELMSMAN_SOURCE_DIR)].insert(t.type_name);
  std::size_t folders = 0;
  for (const auto& e : fs::directory_iterator(fs::path(HELMSMAN_SOURCE_DIR) / "plugins")) {
    if (!fs::exists(e.path() / "CMakeLists.txt")) continue;
    ++folders;
    const fs::path f = e.path() / "conformance.yaml";
    ASSERT_TRUE(fs::exists(f)) << e.path().filename() << " has no conformance.yaml";
    EXPECT_TRUE(helmsman_test::Contains(helmsman_test::ReadFile((e.path() / "README.md").string()),
                                        "conformance.yaml"))
        << e.path().filename() << "/README.md does not link its conformance.yaml";
    const auto it = registered.find(f.string());
    ASSERT_NE(it, registered.end()) << f << ": the plugin registers no type in this build";
    for (const std::string& key : helmsman::ConfigNode::LoadFile(f.string()).Keys())
      EXPECT_TRUE(it->second.count(key)) << f << ": entry '" << key << "' is not a type the plugin registers";
  }
  EXPECT_GE(folders, 22u);  // the in-tree plugins at the time of writing; more is fine
}

}  // namespace
