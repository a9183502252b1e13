// Output that is never silently wrong: damaged run.h5 files fail fast naming the last good frame,
// runs never overwrite or share a directory, a full disk is one line, summaries are valid JSON.
#include <gtest/gtest.h>

#include <hdf5.h>
#include <omp.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/formats/run_file_reader.hpp"
#include "sim/io/output_directory.hpp"
#include "sim/io/run_summary.hpp"
#include "sim/io/snapshot_writer.hpp"
#include "sim/observables.hpp"
#include "sim/physics/time_step.hpp"
#include "sim/run_driver.hpp"
#include "sim/scene/random_fill.hpp"
#include "sim/scene/scene_parser.hpp"
#include "sim/simulation.hpp"
#include "temp_files.hpp"

using namespace sandpile;
using namespace sandpile::testing;

namespace {

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = temp_path(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("scene text lacks " + from);
  return text.replace(at, from.size(), to);
}

// The CI-size reference scene, cut to 0.2 s of settling with a frame every 0.01 s: a run.h5 of
// a few MB with contacts, made in about a second.
Scene short_ci_scene(double end_time = 0.2, double interval = 0.01) {
  std::ifstream in(std::string(SANDPILE_SOURCE_DIR) + "/data/scenes/zhou2001_ci.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = replaced(text.str(), "end_time = 6.0", "end_time = " + std::to_string(end_time));
  s = replaced(s, "interval = 0.5", "interval = " + std::to_string(interval));
  return parse_scene(s, "zhou2001_ci (shortened)");
}

struct FrameData {
  std::vector<Frame> frames;
};

FrameData read_all(const std::filesystem::path& file) {
  FrameData d;
  const std::size_t n = count_run_frames(file);
  for (std::size_t k = 0; k < n; ++k) d.frames.push_back(read_run_frame(file, long(k)));
  return d;
}

bool same(const Frame& a, const Frame& b) {
  if (a.step != b.step || a.time != b.time || a.id != b.id || a.position != b.position ||
      a.velocity != b.velocity || a.radius != b.radius || a.contacts.size() != b.contacts.size()) {
    return false;
  }
  for (std::size_t c = 0; c < a.contacts.size(); ++c) {
    const FrameContact &x = a.contacts[c], &y = b.contacts[c];
    if (x.a != y.a || x.b != y.b || x.normal_force != y.normal_force || x.tangential_force != y.tangential_force ||
        x.overlap != y.overlap || x.rolling_resistance != y.rolling_resistance) {
      return false;
    }
  }
  return true;
}

// 64 KiB of random bytes (as the reproduction) written at `fraction` of the file's length.
std::filesystem::path damaged_copy(const std::filesystem::path& file, double fraction, const std::string& name) {
  const auto copy = temp_path(name);
  std::filesystem::copy_file(file, copy, std::filesystem::copy_options::overwrite_existing);
  const auto size = std::filesystem::file_size(copy);
  std::fstream out(copy, std::ios::in | std::ios::out | std::ios::binary);
  out.seekp(std::streamoff(double(size) * fraction));
  std::mt19937 random(std::uint32_t(fraction * 1000));
  for (int k = 0; k < 65536; ++k) out.put(char(random() & 0xff));
  return copy;
}

enum class Outcome { intact, detected, silently_wrong };

// Reads every frame of a damaged copy: either everything reads back exactly as the original,
// or the reader says "damaged" with the last good frame. Anything else is silently wrong.
Outcome read_damaged(const std::filesystem::path& copy, const FrameData& original, std::string& message) {
  try {
    const FrameData d = read_all(copy);
    if (d.frames.size() != original.frames.size()) return Outcome::silently_wrong;
    for (std::size_t k = 0; k < d.frames.size(); ++k) {
      if (!same(d.frames[k], original.frames[k])) return Outcome::silently_wrong;
    }
    return Outcome::intact;
  } catch (const std::exception& e) {
    message = e.what();
    return Outcome::detected;
  }
}

}  // namespace

TEST(DamagedRunFile, EveryDamageIsDetectedOrHarmlessAndNamesTheLastGoodFrame) {
  const auto dir = fresh_directory("damage");
  std::ostringstream log;
  run_scene(short_ci_scene(), RunOptions{dir, 1, 0.0}, log);
  const FrameData original = read_all(dir / "run.h5");
  ASSERT_GT(original.frames.size(), 10u);
  ASSERT_GT(std::filesystem::file_size(dir / "run.h5"), 20u * 65536u);
  int detected = 0;
  for (double fraction : {0.10, 0.25, 0.40, 0.60, 0.75}) {
    const auto copy = damaged_copy(dir / "run.h5", fraction, "damaged.h5");
    std::string message;
    const auto start = std::chrono::steady_clock::now();
    const Outcome outcome = read_damaged(copy, original, message);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_NE(outcome, Outcome::silently_wrong) << "damage at " << fraction;
    EXPECT_LT(seconds, 10.0) << "damage at " << fraction;
    // Every handle is owned: an exception out of the reader leaves no file, dataset or space open.
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "damage at " << fraction;
    if (outcome == Outcome::detected) {
      ++detected;
      EXPECT_NE(message.find(copy.string()), std::string::npos) << message;
      EXPECT_NE(message.find("damaged"), std::string::npos) << message;
      const bool names_frame = message.find("last good frame is") != std::string::npos ||
                               message.find("no frame") != std::string::npos || message.find("first frame") != std::string::npos;
      EXPECT_TRUE(names_frame) << message;
    }
  }
  // The data fill most of the file: random bytes there cannot all land in unused space.
  EXPECT_GE(detected, 4);
}

TEST(DamagedRunFile, FileOfAKilledWriterFailsWithinSecondsInsteadOfRetryingForever) {
  // A writer killed mid-run leaves the file marked open for writing, so it is read in SWMR mode,
  // whose metadata retries (100 by default, each sleeping twice as long) never end on damage.
  const auto dir = fresh_directory("killed-writer");
  const Scene scene = short_ci_scene();
  const pid_t child = fork();
  if (child == 0) {
    const auto particles = initial_particles(scene);
    Simulation sim(scene, particles, choose_time_step(scene, particles).time_step);
    SnapshotWriter writer(dir / "run.h5", sim, "test", true);
    for (int frame = 0; frame < 20; ++frame) {
      for (int k = 0; k < 200; ++k) sim.advance();
      writer.write_frame(sim);
      writer.write_observables(sim, observe(sim));
    }
    kill(getpid(), SIGKILL);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const FrameData original = read_all(dir / "run.h5");
  ASSERT_EQ(original.frames.size(), 20u);
  for (double fraction : {0.10, 0.25, 0.40, 0.60, 0.75}) {
    const auto copy = damaged_copy(dir / "run.h5", fraction, "damaged-live.h5");
    std::string message;
    const auto start = std::chrono::steady_clock::now();
    EXPECT_NE(read_damaged(copy, original, message), Outcome::silently_wrong) << fraction;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0) << fraction;
  }
}

TEST(OutputDirectory, AnExistingRunIsNotOverwrittenWithoutForce) {
  const auto dir = fresh_directory("overwrite");
  std::ostringstream log;
  const Scene scene = short_ci_scene(0.02, 0.01);
  run_scene(scene, RunOptions{dir, 1, 0.0}, log);
  const auto written = std::filesystem::last_write_time(dir / "run.h5");
  try {
    run_scene(scene, RunOptions{dir, 1, 0.0}, log);
    FAIL() << "a second run overwrote run.h5";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already exists"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::last_write_time(dir / "run.h5"), written);
  RunOptions forced{dir, 1, 0.0};
  forced.force = true;
  EXPECT_NO_THROW(run_scene(scene, forced, log));
}

TEST(OutputDirectory, ASecondRunIntoALockedDirectoryIsRefused) {
  const auto dir = fresh_directory("locked");
  const OutputLock held(dir);  // as a concurrent run would hold it
  std::ostringstream log;
  try {
    run_scene(short_ci_scene(0.02, 0.01), RunOptions{dir, 1, 0.0}, log);
    FAIL() << "two runs shared one directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another sandpile run (pid " + std::to_string(getpid())), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "run.h5"));
}

TEST(OutputDirectory, AFailedRunLeavesNoSummaryOfAnEarlierRun) {
  const auto dir = fresh_directory("stale");
  std::ofstream(dir / "summary.json") << "{\"steps\": 1}\n";
  Scene scene = short_ci_scene(0.02, 0.01);
  scene.fill->count = 1000000;  // cannot be placed: the run fails after it has claimed the directory
  std::ostringstream log;
  EXPECT_ANY_THROW(run_scene(scene, RunOptions{dir, 1, 0.0}, log));
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
}

TEST(OutputDirectory, AFileGivenAsTheDirectoryIsNamedAsAFile) {
  const auto file = write_file("not-a-directory", "x");
  try {
    require_writable_directory(file);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a file"), std::string::npos) << e.what();
  }
}

TEST(RunSummaryJson, ControlCharactersAreEscapedSoJsonParsersAcceptIt) {
  RunSummary s;
  s.scene_path = std::string("odd\x01name\t\"quoted\"\\\n\x1f.toml");
  s.effects = "hertz";
  s.rest_time = 1.25;
  const auto file = temp_path("summary.json");
  write_summary_json(s, file);
  std::ifstream in(file);
  const nlohmann::json parsed = nlohmann::json::parse(in);  // throws on a raw control character
  EXPECT_EQ(parsed["scene"].get<std::string>(), s.scene_path);
  EXPECT_EQ(parsed["rest_time"].get<double>(), 1.25);
  EXPECT_FALSE(std::filesystem::exists(file.string() + ".partial"));
}

TEST(RunThreads, MoreThreadsThanCoresIsWarned) {
  const auto dir = fresh_directory("threads");
  std::ostringstream log;
  const int threads = omp_get_num_procs() + 1;
  run_scene(short_ci_scene(0.002, 0.001), RunOptions{dir, threads, 0.0}, log);
  EXPECT_NE(log.str().find("warning: --threads " + std::to_string(threads) + " exceeds the " +
                           std::to_string(omp_get_num_procs()) + " cores"),
            std::string::npos)
      << log.str();
  std::ostringstream quiet;
  RunOptions fewer{dir, 1, 0.0};
  fewer.force = true;
  run_scene(short_ci_scene(0.002, 0.001), fewer, quiet);
  EXPECT_EQ(quiet.str().find("exceeds"), std::string::npos);
}

// A full disk, made real with a small tmpfs in a private mount namespace (needs root or user
// namespaces; skipped where neither is allowed).
TEST(DiskFull, IsReportedInOneLineAndTheFramesWrittenBeforeAreKept) {
  const auto dir = fresh_directory("disk-full");
  const auto messages = temp_path("disk-full-messages.txt");
  const auto stderr_file = temp_path("disk-full-stderr.txt");
  const pid_t child = fork();
  if (child == 0) {
    if (unshare(CLONE_NEWNS) != 0) _exit(77);
    if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) _exit(77);
    if (mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=1m") != 0) _exit(77);
    std::FILE* err = std::freopen(stderr_file.c_str(), "w", stderr);  // HDF5 would print here
    (void)err;
    std::ofstream out(messages);
    std::ostringstream log;
    try {
      RunOptions options{dir, 1, 0.0};
      options.checkpoint_interval = 0.0;  // run.h5 alone fills the disk
      run_scene(short_ci_scene(0.2, 0.01), options, log);
      out << "no error\n";
      _exit(1);
    } catch (const std::exception& e) {
      out << e.what() << "\n";
    }
    try {
      out << "frames: " << count_run_frames(dir / "run.h5") << "\n";
      const Frame last = read_run_frame(dir / "run.h5", -1);
      out << "last frame particles: " << last.size() << "\n";
    } catch (const std::exception& e) {
      out << "reading back failed: " << e.what() << "\n";
    }
    out.close();
    std::fflush(stderr);
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "cannot mount a small tmpfs here";
  ASSERT_EQ(WEXITSTATUS(status), 0);
  std::ifstream in(messages);
  std::string error, frames, last;
  std::getline(in, error);
  std::getline(in, frames);
  std::getline(in, last);
  EXPECT_NE(error.find("disk full"), std::string::npos) << error;
  EXPECT_NE(error.find((dir / "run.h5").string()), std::string::npos) << error;
  EXPECT_EQ(frames.rfind("frames: ", 0), 0u) << frames;
  EXPECT_GT(std::stoi(frames.substr(8)), 0) << frames;
  EXPECT_EQ(last, "last frame particles: 400") << last;
  std::ifstream printed(stderr_file);
  std::stringstream diagnostics;
  diagnostics << printed.rdbuf();
  EXPECT_EQ(diagnostics.str(), "") << "HDF5 printed its error stack";
}

TEST(Resume, SaysWhyThereIsNothingToResume) {
  auto error_of = [](const std::filesystem::path& dir) {
    std::ostringstream log;
    try {
      resume_run(RunOptions{dir, 1, 0.0}, log);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(temp_path("no-such-run")).find("no such run directory"), std::string::npos);
  const auto empty = fresh_directory("resume-empty");
  EXPECT_NE(error_of(empty).find("no checkpoint to resume from"), std::string::npos) << error_of(empty);
  const auto finished = fresh_directory("resume-finished");
  std::ostringstream log;
  run_scene(short_ci_scene(0.02, 0.01), RunOptions{finished, 1, 0.0}, log);
  EXPECT_FALSE(std::filesystem::exists(finished / "checkpoint.h5"));  // a finished run leaves none
  EXPECT_NE(error_of(finished).find("finished"), std::string::npos) << error_of(finished);
}
