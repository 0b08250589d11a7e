#include "diag/diagnostic.hpp"

#include <ostream>

namespace dynalist::diag {

void Sink::report(Severity s, SourceRef where, std::string message, std::string card_image) {
  if (s == Severity::error) {
    if (errors_ >= limit_) {
      throw InputError("too many errors (" + std::to_string(limit_) + "); stopped");
    }
    ++errors_;
  }
  items_.push_back({s, std::move(where), std::move(message), std::move(card_image)});
  if (s == Severity::error && errors_ == limit_) {
    items_.push_back({Severity::note, items_.back().where,
                      "stopping after " + std::to_string(limit_) + " errors", {}});
    throw InputError("too many errors (" + std::to_string(limit_) + "); stopped");
  }
}

void Sink::throw_if_errors() const {
  if (errors_ > 0) throw InputError(std::to_string(errors_) + " error(s) in the input");
}

static const char* severity_name(Severity s) {
  switch (s) {
    case Severity::note: return "note";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "error";
}

std::string format(const Diagnostic& d) {
  // Built with append() only: GCC 12's -Wrestrict misfires on chains of string operator+.
  std::string out = d.where.file.empty() ? std::string("dynalist") : d.where.file;
  if (!d.where.json_path.empty()) {
    out.append(":").append(d.where.json_path);
  } else if (d.where.card > 0) {
    out.append(":").append(std::to_string(d.where.card));
    if (d.where.column > 0) out.append(":").append(std::to_string(d.where.column));
  }
  out.append(": ").append(severity_name(d.severity)).append(": ").append(d.message).append("\n");
  if (!d.card_image.empty()) {
    out.append("  ").append(d.card_image).append("\n");
    if (d.where.column > 0) {
      out.append("  ").append(static_cast<std::size_t>(d.where.column - 1), ' ').append("^\n");
    }
  }
  return out;
}

void print(std::ostream& os, const std::vector<Diagnostic>& all) {
  for (const auto& d : all) os << format(d);
}

}  // namespace dynalist::diag
