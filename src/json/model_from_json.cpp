// run_from_json: a "dynalist-model" file to a deck::Run, with every error naming the JSON
// path of the offending value, all of them collected before InputError is thrown. The model
// rules (limits, counts that agree, IARANG a permutation) are the deck builder's:
// deck/model_rules.hpp; the rules of JSON itself (types, keys, array shapes) are here.
#include <cstdint>
#include <nlohmann/json.hpp>

#include "deck/limits.hpp"
#include "deck/model_rules.hpp"
#include "json/model_json.hpp"
#include "json/number_text.hpp"

namespace dynalist::json {

namespace {

using nlohmann::json;
namespace limits = deck::limits;
namespace rules = deck::rules;
constexpr rules::Spelling kJson = rules::Spelling::json;

std::string at(const std::string& path, const std::string& key) {
  return path + "/" + key;
}
std::string at(const std::string& path, std::size_t index) {
  return path + "/" + std::to_string(index);
}

const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_float:
      return "a real number";
    default:
      return "an integer";
  }
}

// Reading helpers that report into the sink and return nullopt / defaults on error.
class Reader {
 public:
  Reader(std::string file, diag::Sink& sink) : file_(std::move(file)), sink_(sink) {}

  deck::SourceRef ref(const std::string& path) const { return {file_, 0, 0, path}; }
  void error(const std::string& path, const std::string& message) {
    sink_.error(ref(path), message);
  }
  void warning(const std::string& path, const std::string& message) {
    sink_.warning(ref(path), message);
  }
  std::size_t errors() const { return sink_.error_count(); }

  // Places the model rules' faults under the object at `path`: a variable at its key, an
  // element at its index there, the object itself at `path`. Clears them; true if there were
  // none.
  bool report(rules::Faults& faults, const std::string& path) {
    for (const rules::Fault& f : faults) {
      std::string p = f.variable.empty() ? path : at(path, rules::json_key(f.variable));
      if (f.index > 0) p = at(p, static_cast<std::size_t>(f.index - 1));
      error(p, f.message);
    }
    const bool none = faults.empty();
    faults.clear();
    return none;
  }

  // The object's keys must be among `known`: a misspelt key would otherwise be a silent
  // default (a zero stiffness matrix).
  bool object(const json& v, const std::string& path, std::initializer_list<const char*> known) {
    if (!v.is_object()) {
      error(path, std::string("must be an object, not ") + type_name(v));
      return false;
    }
    for (const auto& [key, value] : v.items()) {
      bool ok = false;
      for (const char* k : known) ok = ok || key == k;
      if (!ok) {
        std::string list;
        for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        error(at(path, key), "unknown key \"" + key + "\" (known here: " + list + ")");
      }
    }
    return true;
  }

  const json* field(const json& obj, const std::string& path, const char* key, bool required) {
    if (auto it = obj.find(key); it != obj.end()) return &*it;
    if (required) error(at(path, key), std::string("missing required \"") + key + "\"");
    return nullptr;
  }

  std::optional<long long> integer(const json& v, const std::string& path, long long lo,
                                   long long hi) {
    if (!v.is_number_integer()) {
      error(path, std::string("must be an integer, not ") + type_name(v));
      return std::nullopt;
    }
    if (v.is_number_unsigned() &&
        v.get<unsigned long long>() > static_cast<unsigned long long>(hi)) {
      error(path, "value " + v.dump() + " is out of range " + std::to_string(lo) + ".." +
                      std::to_string(hi));
      return std::nullopt;
    }
    const long long x = v.get<long long>();
    if (x < lo || x > hi) {
      error(path, "value " + std::to_string(x) + " is out of range " + std::to_string(lo) + ".." +
                      std::to_string(hi));
      return std::nullopt;
    }
    return x;
  }

  // An int field with a default when absent (nullopt default: required).
  std::optional<int> int_field(const json& obj, const std::string& path, const char* key,
                               std::optional<int> def, long long lo, long long hi) {
    const json* v = field(obj, path, key, !def.has_value());
    if (!v) return def;
    auto x = integer(*v, at(path, key), lo, hi);
    return x ? std::optional<int>(static_cast<int>(*x)) : std::nullopt;
  }

  std::optional<double> real(const json& v, const std::string& path) {
    if (!v.is_number()) {
      error(path, std::string("must be a number, not ") + type_name(v));
      return std::nullopt;
    }
    return v.get<double>();
  }

  // A component name: "1.00" (as the listing prints it) or a number.
  std::optional<double> name(const json& v, const std::string& path) {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
      if (auto x = parse_name(v.get<std::string>())) return x;
      error(path, "\"" + v.get<std::string>() + "\" is not a component name like \"1.00\"");
      return std::nullopt;
    }
    error(path, std::string("must be a component name like \"1.00\", not ") + type_name(v));
    return std::nullopt;
  }

  std::optional<std::string> string(const json& v, const std::string& path) {
    if (!v.is_string()) {
      error(path, std::string("must be a string, not ") + type_name(v));
      return std::nullopt;
    }
    return v.get<std::string>();
  }

  std::optional<bool> boolean(const json& v, const std::string& path) {
    if (!v.is_boolean()) {
      error(path, std::string("must be true or false, not ") + type_name(v));
      return std::nullopt;
    }
    return v.get<bool>();
  }

  const json* array(const json& obj, const std::string& path, const char* key, bool required) {
    const json* v = field(obj, path, key, required);
    if (v && !v->is_array()) {
      error(at(path, key), std::string("must be an array, not ") + type_name(*v));
      return nullptr;
    }
    return v;
  }

  // A matrix as an array of `rows` rows of `cols` numbers. Absent and not required: zero.
  // Origins are set for every non-zero element and for (1,1), so that any element's
  // lookup finds a JSON path.
  deck::Matrix matrix(const json& obj, const std::string& path, const char* key, int rows, int cols,
                      bool required, const char* variable, deck::Origins& origins) {
    deck::Matrix m(rows, cols);
    const std::string p = at(path, key);
    const json* v = array(obj, path, key, required);
    if (!v) return m;
    origins.set(variable, 1, 1, ref(p));
    if (v->size() != static_cast<std::size_t>(rows)) {
      error(p, "has " + std::to_string(v->size()) + " rows; expected " + std::to_string(rows));
      return m;
    }
    for (int i = 0; i < rows; ++i) {
      const json& row = (*v)[static_cast<std::size_t>(i)];
      const std::string rp = at(p, static_cast<std::size_t>(i));
      if (!row.is_array()) {
        error(rp, std::string("a matrix row must be an array, not ") + type_name(row));
        continue;
      }
      if (row.size() != static_cast<std::size_t>(cols)) {
        error(rp, "row has " + std::to_string(row.size()) + " values; expected " +
                      std::to_string(cols));
        continue;
      }
      for (int j = 0; j < cols; ++j) {
        const std::string ep = at(rp, static_cast<std::size_t>(j));
        if (auto x = real(row[static_cast<std::size_t>(j)], ep)) {
          m(i, j) = *x;
          if (*x != 0.0) origins.set(variable, i + 1, j + 1, ref(ep));
        }
      }
    }
    return m;
  }

  std::vector<int> int_list(const json& list, const std::string& path, long long lo, long long hi,
                            const char* variable, int column, deck::Origins& origins) {
    std::vector<int> out;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string p = at(path, k);
      auto x = integer(list[k], p, lo, hi);
      out.push_back(x ? static_cast<int>(*x) : 0);
      origins.set(variable, static_cast<int>(k) + 1, column, ref(p));
    }
    return out;
  }

 private:
  std::string file_;
  diag::Sink& sink_;
};

void check_symmetric(Reader& r, const deck::Matrix& m, const std::string& path, const char* flag) {
  for (int j = 0; j < m.cols; ++j) {
    for (int i = j + 1; i < m.rows; ++i) {
      if (m(i, j) != m(j, i)) {
        r.error(at(at(path, static_cast<std::size_t>(i)), static_cast<std::size_t>(j)),
                std::string(flag) + "=0 says the matrix is symmetric, but element (" +
                    std::to_string(i + 1) + "," + std::to_string(j + 1) + ") differs from (" +
                    std::to_string(j + 1) + "," + std::to_string(i + 1) + ")");
        return;
      }
    }
  }
}

deck::Component read_component(Reader& r, const json& v, const std::string& path,
                               deck::Origins& o) {
  deck::Component c;
  if (!r.object(v, path,
                {"name", "nj", "ifout", "ncon", "nrigs", "nfree", "isymc", "isymk", "mass",
                 "damping", "stiffness", "phi", "free_coordinates"})) {
    return c;
  }
  if (const json* n = r.field(v, path, "name", true)) {
    if (auto x = r.name(*n, at(path, "name"))) c.comnam = *x;
    o.set("COMNAM", 1, 1, r.ref(at(path, "name")));
  }
  const auto nj = r.int_field(v, path, "nj", std::nullopt, INT32_MIN, INT32_MAX);
  const auto ifout = r.int_field(v, path, "ifout", 0, INT32_MIN, INT32_MAX);
  const auto ncon = r.int_field(v, path, "ncon", 0, INT32_MIN, INT32_MAX);
  const auto nrigs = r.int_field(v, path, "nrigs", 0, INT32_MIN, INT32_MAX);
  const auto nfree = r.int_field(v, path, "nfree", 0, INT32_MIN, INT32_MAX);
  const auto isymc = r.int_field(v, path, "isymc", 1, 0, 1);
  const auto isymk = r.int_field(v, path, "isymk", 1, 0, 1);
  for (const char* k : {"nj", "ifout", "ncon", "nrigs", "nfree", "isymc", "isymk"}) {
    std::string upper;
    for (const char* p = k; *p; ++p) upper += static_cast<char>(*p - 'a' + 'A');
    o.set(upper, 1, 1, r.ref(at(path, k)));
  }
  c.ifout = ifout.value_or(0);
  c.isymc = isymc.value_or(1);
  c.isymk = isymk.value_or(1);
  if (!nj || !ncon || !nrigs || !nfree) return c;  // sizes unknown: the matrices cannot be checked
  rules::Faults sizes;
  const bool sized = rules::check_component_sizes(*nj, *ncon, *nrigs, *nfree, kJson, sizes);
  r.report(sizes, path);
  if (!sized) return c;
  c.nj = *nj;
  c.ncon = *ncon;
  c.nrigs = *nrigs;
  c.nfree = *nfree;
  const long long ordered = static_cast<long long>(c.ncon) + c.nrigs + c.nfree;
  c.amass = r.matrix(v, path, "mass", c.nj, c.nj, true, "AMASS", o);
  c.damp = r.matrix(v, path, "damping", c.nj, c.nj, false, "DAMP", o);
  c.stiff = r.matrix(v, path, "stiffness", c.nj, c.nj, false, "STIFF", o);
  c.phi = r.matrix(v, path, "phi", c.nj, static_cast<int>(ordered), true, "PHI", o);
  if (c.isymc == 0) check_symmetric(r, c.damp, at(path, "damping"), "isymc");
  if (c.isymk == 0) check_symmetric(r, c.stiff, at(path, "stiffness"), "isymk");

  const std::string fp = at(path, "free_coordinates");
  if (const json* f = r.array(v, path, "free_coordinates", c.nfree > 0)) {
    const std::size_t before = r.errors();
    c.ncorcn = r.int_list(*f, fp, INT32_MIN, INT32_MAX, "NCORCN", 1, o);
    rules::Faults faults;
    rules::count_mismatch("NCORCN", static_cast<long long>(c.ncorcn.size()), "values", "NFREE",
                          c.nfree, "NCORCN", kJson, faults);
    rules::check_free_coordinates(c.ncorcn, c.nj, r.errors() != before, kJson, faults);
    r.report(faults, path);
  }
  return c;
}

deck::Segment2 read_edit(Reader& r, const json& v, const std::string& path, deck::Origins& o) {
  deck::Segment2 s;
  const json* modes = r.array(v, path, "modes", true);
  if (!modes) return s;
  const std::string mp = at(path, "modes");
  rules::Faults faults;
  if (!rules::check_mode_counts_length(static_cast<long long>(modes->size()), "MODES", kJson,
                                       faults)) {
    r.report(faults, path);
    return s;
  }
  for (std::size_t i = 0; i < modes->size(); ++i) {
    const json& list = (*modes)[i];
    const std::string lp = at(mp, i);
    if (!list.is_array()) {
      r.error(lp, std::string("the kept modes of a component must be an array, not ") +
                      type_name(list));
      s.modes.emplace_back();
      continue;
    }
    if (list.size() > static_cast<std::size_t>(limits::kMaxModes)) {
      r.error(lp, "keeps " + std::to_string(list.size()) + " modes; at most " +
                      std::to_string(limits::kMaxModes));
      s.modes.emplace_back();
      continue;
    }
    s.modes.push_back(
        r.int_list(list, lp, 1, limits::kMaxModes, "MODES", static_cast<int>(i) + 1, o));
  }
  for (const auto& m : s.modes) s.nmode2.push_back(static_cast<int>(m.size()));
  const std::string np = at(path, "nmode2");
  if (const json* nmode2 = r.array(v, path, "nmode2", false)) {
    auto given = r.int_list(*nmode2, np, INT32_MIN, INT32_MAX, "NMODE2", 1, o);
    rules::check_mode_counts(given, kJson, faults);
    r.report(faults, path);
    if (given.size() != s.modes.size()) {
      r.error(np, "has " + std::to_string(given.size()) + " values but \"modes\" has " +
                      std::to_string(s.modes.size()) + " components");
    } else {
      for (std::size_t i = 0; i < given.size(); ++i) {
        if (given[i] != s.nmode2[i]) {
          r.error(at(np, i), "says " + std::to_string(given[i]) + " modes but modes/" +
                                 std::to_string(i) + " lists " + std::to_string(s.nmode2[i]));
        }
      }
    }
  } else {
    for (std::size_t i = 0; i < s.nmode2.size(); ++i) {
      o.set("NMODE2", static_cast<int>(i) + 1, 1, r.ref(at(mp, i)));
    }
  }
  return s;
}

deck::Segment3 read_synthesis(Reader& r, const json& v, const std::string& path, deck::Origins& o) {
  deck::Segment3 s;
  s.ifout = r.int_field(v, path, "ifout", 0, INT32_MIN, INT32_MAX).value_or(0);
  o.set("IFOUT", 1, 1, r.ref(at(path, "ifout")));
  const std::string pp = at(path, "prenam");
  if (const json* prenam = r.array(v, path, "prenam", true)) {
    if (prenam->empty() || prenam->size() > static_cast<std::size_t>(limits::kMaxComponents)) {
      r.error(pp, "has " + std::to_string(prenam->size()) + " names; 1.." +
                      std::to_string(limits::kMaxComponents) + " allowed");
    } else {
      for (std::size_t k = 0; k < prenam->size(); ++k) {
        s.prenam.push_back(r.name((*prenam)[k], at(pp, k)).value_or(0.0));
        o.set("PRENAM", static_cast<int>(k) + 1, 1, r.ref(at(pp, k)));
      }
    }
  }
  s.ncomp = static_cast<int>(s.prenam.size());
  if (const json* n = r.field(v, path, "ncomp", false)) {
    o.set("NCOMP", 1, 1, r.ref(at(path, "ncomp")));
    rules::Faults faults;
    if (auto x = r.integer(*n, at(path, "ncomp"), INT32_MIN, INT32_MAX);
        x && rules::in_range("NCOMP", 0, *x, 1, limits::kMaxComponents, "", kJson, faults)) {
      if (!s.prenam.empty())
        rules::count_mismatch("PRENAM", s.ncomp, "names", "NCOMP", *x, "NCOMP", kJson, faults);
      s.ncomp = static_cast<int>(*x);
    }
    r.report(faults, path);
  }

  const std::string ip = at(path, "iarang");
  const json* iarang = r.array(v, path, "iarang", true);
  const json* g = r.array(v, path, "constraints", true);
  if (!iarang || !g) return s;
  rules::Faults faults;
  if (!rules::check_g_columns(static_cast<long long>(iarang->size()), "IARANG", faults)) {
    r.report(faults, path);
    return s;
  }
  const int cols = static_cast<int>(iarang->size());
  const std::size_t before = r.errors();
  s.iarang = r.int_list(*iarang, ip, INT32_MIN, INT32_MAX, "IARANG", 1, o);
  rules::check_permutation(s.iarang, r.errors() != before, kJson, faults);
  r.report(faults, path);

  const std::string gp = at(path, "constraints");
  long long rows = static_cast<long long>(g->size());
  if (const json* n = r.field(v, path, "nrowg", false)) {
    o.set("NROWG", 1, 1, r.ref(at(path, "nrowg")));
    if (auto x = r.integer(*n, at(path, "nrowg"), INT32_MIN, INT32_MAX);
        x && rules::in_range("NROWG", 0, *x, 1, limits::kMaxRowsG, "", kJson, faults)) {
      if (*x != rows) {
        r.error(at(path, "nrowg"), "nrowg=" + std::to_string(*x) + " but constraints has " +
                                       std::to_string(rows) + " rows");
      }
    }
  }
  r.report(faults, path);
  if (rows < 1 || rows > limits::kMaxRowsG) {
    r.error(gp, "has " + std::to_string(rows) + " rows; 1.." + std::to_string(limits::kMaxRowsG) +
                    " allowed");
    return s;
  }
  if (!rules::check_g_elements(rows, cols, "G", faults)) {
    r.report(faults, path);
    return s;
  }
  s.nrowg = static_cast<int>(rows);
  s.g = r.matrix(v, path, "constraints", s.nrowg, cols, true, "G", o);
  return s;
}

deck::JobDeck read_job(Reader& r, const json& v, const std::string& path, deck::Run& run) {
  deck::JobDeck job;
  if (!r.object(v, path,
                {"control_cards", "job_card", "had_separators", "had_end_of_information",
                 "title_card"})) {
    return job;
  }
  const std::string cp = at(path, "control_cards");
  if (const json* cards = r.array(v, path, "control_cards", false)) {
    for (std::size_t k = 0; k < cards->size(); ++k) {
      const json& c = (*cards)[k];
      const std::string p = at(cp, k);
      deck::ControlCard card;
      if (c.is_string()) {
        card.text = c.get<std::string>();
      } else if (r.object(c, p, {"card", "text"})) {
        card.card = r.int_field(c, p, "card", 0, 0, INT32_MAX).value_or(0);
        if (const json* t = r.field(c, p, "text", true))
          card.text = r.string(*t, at(p, "text")).value_or("");
      }
      if (card.text.size() > 80) {
        r.error(
            p, "a control card holds 80 columns; this one has " + std::to_string(card.text.size()));
      }
      job.control_cards.push_back(std::move(card));
    }
  }
  if (const json* jc = r.field(v, path, "job_card", false); jc && !jc->is_null()) {
    const std::string p = at(path, "job_card");
    if (r.object(*jc, p, {"name", "cm_words", "time_limit_seconds", "priority", "card"})) {
      deck::JobCard j;
      if (const json* n = r.field(*jc, p, "name", false))
        j.name = r.string(*n, at(p, "name")).value_or("");
      auto optional_int = [&](const char* key, long long hi) -> std::optional<long long> {
        const json* x = r.field(*jc, p, key, false);
        if (!x || x->is_null()) return std::nullopt;
        return r.integer(*x, at(p, key), 0, hi);
      };
      j.cm_words = optional_int("cm_words", INT64_MAX);
      j.time_limit_seconds = optional_int("time_limit_seconds", INT64_MAX);
      if (auto pr = optional_int("priority", INT32_MAX)) j.priority = static_cast<int>(*pr);
      j.card = static_cast<int>(optional_int("card", INT32_MAX).value_or(0));
      job.job = std::move(j);
    }
  }
  const bool has_cards = !job.control_cards.empty() || job.job.has_value();
  job.had_separators = has_cards;
  if (const json* b = r.field(v, path, "had_separators", false)) {
    job.had_separators = r.boolean(*b, at(path, "had_separators")).value_or(has_cards);
  }
  if (const json* b = r.field(v, path, "had_end_of_information", false)) {
    job.had_end_of_information = r.boolean(*b, at(path, "had_end_of_information")).value_or(false);
  }
  run.title_card = r.int_field(v, path, "title_card", 0, 0, INT32_MAX).value_or(0);
  return job;
}

void read_step(Reader& r, const json& v, const std::string& path, deck::Run& run) {
  deck::Step step;
  step.where = r.ref(path);
  if (!v.is_object()) {
    r.error(path, std::string("a step must be an object, not ") + type_name(v));
    return;
  }
  const auto ntype = r.int_field(v, path, "ntype", std::nullopt, 1, 4);
  step.origins.set("NTYPE", 1, 1, r.ref(at(path, "ntype")));
  if (!ntype) return;
  switch (*ntype) {
    case 1:
      r.object(v, path, {"ntype", "newtap", "cards", "component"});
      break;
    case 2:
      r.object(v, path, {"ntype", "cards", "nmode2", "modes"});
      break;
    case 3:
      r.object(v, path,
               {"ntype", "cards", "ifout", "ncomp", "nrowg", "prenam", "constraints", "iarang"});
      break;
    default:
      r.object(v, path, {"ntype", "cards"});
      break;
  }
  if (const json* cards = r.array(v, path, "cards", false)) {
    deck::Origins unused;
    step.cards = r.int_list(*cards, at(path, "cards"), 1, INT32_MAX, "cards", 1, unused);
  }
  switch (*ntype) {
    case 1: {
      deck::Segment1 s;
      s.newtap = r.int_field(v, path, "newtap", 0, INT32_MIN, INT32_MAX).value_or(0);
      step.origins.set("NEWTAP", 1, 1, r.ref(at(path, "newtap")));
      if (const json* c = r.field(v, path, "component", true)) {
        s.component = read_component(r, *c, at(path, "component"), step.origins);
      }
      step.body = std::move(s);
      break;
    }
    case 2:
      step.body = read_edit(r, v, path, step.origins);
      break;
    case 3:
      step.body = read_synthesis(r, v, path, step.origins);
      break;
    default:
      step.body = deck::Stop{};
      break;
  }
  run.steps.push_back(std::move(step));
}

std::string read_title(Reader& r, const json& v, const std::string& path) {
  std::string title = r.string(v, path).value_or("");
  bool folded = false;
  for (char& ch : title) {
    if (ch < ' ' || ch > '~') {
      r.error(path, "the title holds a character a card cannot (only printable ASCII)");
      break;
    }
    if (ch >= 'a' && ch <= 'z') {
      ch = static_cast<char>(ch - 'a' + 'A');
      folded = true;
    }
  }
  if (folded)
    r.warning(path, "lower case in the title folded to upper case (a 026 keypunch has none)");
  while (!title.empty() && title.back() == ' ') title.pop_back();
  if (title.size() > 79) {
    r.error(path, "the title has " + std::to_string(title.size()) +
                      " characters; the title card holds 79 (columns 2-80)");
  }
  return title;
}

}  // namespace

deck::Run run_from_json(const std::string& path, std::string_view text, diag::Sink& sink) {
  Reader r(path, sink);
  deck::Run run;
  run.source_file = path;
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (1E999): both the file's fault
    sink.error({path, 0, 0, ""}, std::string("not valid JSON: ") + e.what());
    throw diag::InputError("not valid JSON");
  }
  if (!r.object(doc, "", {"format", "version", "job", "title", "steps"})) {
    sink.throw_if_errors();
  }
  const json* format = r.field(doc, "", "format", true);
  if (format && (!format->is_string() || format->get<std::string>() != "dynalist-model")) {
    r.error("/format", "must be \"dynalist-model\", not " + format->dump());
    sink.throw_if_errors();  // some other JSON file: its other errors would be noise
  }
  if (const json* version = r.field(doc, "", "version", true)) {
    if (auto x = r.integer(*version, "/version", 1, INT32_MAX); x && *x != 1) {
      r.error("/version",
              "model version " + std::to_string(*x) + " is newer than this program reads (1)");
      sink.throw_if_errors();
    }
  }
  if (const json* job = r.field(doc, "", "job", false)) run.job = read_job(r, *job, "/job", run);
  if (const json* title = r.field(doc, "", "title", false))
    run.title = read_title(r, *title, "/title");
  if (const json* steps = r.array(doc, "", "steps", true)) {
    for (std::size_t k = 0; k < steps->size(); ++k) read_step(r, (*steps)[k], at("/steps", k), run);
  }
  sink.throw_if_errors();
  return run;
}

}  // namespace dynalist::json
