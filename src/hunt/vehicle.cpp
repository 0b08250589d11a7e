// The builder: Table 1 symbols -> Tables 2-7. Every formula is in docs/hunting.md.
#include "hunt/vehicle.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <tuple>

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

// The suspension between the two wheelsets (coordinates 1,2 and 5,6) and the truck frame
// (3 lateral, 4 yaw), and between the truck and the body (7 lateral at the truck, 8 yaw),
// for one kind of element: lateral springs (or dampers) `lat` at each wheelset, a yaw
// element `yaw` at each wheelset, secondary lateral `sec_lat` and yaw `sec_yaw`.
// The front wheelset sits at +b from the truck centre, the rear one at -b, so the primary
// lateral element stretches by y1 - yT - b psiT (front) and y2 - yT + b psiT (rear).
void add_suspension(deck::Matrix& m, double lat, double yaw, double sec_lat, double sec_yaw,
                    double b) {
  // front wheelset (1 lateral, 2 yaw) and rear wheelset (5, 6); `sign` is +1 front, -1 rear
  for (auto [yw, pw, sign] : {std::tuple{1, 2, 1.0}, std::tuple{5, 6, -1.0}}) {
    at(m, yw, yw) += lat;
    at(m, yw, 3) -= lat;
    at(m, 3, yw) -= lat;
    at(m, yw, 4) -= sign * lat * b;
    at(m, 4, yw) -= sign * lat * b;
    at(m, pw, pw) += yaw;
    at(m, pw, 4) -= yaw;
    at(m, 4, pw) -= yaw;
  }
  at(m, 3, 3) += 2 * lat + sec_lat;
  at(m, 4, 4) += 2 * yaw + 2 * lat * b * b + sec_yaw;
  at(m, 3, 7) -= sec_lat;
  at(m, 7, 3) -= sec_lat;
  at(m, 7, 7) += sec_lat;
  at(m, 4, 8) -= sec_yaw;
  at(m, 8, 4) -= sec_yaw;
  at(m, 8, 8) += sec_yaw;
}

}  // namespace

deck::Component build_truck(const Vehicle& v, double speed) {
  if (!(speed > 0) || !std::isfinite(speed)) {
    throw std::invalid_argument("build_truck: the speed must be positive and finite");
  }
  const double f = v.creep_coefficient, a = v.half_track_gauge, b = v.truck_wheelbase / 2;
  deck::Component c;
  c.comnam = truck_name;
  c.nj = 8;
  c.ifout = 0;
  c.ncon = 2;
  c.nrigs = 0;
  c.nfree = 6;
  c.isymc = 1;  // neither matrix is symmetric in general (STIFF is not): punch them whole
  c.isymk = 1;
  c.amass = deck::Matrix(8, 8);
  c.damp = deck::Matrix(8, 8);
  c.stiff = deck::Matrix(8, 8);
  c.phi = deck::Matrix(8, 8);

  // Table 2
  at(c.amass, 1, 1) = at(c.amass, 5, 5) = v.wheelset_mass;
  at(c.amass, 2, 2) = at(c.amass, 6, 6) = v.wheelset_yaw_inertia;
  at(c.amass, 3, 3) = v.truck_mass;
  at(c.amass, 4, 4) = v.truck_yaw_inertia;

  // Table 3: suspension dampers plus the creep damping of each wheelset (linear creep:
  // lateral force 2f (y'/V - psi), yaw moment 2 f a^2 psi'/V + 2 f a lambda y / r0).
  add_suspension(c.damp, v.primary_lateral_damping, v.primary_yaw_damping,
                 v.secondary_lateral_damping, v.secondary_yaw_damping, b);
  for (int w : {1, 5}) {
    at(c.damp, w, w) += 2 * f / speed;
    at(c.damp, w + 1, w + 1) += 2 * f * a * a / speed;
  }

  // Table 4: suspension springs plus the creep stiffness (-2f, lateral row, yaw column) and
  // the gravitational / conicity term (2 f a lambda / r0, yaw row, lateral column).
  add_suspension(c.stiff, v.primary_lateral_stiffness, v.primary_yaw_stiffness,
                 v.secondary_lateral_stiffness, v.secondary_yaw_stiffness, b);
  for (int w : {1, 5}) {
    at(c.stiff, w, w + 1) += -2 * f;
    at(c.stiff, w + 1, w) += 2 * f * a * v.cone_angle / v.wheel_radius;
  }

  // Table 5: ordered coordinates [u7, u8 (constraint) ; u1..u6 (free)]
  at(c.phi, 7, 1) = 1;
  at(c.phi, 8, 2) = 1;
  for (int k = 1; k <= 6; ++k) at(c.phi, k, k + 2) = 1;
  c.ncorcn = {1, 2, 3, 4, 5, 6};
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

deck::Segment2 build_edit(int keep) {
  if (keep < 0) keep = truck_free_modes;
  if (keep > truck_free_modes) {
    throw std::invalid_argument("build_edit: a truck has only 12 modes");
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
  deck::Segment3 s;
  s.ifout = 0;
  s.ncomp = 3;
  s.nrowg = 4;
  s.prenam = {truck_name, body_name, truck_name};
  // Columns: front truck 1-8, body 9 (lateral) and 10 (yaw), rear truck 11-18.
  // The front truck sits at +L: its body coordinates are yB + L psiB and psiB; the rear one
  // at -L: yB - L psiB and psiB.
  s.g = deck::Matrix(4, 18);
  at(s.g, 1, 7) = 1;
  at(s.g, 1, 9) = -1;
  at(s.g, 1, 10) = -l;
  at(s.g, 2, 8) = 1;
  at(s.g, 2, 10) = -1;
  at(s.g, 3, 9) = -1;
  at(s.g, 3, 10) = l;
  at(s.g, 3, 17) = 1;
  at(s.g, 4, 10) = -1;
  at(s.g, 4, 18) = 1;
  // Vector A (ordered coordinates instance by instance: truck [u7 u8 u1..u6], body
  // [yB psiB], truck) to vector B (the four truck constraint coordinates first).
  s.iarang = {1, 2, 7, 8, 9, 10, 11, 12, 5, 6, 3, 4, 13, 14, 15, 16, 17, 18};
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
  run.steps.push_back(make_step(build_edit(keep), source));
  run.steps.push_back(make_step(build_synthesis(v), source));
  run.steps.push_back(make_step(deck::Stop{}, source));
  return run;
}

}  // namespace dynalist::hunt
