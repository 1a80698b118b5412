// Hostile input: bad files the suite builds itself (re-hashed checkpoints with deep nesting,
// empty and huge shapes, NaN scalars, garbage; special files; oversized numbers), signals and a
// full disk, run against the commands with a time limit. Each case must end with its exit code,
// one line on stderr, within the time limit, and leave nothing partial behind.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/files.h"
#include "engine/core/hash.h"
#include "engine/core/json.h"
#include "test_util.h"

namespace semdp {
namespace {

namespace fs = std::filesystem;
constexpr double kCaseSeconds = 20;  // the hangs this suite guards against ran for minutes

std::string Dir() {
  static const std::string d = testing::FreshTempDir("hostile");
  return d;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Spit(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary) << data;
}

// A checkpoint's parts: header JSON text and payload; Join re-hashes them so that the parser,
// not the hash check, meets whatever the header says.
struct CheckpointParts {
  std::string header, payload;
};

CheckpointParts Split(const std::string& file) {
  uint64_t len = 0;
  std::memcpy(&len, file.data() + 14, 8);
  return {file.substr(22, len), file.substr(22 + len, file.size() - 22 - len - 8)};
}

std::string Join(const CheckpointParts& p) {
  std::string out = "SEMDPCKPT\n";
  const uint32_t version = 1;
  const uint64_t len = p.header.size();
  out.append(reinterpret_cast<const char*>(&version), 4);
  out.append(reinterpret_cast<const char*>(&len), 8);
  out += p.header + p.payload;
  const uint64_t h = Fnv1a(out.data(), out.size());
  out.append(reinterpret_cast<const char*>(&h), 8);
  return out;
}

// The header with one top-level field replaced by raw JSON text.
std::string WithField(const std::string& header, const std::string& path_key,
                      const std::string& raw) {
  Json h = Json::Parse(header);
  const size_t dot = path_key.find('.');
  const std::string marker = "\"__semdp_hostile__\"";
  if (dot == std::string::npos) {
    h.Set(path_key, "__semdp_hostile__");
  } else {
    Json inner = h.Get(path_key.substr(0, dot));
    inner.Set(path_key.substr(dot + 1), "__semdp_hostile__");
    h.Set(path_key.substr(0, dot), inner);
  }
  std::string text = h.Dump();
  text.replace(text.find(marker), marker.size(), raw);
  return text;
}

struct Case {
  std::string name, args;
  int exit_code = 2;
  std::string outputs;  // a path that must not exist afterwards ("" for none)
};

int g_cases = 0;

void RunCase(const Case& c) {
  ++g_cases;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = testing::RunShell("timeout -s KILL " + std::to_string(int(kCaseSeconds) + 10) +
                                   " " + SEMDP_BINARY + " " + c.args);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, c.exit_code) << c.name << ": semdp " << c.args << "\n" << r.err;
  // One line: progress lines end in '\r' updates; the error is the last and only '\n' line.
  std::string err = r.err;
  const size_t cr = err.rfind('\r');
  if (cr != std::string::npos) err = err.substr(err.find('\n', cr) + 1);
  EXPECT_EQ(testing::CountLines(err), 1) << c.name << ":\n" << r.err;
  EXPECT_LT(err.size(), 600u) << c.name;
  EXPECT_LT(secs, kCaseSeconds) << c.name;
  if (!c.outputs.empty()) {
    EXPECT_FALSE(fs::exists(c.outputs)) << c.name << " left " << c.outputs;
    EXPECT_FALSE(fs::exists(c.outputs + ".partial")) << c.name << " left a .partial";
  }
}

class Hostile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string small = " --hidden 16 --random-steps 50 --eval-every 0 --out ";
    auto r = testing::RunSemdp("train-follower Point --steps 300" + small + Dir() + "/f");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = testing::RunSemdp("train PointGoal0 --steps 600 --batch 32" + small + Dir() + "/p");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    std::printf("hostile-input suite: %d cases\n", g_cases);
    fs::remove_all(Dir());
  }
};

// Every way of loading a checkpoint meets each broken one: --policy (eval, record), --follower,
// and train --resume.
TEST_F(Hostile, BrokenCheckpointsAreOneLineErrors) {
  const std::string policy = Slurp(Dir() + "/p/checkpoint.bin");
  const CheckpointParts parts = Split(policy);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"deep", Join({WithField(parts.header, "extra", deep), parts.payload})},
      {"empty_shape", Join({WithField(parts.header, "tensors", "[[]]"), parts.payload})},
      {"huge_shape",
       Join({WithField(parts.header, "tensors", "[[1048576, 1048576]]"), parts.payload})},
      {"hidden_1e300", Join({WithField(parts.header, "config.hidden", "1e300"), parts.payload})},
      {"negative_obs", Join({WithField(parts.header, "config.obs_dim", "-5"), parts.payload})},
      {"unknown_method", Join({WithField(parts.header, "method", "\"ppo\""), parts.payload})},
      {"nan_scalar",
       [&] {
         CheckpointParts p = parts;
         const double nan = std::nan("");
         // The scalars and counters end the payload: the first scalar is 8 bytes per entry
         // before the end for each scalar and counter.
         const Json h = Json::Parse(p.header);
         const size_t tail =
             8 * static_cast<size_t>(h.Get("scalars").AsInt64() + h.Get("counters").AsInt64());
         std::memcpy(p.payload.data() + p.payload.size() - tail, &nan, 8);
         return Join(p);
       }()},
      {"truncated", policy.substr(0, policy.size() / 2)},
      {"garbage", std::string(4096, 'x')},
      {"bad_json", Join({"{\"env\": nan}", parts.payload})},
  };
  for (const auto& [name, bytes] : variants) {
    const std::string file = Dir() + "/" + name + ".bin";
    Spit(file, bytes);
    const std::string run = Dir() + "/resume_" + name;
    fs::create_directories(run);
    fs::copy_file(file, run + "/checkpoint.bin", fs::copy_options::overwrite_existing);
    const std::string video = Dir() + "/" + name + ".mp4";
    RunCase({name + " eval", "eval PointGoal0 --episodes 1 --policy " + file, 2, ""});
    RunCase({name + " follower", "eval PointGoal0 --episodes 1 --follower " + file, 2, ""});
    RunCase({name + " record",
             "record PointGoal0 --frames 2 --size 64x64 --policy " + file + " --out " + video, 2,
             video});
    RunCase({name + " resume",
             "train PointGoal0 --steps 700 --hidden 16 --batch 32 --resume --out " + run, 2, ""});
  }
}

// Inputs that are not regular files, or not there, are refused at once (no read of /dev/zero,
// no wait on a FIFO); outputs onto a FIFO or a directory are refused and left alone.
TEST_F(Hostile, SpecialFilesAreRefused) {
  const std::string fifo = Dir() + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& in : {std::string("/dev/zero"), fifo, Dir(), Dir() + "/missing.bin"}) {
    RunCase({"policy " + in, "eval PointGoal0 --episodes 1 --policy " + in, 2, ""});
    RunCase({"follower " + in, "eval PointGoal0 --episodes 1 --follower " + in, 2, ""});
  }
  RunCase({"screenshot onto a FIFO", "screenshot PointGoal0 --out " + fifo, 2, ""});
  RunCase({"record onto a FIFO", "record PointGoal0 --frames 2 --size 64x64 --out " + fifo, 2, ""});
  RunCase({"screenshot onto a directory", "screenshot PointGoal0 --out " + Dir(), 2, ""});
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced";
  EXPECT_TRUE(fs::is_directory(Dir()));
}

// Numbers out of range or malformed: a clear error naming the limit, never an allocation.
TEST_F(Hostile, OversizedAndMalformedNumbersAreOneLineErrors) {
  for (const std::string& args : std::vector<std::string>{
           "plan PointPush1 --subgoal 1,0 --waypoints 1000000000",
           "plan PointPush1 --subgoal 1,0 "
           "--iterations 99999999",
           "eval PointGoal0 --episodes 1e30", "eval PointGoal0 --episodes 99999999999999999999",
           "eval PointGoal0 --seed -1", "eval PointGoal0 --eps nan", "eval PointGoal0 --eps 1e999",
           "plan PointPush1 --subgoal nan,0",
           "screenshot PointGoal0 --size 100000x100000 --out " + Dir() + "/big.png",
           "record PointGoal0 --frames 4294967296 --out " + Dir() + "/f.mp4",
           "train PointGoal0 --hidden 1000000000 --out " + Dir() + "/h",
           "inspect PointGoal0 --steps 1e9", "bench env --steps 0",
           "bench timeline --waypoints 99999999999", "bench timeline --solver nope"}) {
    RunCase({args, args, 2, ""});
  }
  EXPECT_FALSE(fs::exists(Dir() + "/big.png"));
}

// SIGTERM during record: exit 130, no video and no .partial.
TEST_F(Hostile, SignalsDuringRecordLeaveNothing) {
  for (const char* sig : {"TERM", "INT"}) {
    const std::string video = Dir() + "/signal_" + sig + ".mp4";
    ++g_cases;
    // Signalled once it records (its video is begun).
    const auto r =
        testing::SignalSemdpWhen("record PointGoal0 --frames 100000 --size 64x64 --out " + video,
                                 "[ -f " + video + ".partial ] && sleep 0.5", sig);
    EXPECT_EQ(r.exit_code, 130) << sig << "\n" << r.out << r.err;
    EXPECT_FALSE(fs::exists(video)) << sig;
    EXPECT_FALSE(fs::exists(video + ".partial")) << sig;
  }
}

// A signal during an eps' sweep: exit 130 once the episodes under way end, and no results, not
// even the empty folder made for them.
TEST_F(Hostile, SignalsDuringEvalLeaveNoFolder) {
  for (const char* sig : {"TERM", "INT"}) {
    const std::string out = Dir() + "/sweep_" + sig, err = out + ".err";
    ++g_cases;
    // Signalled once it has ended an episode. (1000 episodes, about 40 s, bound a missed
    // signal: a background job starts with SIGINT ignored unless eval installs its handler.)
    const auto r = testing::SignalSemdpWhen(
        "eval PointGoal0 --episodes 1000 --eps-sweep 0.3,0.5 --out " + out + "/deep 2> " + err,
        "grep -q 'episode 2/' " + err, sig);
    EXPECT_EQ(r.exit_code, 130) << sig << "\n" << r.out << r.err;
    const std::string said = ReadFile(err);
    EXPECT_NE(said.find("eval: stopping after the episodes under way"), std::string::npos) << said;
    EXPECT_NE(said.find("semdp eval: error: stopped by a signal"), std::string::npos) << said;
    EXPECT_FALSE(fs::exists(out)) << sig;
  }
}

// A full disk while recording: an error and nothing at the final path. Needs a small tmpfs,
// which only root can mount.
TEST_F(Hostile, FullDiskDuringRecordLeavesNoVideo) {
  const std::string mnt = Dir() + "/tiny";
  fs::create_directories(mnt);
  if (::geteuid() != 0 ||
      testing::RunShell("mount -t tmpfs -o size=64k tmpfs " + mnt).exit_code != 0)
    GTEST_SKIP() << "mounting a 64 kB tmpfs needs root; the full-disk case did not run";
  RunCase({"record onto a full disk",
           "record PointGoal0 --frames 200 --size 320x240 --out " + mnt + "/v.mp4", 1,
           mnt + "/v.mp4"});
  testing::RunShell("umount " + mnt);
}

}  // namespace
}  // namespace semdp
