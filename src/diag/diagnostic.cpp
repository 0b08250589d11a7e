// The sink's limits (errors, warnings per kind and in all) and the gcc-style printed form.
#include "diag/diagnostic.hpp"

#include <cstdint>
#include <ostream>

namespace dynalist::diag {

namespace {

// What makes two warnings "alike": their message with every run of digits taken as one.
std::string warning_kind(const std::string& message) {
  std::string kind;
  kind.reserve(message.size());
  for (std::size_t i = 0; i < message.size(); ++i) {
    const bool digit = message[i] >= '0' && message[i] <= '9';
    if (!digit) {
      kind += message[i];
    } else if (i == 0 || !(message[i - 1] >= '0' && message[i - 1] <= '9')) {
      kind += '#';
    }
  }
  return kind;
}

std::string more_warnings(std::size_t n, const std::string& how) {
  return "and " + std::to_string(n) + " more warning" + (n == 1 ? "" : "s") + how;
}

}  // namespace

void Sink::report(Severity s, SourceRef where, std::string message, std::string card_image) {
  last_index_ = SIZE_MAX;
  if (limit_reached()) {
    if (s == Severity::error) ++errors_;
    return;
  }
  if (s == Severity::warning) {
    WarningKind& kind = warning_kinds_[warning_kind(message)];
    if (kind.kept >= kWarningsOfAKind) {
      hide_warning(kind);
      return;
    }
    if (warnings_kept_ >= limit_) {
      ++warnings_hidden_;
      notes_stale_ = true;
      if (hidden_note_ == SIZE_MAX) {
        hidden_note_ = items_.size();
        items_.push_back({Severity::note, {where.file, 0, 0, {}}, {}, {}});
      }
      return;
    }
    ++kind.kept;
    ++warnings_kept_;
    kind.last_kept = items_.size();
  }
  if (s == Severity::error) ++errors_;
  last_index_ = items_.size();
  items_.push_back({s, std::move(where), std::move(message), std::move(card_image)});
  if (s == Severity::error && errors_ == limit_) {
    items_.push_back({Severity::note,
                      items_.back().where,
                      "stopping after " + std::to_string(limit_) + " errors",
                      {}});
  }
}

// The note goes right after the last warning of its kind that was kept, so that "like this"
// reads as meant. Its count is written when the diagnostics are read (all()).
void Sink::hide_warning(WarningKind& kind) {
  ++kind.hidden;
  notes_stale_ = true;
  if (kind.note != SIZE_MAX) return;
  const std::size_t at = kind.last_kept + 1;
  insert_item(at, {Severity::note, {items_[kind.last_kept].where.file, 0, 0, {}}, {}, {}});
  kind.note = at;
}

const std::vector<Diagnostic>& Sink::all() const {
  if (notes_stale_) {
    for (const auto& entry : warning_kinds_) {
      const WarningKind& kind = entry.second;
      if (kind.note == SIZE_MAX) continue;
      items_[kind.note].message =
          more_warnings(kind.hidden, " like this one (at most " + std::to_string(kWarningsOfAKind) +
                                         " of a kind are shown)");
    }
    if (hidden_note_ != SIZE_MAX) {
      items_[hidden_note_].message =
          more_warnings(warnings_hidden_, " (at most " + std::to_string(limit_) + " are shown)");
    }
    notes_stale_ = false;
  }
  return items_;
}

void Sink::insert_item(std::size_t at, Diagnostic d) {
  items_.insert(items_.begin() + static_cast<std::ptrdiff_t>(at), std::move(d));
  // Every index kept at or after `at` moves one on.
  const auto shift = [at](std::size_t& index) {
    if (index != SIZE_MAX && index >= at) ++index;
  };
  shift(hidden_note_);
  for (auto& entry : warning_kinds_) {
    shift(entry.second.note);
    shift(entry.second.last_kept);
  }
}

void Sink::report(Diagnostic d) {
  // Through the plain report(), so that the limits are applied in one place; the hint goes
  // onto the diagnostic it kept, if it kept it.
  report(d.severity, std::move(d.where), std::move(d.message), std::move(d.card_image));
  set_hint(last_index_, std::move(d.hint), std::move(d.fixit));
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
    case Severity::note:
      return "note";
    case Severity::warning:
      return "warning";
    case Severity::error:
      return "error";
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
