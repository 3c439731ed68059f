// Plugin loading: test plugin libraries built into ${CMAKE_BINARY_DIR}/test_plugins (never
// the real plugin directory). Every PluginError must name the library path and say what is
// wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "helmsman/units.hpp"
#include "support/test_support.hpp"

using helmsman::PluginError;
using helmsman::PluginHost;
using namespace helmsman_test;

namespace {

const std::string kRealDir = HELMSMAN_PLUGIN_DIR;
const std::string kGood = TEST_PLUGIN_GOOD;
const std::string kGoodDir = TEST_PLUGIN_GOOD_DIR;
const std::string kNoManifest = TEST_PLUGIN_NO_MANIFEST;
const std::string kWrongAbi = TEST_PLUGIN_WRONG_ABI;
const std::string kWrongSize = TEST_PLUGIN_WRONG_REGISTRY_SIZE;
const std::string kWrongFingerprint = TEST_PLUGIN_WRONG_FINGERPRINT;
const std::string kDuplicate = TEST_PLUGIN_DUPLICATE_TYPE;

std::string LoadError(PluginHost& host, const std::string& lib) {
  return MessageOf<PluginError>([&] { host.LoadLibrary(lib); });
}

TEST(PluginLoading, TestPluginsAreNotInTheRealPluginDirectory) {
  for (const auto& p : {kGood, kNoManifest, kWrongAbi, kWrongSize, kWrongFingerprint, kDuplicate}) {
    EXPECT_NE(boost::filesystem::path(p).parent_path().lexically_normal(),
              boost::filesystem::path(kRealDir).lexically_normal())
        << p;
  }
}

TEST(PluginLoading, RealPluginsLoad) {
  PluginHost host;
  host.LoadDirectory(kRealDir);
  std::vector<std::string> names;
  for (const auto& l : host.libraries()) names.push_back(l.name);
  for (const char* n : {"linear_3dof", "propulsion_first_order_delay", "rudder_servo"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  // Types are attributed to the library that registered them; built-ins to "built-in".
  for (const auto& e : host.registry().entries()) {
    if (e.type_name == "rudder_servo") {
      EXPECT_EQ(e.library, kRealDir + "/libhelmsman_plugin_rudder_servo.so");
    }
    if (e.type_name == "command_pulse") {
      EXPECT_EQ(e.library, "built-in");
    }
  }
  EXPECT_TRUE(host.registry().Has("Hull", "linear_3dof"));
}

TEST(PluginLoading, NoManifest) {
  PluginHost host;
  EXPECT_EQ(LoadError(host, kNoManifest),
            kNoManifest +
                ": not a Helmsman plugin: no 'helmsman_plugin_manifest' symbol; define one with "
                "HELMSMAN_PLUGIN(name, version, register_fn)");
  EXPECT_TRUE(host.libraries().empty());
}

TEST(PluginLoading, WrongAbiVersion) {
  PluginHost host;
  EXPECT_EQ(LoadError(host, kWrongAbi),
            kWrongAbi + ": built against plugin ABI 99, framework is ABI 7; rebuild the plugin");
  EXPECT_TRUE(host.libraries().empty());
}

TEST(PluginLoading, WrongRegistrySize) {
  PluginHost host;
  const std::string n = std::to_string(sizeof(helmsman::Registry));
  const std::string n8 = std::to_string(sizeof(helmsman::Registry) + 8);
  EXPECT_EQ(LoadError(host, kWrongSize), kWrongSize + ": plugin saw sizeof(Registry) = " + n8 +
                                             ", framework has " + n + "; rebuild the plugin");
}

TEST(PluginLoading, WrongBuildFingerprint) {
  PluginHost host;
  const std::string m = LoadError(host, kWrongFingerprint);
  EXPECT_EQ(m, kWrongFingerprint +
                   ": build fingerprint 'gcc-0.0 cxx-199711L eigen-0.0.0 ptr-8' differs from the "
                   "framework's '" HELMSMAN_BUILD_FINGERPRINT "'; rebuild the plugin with the same compiler");
}

TEST(PluginLoading, DuplicateTypeNamesBothLibraries) {
  // A host on the stack: its destructor must not call into the unloaded library (see
  // FailedRegistrationIsRolledBack).
  PluginHost host;
  host.LoadDirectory(kRealDir);
  EXPECT_EQ(LoadError(host, kDuplicate),
            kDuplicate + ": duplicate type: Actuator 'rudder_servo' is already registered by " + kRealDir +
                "/libhelmsman_plugin_rudder_servo.so; remove one of the two libraries or rename the type");
  // The failed library is not listed as loaded.
  for (const auto& l : host.libraries()) EXPECT_NE(l.path, kDuplicate);
}

// Regression (fixed): types that a library registered before its registration failed used to
// stay in the registry although the library was unloaded again, so using such a type, or
// just destroying the host (std::function managers and shared_ptr control blocks live in the
// unloaded code), jumped into unmapped memory. The registration is now rolled back. Run in a
// child process so that a crash is a test failure, not the end of the test program.
TEST(PluginLoadingDeathTest, FailedRegistrationIsRolledBack) {
  EXPECT_EXIT(
      {
        {
          PluginHost host;
          host.LoadDirectory(kRealDir);
          try {
            host.LoadLibrary(kDuplicate);
          } catch (const PluginError&) {
          }
          if (host.registry().Has("Actuator", "test_dup_extra")) std::_Exit(2);
        }
        std::_Exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(PluginLoading, NotASharedLibrary) {
  TempDir dir;
  const std::string fake = dir / "libhelmsman_plugin_fake.so";
  WriteFile(fake, "this is not an ELF file\n");
  PluginHost host;
  const std::string m = LoadError(host, fake);
  EXPECT_EQ(m.rfind(fake + ": cannot load library: ", 0), 0u) << m;
  EXPECT_TRUE(Contains(m, "; check that it was built for this Helmsman")) << m;
  // LoadDirectory picks it up by its name and fails the same way.
  EXPECT_EQ(MessageOf<PluginError>([&] {
              host.LoadDirectory(dir.str());
            }).rfind(fake + ": cannot load library: ", 0),
            0u);
}

TEST(PluginLoading, MissingLibraryFile) {
  PluginHost host;
  const std::string p = kGoodDir + "/libhelmsman_plugin_does_not_exist.so";
  const std::string m = LoadError(host, p);
  EXPECT_EQ(m.rfind(p + ": cannot load library: ", 0), 0u) << m;
}

TEST(PluginLoading, MissingDirectory) {
  PluginHost host;
  const std::string d = kGoodDir + "/no_such_dir";
  EXPECT_EQ(
      MessageOf<PluginError>([&] { host.LoadDirectory(d); }),
      d + ": plugin directory does not exist; build the plugins first (tools/setup) or pass an existing "
          "--plugin-dir");
}

TEST(PluginLoading, DirectoryLoadsOnlyPluginNamedFiles) {
  TempDir dir;
  WriteFile(dir / "README.txt", "not a plugin\n");
  WriteFile(dir / "libother.so", "not a plugin either, and not named libhelmsman_plugin_*\n");
  PluginHost host;
  host.LoadDirectory(dir.str());  // nothing matches: no error, nothing loaded
  EXPECT_TRUE(host.libraries().empty());
}

TEST(PluginLoading, GoodPluginByDirectoryAndManifest) {
  PluginHost host;
  host.LoadDirectory(kGoodDir);
  ASSERT_EQ(host.libraries().size(), 1u);
  EXPECT_EQ(host.libraries()[0].name, "test_good");
  EXPECT_EQ(host.libraries()[0].version, "2.5.0");
  EXPECT_EQ(host.libraries()[0].path, kGood);
  EXPECT_TRUE(host.registry().Has("Actuator", "test_fixed_rudder"));
  EXPECT_TRUE(host.registry().Has("ForceModel", "test_yaw_moment"));
  EXPECT_FALSE(host.registry().Has("Actuator", "rudder_servo"));
  // Loading the same library twice registers its types twice: a duplicate error.
  const std::string m = LoadError(host, kGood);
  EXPECT_TRUE(Contains(m, "duplicate type: Actuator 'test_fixed_rudder' is already registered by " + kGood))
      << m;
}

// A scenario names the test plugin under `plugins:`; its types then run like built-in ones.
std::string GoodScenario(const TempDir& dir, const std::string& actuator_type, double angle_deg, double N) {
  std::ostringstream y;
  y << "scenario: good_plugin\n"
    << "plugins: [" << kGood << "]\n"
    << "time: {dt_T: 0.04, t_end_T: 60.0, record_every: 25}\n"
    << "vessels:\n"
    << "  - name: A\n"
    << "    hull: " << MarinerHull() << "\n"
    << "    actuators:\n"
    << "      - type: " << actuator_type << "\n"
    << "        angle_deg: " << angle_deg << "\n"
    << "    forces:\n"
    << "      - type: test_yaw_moment\n"
    << "        N: " << N << "\n";
  const std::string path = dir / "good_plugin.yaml";
  WriteFile(path, y.str());
  return path;
}

TEST(PluginLoading, GoodPluginTypesRunInAScenario) {
  TempDir dir;
  PluginHost host;
  host.LoadDirectory(kRealDir);
  const std::size_t real_libraries = host.libraries().size();
  {
    auto s = helmsman::Scenario::Load(GoodScenario(dir, "test_fixed_rudder", 5.0, 0.0), host);
    ASSERT_EQ(host.libraries().size(), real_libraries + 1);
    ASSERT_EQ(host.libraries().back().path, kGood);  // loaded because the scenario names it
    auto d = s->AllocateData();
    helmsman::MemoryRecorder rec;
    helmsman::Simulate(*s, *d, &rec);
    // Steady yaw rate r'/delta = -2.437087 (README §8) for delta = 5 deg; after 60 T the slow
    // mode (3.663 T) has decayed to exp(-16.4) = 8e-8 of the step.
    EXPECT_NEAR(rec.Column("A.r").back(), -2.437087376758345 * 5 * helmsman::kDegToRad, 1e-6);
    EXPECT_NEAR(rec.Column("A.rudder_deg").back(), 5.0, 1e-12);
    EXPECT_EQ(rec.Column("A.test_yaw_moment.N").back(), 0.0);
  }
  {
    // The yaw moment alone: steady r = N B11/(B11 B22 - B21 B12) = 1205.03 N.
    auto s = helmsman::Scenario::Load(GoodScenario(dir, "test_fixed_rudder", 0.0, 1e-4), host);
    EXPECT_EQ(host.libraries().size(), real_libraries + 1);  // not loaded a second time
    auto d = s->AllocateData();
    helmsman::MemoryRecorder rec;
    helmsman::Simulate(*s, *d, &rec);
    const double gain = 0.01243 / (0.01243 * 0.00227 - 0.0051 * 0.00351);
    EXPECT_NEAR(rec.Column("A.r").back(), 1e-4 * gain, 1e-6);
  }
}

TEST(PluginLoading, UnknownTypeListsKnownTypesIncludingPluginTypes) {
  TempDir dir;
  PluginHost host;
  host.LoadDirectory(kRealDir);
  const std::string path = GoodScenario(dir, "test_fixed_ruder", 5.0, 0.0);
  const std::string m = MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(path, host); });
  std::string list;
  for (const auto& k : host.registry().Known("Actuator")) list += (list.empty() ? "" : ", ") + k;
  EXPECT_TRUE(Contains(list, "test_fixed_rudder")) << list;
  EXPECT_TRUE(Contains(list, "rudder_servo")) << list;
  EXPECT_EQ(m, path +
                   ":8:15: error: vessels[0].actuators[0].type: unknown Actuator type 'test_fixed_ruder'; "
                   "known types: " +
                   list);
}

TEST(PluginLoading, UnknownTypeWithNothingLoaded) {
  // Without plugins there is no Hull type at all: the message says so.
  PluginHost host;
  const std::string f = SourcePath("configs/uhrin1976/reference_turn.yaml");
  const std::string m = MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(f, host); });
  EXPECT_TRUE(Contains(m, "mariner.yaml:")) << m;
  EXPECT_TRUE(Contains(m, "error: model: unknown Hull type 'linear_3dof'; known types: (none loaded)")) << m;
}

TEST(PluginLoading, ScenarioNamesAMissingPluginLibrary) {
  TempDir dir;
  const std::string path = dir / "missing_plugin.yaml";
  WriteFile(path, "scenario: x\nplugins: [libhelmsman_plugin_nothing.so]\ntime: {t_end_T: 1}\nvessels: []\n");
  PluginHost host;
  const std::string m = MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(path, host); });
  EXPECT_EQ(m, path + ":2:11: error: plugins[0]: plugin library '" + dir.str() +
                   "/libhelmsman_plugin_nothing.so' does not exist; check the path");
}

// Required channels (ChannelSpec::required), with the test plugin's test_required_reader: it
// reads the command test_demand and the signal test_level (written by test_level_source) and
// writes their product as test_echo (tests/data/bad_channel_required_*.yaml,
// bad_channel_signal_order.yaml).
TEST(PluginLoading, RequiredChannelsMustBeConnected) {
  PluginHost host;
  host.LoadDirectory(kRealDir);
  host.LoadLibrary(kGood);
  auto error = [&](const std::string& f) {
    return MessageOf<helmsman::ConfigError>([&] { helmsman::Scenario::Load(f, host); });
  };
  // A required signal with no writer at all.
  std::string f = DataPath("bad_channel_required_signal.yaml");
  EXPECT_EQ(error(f),
            f + ":11:15: error: vessels[0].actuators[0].type: actuator 'test_required_reader' "
                "(test_required_reader) reads signal 'test_level' [1], which no component of vessel 'A' "
                "writes; add the actuator that writes it before this one; signals written now: (none)");
  // Its writer listed after the reader.
  f = DataPath("bad_channel_signal_order.yaml");
  EXPECT_EQ(error(f),
            f + ":11:15: error: vessels[0].actuators[0].type: actuator 'test_required_reader' "
                "(test_required_reader) reads signal 'test_level', which an actuator listed after it writes; "
                "list the writer before the reader under 'actuators:'");
  // Written, but the required command is set by nothing (no `commands:` entry, law or event).
  f = DataPath("bad_channel_required_command.yaml");
  EXPECT_EQ(error(f),
            f + ":6:5: error: vessels[0]: command 'test_demand' [1] read by actuator 'test_required_reader' "
                "is set by nothing; give it a value under 'commands:' or add a guidance law or event that "
                "writes it");
  // Connected: the reader sees the command and the signal (2 * 3); the signals with a writer
  // are recorded as <vessel>.sig.<name>, the command as <vessel>.cmd.<name>.
  auto s = helmsman::Scenario::Load(f, host, {"vessels[0].commands={test_demand: 2.0}"});
  auto d = s->AllocateData();
  helmsman::MemoryRecorder rec;
  helmsman::Simulate(*s, *d, &rec);
  EXPECT_EQ(rec.Column("A.sig.test_level").back(), 3.0);
  EXPECT_EQ(rec.Column("A.sig.test_echo").back(), 6.0);
  EXPECT_EQ(rec.Column("A.cmd.test_demand").back(), 2.0);
}

}  // namespace
