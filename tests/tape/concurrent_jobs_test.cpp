// Jobs of the real executable sharing one tape directory (issue 17): eight appenders started
// together all land; a job killed by SIGKILL holds nothing up; a job started while a 30-car
// train holds the directory waits, says so once, and lands after it; --no-wait refuses with
// exit status 2; a COMNAM already on the tape is warned of, and PRENAM finds the first. The
// tests synchronise on the lock (held by the test, or asked who holds it) and on the jobs'
// standard error, never on a timer.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <set>
#include <sstream>

#include "job_process.hpp"
#include "tape/tape_directory.hpp"
#include "tape_test_support.hpp"

namespace dynalist::tape {
namespace {

using namespace testing;
namespace fs = std::filesystem;

fs::path source_dir() {
  return DYNALIST_SOURCE_DIR;
}

std::string in_use(const fs::path& dir, pid_t pid) {
  return "tape directory " + dir.string() + ", in use by process " + std::to_string(pid);
}

const std::string kEnd = " $START NTYPE=4,$END\n6/7/8/9\n";

// Segment 1 of a rigid mass named `comnam`, appended (NEWTAP=1) or on a new tape (0).
std::string rigid_mass_deck(const std::string& comnam, int newtap) {
  return " RIGID MASS " + comnam + "\n $START NTYPE=1,NEWTAP=" + std::to_string(newtap) +
         ",\n $END\n $COMPO\n COMNAM=" + comnam +
         ",NJ=1,\n IFOUT=0,\n NCON=0,NRIGS=1,\n NFREE=0,\n AMASS(1,1)=50.,\n PHI(1,1)=1,\n $END\n" +
         kEnd;
}

// Component 1.00 of legacy/fig1-two-mass.deck with the spring `k` (1000. there).
std::string two_mass_deck(const std::string& k, int newtap) {
  return " TWO MASS K=" + k + "\n $START NTYPE=1,NEWTAP=" + std::to_string(newtap) +
         ",\n $END\n $COMPO\n COMNAM=1.00,NJ=2,\n IFOUT=0,\n NCON=1,NRIGS=0,\n"
         " ISYMC=0,ISYMK=0,\n AMASS(1,1)=10.,\n DAMP(1,1)=5.,DAMP(1,2)=-5.,5.,\n STIFF(1,1)=" +
         k + ",STIFF(1,2)=-" + k + "," + k +
         ",\n NFREE=1,NCORCN(1)=1,\n PHI(2,1)=1,PHI(1,2)=1,\n $END\n" + kEnd;
}

// Segments 2 and 3 of legacy/fig1-two-mass.deck against a tape of three components: two
// named 1.00, then the rigid mass 2.00.
std::string synthesis_deck() {
  return " SYNTHESIS\n $START NTYPE=2,\n $END\n $EDITT\n NMODE2(1)=2,2,0,\n MODES(1,1)=1,2,\n"
         " MODES(1,2)=1,2,\n $END\n $START NTYPE=3,\n $END\n $SYN\n IFOUT=0,NCOMP=2,NROWG=1,\n"
         " PRENAM(1)=1.00,2.00,\n G(1,2)=1,G(1,3)=-1,\n IARANG(1)=1,3,2,\n $END\n" +
         kEnd;
}

fs::path write_deck(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  write_bytes(p, text);
  return p;
}

std::vector<std::string> run_args(const fs::path& deck, const fs::path& tapes,
                                  std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"run", deck.string(), "--tape-dir", tapes.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::vector<std::string> component_names(const fs::path& tapes) {
  std::vector<std::string> out;
  for (const auto& c : read_tape(tapes / kComponentFileName).components) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", c.name);
    out.emplace_back(buf);
  }
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The EIGENVALUES block of a listing.
std::string eigenvalues(const std::string& listing) {
  std::istringstream in(listing);
  std::string out;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (inside && (line.empty() || line[0] != ' ')) break;
    if (inside) out += line + "\n";
    inside = inside || line == "1EIGENVALUES";
  }
  return out;
}

TEST(ConcurrentJobs, EightAppendersStartedTogetherAllLand) {
  ScratchDir scratch;
  const fs::path tapes = scratch.path() / "tapes";
  HeldLock test_holds(tapes);  // every job starts, and waits, before any appends
  ASSERT_TRUE(test_holds.held());
  std::vector<std::unique_ptr<Job>> jobs;
  std::set<std::string> expected;
  for (int k = 11; k <= 18; ++k) {
    const std::string name = std::to_string(k) + ".00";
    expected.insert(name);
    jobs.push_back(std::make_unique<Job>(
        run_args(write_deck(scratch.path(), name + ".deck", rigid_mass_deck(name, 1)), tapes,
                 {"-o", "/dev/null"})));
  }
  for (auto& job : jobs) ASSERT_TRUE(job->wait_for(in_use(tapes, ::getpid()))) << job->err();
  test_holds.release();
  for (auto& job : jobs) {
    EXPECT_EQ(job->exit_status(), 0) << job->err();
    EXPECT_EQ(count(job->err(), "waiting for tape directory"), 1u) << job->err();
  }
  const std::vector<std::string> landed = component_names(tapes);
  EXPECT_EQ(landed.size(), 8u);
  EXPECT_EQ(std::set<std::string>(landed.begin(), landed.end()), expected);
}

// A 30-car train (about ten seconds of a job) that holds the tape directory when the test
// begins: started, then waited for on the lock itself.
class WhileATrainHoldsTheDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(tapes);
    const fs::path deck = scratch.path() / "train.deck";
    const std::string cmd = "python3 '" + (source_dir() / "tools" / "make-train-deck").string() +
                            "' 30 -o '" + deck.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    train = std::make_unique<Job>(std::vector<std::string>{"run", deck.string(), "--tape-dir",
                                                           tapes.string(), "-o", "/dev/null"});
    ASSERT_TRUE(wait_until_locked_by(tapes, train->pid())) << train->err();
  }

  ScratchDir scratch;
  const fs::path tapes = scratch.path() / "tapes";
  std::unique_ptr<Job> train;
};

TEST_F(WhileATrainHoldsTheDirectory, ASecondJobWaitsAndLandsAfterIt) {
  Job second(run_args(write_deck(scratch.path(), "9.deck", rigid_mass_deck("9.00", 1)), tapes,
                      {"-o", "/dev/null"}));
  ASSERT_TRUE(second.wait_for("dynalist run: waiting for " + in_use(tapes, train->pid())))
      << second.err();
  EXPECT_EQ(train->exit_status(), 0) << train->err();
  EXPECT_EQ(second.exit_status(), 0) << second.err();
  EXPECT_EQ(count(second.err(), "waiting for tape directory"), 1u) << second.err();
  // The train's truck, body and coupler (it began a new tape), then the second job's mass.
  EXPECT_EQ(component_names(tapes), (std::vector<std::string>{"1.00", "2.00", "3.00", "9.00"}));
}

TEST_F(WhileATrainHoldsTheDirectory, KilledByTheSigkillItHoldsNothingUp) {
  ::kill(train->pid(), SIGKILL);
  const int status = train->wait();
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the train ended first";
  // --no-wait: the next job gets the directory at once or fails.
  Job next(run_args(write_deck(scratch.path(), "9.deck", rigid_mass_deck("9.00", 0)), tapes,
                    {"-o", "/dev/null", "--no-wait"}));
  EXPECT_EQ(next.exit_status(), 0) << next.err();
  EXPECT_EQ(component_names(tapes), std::vector<std::string>{"9.00"});
  // The killed job's temporary tape is gone, cleared by the next job.
  EXPECT_EQ(file_names(tapes), (std::set<std::string>{kComponentFileName, kLockFileName}));
}

TEST(ConcurrentJobs, NoWaitRefusesWithExitStatusTwo) {
  ScratchDir scratch;
  const fs::path tapes = scratch.path() / "tapes";
  const fs::path deck = write_deck(scratch.path(), "a.deck", rigid_mass_deck("1.00", 0));
  const fs::path listing = scratch.path() / "listing.txt";
  {
    HeldLock test_holds(tapes);
    ASSERT_TRUE(test_holds.held());
    Job refused(run_args(deck, tapes, {"-o", listing.string(), "--no-wait"}));
    EXPECT_EQ(refused.exit_status(), 2);
    EXPECT_NE(refused.err().find(deck.string() + ":2:2: error: not waiting for " +
                                 in_use(tapes, ::getpid())),
              std::string::npos)
        << refused.err();
    EXPECT_EQ(count(refused.err(), "waiting for tape directory"), 1u) << refused.err();
    EXPECT_FALSE(fs::exists(tapes / kComponentFileName));
    EXPECT_NE(file_bytes(listing).find("JOB STOPPED: INPUT ERROR"), std::string::npos);
  }
  Job unblocked(run_args(deck, tapes, {"-o", listing.string(), "--no-wait"}));
  EXPECT_EQ(unblocked.exit_status(), 0) << unblocked.err();
}

// Two components named 1.00, the first with fig1's spring: the synthesis must give fig1's
// roots, so PRENAM=1.00 took the first; with the order swapped it must not.
TEST(ConcurrentJobs, DuplicateComnamIsWarnedAndPrenamFindsTheFirst) {
  ScratchDir scratch;
  const fs::path fig1_listing = scratch.path() / "fig1.txt";
  Job fig1({"run", "--reproducible", (source_dir() / "legacy" / "fig1-two-mass.deck").string(),
            "--tape-dir", (scratch.path() / "fig1").string(), "-o", fig1_listing.string()});
  ASSERT_EQ(fig1.exit_status(), 0) << fig1.err();
  const std::string expected = eigenvalues(file_bytes(fig1_listing));
  ASSERT_FALSE(expected.empty());

  // The roots after jobs appending the 1000. spring, the 4000. one, the rigid mass.
  auto roots = [&](const std::string& first_k, const std::string& second_k, std::string* warned) {
    const fs::path tapes = scratch.path() / ("tapes-" + first_k);
    const std::string decks[] = {two_mass_deck(first_k, 0), two_mass_deck(second_k, 1),
                                 rigid_mass_deck("2.00", 1), synthesis_deck()};
    const fs::path listing = scratch.path() / "listing.txt";
    for (int i = 0; i < 4; ++i) {
      const fs::path deck = write_deck(scratch.path(), std::to_string(i) + ".deck", decks[i]);
      Job job(run_args(deck, tapes, {"--reproducible", "-o", listing.string()}));
      EXPECT_EQ(job.exit_status(), 0) << job.err();
      if (i == 1) *warned = job.err();
    }
    return eigenvalues(file_bytes(listing));
  };
  std::string warned;
  EXPECT_EQ(roots("1000.", "4000.", &warned), expected);
  const std::string warning =
      (scratch.path() / "1.deck").string() +
      ":5:9: warning: COMNAM=1.00 is already on the component data file as record 1; this one is "
      "appended as record 2, and PRENAM=1.00 finds record 1, the first";
  EXPECT_NE(warned.find(warning), std::string::npos) << warned;
  EXPECT_NE(roots("4000.", "1000.", &warned), expected) << "the test cannot tell the two apart";
}

}  // namespace
}  // namespace dynalist::tape
