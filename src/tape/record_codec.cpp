// Record payloads: the header (magic, version, kind, component count) and one component
// (scalars, then every array column-major as little-endian IEEE doubles, complex numbers
// as re,im pairs, each array preceded by its dimensions). See docs/tape.md.
#include "tape/record_codec.hpp"

#include <stdexcept>

#include "deck/matrix.hpp"
#include "tape/crc32.hpp"
#include "tape/little_endian.hpp"

namespace dynalist::tape::detail {

namespace {

std::uint32_t kind_code(Kind k) {
  return k == Kind::component_data ? 1u : 2u;
}

void put_matrix(ByteWriter& w, const deck::Matrix& m) {
  w.i32(m.rows);
  w.i32(m.cols);
  for (double v : m.data) w.f64(v);
}

void put_complex_matrix(ByteWriter& w, const numeric::ComplexMatrix& m) {
  w.i32(m.rows);
  w.i32(m.cols);
  for (const auto& v : m.data) {
    w.f64(v.real());
    w.f64(v.imag());
  }
}

// Reads a dimension pair and checks that the elements fit in what is left of the payload
// before allocating anything: a corrupted size must not ask for gigabytes.
std::size_t get_shape(ByteReader& r, const char* what, std::size_t element_bytes, int& rows,
                      int& cols) {
  rows = r.i32();
  cols = r.i32();
  if (rows < 0 || cols < 0) {
    throw std::runtime_error(std::string(what) + " has negative dimensions " +
                             std::to_string(rows) + " x " + std::to_string(cols));
  }
  const auto count = static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols);
  if (count > r.remaining() / element_bytes) {
    throw std::runtime_error(std::string(what) + " of " + std::to_string(rows) + " x " +
                             std::to_string(cols) + " does not fit in the record");
  }
  return static_cast<std::size_t>(count);
}

deck::Matrix get_matrix(ByteReader& r, const char* what) {
  int rows = 0, cols = 0;
  const std::size_t n = get_shape(r, what, 8, rows, cols);
  deck::Matrix m;
  m.rows = rows;
  m.cols = cols;
  m.data.resize(n);
  for (auto& v : m.data) v = r.f64();
  return m;
}

numeric::ComplexMatrix get_complex_matrix(ByteReader& r, const char* what) {
  int rows = 0, cols = 0;
  const std::size_t n = get_shape(r, what, 16, rows, cols);
  numeric::ComplexMatrix m;
  m.rows = rows;
  m.cols = cols;
  m.data.resize(n);
  for (auto& v : m.data) {
    const double re = r.f64();
    const double im = r.f64();
    v = {re, im};
  }
  return m;
}

std::size_t get_count(ByteReader& r, const char* what, std::size_t element_bytes) {
  const std::uint64_t n = r.u64();
  if (n > r.remaining() / element_bytes) {
    throw std::runtime_error(std::string(what) + " count " + std::to_string(n) +
                             " does not fit in the record");
  }
  return static_cast<std::size_t>(n);
}

std::string shape(int rows, int cols) {
  return std::to_string(rows) + " x " + std::to_string(cols);
}

}  // namespace

std::string frame(std::string_view payload) {
  ByteWriter w;
  w.buffer().reserve(payload.size() + kFrameLead + kFrameTail);
  w.u64(payload.size());
  w.bytes(payload);
  w.u32(crc32(payload));
  w.u64(payload.size());
  return std::move(w.buffer());
}

std::string encode_header(const Header& h) {
  ByteWriter w;
  w.bytes(std::string_view(kMagic, kMagicSize));
  w.u32(h.version);
  w.u32(kind_code(h.kind));
  w.u64(h.component_count);
  return std::move(w.buffer());
}

Header decode_header(std::string_view payload) {
  ByteReader r(payload);
  if (payload.substr(0, kMagicSize) != std::string_view(kMagic, kMagicSize)) {
    throw std::runtime_error("not a DYNALIST tape (wrong magic)");
  }
  r.bytes(kMagicSize);
  Header h;
  h.version = r.u32();
  if (h.version > kFormatVersion) {
    throw std::runtime_error("tape format version " + std::to_string(h.version) +
                             " is newer than this program reads (" +
                             std::to_string(kFormatVersion) + ")");
  }
  if (h.version == 0) throw std::runtime_error("tape format version 0 does not exist");
  const std::uint32_t kind = r.u32();
  if (kind != 1 && kind != 2) {
    throw std::runtime_error("unknown tape kind " + std::to_string(kind));
  }
  h.kind = kind == 1 ? Kind::component_data : Kind::edited;
  h.component_count = r.u64();
  if (r.remaining() != 0) throw std::runtime_error("header record is longer than version 1's");
  return h;
}

std::string encode_component(const numeric::ComponentData& c, std::uint32_t version) {
  if (version < 2 && c.static_vectors.cols > 0) {
    throw std::logic_error("encode_component: tape format 1 cannot hold static vectors");
  }
  ByteWriter w;
  w.f64(c.name);
  w.i32(c.nj);
  w.i32(c.ncon);
  w.i32(c.nrigs);
  w.i32(c.nfree);
  w.i32(c.dropped_infinite);
  put_matrix(w, c.mass);
  put_matrix(w, c.damping);
  put_matrix(w, c.stiffness);
  put_matrix(w, c.phi);
  w.u64(c.eigenvalues.size());
  for (const auto& v : c.eigenvalues) {
    w.f64(v.real());
    w.f64(v.imag());
  }
  put_complex_matrix(w, c.eigenvectors);
  w.u64(c.original_mode_numbers.size());
  for (int m : c.original_mode_numbers) w.i32(m);
  if (version >= 2) put_matrix(w, c.static_vectors);
  return std::move(w.buffer());
}

numeric::ComponentData decode_component(std::string_view payload, std::uint32_t version) {
  ByteReader r(payload);
  numeric::ComponentData c;
  c.name = r.f64();
  c.nj = r.i32();
  c.ncon = r.i32();
  c.nrigs = r.i32();
  c.nfree = r.i32();
  c.dropped_infinite = r.i32();
  c.mass = get_matrix(r, "mass matrix");
  c.damping = get_matrix(r, "damping matrix");
  c.stiffness = get_matrix(r, "stiffness matrix");
  c.phi = get_matrix(r, "PHI");
  c.eigenvalues.resize(get_count(r, "eigenvalue", 16));
  for (auto& v : c.eigenvalues) {
    const double re = r.f64();
    const double im = r.f64();
    v = {re, im};
  }
  c.eigenvectors = get_complex_matrix(r, "eigenvector matrix");
  c.original_mode_numbers.resize(get_count(r, "original mode number", 4));
  for (auto& m : c.original_mode_numbers) m = r.i32();
  if (version >= 2) c.static_vectors = get_matrix(r, "static vectors");
  if (r.remaining() != 0) {
    throw std::runtime_error(std::to_string(r.remaining()) +
                             " bytes left over after the component's last field");
  }
  if (auto why = inconsistency(c)) throw std::runtime_error(*why);
  return c;
}

std::optional<std::string> inconsistency(const numeric::ComponentData& c) {
  if (c.nj < 0 || c.ncon < 0 || c.nrigs < 0 || c.nfree < 0 || c.dropped_infinite < 0) {
    return "negative count (NJ, NCON, NRIGS, NFREE or dropped infinite eigenvalues)";
  }
  const struct {
    const deck::Matrix* m;
    const char* name;
  } square[] = {{&c.mass, "mass"}, {&c.damping, "damping"}, {&c.stiffness, "stiffness"}};
  for (const auto& s : square) {
    if (s.m->rows != c.nj || s.m->cols != c.nj) {
      return std::string(s.name) + " matrix is " + shape(s.m->rows, s.m->cols) + ", NJ is " +
             std::to_string(c.nj);
    }
  }
  const long long ordered = static_cast<long long>(c.ncon) + c.nrigs + c.nfree;
  if (c.phi.rows != c.nj || c.phi.cols != ordered) {
    return "PHI is " + shape(c.phi.rows, c.phi.cols) +
           ", expected NJ x (NCON+NRIGS+NFREE) = " + std::to_string(c.nj) + " x " +
           std::to_string(ordered);
  }
  const std::size_t modes = c.eigenvalues.size();
  if (static_cast<std::size_t>(c.eigenvectors.cols) != modes ||
      (modes > 0 && c.eigenvectors.rows != 2 * c.nfree)) {
    return "eigenvector matrix is " + shape(c.eigenvectors.rows, c.eigenvectors.cols) + " for " +
           std::to_string(modes) + " eigenvalues and NFREE " + std::to_string(c.nfree) +
           " (expected 2*NFREE x modes)";
  }
  if (c.static_vectors.cols > 0 && c.static_vectors.rows != 2 * c.nfree) {
    return "static vector matrix is " + shape(c.static_vectors.rows, c.static_vectors.cols) +
           " for NFREE " + std::to_string(c.nfree) + " (expected 2*NFREE x count)";
  }
  if (!c.original_mode_numbers.empty() && c.original_mode_numbers.size() != modes) {
    return std::to_string(c.original_mode_numbers.size()) + " original mode numbers for " +
           std::to_string(modes) + " modes";
  }
  return std::nullopt;
}

}  // namespace dynalist::tape::detail
