// The 14-degree-of-freedom TVS car of the report (Table 1) and the builder that turns its
// physical parameters and a speed into DYNALIST's input (Tables 2-7): two identical trucks
// (component 1.00, 8 coordinates, 2 of them constraint coordinates to the body) and the
// body (component 2.00, 2 rigid-body coordinates), coupled through G.
//
// The formulas are documented in docs/hunting.md. The report's tables print values rounded
// to three digits (1.33E4 for 2f/V); the builder uses the exact formulas.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "deck/model.hpp"

namespace dynalist::hunt {

// Table 1, in the report's units (slug, ft, lb, s, rad). Symbols as in docs/hunting.md.
struct Vehicle {
  std::string name;
  double wheelset_mass = 0;                // m_W, slug
  double wheelset_yaw_inertia = 0;         // I_W, slug ft^2
  double truck_mass = 0;                   // m_T, slug
  double truck_yaw_inertia = 0;            // I_T, slug ft^2
  double body_mass = 0;                    // m_B, slug
  double body_yaw_inertia = 0;             // I_B, slug ft^2
  double primary_lateral_damping = 0;      // C1, lb s/ft
  double primary_lateral_stiffness = 0;    // K1, lb/ft
  double primary_yaw_damping = 0;          // C2, ft lb s/rad
  double primary_yaw_stiffness = 0;        // K2, ft lb/rad
  double secondary_lateral_damping = 0;    // C3, lb s/ft
  double secondary_lateral_stiffness = 0;  // K3, lb/ft
  double secondary_yaw_damping = 0;        // C4, ft lb s/rad
  double secondary_yaw_stiffness = 0;      // K4, ft lb/rad
  double half_truck_center_distance = 0;   // L, ft
  double half_track_gauge = 0;             // a, ft
  double truck_wheelbase = 0;              // 2b, ft
  double cone_angle = 0;                   // lambda, rad
  double wheel_radius = 0;                 // r0, ft
  double creep_coefficient = 0;            // f, lb
  // Optional (beyond Table 1): the stiffness in series with each kind of damper, its bushing.
  // 0 (the default) is the 1974 model, a rigid connection. A positive one with a damper makes
  // that damper a Maxwell element: the damper and the spring meet at a massless node, one
  // more (free) coordinate of the truck per damper.
  double primary_lateral_series_stiffness = 0;    // lb/ft, with C1
  double primary_yaw_series_stiffness = 0;        // ft lb/rad, with C2
  double secondary_lateral_series_stiffness = 0;  // lb/ft, with C3
  double secondary_yaw_series_stiffness = 0;      // ft lb/rad, with C4
};

// Table 1 exactly as printed (the 450 ft/s of its last line is a speed, not a vehicle
// parameter).
Vehicle tvs14_vehicle();

// Truck coordinates 1..8 (Tables 2-5) and body coordinates 1..2 (Table 6).
inline constexpr std::array<std::string_view, 8> truck_coordinate_names = {
    "front wheelset lateral",
    "front wheelset yaw",
    "truck lateral",
    "truck yaw",
    "rear wheelset lateral",
    "rear wheelset yaw",
    "body lateral at this truck (constraint)",
    "body yaw (constraint)"};
inline constexpr std::array<std::string_view, 2> body_coordinate_names = {"body lateral",
                                                                          "body yaw"};
inline constexpr double truck_name = 1.0;    // COMNAM of the truck
inline constexpr double body_name = 2.0;     // COMNAM of the body
inline constexpr int truck_free_modes = 12;  // every mode segment 1 finds for a 1974 truck

// The massless damper nodes of the truck's Maxwell elements, coordinates 9, 10, ... in the
// order front wheelset, rear wheelset (primary lateral, then primary yaw), secondary lateral,
// secondary yaw; their names for labels and listings.
std::vector<std::string> truck_node_names(const Vehicle& v);
// The modes segment 1 finds for the truck: 12, plus one per damper node (its velocity is not
// a state, its first-order equation gives one root).
int truck_modes(const Vehicle& v);
// The --keep rule of `hunt` and `deck` alike: 1 to truck_modes(v). Empty when `keep` obeys it,
// else the error's text.
std::string keep_error(int keep, const Vehicle& v);

// Tables 2-5: the truck at speed V (ft/s, > 0). Speed enters only through the creep damping.
// With series stiffnesses the truck has a massless node per Maxwell damper (coordinates 9..).
deck::Component build_truck(const Vehicle& v, double speed);
// Table 6: the body, two rigid-body coordinates.
deck::Component build_body(const Vehicle& v);
// Segment 2: keep the `keep` lowest-modulus truck modes (keep < 0: all of the truck's
// truck_mode_count modes); the body has none.
deck::Segment2 build_edit(int keep, int truck_mode_count = truck_free_modes);
// Table 7: front truck, body, rear truck coupled through G (4 x 18, wider with damper nodes)
// with IARANG.
deck::Segment3 build_synthesis(const Vehicle& v);

// The whole job as a 1974 engineer would have punched it for one speed: segment 1 for the
// truck and the body, segment 2, segment 3, stop. `source` names the vehicle file.
deck::Run build_run(const Vehicle& v, double speed, int keep, const std::string& source);

}  // namespace dynalist::hunt
