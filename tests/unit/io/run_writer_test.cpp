// The run's files written on their own thread (io::RunWriter). Oracle: the same writers called
// in turn on the loop's thread (TrajectoryCsvWriter, CcsdsWriter), fed by the same run; and a
// write that fails on the writing thread (a file-size limit: EFBIG) reported to the caller.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "srpgnc/core/units.hpp"
#include "srpgnc/io/input_error.hpp"
#include "srpgnc/io/run_writer.hpp"
#include "io_test_support.hpp"
#include "test_support.hpp"

using namespace srpgnc;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("srpgnc_run_writer_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

//! Every callback to both observers, in turn.
class Both final : public sim::SimObserver {
 public:
  Both(sim::SimObserver& a, sim::SimObserver& b) : a_(a), b_(b) {}
  void onSample(const sim::Sample& s) override {
    a_.onSample(s);
    b_.onSample(s);
    ++samples;
  }
  void onAttitude(const sim::AttitudeKnot& k) override {
    a_.onAttitude(k);
    b_.onAttitude(k);
    ++knots;
  }
  long samples = 0, knots = 0;

 private:
  sim::SimObserver& a_;
  sim::SimObserver& b_;
};

//! The loop's thread writing trajectory.csv and the CCSDS files itself.
class InTurn final : public sim::SimObserver {
 public:
  InTurn(const io::Scenario& sc, const fs::path& dir)
      : csv_((dir / "trajectory.csv").string(), sc.config.navigation.enabled), ccsds_(sc, dir.string(), true, true) {}
  void onSample(const sim::Sample& s) override {
    csv_.onSample(s);
    ccsds_.onSample(s);
  }
  void onAttitude(const sim::AttitudeKnot& k) override { ccsds_.onAttitude(k); }
  void close() {
    csv_.close();
    ccsds_.close();
  }

 private:
  io::TrajectoryCsvWriter csv_;
  io::CcsdsWriter ccsds_;
};

}  // namespace

TEST(RunWriter, FilesAreThoseOfTheWritersCalledInTurn) {
  io::Scenario sc = io::loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  ASSERT_TRUE(sc.writeOem && sc.writeAem) << "S2 asks for both CCSDS files";
  sc.config.duration = daysToSeconds(3.0);
  sc.config.keepSamples = false;
  const fs::path threaded = freshDir("threaded"), inTurn = freshDir("in_turn");
  io::RunWriter writer(sc, threaded.string());
  InTurn direct(sc, inTurn);
  Both both(writer, direct);
  const sim::SimResult result = sim::simulate(sc.config, both);
  writer.close();
  direct.close();
  ASSERT_TRUE(result.complete);
  for (const auto& e : fs::directory_iterator(threaded))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << "a temporary was left: " << e.path();
  // Several hand-overs of 256 items, and a last batch that is not full.
  EXPECT_GT(both.samples + both.knots, 4 * 256) << both.samples << " samples, " << both.knots << " knots";
  for (const char* name : {"trajectory.csv", "trajectory.oem", "attitude.aem"}) {
    const std::string a = test::textWithoutCreationDate(threaded / name),
                      b = test::textWithoutCreationDate(inTurn / name);
    EXPECT_GT(a.size(), 10000u) << name;
    EXPECT_EQ(a, b) << name;
  }
}

TEST(RunWriter, AFailedWriteOnTheWritingThreadStopsTheRun) {
  io::Scenario sc = io::loadScenario((test::sourceDir() / "scenarios/paper/s2_stationkeeping_qlaw.yaml").string());
  sc.config.keepSamples = false;
  const fs::path dir = freshDir("full");
  // A file-size limit of 64 KiB (SIGXFSZ ignored, as the CLI does): the first 1 MiB block of
  // trajectory.csv (about 11 days of S2's rows) fails with EFBIG on the writing thread.
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit limited = old;
  limited.rlim_cur = 64 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  struct Restore {
    rlimit old;
    void (*handler)(int);
    ~Restore() {
      ::setrlimit(RLIMIT_FSIZE, &old);
      std::signal(SIGXFSZ, handler);
    }
  } restore{old, oldHandler};
  io::RunWriter writer(sc, dir.string());
  long samples = 0;
  class Counting final : public sim::SimObserver {
   public:
    Counting(io::RunWriter& w, long& n) : w_(w), n_(n) {}
    void onSample(const sim::Sample& s) override {
      ++n_;
      w_.onSample(s);
    }
    void onAttitude(const sim::AttitudeKnot& k) override { w_.onAttitude(k); }

   private:
    io::RunWriter& w_;
    long& n_;
  } counting(writer, samples);
  try {
    (void)sim::simulate(sc.config, counting);
    writer.close();
    FAIL() << "a write to /dev/full succeeded";
  } catch (const io::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "trajectory.csv").string() + ": write failed (File too large)"),
              std::string::npos)
        << e.what();
  }
  // Stopped within a few batches of the failed block, long before the run's 5,041 samples.
  EXPECT_LT(samples, 2500) << "the run went on after the failed write";
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find("trajectory.csv"), std::string::npos) << "left " << e.path();
}
