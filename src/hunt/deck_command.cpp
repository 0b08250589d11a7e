// `dynalist deck VEHICLE.json --speed V -o DECK`: the card deck a 1974 engineer would have
// punched for the vehicle at one speed (built by build_run, punched by json::run_to_deck).
#include <cmath>
#include <ostream>

#include "diag/diagnostic.hpp"
#include "diag/exit_status.hpp"
#include "hunt/hunt.hpp"
#include "hunt/vehicle_file.hpp"
#include "io/checked_file.hpp"
#include "json/model_json.hpp"

namespace dynalist::hunt {

int run_deck_from_vehicle(const DeckFromVehicleOptions& o, std::ostream& err) {
  diag::Sink sink;
  try {
    const diag::SourceRef cli{"dynalist deck", 0, 0, {}};
    if (!(o.speed > 0) || !std::isfinite(o.speed)) {
      sink.error(cli, "--speed must be a positive speed in ft/s (the creep damping is 2f/V)");
    }
    const Vehicle v = read_vehicle_file(o.vehicle_path, sink);
    if (const std::string e = keep_error(o.keep, v); !sink.has_errors() && !e.empty())
      sink.error(cli, e);
    sink.throw_if_errors();
    io::write_file(o.out, json::run_to_deck(build_run(v, o.speed, o.keep, o.vehicle_path)));
    diag::print(err, sink.all());
    return diag::exit_ok;
  } catch (const diag::InputError&) {
    diag::print(err, sink.all());
    return diag::exit_input;
  } catch (const io::FileError& e) {
    sink.error({e.path().string(), 0, 0, {}}, "cannot write the deck: " + e.message());
    diag::print(err, sink.all());
    return diag::exit_input;
  } catch (const std::exception& e) {
    diag::print(err, sink.all());
    err << "dynalist deck: internal error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace dynalist::hunt
