// Shared helpers of the tape tests: random components, a scratch directory, file bytes and
// names, the golden tapes.
#pragma once

#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "deck/matrix.hpp"
#include "numeric/component_data.hpp"
#include "tape/tape_file.hpp"

namespace dynalist::tape::testing {

// Doubles from random bit patterns (NaNs with payloads, subnormals, -0 included) and
// ordinary values, so that "bitwise equal" really tests every bit.
inline double random_double(std::mt19937_64& rng) {
  if (rng() % 2 == 0) return std::bit_cast<double>(rng());
  return std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
}

inline numeric::ComponentData random_component(std::mt19937_64& rng, int nj, int ncon, int nrigs,
                                               int nfree, int modes) {
  numeric::ComponentData c;
  c.name = static_cast<double>(rng() % 1000) / 100.0;
  c.nj = nj;
  c.ncon = ncon;
  c.nrigs = nrigs;
  c.nfree = nfree;
  c.dropped_infinite = static_cast<int>(rng() % 3);
  for (auto* m : {&c.mass, &c.damping, &c.stiffness}) {
    *m = deck::Matrix(nj, nj);
    for (auto& v : m->data) v = random_double(rng);
  }
  c.phi = deck::Matrix(nj, ncon + nrigs + nfree);
  for (auto& v : c.phi.data) v = random_double(rng);
  c.eigenvectors = numeric::ComplexMatrix(2 * nfree, modes);
  for (auto& v : c.eigenvectors.data) v = {random_double(rng), random_double(rng)};
  for (int k = 0; k < modes; ++k) {
    c.eigenvalues.emplace_back(random_double(rng), random_double(rng));
    c.original_mode_numbers.push_back(static_cast<int>(rng() % 50) + 1);
  }
  return c;
}

inline Tape random_tape(std::uint64_t seed, Kind kind = Kind::component_data, int count = 3) {
  std::mt19937_64 rng(seed);
  Tape t;
  t.kind = kind;
  for (int i = 0; i < count; ++i) {
    const int nfree = static_cast<int>(rng() % 4);
    const int ncon = static_cast<int>(rng() % 3);
    const int nrigs = static_cast<int>(rng() % 2);
    t.components.push_back(
        random_component(rng, ncon + nrigs + nfree, ncon, nrigs, nfree, 2 * nfree));
  }
  return t;
}

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The names in a directory (what a job left there).
inline std::set<std::string> file_names(const std::filesystem::path& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out.insert(e.path().filename().string());
  return out;
}

// The golden tape directory, written from docs/tape.md by make-golden-tapes.py.
inline std::filesystem::path golden_dir() {
  return std::filesystem::path(DYNALIST_SOURCE_DIR) / "tests" / "tape" / "golden";
}

// A fresh directory under the system's temporary directory, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    static int serial = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("dynalist-tape-test-" + std::to_string(::getpid()) + "-" + std::to_string(++serial));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Bitwise comparison: NaN payloads and the sign of zero count.
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace dynalist::tape::testing
