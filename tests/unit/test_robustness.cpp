// Hostile and broken input files (issue 10, "crash and hang classes found by outside
// testing"): each must end in a configuration (or plugin) error naming the file, line and
// key, within a few seconds, and never in a crash or a hang. The bad files are written by
// the tests into a temporary directory; every load runs in a forked child with a deadline,
// so that a regression shows as "crashed with signal N" or "did not finish", not as a dead
// test runner.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>

#include "helmsman/config.hpp"
#include "helmsman/geometry.hpp"
#include "helmsman/plugin.hpp"
#include "support/test_support.hpp"

using helmsman::ConfigError;
using helmsman::ConfigNode;
using helmsman::InputLimits;
using helmsman::PluginError;
using helmsman::PluginHost;
using helmsman::Scenario;
using namespace helmsman_test;

namespace {

// What a child process reported: the message of the error it caught, or how it ended.
struct Outcome {
  std::string text;       // the error's what(), prefixed "ConfigError: " / "PluginError: " / ...
  bool finished = false;  // exited by itself before the deadline
  int signal = 0;         // the signal that killed it (0: none)
  double seconds = 0;
};

// A hang guard, not a timing: a hang never ends, while the slowest of these inputs takes about
// 1.3 s of CPU in a Release build and 11 s of wall time in the ASan+UBSan build on a loaded
// 2-core machine. 120 s tells the two apart on any machine CI uses.
constexpr double kHangGuardS = 120;

// Runs `f` in a forked child with a deadline of `limit_s` seconds. The child writes what
// `f` threw (or "no error") to a pipe and exits; a child that crashes or overruns is reported.
Outcome Isolated(const std::function<void()>& f, double limit_s = kHangGuardS) {
  Host();  // load the plugins once, in the parent, before forking
  int fds[2];
  if (::pipe(fds) != 0) return {"pipe failed"};
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::string msg;
    try {
      f();
      msg = "no error";
    } catch (const ConfigError& e) {
      msg = std::string("ConfigError: ") + e.what();
    } catch (const PluginError& e) {
      msg = std::string("PluginError: ") + e.what();
    } catch (const std::exception& e) {
      msg = std::string("other exception: ") + e.what();
    }
    std::size_t off = 0;
    while (off < msg.size()) {
      const ssize_t n = ::write(fds[1], msg.data() + off, msg.size() - off);
      if (n <= 0) break;
      off += static_cast<std::size_t>(n);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  Outcome o;
  char buf[4096];
  for (;;) {
    const double left =
        limit_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) break;
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left * 1000) + 1) <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;  // the child closed the pipe (it exited or died)
    o.text.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  if (::waitpid(pid, &status, WNOHANG) == 0) {
    // still running after the deadline (or hung after closing the pipe): kill it
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(0.5);
    while (::waitpid(pid, &status, WNOHANG) == 0 && std::chrono::steady_clock::now() < until) ::usleep(10000);
    if (::waitpid(pid, &status, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return o;  // not finished
    }
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.finished = WIFEXITED(status);
  o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return o;
}

// Checks that the child finished in time (no crash, no hang) and returns its message.
std::string Message(const Outcome& o, double limit_s = kHangGuardS) {
  EXPECT_TRUE(o.finished) << (o.signal ? "crashed with signal " + std::to_string(o.signal)
                                       : "did not finish in time");
  EXPECT_LT(o.seconds, limit_s) << o.text;
  return o.text;
}

std::string LoadScenarioError(const std::string& file, const std::vector<std::string>& sets = {}) {
  return Message(Isolated([&] { Scenario::Load(file, Host(), sets); }));
}

// A small valid scenario with `extra` appended (and its hull at `hull`).
std::string Scenario1(const std::string& hull = MarinerHull(), const std::string& extra = "") {
  return "scenario: robust\n"
         "time: {integrator: rk4, dt_T: 0.04, t_end_T: 1.0}\n"
         "vessels:\n"
         "  - name: A\n"
         "    hull: " +
         hull +
         "\n"
         "    actuators: [{type: rudder_servo}]\n" +
         extra;
}

// A copy of the Mariner hull (YAML and URDF) in `dir`, with `edit` applied to the YAML text.
std::string HullCopy(const TempDir& dir, const std::function<void(std::string&)>& edit = {},
                     const std::function<void(std::string&)>& edit_urdf = {}) {
  std::string y = ReadFile(MarinerHull());
  std::string u = ReadFile(SourcePath("hulls/mariner/mariner.urdf"));
  if (edit) edit(y);
  if (edit_urdf) edit_urdf(u);
  WriteFile(dir / "mariner.yaml", y);
  WriteFile(dir / "mariner.urdf", u);
  return dir / "mariner.yaml";
}

void Replace(std::string& s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

// --- 1. an alias inside its own anchor (a cyclic tree; used to end in SIGSEGV) ---------

TEST(Robustness, AliasCycleInScenario) {
  TempDir d;
  const std::string f = d / "cycle.yaml";
  WriteFile(f, "scenario: cyc\ntype: &a {x: *a}\n");
  EXPECT_EQ(LoadScenarioError(f),
            "ConfigError: " + f +
                ":2:14: error: type.x: alias '*a' is inside the node of its own anchor '&a' (a "
                "cycle); an alias may only repeat a complete node written before it");
  // deeper inside, in a list
  WriteFile(f, Scenario1(MarinerHull(), "events:\n  - &ev {type: command_pulse, more: [1, *ev]}\n"));
  EXPECT_EQ(LoadScenarioError(f),
            "ConfigError: " + f +
                ":8:41: error: events[0].more[1]: alias '*ev' is inside the node of its own "
                "anchor '&ev' (a cycle); an alias may only repeat a complete node written before it");
}

TEST(Robustness, AliasCycleInHullFile) {
  TempDir d;
  const std::string hull = HullCopy(d, [](std::string& y) { y += "\nextra: &h [1, {again: *h}]\n"; });
  const std::string f = d / "s.yaml";
  WriteFile(f, Scenario1(hull));
  const std::string m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(m, hull + ":")) << m;
  EXPECT_TRUE(
      Contains(m, ": error: extra[1].again: alias '*h' is inside the node of its own anchor '&h' (a cycle)"))
      << m;
}

TEST(Robustness, AliasCycleInSetValue) {
  const std::string turn = SourcePath("configs/uhrin1976/reference_turn.yaml");
  const std::string m = LoadScenarioError(turn, {"description=&a [*a]"});
  EXPECT_EQ(m, "ConfigError: " + turn +
                   ": error: --set description=&a [*a]: the value is refused ([0]: "
                   "alias '*a' is inside the node of its own anchor '&a' (a cycle); an alias may "
                   "only repeat a complete node written before it); write --set key.path=value, "
                   "e.g. --set time.t_end_T=10");
}

// --- 2. "billion laughs": aliases that expand to 10^10 nodes --------------------------

TEST(Robustness, BillionLaughs) {
  TempDir d;
  const std::string f = d / "laughs.yaml";
  std::string y = "scenario: lol\nl0: &l0 [ha, ha, ha, ha, ha, ha, ha, ha, ha, ha]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string p = "*l" + std::to_string(i - 1);
    y += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 10; ++k) y += ", " + p;
    y += "]\n";
  }
  WriteFile(f, y);
  const std::string m = LoadScenarioError(f);
  // l0..l4 hold 123455 nodes, l5 (1111111) passes 10^6 in all at its eighth alias
  EXPECT_EQ(m, "ConfigError: " + f +
                   ":7:45: error: l5[7]: alias '*l4' makes the document hold more than 1000000 "
                   "nodes with its aliases expanded; at most 1000000 nodes (aliases count as often as "
                   "they are used)");
}

// --- 3. size and nesting limits; unknown keys are reported in linear time ---------------

TEST(Robustness, FileOverSizeLimit) {
  TempDir d;
  const std::string f = d / "big.yaml";
  {
    std::string y = "scenario: big\n";
    y.reserve(20u << 20);
    for (int i = 0; y.size() < (20u << 20); ++i) y += "unknown_key_" + std::to_string(i) + ": 1\n";
    WriteFile(f, y);
  }
  const std::string m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(m, f + ": error: the file has ")) << m;
  EXPECT_TRUE(Contains(m, " bytes, more than the limit for a YAML file (1 MB); at most 1048576 bytes")) << m;
}

TEST(Robustness, ManyUnknownKeysListedUpToALimit) {
  TempDir d;
  const std::string f = d / "many.yaml";
  std::string y = Scenario1();
  std::size_t n = 0;
  while (y.size() < InputLimits::kYamlBytes - 100) y += "unknown_key_" + std::to_string(n++) + ": 1\n";
  WriteFile(f, y);
  const std::string m = LoadScenarioError(f);
  EXPECT_TRUE(
      Contains(m, f + ":7:1: error: (top level): key 'unknown_key_0' is not a parameter; known keys: "))
      << m;
  EXPECT_TRUE(Contains(m, f + ":26:1: error: (top level): key 'unknown_key_19' is not a parameter")) << m;
  EXPECT_FALSE(Contains(m, "'unknown_key_20'")) << "at most 20 are listed";
  EXPECT_TRUE(Contains(m, "\n" + f + ": error: " + std::to_string(n - 20) +
                              " more keys that are not parameters are not listed; fix the ones above first"))
      << m.substr(m.size() - 300);
}

TEST(Robustness, ManyDuplicateKeysListedUpToALimit) {
  TempDir d;
  const std::string f = d / "dup.yaml";
  std::string y = Scenario1();
  for (int i = 0; i < 30; ++i) y += "scenario: again\n";
  WriteFile(f, y);
  const std::string m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(m, "ConfigError: " + f +
                              ":7:1: error: scenario: duplicate key (first at line 1); each key may "
                              "appear once\n"))
      << m;
  EXPECT_TRUE(Contains(m, f + ":26:1: error: scenario: duplicate key")) << m;
  EXPECT_FALSE(Contains(m, f + ":27:1:")) << m;
  EXPECT_TRUE(
      Contains(m, "\n" + f + ": error: 10 more duplicate keys are not listed; fix the ones above first"))
      << m;
}

TEST(Robustness, DeepYamlNesting) {
  TempDir d;
  const std::string f = d / "deep.yaml";
  WriteFile(f, "scenario: deep\nx: " + std::string(100, '[') + std::string(100, ']') + "\n");
  const std::string m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(m, "ConfigError: " + f + ":2:67: error: x")) << m;
  EXPECT_TRUE(
      Contains(m, ": maps and lists are nested deeper than 64 levels; at most 64 nested maps and lists"))
      << m;
}

// --- 5. FIFOs, directories and devices given as input files ---------------------------

TEST(Robustness, FifoAndDevicesAsInputFiles) {
  TempDir d;
  const std::string fifo = d / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(LoadScenarioError(fifo),
            "ConfigError: " + fifo + ": error: is a FIFO (named pipe), not a regular file; give a YAML file");
  EXPECT_EQ(LoadScenarioError("/dev/zero"),
            "ConfigError: /dev/zero: error: is a character device, not a regular file; give a YAML file");
  // as the hull of a vessel: at the scenario's `hull:` key
  const std::string f = d / "s.yaml";
  WriteFile(f, Scenario1(fifo));
  EXPECT_EQ(LoadScenarioError(f), "ConfigError: " + f + ":5:11: error: vessels[0].hull: '" + fifo +
                                      "' is a FIFO (named pipe), not a regular file; give a file");
  // as the URDF of a hull: at the hull's `geometry:` key
  const std::string urdf_fifo = d / "fifo.urdf";
  ASSERT_EQ(::mkfifo(urdf_fifo.c_str(), 0600), 0);
  const std::string hull =
      HullCopy(d, [&](std::string& y) { Replace(y, "geometry: mariner.urdf", "geometry: fifo.urdf"); });
  WriteFile(f, Scenario1(hull));
  std::string m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(m, hull + ":")) << m;
  EXPECT_TRUE(Contains(
      m, ": error: geometry: '" + urdf_fifo + "' is a FIFO (named pipe), not a regular file; give a file"))
      << m;
  // and LoadHullGeometry itself
  EXPECT_EQ(
      Message(Isolated([&] { helmsman::LoadHullGeometry(urdf_fifo); })),
      "ConfigError: " + urdf_fifo + ": error: is a FIFO (named pipe), not a regular file; give a URDF file");
  // as a table of a plugin (SLOPES y_table): at its key
  const std::string table_fifo = d / "y.csv";
  ASSERT_EQ(::mkfifo(table_fifo.c_str(), 0600), 0);
  WriteFile(
      f, Scenario1(
             MarinerHull(),
             "  - {name: B, hull: " + MarinerHull() +
                 ", initial: {y_L: 0.2}, actuators: [{type: rudder_servo}]}\n"
                 "interactions:\n  - {type: interaction_slopes, reference: A, other: B, y_table: y.csv}\n"));
  m = LoadScenarioError(f);
  EXPECT_EQ(m, "ConfigError: " + f + ":9:65: error: interactions[0].y_table: '" + table_fifo +
                   "' is a FIFO (named pipe), not a regular file; give a file");
  // a directory, as before
  EXPECT_EQ(LoadScenarioError(d.str()),
            "ConfigError: " + d.str() + ": error: is a directory; give a YAML file");
}

// --- 6. URDF: nesting depth and unquoted attributes, checked before TinyXML/urdfdom ------

TEST(Robustness, DeepUrdf) {
  TempDir d;
  const std::string urdf = d / "deep.urdf";
  std::string u = ReadFile(SourcePath("hulls/mariner/mariner.urdf"));
  std::string deep;
  for (int i = 0; i < 5000; ++i) deep += "<n>";
  for (int i = 0; i < 5000; ++i) deep += "</n>";
  Replace(u, "<link name=\"fore_sensor\"/>", "<link name=\"fore_sensor\"/>" + deep);
  WriteFile(urdf, u);
  const std::string m = Message(Isolated([&] { helmsman::LoadHullGeometry(urdf); }));
  // <robot> is level 1: the 64th <n> is level 65, at column 29 + 3 * 63 of line 47
  EXPECT_EQ(m, "ConfigError: " + urdf + ":47:" + std::to_string(29 + 3 * 63) +
                   ": error: n: elements are nested deeper than 64 levels; at most 64 nested elements");
}

TEST(Robustness, UnquotedUrdfAttribute) {
  TempDir d;
  const std::string urdf = d / "unquoted.urdf";
  std::string u = ReadFile(SourcePath("hulls/mariner/mariner.urdf"));
  Replace(u, "<link name=\"fore_sensor\"/>", "<link name=fore_sensor/>");
  WriteFile(urdf, u);
  EXPECT_EQ(Message(Isolated([&] { helmsman::LoadHullGeometry(urdf); })),
            "ConfigError: " + urdf +
                ":47:14: error: link.name: the attribute value is not in quotes; write "
                "name=\"...\" (XML attribute values are quoted)");
}

TEST(Robustness, InvalidUtf8Urdf) {
  // A UTF-8 lead byte as the file's last byte made TinyXML read past the end of the text
  // (ASan, tests/fuzz/regressions/urdf/utf8_lead_byte_at_end.urdf): now refused first.
  TempDir d;
  const std::string urdf = d / "cut.urdf";
  const std::string u = ReadFile(SourcePath("hulls/mariner/mariner.urdf"));
  ASSERT_EQ(u.back(), '\n');
  WriteFile(urdf, u + "\xD0");
  const auto lines = std::count(u.begin(), u.end(), '\n');  // the byte is alone on the next line
  EXPECT_EQ(Message(Isolated([&] { helmsman::LoadHullGeometry(urdf); })),
            "ConfigError: " + urdf + ":" + std::to_string(lines + 1) +
                ":1: error: invalid UTF-8 (byte 0xD0); save the file as UTF-8 text");
}

// --- 7. absurd step counts ------------------------------------------------------------

TEST(Robustness, AbsurdStepCount) {
  TempDir d;
  const std::string f = d / "long.yaml";
  std::string y = Scenario1();
  Replace(y, "t_end_T: 1.0", "t_end_T: 4e10");
  WriteFile(f, y);
  EXPECT_EQ(LoadScenarioError(f),
            "ConfigError: " + f +
                ":2:46: error: time.t_end_T: the run would take 1e+12 steps (t_end_T = 4e10 / "
                "dt_T = 0.04); at most 100000000 steps are allowed: use a larger step or a "
                "shorter run, or raise time.max_steps");
  Replace(y, "t_end_T: 4e10", "t_end_T: 1.0");
  Replace(y, "dt_T: 0.04", "dt_T: 1e-12");
  WriteFile(f, y);
  EXPECT_TRUE(Contains(LoadScenarioError(f),
                       "time.t_end_T: the run would take 1e+12 steps (t_end_T = 1.0 / dt_T = 1e-12)"));
  // in seconds, from --set
  const std::string turn = SourcePath("configs/uhrin1976/reference_turn.yaml");
  const std::string m = LoadScenarioError(turn, {"time.t_end_T=1e7", "time.dt_T=0.01"});
  EXPECT_EQ(m, "ConfigError: " + turn +
                   ": --set time.t_end_T: error: time.t_end_T: the run would take 1e+09 steps "
                   "(t_end_T = 1e7 / dt_T = 0.01); at most 100000000 steps are allowed: use a "
                   "larger step or a shorter run, or raise time.max_steps");
  // time.max_steps: the explicit option for more
  EXPECT_EQ(LoadScenarioError(turn, {"time.t_end_T=1e7", "time.dt_T=0.01", "time.max_steps=2e9"}),
            "no error");
}

// --- 8. numbers and names too large ---------------------------------------------------

TEST(Robustness, HugeTunableIndex) {
  auto run = RunScenario(SourcePath("configs/uhrin1976/reference_turn.yaml"), {"time.t_end_T=0.1"});
  const std::string m =
      Message(Isolated([&] { run->data->SetTunable("guidance[99999999999999999999].RSENS", 1); }));
  EXPECT_TRUE(Contains(m, "ConfigError: ")) << m;
  EXPECT_TRUE(Contains(m,
                       ": error: tunable 'guidance[99999999999999999999].RSENS': no guidance law "
                       "'99999999999999999999' (the scenario has 0)"))
      << m;
}

TEST(Robustness, HugeSetIndex) {
  const std::string turn = SourcePath("configs/uhrin1976/reference_turn.yaml");
  EXPECT_EQ(LoadScenarioError(turn, {"vessels[18446744073709551616].name=B"}),
            "ConfigError: " + turn +
                ": error: --set vessels[18446744073709551616].name=B: index "
                "[18446744073709551616] is out of range; write --set key.path=value, e.g. --set "
                "time.t_end_T=10");
  // a key path of more parts than the nesting limit
  std::string deep = "description";
  for (int i = 0; i < 70; ++i) deep += ".x";
  EXPECT_TRUE(Contains(LoadScenarioError(turn, {deep + "=1"}),
                       ": the key path has 71 parts; at most 64 are allowed"));
}

TEST(Robustness, LongScenarioName) {
  TempDir d;
  const std::string f = d / "name.yaml";
  std::string y = Scenario1();
  Replace(y, "scenario: robust", "scenario: " + std::string(300, 'n'));
  WriteFile(f, y);
  EXPECT_EQ(LoadScenarioError(f),
            "ConfigError: " + f +
                ":1:11: error: scenario: the scenario name has 300 bytes, longer than the "
                "file-name limit; the name is the default output directory out/<name>: at most "
                "255 bytes");
}

TEST(Robustness, LongPathsInFiles) {
  TempDir d;
  const std::string f = d / "s.yaml";
  const std::string longname(300, 'h');
  const std::string limits = "at most 255 bytes per file or directory name and 4095 in all";
  // the hull of a vessel
  WriteFile(f, Scenario1(longname + ".yaml"));
  EXPECT_EQ(LoadScenarioError(f), "ConfigError: " + f +
                                      ":5:11: error: vessels[0].hull: the path has a name of 305 "
                                      "bytes, longer than the file-name limit; " +
                                      limits);
  // the URDF of a hull
  const std::string hull =
      HullCopy(d, [&](std::string& y) { Replace(y, "geometry: mariner.urdf", "geometry: " + longname); });
  WriteFile(f, Scenario1(hull));
  std::string m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(m, hull + ":")) << m;
  EXPECT_TRUE(Contains(
      m, ": error: geometry: the path has a name of 300 bytes, longer than the file-name limit; " + limits))
      << m;
  // a plugin's table
  WriteFile(f,
            Scenario1(MarinerHull(),
                      "  - {name: B, hull: " + MarinerHull() +
                          ", initial: {y_L: 0.2}, actuators: [{type: rudder_servo}]}\n"
                          "interactions:\n  - {type: interaction_slopes, reference: A, other: B, y_table: " +
                          longname + "}\n"));
  EXPECT_EQ(LoadScenarioError(f), "ConfigError: " + f +
                                      ":9:65: error: interactions[0].y_table: the path has a name of "
                                      "300 bytes, longer than the file-name limit; " +
                                      limits);
  // a whole path over the limit (many short names)
  std::string deep_path;
  for (int i = 0; i < 1000; ++i) deep_path += "abcd/";
  WriteFile(f, Scenario1(deep_path + "h.yaml"));
  m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(m, "vessels[0].hull: the path is ")) << m;
  EXPECT_TRUE(Contains(m, " bytes long, longer than the path limit; " + limits)) << m;
  // the file itself
  EXPECT_EQ(LoadScenarioError(d / longname),
            "ConfigError: " + (d / longname) +
                ": error: the path has a name of 300 bytes, longer than the file-name "
                "limit; " +
                limits);
}

// --- 9. accepted silently before: now errors ------------------------------------------

TEST(Robustness, TwoYamlDocuments) {
  TempDir d;
  const std::string f = d / "two.yaml";
  WriteFile(f, Scenario1() + "---\nscenario: second\n");
  EXPECT_EQ(LoadScenarioError(f), "ConfigError: " + f +
                                      ":7:1: error: (top level): a second YAML document starts here; a "
                                      "file holds one document: remove this '---' line and what "
                                      "follows, or split the file");
  // one document with an explicit start and end marker is fine
  WriteFile(f, "---\n" + Scenario1() + "...\n");
  EXPECT_EQ(LoadScenarioError(f), "no error");
}

TEST(Robustness, InvalidUtf8) {
  TempDir d;
  const std::string f = d / "latin1.yaml";
  std::string y = Scenario1();
  Replace(y, "scenario: robust", "scenario: robust\ndescription: caf\xE9 au lait");
  WriteFile(f, y);
  EXPECT_EQ(LoadScenarioError(f),
            "ConfigError: " + f + ":2:17: error: invalid UTF-8 (byte 0xE9); save the file as UTF-8 text");
  // valid UTF-8 (two- and three-byte characters) is accepted; columns count characters
  Replace(y, "caf\xE9", "caf\xC3\xA9 \xE2\x89\xA4");
  WriteFile(f, y);
  EXPECT_EQ(LoadScenarioError(f), "no error");
  // overlong encodings and surrogates are invalid too
  EXPECT_THROW(helmsman::CheckYamlText("a: \xC0\xAF", "t"), ConfigError);
  EXPECT_THROW(helmsman::CheckYamlText("a: \xED\xA0\x80", "t"), ConfigError);
  EXPECT_THROW(helmsman::CheckYamlText("a: \xF4\x90\x80\x80", "t"), ConfigError);
  EXPECT_NO_THROW(helmsman::CheckYamlText("a: \xF0\x9F\x9A\xA2", "t"));
}

TEST(Robustness, GuidanceSensorChannelNobodyProvides) {
  const std::string ras = SourcePath("configs/uhrin1976/program06_swtch.yaml");
  std::string m = LoadScenarioError(ras, {"guidance[0].sensor=radar"});
  EXPECT_TRUE(Contains(m, "ConfigError: " + ras +
                              ": --set guidance[0].sensor: error: guidance[0].sensor: vessel 'B' has "
                              "no sensor channel 'radar.R1'; give the vessel a range_bearing sensor "
                              "with id 'radar' or set 'sensor:' to its id (channels: range_bearing.R1,"))
      << m;
  // formation_station (its plugin is not among the ones this executable depends on: it is
  // checked when the build has made it)
  if (Host().registry().Has("GuidanceLaw", "formation_station")) {
    const std::string column = SourcePath("configs/formation/column.yaml");
    m = LoadScenarioError(column, {"guidance[0].sensor=radar"});
    EXPECT_TRUE(Contains(
        m, "ConfigError: " + column + ": --set guidance[0].sensor: error: guidance[0].sensor: vessel "))
        << m;
    EXPECT_TRUE(Contains(m,
                         " has no sensor channel 'radar.R1'; give it a range_bearing sensor with id 'radar' "
                         "targeting the guide "))
        << m;
  }
  // and a vessel without any sensor, with the law's default sensor id
  TempDir d;
  std::string text = ReadFile(ras);
  Replace(text, "sensors:", "sensors_gone:");
  const std::string f = d / "nosensor.yaml";
  std::string hull_fix = text;
  // the copy lives elsewhere: make its relative hull paths absolute
  for (std::size_t at; (at = hull_fix.find("../../hulls/")) != std::string::npos;)
    hull_fix.replace(at, std::string("../../hulls/").size(), SourcePath("hulls") + "/");
  WriteFile(f, hull_fix);
  m = LoadScenarioError(f);
  EXPECT_TRUE(Contains(
      m, f + ":40:13: error: guidance[0].sensor: vessel 'B' has no sensor channel 'range_bearing.R1'; give "
             "the vessel "
             "a range_bearing sensor with id 'range_bearing' or set 'sensor:' to its id (channels: none)"))
      << m;
}

// --- 4. plugin directories: truncated libraries and things that are not files ----------

const std::string kRebuild = "; check that it was built for this Helmsman (rebuild or reinstall it)";

TEST(Robustness, TruncatedPluginLibrary) {
  TempDir d;
  const std::string real = std::string(HELMSMAN_PLUGIN_DIR) + "/libhelmsman_plugin_rudder_servo.so";
  const std::string text = ReadFile(real);
  ASSERT_GT(text.size(), 4096u);
  const std::string cut = d / "libhelmsman_plugin_rudder_servo.so";
  WriteFile(cut, text.substr(0, text.size() / 2));
  std::string m = Message(Isolated([&] {
    PluginHost h;
    h.LoadDirectory(d.str());
  }));
  EXPECT_TRUE(Contains(m, "PluginError: " + cut + ": cannot load library: its ")) << m;
  EXPECT_TRUE(Contains(m, "past the end of the file (" + std::to_string(text.size() / 2) +
                              " bytes): the file is truncated" + kRebuild))
      << m;
  // shorter than an ELF header, and not ELF at all
  WriteFile(cut, text.substr(0, 10));
  m = Message(Isolated([&] { PluginHost().LoadLibrary(cut); }));
  EXPECT_EQ(m, "PluginError: " + cut +
                   ": cannot load library: the file has 10 bytes, fewer than an ELF header (64): it "
                   "is truncated or not a library" +
                   kRebuild);
  WriteFile(cut, std::string(200, 'x'));
  m = Message(Isolated([&] { PluginHost().LoadLibrary(cut); }));
  EXPECT_EQ(
      m, "PluginError: " + cut + ": cannot load library: not an ELF file (no ELF magic number)" + kRebuild);
  // a whole copy still loads
  WriteFile(cut, text);
  EXPECT_EQ(Message(Isolated([&] { PluginHost().LoadLibrary(cut); })), "no error");
}

TEST(Robustness, NonRegularFilesInPluginDirectory) {
  TempDir d;
  const std::string fifo = d / "libhelmsman_plugin_fifo.so";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(d / "libhelmsman_plugin_dir.so");
  const std::string m = Message(Isolated([&] {
    PluginHost h;
    h.LoadDirectory(d.str());
    std::vector<std::string> w = h.warnings();
    std::sort(w.begin(), w.end());
    std::string all;
    for (const auto& line : w) all += line + "\n";
    throw ConfigError(all);  // hand the warnings to the parent
  }));
  EXPECT_EQ(m, "ConfigError: " + (d / "libhelmsman_plugin_dir.so") +
                   ": skipped: it is a directory, not a regular file\n" + fifo +
                   ": skipped: it is a FIFO (named pipe), not a regular file\n")
      << m;
  // named directly (e.g. under a scenario's plugins:), it is an error
  EXPECT_EQ(Message(Isolated([&] { PluginHost().LoadLibrary(fifo); })),
            "PluginError: " + fifo + ": cannot load library: it is a FIFO (named pipe), not a regular file" +
                kRebuild);
}

}  // namespace
