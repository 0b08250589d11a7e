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

void Sink::report(Diagnostic d) {
  // Through the plain report(), so that the error limit is applied in one place; the hint
  // goes onto the diagnostic it pushed (also when the limit then throws).
  const std::size_t index = items_.size();
  auto attach = [&] {
    if (index < items_.size()) set_hint(index, std::move(d.hint), std::move(d.fixit));
  };
  try {
    report(d.severity, std::move(d.where), std::move(d.message), std::move(d.card_image));
  } catch (const InputError&) {
    attach();
    throw;
  }
  attach();
}

void Sink::set_hint(std::size_t index, std::string hint, std::optional<FixIt> fixit) {
  if (index >= items_.size()) return;
  items_[index].hint = std::move(hint);
  items_[index].fixit = std::move(fixit);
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

// Clang's fix-it line: the new text on a line of its own, under the column it goes to.
// Only a fix-it on the diagnostic's own card is drawn; the hint's words name any other.
static void append_fixit(std::string& out, const Diagnostic& d) {
  if (!d.fixit || d.fixit->where.card != d.where.card || d.fixit->where.column < 1) return;
  const FixIt& f = *d.fixit;
  out.append("\n  ").append(static_cast<std::size_t>(f.where.column - 1), ' ').append(f.new_text);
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
  out.append(": ").append(severity_name(d.severity)).append(": ").append(d.message);
  if (!d.hint.empty()) out.append("; ").append(d.hint);
  out.append("\n");
  if (!d.card_image.empty()) {
    out.append("  ").append(d.card_image).append("\n");
    if (d.where.column > 0) {
      out.append("  ").append(static_cast<std::size_t>(d.where.column - 1), ' ').append("^");
      append_fixit(out, d);
      out.append("\n");
    }
  }
  return out;
}

void print(std::ostream& os, const std::vector<Diagnostic>& all) {
  for (const auto& d : all) os << format(d);
}

}  // namespace dynalist::diag
