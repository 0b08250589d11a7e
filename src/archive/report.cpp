// The text and JSON forms of a comparison. Both name each number by its archive line, so
// that the person holding the printout finds it there.
#include "archive/report.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace dynalist::archive {

namespace {

std::string line_text(const Listing& archive, int line) {
  if (line < 1 || static_cast<std::size_t>(line) > archive.lines.size()) return {};
  std::string t = archive.lines[static_cast<std::size_t>(line - 1)];
  while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.pop_back();
  return t;
}

std::string scientific(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1E", v);
  return buf;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

std::string right(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

// "  " + text, broken after a ", " so that no line passes `width`; the rest indented.
std::string wrapped(const std::string& text, std::size_t width) {
  std::string out = "  ";
  std::size_t column = 2;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t next = text.find(", ", pos);
    next = next == std::string::npos ? text.size() : next + 2;
    const std::string piece = text.substr(pos, next - pos);
    if (column > 6 && column + piece.size() > width) {
      while (!out.empty() && out.back() == ' ') out.pop_back();
      out += "\n      ";
      column = 6;
    }
    out += piece;
    column += piece.size();
    pos = next;
  }
  return out + "\n";
}

void finding_lines(std::string& out, const Finding& f, const Listing& archive,
                   const ReportSources& s) {
  out += "  " + s.archive + ":" + std::to_string(f.archive.line) + ": " + f.where + ": archive " +
         quoted(f.archive.text);
  if (f.archive.repaired()) out += " (read as " + quoted(f.archive.read_as) + ")";
  if (f.rerun)
    out += ", rerun " + quoted(f.rerun->text) + " (relative difference " + scientific(f.relative) +
           ")";
  else
    out += ", rerun: nothing there";
  out += "\n      | " + line_text(archive, f.archive.line) + "\n";
  if (f.likely_transcription_error) out += "      likely a transcription error: " + f.note + "\n";
}

}  // namespace

std::string text_report(const Comparison& c, const Listing& archive, const ReportSources& s) {
  std::string out = "dynalist compare: archive " + s.archive + ", rerun " + s.rerun + " (" +
                    s.rerun_how + "), rtol " + scientific(c.rtol) + "\n\n";
  std::size_t width = 5;
  for (const BlockCounts& b : c.blocks) width = std::max(width, b.block.size());
  auto row = [&](const BlockCounts& b) {
    out += pad(b.block, width) + right(std::to_string(b.compared), 10) +
           right(std::to_string(b.identical), 11) + right(std::to_string(b.within_tolerance), 8) +
           right(std::to_string(b.different), 11) + right(std::to_string(b.repaired), 10) + "\n";
  };
  out += pad("block", width) + "  compared  identical  within  different  repaired\n";
  for (const BlockCounts& b : c.blocks) row(b);
  row(c.total());

  if (!c.repairs.empty()) {
    out += "\nrepaired (OCR confusions inside a number; not differences):\n";
    for (const RepairFound& r : c.repairs)
      out += "  " + s.archive + ":" + std::to_string(r.archive.line) + ": " +
             quoted(r.archive.text) + " read as " + quoted(r.archive.read_as) + " (" + r.where +
             ")\n";
  }
  out += "\ndifferent (" + std::to_string(c.differences.size()) + "):\n";
  if (c.differences.empty()) out += "  none\n";
  for (const Finding& f : c.differences) finding_lines(out, f, archive, s);
  if (!c.within_tolerance.empty()) {
    out += "\nwithin tolerance (" + std::to_string(c.within_tolerance.size()) + "):\n";
    for (const Finding& f : c.within_tolerance) finding_lines(out, f, archive, s);
  }
  if (!c.missing.empty()) {
    out += "\nthe archive lacks (the rerun has it):\n";
    for (const std::string& m : c.missing) out += wrapped(m, 98);
  }
  if (!c.notes.empty()) {
    out += "\nnotes:\n";
    for (const std::string& n : c.notes) out += "  " + n + "\n";
  }
  const long likely = std::count_if(c.differences.begin(), c.differences.end(),
                                    [](const Finding& f) { return f.likely_transcription_error; });
  const BlockCounts t = c.total();
  out += "\n" + std::to_string(t.compared) + " numbers compared: " + std::to_string(t.identical) +
         " identical, " + std::to_string(t.within_tolerance) + " within tolerance, " +
         std::to_string(t.different) + " different";
  if (likely > 0) out += " (" + std::to_string(likely) + " likely a transcription error)";
  out += "; " + std::to_string(t.repaired) + " repaired\n";
  return out;
}

std::string json_report(const Comparison& c, const Listing& archive, const ReportSources& s) {
  using nlohmann::ordered_json;
  const BlockCounts t = c.total();
  ordered_json j;
  j["archive"] = s.archive;
  j["rerun"] = s.rerun;
  j["rerun_how"] = s.rerun_how;
  j["rtol"] = c.rtol;
  j["numbers_compared"] = t.compared;
  j["identical"] = t.identical;
  j["within_tolerance"] = t.within_tolerance;
  j["different"] = t.different;
  j["repaired"] = t.repaired;
  j["blocks"] = ordered_json::array();
  for (const BlockCounts& b : c.blocks)
    j["blocks"].push_back({{"block", b.block},
                           {"compared", b.compared},
                           {"identical", b.identical},
                           {"within_tolerance", b.within_tolerance},
                           {"different", b.different},
                           {"repaired", b.repaired}});
  auto finding = [&](const Finding& f) {
    ordered_json e;
    e["block"] = f.block;
    e["where"] = f.where;
    e["archive"] = f.archive.text;
    e["archive_read_as"] = f.archive.read_as;
    e["rerun"] = f.rerun ? ordered_json(f.rerun->text) : ordered_json(nullptr);
    e["archive_line"] = f.archive.line;
    e["archive_line_text"] = line_text(archive, f.archive.line);
    e["relative_difference"] = f.relative;
    e["likely_transcription_error"] = f.likely_transcription_error;
    if (!f.note.empty()) e["note"] = f.note;
    return e;
  };
  j["differences"] = ordered_json::array();
  for (const Finding& f : c.differences) j["differences"].push_back(finding(f));
  j["within"] = ordered_json::array();
  for (const Finding& f : c.within_tolerance) j["within"].push_back(finding(f));
  j["repairs"] = ordered_json::array();
  for (const RepairFound& r : c.repairs)
    j["repairs"].push_back({{"archive", r.archive.text},
                            {"read_as", r.archive.read_as},
                            {"archive_line", r.archive.line},
                            {"where", r.where}});
  j["missing"] = c.missing;
  j["notes"] = c.notes;
  return j.dump(2) + "\n";
}

}  // namespace dynalist::archive
