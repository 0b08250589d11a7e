// Benchmark: a whole DYNALIST job on trains of N coupled TVS cars, N = 1, 5, 20, 50
// (decks written by tools/make-train-deck at benchmark start into a temporary directory,
// every truck mode kept: 28N states). See docs/performance.md for the numbers.
//
//   BM_TrainJob/N/keep         the whole job in-process through cli::run_job (read, segments
//                              1-3, listing to /dev/null, tapes), as `dynalist run` runs it
//   BM_TrainRead/N             deck::read_deck_file alone
//   BM_TrainSynthesis/N        segment 3 alone (numeric::synthesize, A_s and B_s not kept, as
//                              for IFOUT=0) on the edited modes
//   BM_TrainBareGgev/N         the bare LAPACK call (dggev, right vectors) on the very final
//                              matrices segment 3 assembled: the floor segment 3 is held to
//   BM_TrainPeakMemory/N       the built `dynalist run` as a child process: its peak RSS
//                              (VmHWM at its exit stop, see run_traced) above the baseline of
//                              the same executable's `dynalist --version` (the loader, the
//                              shared libraries' pages, the program's start), against the
//                              bytes of the dense synthesized pencil, D = 2 n^2 * 8 (real
//                              form); the goal: peak - baseline <= 3 D
//
// Real (wall) time is the primary measure; CPU time is the whole process's (every OpenBLAS
// thread), the better measure of work when other jobs load the 2 cores. BM_TrainJob leaves
// OpenBLAS at one thread for the rest of the process (run_job asks for one, as `dynalist run`
// does, unless OPENBLAS_NUM_THREADS is set): the Synthesis/BareGgev comparisons of
// docs/performance.md section 3 are run on their own, by the filters given there.
// tools/bench fits the exponent of the job time against N from the JSON output.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/ptrace.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/job.hpp"
#include "deck/read.hpp"
#include "numeric/eigen_bridge.hpp"
#include "numeric/generalized_eigen.hpp"
#include "numeric/segments.hpp"
#include "numeric/synthesis.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace dynalist;

// The scratch directory of this benchmark run (decks, tapes), removed at exit.
struct Scratch {
  fs::path path;
  Scratch() {
    path = fs::temp_directory_path() / ("dynalist-train-bench-" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& scratch() {
  static Scratch s;
  return s.path;
}

// The deck of an N-car train with `keep` truck modes, generated once per run.
fs::path train_deck(int cars, int keep) {
  static std::map<std::pair<int, int>, fs::path> made;
  auto key = std::pair{cars, keep};
  if (auto it = made.find(key); it != made.end()) return it->second;
  const fs::path deck =
      scratch() / ("train" + std::to_string(cars) + "-" + std::to_string(keep) + ".deck");
  const std::string cmd =
      "python3 '" + (fs::path(DYNALIST_SOURCE_DIR) / "tools" / "make-train-deck").string() + "' " +
      std::to_string(cars) + " --keep " + std::to_string(keep) + " -o '" + deck.string() + "'";
  if (std::system(cmd.c_str()) != 0) return {};
  made[key] = deck;
  return deck;
}

int system_size(int cars, int keep) {
  return 4 * cars + 2 * cars * keep;
}

// Segments 1 and 2 of a train deck, in-process: what segment 3 starts from.
struct Prepared {
  deck::Run run;
  std::vector<numeric::ComponentData> edited;
  const deck::Segment3* syn = nullptr;
  const deck::Origins* syn_origins = nullptr;
};

const Prepared& prepared(int cars, int keep) {
  static std::map<std::pair<int, int>, Prepared> cache;
  auto key = std::pair{cars, keep};
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  Prepared& p = cache[key];
  diag::Sink sink;
  p.run = deck::read_deck_file(train_deck(cars, keep).string(), {}, sink);
  std::vector<numeric::ComponentData> file;
  for (const auto& step : p.run.steps) {
    if (auto* s1 = std::get_if<deck::Segment1>(&step.body)) {
      file.push_back(numeric::compute_component_modes(s1->component).value());
    } else if (auto* s2 = std::get_if<deck::Segment2>(&step.body)) {
      p.edited = numeric::edit_modes(file, *s2).value();
    } else if (auto* s3 = std::get_if<deck::Segment3>(&step.body)) {
      p.syn = s3;
      p.syn_origins = &step.origins;
    }
  }
  return p;
}

void label(benchmark::State& state, int cars, int keep) {
  state.counters["cars"] = cars;
  state.counters["states"] = system_size(cars, keep);
  state.SetComplexityN(system_size(cars, keep));
}

// The dynalist executable: DYNALIST_BINARY from the environment, else next to bench/.
fs::path dynalist_binary() {
  if (const char* env = std::getenv("DYNALIST_BINARY")) return env;
  std::error_code ec;
  return fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path() / "dynalist";
}

// The child's own peak resident set, in KiB: VmHWM of its address space, read from
// /proc/PID/status at its exit stop (PTRACE_O_TRACEEXIT: the stop comes before the kernel
// releases the address space). wait4's ru_maxrss cannot be used alone: Linux starts an exec'd
// child's maxrss at the peak of the address space it execs from, and that is this benchmark
// process's (a forked copy, or the very space posix_spawn's vfork shares), 7 MB here, above
// the 4.6 MB a small job of the static dynalist needs. Returns -1 when the child could not be
// traced (a kernel that forbids ptrace); `maxrss_kb` then holds wait4's figure.
struct ChildRun {
  long hwm_kb = -1;
  long maxrss_kb = 0;
  double cpu_s = 0;
  bool ok = false;
};

long vm_hwm_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

ChildRun run_traced(std::vector<char*>& argv) {
  ChildRun run;
  const pid_t pid = ::fork();
  if (pid < 0) return run;
  if (pid == 0) {
    const int quiet = ::open("/dev/null", O_WRONLY);  // its output would garble the table
    if (quiet >= 0) {
      ::dup2(quiet, 1);
      ::dup2(quiet, 2);
    }
    if (::ptrace(PTRACE_TRACEME, 0, nullptr, nullptr) == 0) ::raise(SIGSTOP);
    ::execve(argv[0], argv.data(), environ);
    ::_exit(127);
  }
  int status = 0;
  rusage ru{};
  bool traced = false;
  for (;;) {
    if (::wait4(pid, &status, 0, &ru) != pid) return run;
    if (WIFEXITED(status) || WIFSIGNALED(status)) break;
    int pass = 0;  // the signal handed on to the child
    if (!traced && WSTOPSIG(status) == SIGSTOP) {
      traced = ::ptrace(PTRACE_SETOPTIONS, pid, nullptr,
                        PTRACE_O_TRACEEXIT | PTRACE_O_TRACEEXEC | PTRACE_O_EXITKILL) == 0;
    } else if (status >> 8 == (SIGTRAP | (PTRACE_EVENT_EXIT << 8))) {
      run.hwm_kb = vm_hwm_kb(pid);
    } else if (status >> 8 != (SIGTRAP | (PTRACE_EVENT_EXEC << 8))) {
      pass = WSTOPSIG(status);
    }
    ::ptrace(PTRACE_CONT, pid, nullptr, reinterpret_cast<void*>(static_cast<long>(pass)));
  }
  run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  run.maxrss_kb = ru.ru_maxrss;
  run.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
              static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
  return run;
}

// The process's own baseline: `dynalist --version` of the same executable, which maps and
// starts what a job does (the loader, libstdc++, LAPACK and BLAS, the program) and allocates
// nothing of a job. Measured once per executable: the smallest of three runs, in KiB.
long baseline_kb(const fs::path& binary) {
  static std::map<fs::path, long> measured;
  if (auto it = measured.find(binary); it != measured.end()) return it->second;
  std::vector<std::string> args = {binary.string(), "--version"};
  std::vector<char*> argv = {args[0].data(), args[1].data(), nullptr};
  long best = -1;
  for (int i = 0; i < 3; ++i) {
    const ChildRun run = run_traced(argv);
    const long kb = run.hwm_kb >= 0 ? run.hwm_kb : run.maxrss_kb;
    if (run.ok && (best < 0 || kb < best)) best = kb;
  }
  return measured[binary] = best;
}

// Registered first so that it runs first, while this process is still small (it bounds
// wait4's figure from below; spawner_rss_MB records it).
void BM_TrainPeakMemory(benchmark::State& state) {
  const int cars = static_cast<int>(state.range(0));
  const int keep = static_cast<int>(state.range(1));
  const fs::path binary = dynalist_binary();
  const std::string deck = train_deck(cars, keep).string();
  if (!fs::exists(binary)) {
    state.SkipWithError(("no dynalist binary at " + binary.string()).c_str());
    return;
  }
  const long base_kb = baseline_kb(binary);
  if (base_kb < 0) {
    state.SkipWithError("dynalist --version failed");
    return;
  }
  const std::string tapes = (scratch() / ("rss-tapes" + std::to_string(cars))).string();
  std::vector<std::string> args = {binary.string(), "run",        deck, "-o",
                                   "/dev/null",     "--tape-dir", tapes};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  long peak_kb = 0;
  long maxrss_kb = 0;
  bool traced = true;
  double child_cpu = 0;
  for (auto _ : state) {
    const ChildRun run = run_traced(argv);
    if (!run.ok) {
      state.SkipWithError("dynalist run failed");
      return;
    }
    traced = traced && run.hwm_kb >= 0;
    peak_kb = std::max(peak_kb, traced ? run.hwm_kb : run.maxrss_kb);
    maxrss_kb = std::max(maxrss_kb, run.maxrss_kb);
    child_cpu = run.cpu_s;
  }
  rusage self{};
  getrusage(RUSAGE_SELF, &self);
  state.counters["spawner_rss_MB"] = static_cast<double>(self.ru_maxrss) * 1024.0 / 1e6;
  state.counters["maxrss_MB"] = static_cast<double>(maxrss_kb) * 1024.0 / 1e6;
  state.counters["traced"] = traced ? 1 : 0;
  const double n = system_size(cars, keep);
  const double dense_bytes = 2.0 * n * n * 8.0;
  const double above_bytes = static_cast<double>(peak_kb - base_kb) * 1024.0;
  state.counters["peak_rss_MB"] = static_cast<double>(peak_kb) * 1024.0 / 1e6;
  state.counters["baseline_MB"] = static_cast<double>(base_kb) * 1024.0 / 1e6;
  state.counters["above_baseline_MB"] = above_bytes / 1e6;
  state.counters["child_cpu_s"] = child_cpu;
  state.counters["dense_MB"] = dense_bytes / 1e6;
  state.counters["above_over_dense"] = above_bytes / dense_bytes;  // the goal: <= 3
  state.counters["rss_over_dense"] = static_cast<double>(peak_kb) * 1024.0 / dense_bytes;
  label(state, cars, keep);
}
BENCHMARK(BM_TrainPeakMemory)
    ->Args({1, 12})
    ->Args({20, 12})
    ->Args({50, 12})
    ->Args({50, 6})
    ->ArgNames({"cars", "keep"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // the child's CPU time is not this process's

void BM_TrainJob(benchmark::State& state) {
  const int cars = static_cast<int>(state.range(0));
  const int keep = static_cast<int>(state.range(1));
  const fs::path deck = train_deck(cars, keep);
  if (deck.empty()) {
    state.SkipWithError("tools/make-train-deck failed");
    return;
  }
  cli::RunOptions options;
  options.input = deck.string();
  options.listing_out = "/dev/null";
  options.tape_dir = (scratch() / ("tapes" + std::to_string(cars))).string();
  options.reproducible = true;
  for (auto _ : state) {
    std::ostringstream err;
    if (cli::run_job(options, err) != 0) {
      state.SkipWithError(("dynalist run failed: " + err.str()).c_str());
      break;
    }
  }
  label(state, cars, keep);
}
BENCHMARK(BM_TrainJob)
    ->ArgsProduct({{1, 5, 20, 50}, {12}})
    ->Args({50, 6})
    ->ArgNames({"cars", "keep"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_TrainRead(benchmark::State& state) {
  const int cars = static_cast<int>(state.range(0));
  const std::string deck = train_deck(cars, 12).string();
  for (auto _ : state) {
    diag::Sink sink;
    benchmark::DoNotOptimize(deck::read_deck_file(deck, {}, sink));
  }
  label(state, cars, 12);
}
BENCHMARK(BM_TrainRead)
    ->Arg(1)
    ->Arg(5)
    ->Arg(20)
    ->Arg(50)
    ->ArgName("cars")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_TrainSynthesis(benchmark::State& state) {
  const int cars = static_cast<int>(state.range(0));
  const Prepared& p = prepared(cars, 12);
  bool real = false;
  numeric::SynthesisOptions options;  // as `dynalist run` calls it for IFOUT=0
  options.keep_system_matrices = false;
  for (auto _ : state) {
    const auto r = numeric::synthesize(p.edited, *p.syn, options).value();
    real = r.real_form;
    benchmark::DoNotOptimize(r.roots.data());
  }
  state.SetLabel(real ? "real form (dggev)" : "complex form (zggev)");
  label(state, cars, 12);
}
BENCHMARK(BM_TrainSynthesis)
    ->Arg(1)
    ->Arg(5)
    ->Arg(20)
    ->Arg(50)
    ->ArgName("cars")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_TrainBareGgev(benchmark::State& state) {
  const int cars = static_cast<int>(state.range(0));
  const Prepared& p = prepared(cars, 12);
  const auto r = numeric::synthesize(p.edited, *p.syn).value();
  if (!r.real_form) {
    state.SkipWithError("the train's synthesis did not use the real form");
    return;
  }
  const Eigen::MatrixXd a = numeric::view(r.a_real), b = numeric::view(r.b_real);
  numeric::RealGeneralizedEigenSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.compute(b, -a));  // (lambda A + B) w = 0
  state.SetLabel("dggev, right vectors");
  label(state, cars, 12);
}
BENCHMARK(BM_TrainBareGgev)
    ->Arg(1)
    ->Arg(5)
    ->Arg(20)
    ->Arg(50)
    ->ArgName("cars")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
