// The builder: Table 1 symbols -> Tables 2-7. Every formula is in docs/hunting.md.
#include "hunt/vehicle.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace dynalist::hunt {

Vehicle tvs14_vehicle() {
  Vehicle v;
  v.name = "TVS 14 DOF car";
  v.wheelset_mass = 60;
  v.wheelset_yaw_inertia = 290;
  v.truck_mass = 250;
  v.truck_yaw_inertia = 2800;
  v.body_mass = 1700;
  v.body_yaw_inertia = 1.85e6;
  v.primary_lateral_damping = 0;
  v.primary_lateral_stiffness = 5e5;
  v.primary_yaw_damping = 0;
  v.primary_yaw_stiffness = 3e7;
  v.secondary_lateral_damping = 1550;
  v.secondary_lateral_stiffness = 17500;
  v.secondary_yaw_damping = 0;
  v.secondary_yaw_stiffness = 5e6;
  v.half_truck_center_distance = 41.5;
  v.half_track_gauge = 2.5;
  v.truck_wheelbase = 8;
  v.cone_angle = 0.025;
  v.wheel_radius = 1.33;
  v.creep_coefficient = 3e6;
  return v;
}

namespace {

// 1-based element access, as the report numbers rows and columns.
double& at(deck::Matrix& m, int i, int j) {
  return m(i - 1, j - 1);
}

// One suspension element: a spring or damper on the stretch s = a^T u of the truck's
// coordinates (1-based, with coefficients).
struct Element {
  std::vector<std::pair<int, double>> stretch;
  double value = 0;
  double series = 0;      // a damper's series stiffness (0: none)
  const char* node = "";  // the name of its node, if it gets one
};

// The suspension between the two wheelsets (coordinates 1,2 and 5,6) and the truck frame
// (3 lateral, 4 yaw), and between the truck and the body (7 lateral at the truck, 8 yaw),
// for one kind of element: lateral springs (or dampers) `lat` at each wheelset, a yaw
// element `yaw` at each wheelset, secondary lateral `sec_lat` and yaw `sec_yaw`.
// The front wheelset sits at +b from the truck centre, the rear one at -b, so the primary
// lateral element stretches by y1 - yT - b psiT (front) and y2 - yT + b psiT (rear).
std::vector<Element> suspension(double lat, double yaw, double sec_lat, double sec_yaw, double b) {
  return {
      {{{1, 1.0}, {3, -1.0}, {4, -b}}, lat, 0, "front wheelset lateral damper node"},
      {{{5, 1.0}, {3, -1.0}, {4, b}}, lat, 0, "rear wheelset lateral damper node"},
      {{{2, 1.0}, {4, -1.0}}, yaw, 0, "front wheelset yaw damper node"},
      {{{6, 1.0}, {4, -1.0}}, yaw, 0, "rear wheelset yaw damper node"},
      {{{3, 1.0}, {7, -1.0}}, sec_lat, 0, "secondary lateral damper node"},
      {{{4, 1.0}, {8, -1.0}}, sec_yaw, 0, "secondary yaw damper node"},
  };
}

// The dampers with the vehicle's series stiffnesses (suspension()'s order).
std::vector<Element> dampers(const Vehicle& v) {
  std::vector<Element> e =
      suspension(v.primary_lateral_damping, v.primary_yaw_damping, v.secondary_lateral_damping,
                 v.secondary_yaw_damping, v.truck_wheelbase / 2);
  const double series[] = {v.primary_lateral_series_stiffness,   v.primary_lateral_series_stiffness,
                           v.primary_yaw_series_stiffness,       v.primary_yaw_series_stiffness,
                           v.secondary_lateral_series_stiffness, v.secondary_yaw_series_stiffness};
  for (std::size_t k = 0; k < e.size(); ++k) e[k].series = series[k];
  return e;
}

bool has_node(const Element& e) {
  return e.value > 0 && e.series > 0;
}

// x += value a a^T for the stretch a.
void add_element(deck::Matrix& x, const std::vector<std::pair<int, double>>& a, double value) {
  for (const auto& [i, ai] : a)
    for (const auto& [j, aj] : a) at(x, i, j) += value * ai * aj;
}

}  // namespace

std::vector<std::string> truck_node_names(const Vehicle& v) {
  std::vector<std::string> names;
  for (const Element& e : dampers(v))
    if (has_node(e)) names.emplace_back(e.node);
  return names;
}

int truck_modes(const Vehicle& v) {
  return truck_free_modes + static_cast<int>(truck_node_names(v).size());
}

std::string keep_error(int keep, const Vehicle& v) {
  const int modes = truck_modes(v);
  if (keep >= 1 && keep <= modes) return {};
  return "--keep " + std::to_string(keep) + ": a truck has " + std::to_string(modes) + " modes" +
         (modes > truck_free_modes ? " (12 and one per damper node)" : "") + ": keep 1 to " +
         std::to_string(modes) + " of them";
}

namespace {

// The truck's dampers: C += c a a^T for a plain one; a Maxwell element's damper stretches by
// its node coordinate d alone and its spring by a^T u - d: C += c e_d e_d^T,
// K += k_s (a - e_d)(a - e_d)^T. The node has no mass: its equation c d' = k_s (a^T u - d)
// is first order (METHOD.md, "Singular mass").
void add_dampers(const Vehicle& v, deck::Matrix& damp, deck::Matrix& stiff) {
  int node = 8;
  for (Element e : dampers(v)) {
    if (!has_node(e)) {
      add_element(damp, e.stretch, e.value);
      continue;
    }
    ++node;
    add_element(damp, {{node, 1.0}}, e.value);
    e.stretch.emplace_back(node, -1.0);
    add_element(stiff, e.stretch, e.series);
  }
}

}  // namespace

namespace {}  // namespace

deck::Component build_truck(const Vehicle& v, double speed) {
  if (!(speed > 0) || !std::isfinite(speed)) {
    throw std::invalid_argument("build_truck: the speed must be positive and finite");
  }
  const double f = v.creep_coefficient, a = v.half_track_gauge, b = v.truck_wheelbase / 2;
  const int nodes = static_cast<int>(truck_node_names(v).size());
  const int nj = 8 + nodes;
  deck::Component c;
  c.comnam = truck_name;
  c.nj = nj;
  c.ifout = 0;
  c.ncon = 2;
  c.nrigs = 0;
  c.nfree = 6 + nodes;
  c.isymc = 1;  // neither matrix is symmetric in general (STIFF is not): punch them whole
  c.isymk = 1;
  c.amass = deck::Matrix(nj, nj);
  c.damp = deck::Matrix(nj, nj);
  c.stiff = deck::Matrix(nj, nj);
  c.phi = deck::Matrix(nj, nj);

  // Table 2 (the damper nodes have no mass)
  at(c.amass, 1, 1) = at(c.amass, 5, 5) = v.wheelset_mass;
  at(c.amass, 2, 2) = at(c.amass, 6, 6) = v.wheelset_yaw_inertia;
  at(c.amass, 3, 3) = v.truck_mass;
  at(c.amass, 4, 4) = v.truck_yaw_inertia;

  // Table 3: suspension dampers plus the creep damping of each wheelset (linear creep:
  // lateral force 2f (y'/V - psi), yaw moment 2 f a^2 psi'/V + 2 f a lambda y / r0).
  add_dampers(v, c.damp, c.stiff);
  for (int w : {1, 5}) {
    at(c.damp, w, w) += 2 * f / speed;
    at(c.damp, w + 1, w + 1) += 2 * f * a * a / speed;
  }

  // Table 4: suspension springs plus the creep stiffness (-2f, lateral row, yaw column) and
  // the gravitational / conicity term (2 f a lambda / r0, yaw row, lateral column).
  for (const Element& e : suspension(v.primary_lateral_stiffness, v.primary_yaw_stiffness,
                                     v.secondary_lateral_stiffness, v.secondary_yaw_stiffness, b))
    add_element(c.stiff, e.stretch, e.value);
  for (int w : {1, 5}) {
    at(c.stiff, w, w + 1) += -2 * f;
    at(c.stiff, w + 1, w) += 2 * f * a * v.cone_angle / v.wheel_radius;
  }

  // Table 5: ordered coordinates [u7, u8 (constraint) ; u1..u6, the nodes (free)]
  at(c.phi, 7, 1) = 1;
  at(c.phi, 8, 2) = 1;
  for (int k = 1; k <= 6; ++k) at(c.phi, k, k + 2) = 1;
  for (int k = 9; k <= nj; ++k) at(c.phi, k, k) = 1;
  c.ncorcn = {1, 2, 3, 4, 5, 6};
  for (int k = 9; k <= nj; ++k) c.ncorcn.push_back(k);
  return c;
}

deck::Component build_body(const Vehicle& v) {
  deck::Component c;
  c.comnam = body_name;
  c.nj = 2;
  c.ifout = 0;
  c.ncon = 0;
  c.nrigs = 2;
  c.nfree = 0;
  c.isymc = 1;
  c.isymk = 1;
  c.amass = deck::Matrix(2, 2);
  c.damp = deck::Matrix(2, 2);
  c.stiff = deck::Matrix(2, 2);
  c.phi = deck::Matrix(2, 2);
  at(c.amass, 1, 1) = v.body_mass;
  at(c.amass, 2, 2) = v.body_yaw_inertia;
  at(c.phi, 1, 1) = 1;
  at(c.phi, 2, 2) = 1;
  return c;
}

deck::Segment2 build_edit(int keep, int truck_mode_count) {
  if (keep < 0) keep = truck_mode_count;
  if (keep > truck_mode_count) {
    throw std::invalid_argument("build_edit: the truck has only " +
                                std::to_string(truck_mode_count) + " modes");
  }
  deck::Segment2 s;
  s.nmode2 = {keep, 0};
  std::vector<int> modes;
  for (int k = 1; k <= keep; ++k) modes.push_back(k);
  s.modes = {modes, {}};
  return s;
}

deck::Segment3 build_synthesis(const Vehicle& v) {
  const double l = v.half_truck_center_distance;
  const int t = 8 + static_cast<int>(truck_node_names(v).size());  // NJ of a truck
  deck::Segment3 s;
  s.ifout = 0;
  s.ncomp = 3;
  s.nrowg = 4;
  s.prenam = {truck_name, body_name, truck_name};
  // Columns: front truck 1..t, body t+1 (lateral) and t+2 (yaw), rear truck t+3..2t+2.
  // The front truck sits at +L: its body coordinates are yB + L psiB and psiB; the rear one
  // at -L: yB - L psiB and psiB.
  const int body = t, rear = t + 2;
  s.g = deck::Matrix(4, 2 * t + 2);
  at(s.g, 1, 7) = 1;
  at(s.g, 1, body + 1) = -1;
  at(s.g, 1, body + 2) = -l;
  at(s.g, 2, 8) = 1;
  at(s.g, 2, body + 2) = -1;
  at(s.g, 3, body + 1) = -1;
  at(s.g, 3, body + 2) = l;
  at(s.g, 3, rear + 7) = 1;
  at(s.g, 4, body + 2) = -1;
  at(s.g, 4, rear + 8) = 1;
  // Vector A (ordered coordinates instance by instance: truck [u7 u8 u1..u6 nodes], body
  // [yB psiB], truck) to vector B: the four truck constraint coordinates first, then the body,
  // the front truck's free coordinates, the rear truck's. For the 1974 truck (t = 8) that is
  // Table 7's 1, 2, 7, 8, 9, 10, 11, 12, 5, 6, 3, 4, 13 .. 18.
  const int n = 2 * t + 2;
  s.iarang.assign(static_cast<std::size_t>(n), 0);
  for (int a = 1; a <= n; ++a) {
    int to = 0;
    if (a <= 2) {
      to = a;  // front truck's constraint coordinates
    } else if (a <= t) {
      to = a + 4;  // front truck's free coordinates
    } else if (a <= t + 2) {
      to = a - t + 4;  // the body
    } else if (a <= rear + 2) {
      to = a - rear + 2;  // rear truck's constraint coordinates
    } else {
      to = a - rear + t + 2;  // rear truck's free coordinates
    }
    s.iarang[static_cast<std::size_t>(a - 1)] = to;
  }
  return s;
}

namespace {

template <class Body>
deck::Step make_step(Body body, const std::string& source) {
  deck::Step st;
  st.body = std::move(body);
  st.where = deck::SourceRef{source, 0, 0, {}};
  return st;
}

}  // namespace

deck::Run build_run(const Vehicle& v, double speed, int keep, const std::string& source) {
  deck::Run run;
  run.source_file = source;
  // The job card the report recommends (card 3): 250000 octal words, 300 octal seconds, P2.
  deck::JobCard job;
  job.name = "JOB";
  job.cm_words = 0250000;
  job.time_limit_seconds = 0300;
  job.priority = 2;
  job.card = 1;
  run.job.job = job;
  run.job.control_cards = {{1, "JOB,CM250000,T300,P2."}};
  run.job.had_separators = true;
  run.job.had_end_of_information = true;

  // Upper case: the 1974 card punch had no lower case (and the reader folds it with a warning).
  std::string name = v.name;
  for (char& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  char title[128];
  std::snprintf(title, sizeof title, "%s AT V = %.2f FT/S", name.c_str(), speed);
  run.title = title;
  if (run.title.size() > 79) run.title.resize(79);  // the title card holds columns 2-80

  deck::Segment1 truck{0, build_truck(v, speed)};
  deck::Segment1 body{1, build_body(v)};
  run.steps.push_back(make_step(truck, source));
  run.steps.push_back(make_step(body, source));
  run.steps.push_back(make_step(build_edit(keep, truck_modes(v)), source));
  run.steps.push_back(make_step(build_synthesis(v), source));
  run.steps.push_back(make_step(deck::Stop{}, source));
  return run;
}

}  // namespace dynalist::hunt
