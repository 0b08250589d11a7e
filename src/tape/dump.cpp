// Tape dumps. Written by hand (no JSON library in this module: nlohmann stays in src/json).
#include "tape/dump.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "deck/matrix.hpp"

namespace dynalist::tape {

namespace {

std::string printf_string(const char* fmt, auto... args) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// F6.2, the listing's form of a component name; the shortest form when F6.2 would lose it.
std::string name_text(double name) {
  std::string f = printf_string("%.2f", name);
  if (std::strtod(f.c_str(), nullptr) == name) return f;
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, name);
  return std::string(buf, r.ptr);
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string json_real_matrix(const deck::Matrix& m, const std::string& indent) {
  if (m.rows == 0) return "[]";
  std::string out = "[";
  for (int i = 0; i < m.rows; ++i) {
    out += i ? ",\n" + indent + " [" : "\n" + indent + " [";
    for (int j = 0; j < m.cols; ++j) out += (j ? ", " : "") + json_number(m(i, j));
    out += "]";
  }
  return out + "\n" + indent + "]";
}

std::string json_complex(std::complex<double> z) {
  return "[" + json_number(z.real()) + ", " + json_number(z.imag()) + "]";
}

std::string json_complex_matrix(const numeric::ComplexMatrix& m, const std::string& indent) {
  if (m.rows == 0) return "[]";
  std::string out = "[";
  for (int i = 0; i < m.rows; ++i) {
    out += i ? ",\n" + indent + " [" : "\n" + indent + " [";
    for (int j = 0; j < m.cols; ++j) out += (j ? ", " : "") + json_complex(m(i, j));
    out += "]";
  }
  return out + "\n" + indent + "]";
}

}  // namespace

std::string dump_listing(const Tape& tape) {
  std::string out;
  out += "1DYNALIST TAPE DUMP\n";
  out += printf_string("0KIND OF TAPE: %s, FORMAT VERSION%3u\n", kind_title(tape.kind),
                       static_cast<unsigned>(format_version_for(tape)));
  out += printf_string(" THE NUMBER OF COMPONENTS ON THE TAPE =%5zu\n", tape.components.size());
  for (const auto& c : tape.components) {
    out += "0COMPONENT " + printf_string("%6s", name_text(c.name).c_str()) + "\n";
    out += printf_string(" NJ =%5d   NCON =%5d   NRIGS =%5d   NFREE =%5d\n", c.nj, c.ncon, c.nrigs,
                         c.nfree);
    out += printf_string(" THE NUMBER OF MODES ON THE TAPE =%5d\n", c.mode_count());
    out += printf_string(" INFINITE EIGENVALUES DROPPED =%5d\n", c.dropped_infinite);
    if (c.static_vectors.cols > 0) {
      out += printf_string(" STATIC VECTORS (MASSLESS, UNDAMPED COORDINATES) =%5d\n",
                           c.static_vectors.cols);
    }
    if (c.mode_count() == 0) continue;
    out += "0 MODE  SEG1          REAL     IMAGINARY\n";
    for (int k = 0; k < c.mode_count(); ++k) {
      const auto idx = static_cast<std::size_t>(k);
      const int original = c.original_mode_numbers.empty() ? k + 1 : c.original_mode_numbers[idx];
      out += printf_string(" %5d %5d%14.6E%14.6E\n", k + 1, original, c.eigenvalues[idx].real(),
                           c.eigenvalues[idx].imag());
    }
  }
  return out;
}

std::string dump_json(const Tape& tape) {
  std::string out = "{\n  \"format\": \"dynalist-tape\",\n  \"version\": " +
                    std::to_string(format_version_for(tape)) + ",\n  \"kind\": \"" +
                    kind_name(tape.kind) + "\",\n  \"components\": [";
  const std::string in = "      ";
  for (std::size_t n = 0; n < tape.components.size(); ++n) {
    const auto& c = tape.components[n];
    out += n ? ",\n    {\n" : "\n    {\n";
    out += in + "\"name\": \"" + name_text(c.name) + "\",\n";
    out += in + "\"nj\": " + std::to_string(c.nj) + ",\n";
    out += in + "\"ncon\": " + std::to_string(c.ncon) + ",\n";
    out += in + "\"nrigs\": " + std::to_string(c.nrigs) + ",\n";
    out += in + "\"nfree\": " + std::to_string(c.nfree) + ",\n";
    out += in + "\"dropped_infinite\": " + std::to_string(c.dropped_infinite) + ",\n";
    out += in + "\"mass\": " + json_real_matrix(c.mass, in) + ",\n";
    out += in + "\"damping\": " + json_real_matrix(c.damping, in) + ",\n";
    out += in + "\"stiffness\": " + json_real_matrix(c.stiffness, in) + ",\n";
    out += in + "\"phi\": " + json_real_matrix(c.phi, in) + ",\n";
    out += in + "\"eigenvalues\": [";
    for (std::size_t k = 0; k < c.eigenvalues.size(); ++k) {
      out += (k ? ", " : "") + json_complex(c.eigenvalues[k]);
    }
    out += "],\n";
    out += in + "\"eigenvectors\": " + json_complex_matrix(c.eigenvectors, in) + ",\n";
    out += in + "\"original_mode_numbers\": [";
    for (std::size_t k = 0; k < c.original_mode_numbers.size(); ++k) {
      out += (k ? ", " : "") + std::to_string(c.original_mode_numbers[k]);
    }
    out += "]";
    if (c.static_vectors.cols > 0) {
      out += ",\n" + in + "\"static_vectors\": " + json_real_matrix(c.static_vectors, in);
    }
    out += "\n    }";
  }
  out += tape.components.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace dynalist::tape
