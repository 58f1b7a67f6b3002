#include "app/trim_scenario.h"

#include <cmath>

#include <fmt/format.h>

#include "fdm/atmosphere_block.h"
#include "fdm/atmosphere_us76.h"
#include "fdm/sixdof_block.h"

namespace pheagle {

namespace {
std::string num(double v) { return fmt::format("{:.17g}", v); }
}  // namespace

TrimRequest read_trim_request(const Config& t, const SixDofModel& model, double default_alt_ft,
                              const Us76Atmosphere& atmosphere,
                              double air_alt_offset_ft) {
  TrimRequest rq;
  rq.where = t.place();
  if (t.has("vt_fps") && t.has("speed"))
    t.fail("speed", "either vt_fps or speed (the same thing)", "both");
  rq.vt_fps = t.has("speed") ? t.number("speed", "ft/s") : t.number("vt_fps", model.sad.u1_fps, "ft/s");
  if (!(rq.vt_fps > 0)) t.fail(t.has("speed") ? "speed" : "vt_fps", "a true airspeed > 0", t.describe(t.has("speed") ? "speed" : "vt_fps"));
  rq.alt_ft = t.number("alt_ft", default_alt_ft, "ft");
  if (!(rq.alt_ft >= -16404 && rq.alt_ft <= 282152))
    t.fail("alt_ft", "an altitude from -16404 ft to 282152 ft (-5 to 86 km, the atmosphere's range)",
           t.describe("alt_ft"));
  rq.gamma_rad = t.number("gamma", 0.0, "rad");
  if (!(std::abs(rq.gamma_rad) < 1.5707963267948966))
    t.fail("gamma", "a flight path angle between -90 and 90 deg", t.describe("gamma"));
  if (t.has("bank") && t.has("turn_rate"))
    t.fail("turn_rate", "either bank or turn_rate for a steady turn", "both");
  if (t.has("bank")) rq.bank_rad = t.number("bank", "rad");
  if (t.has("turn_rate")) rq.turn_rate_radps = t.number("turn_rate", "rad/s");
  rq.density_slugft3 = density_at_slugft3(atmosphere, rq.alt_ft - air_alt_offset_ft);
  return rq;
}

TrimOptions read_trim_options(const Config& t) {
  TrimOptions o;
  TrimLimits& l = o.limits;
  auto angle = [&](const char* key, double& v, double max) {
    v = t.number(key, v, "rad");
    if (!(v > 0 && v <= max))
      t.fail(key, fmt::format("an angle above 0 and at most {:g} deg", max * 57.29577951308232), t.describe(key));
  };
  angle("alpha_max", l.alpha_max_rad, 1.5);
  angle("elevator_max", l.elevator_max_rad, 1.5);
  angle("aileron_max", l.aileron_max_rad, 1.5);
  angle("rudder_max", l.rudder_max_rad, 1.5);
  l.throttle_min = t.number("throttle_min", l.throttle_min, "1");
  l.throttle_max = t.number("throttle_max", l.throttle_max, "1");
  if (!(l.throttle_max > l.throttle_min))
    t.fail("throttle_max", fmt::format("more than throttle_min ({:g})", l.throttle_min), t.describe("throttle_max"));
  return o;
}

TrimResult trim_scenario_aircraft(const Config& trim, const Config& aircraft_params,
                                  const Config& atmosphere_params, const BlockRegistry& registry,
                                  const LoadContext& load) {
  const BlockType* sixdof = registry.find("sixdof");
  const BlockType* atmosphere = registry.find("atmosphere");
  PHEAGLE_ASSERT(sixdof && atmosphere);
  // Throw-away instances from copies: the very models the scenario will fly.
  const auto aircraft = sixdof->make("aircraft", aircraft_params.detached_copy(), load);
  const auto air = atmosphere->make("atmosphere", atmosphere_params.detached_copy(), load);
  const auto* a = dynamic_cast<const SixDofBlock*>(aircraft.get());
  const auto* m = dynamic_cast<const AtmosphereBlock*>(air.get());
  PHEAGLE_ASSERT(a && m);
  const TrimRequest rq =
      read_trim_request(trim, a->model(), a->initial_condition().alt_ft, m->model(), m->alt_offset_ft());
  const TrimOptions opt = read_trim_options(trim);
  trim.check_all_used();
  return trim_sixdof(a->model(), rq, opt);
}

void check_initial_with_trim(const Config& initial, const Config& trim) {
  for (const auto& k : initial.keys()) {
    if (k == "north_ft" || k == "east_ft" || k == "psi") continue;
    // The altitude may be the scenario's: the trim is flown there (a class's
    // 4000 ft), unless [trim] names its own.
    if (k == "alt_ft" && !trim.has("alt_ft")) continue;
    initial.fail(k, "only north_ft, east_ft, psi (or alt_ft, when [trim] has none) in [initial] when [trim] (at " +
                        trim.place().str() + ") sets the flight condition",
                 "'" + k + "'");
  }
}

void apply_trim_state(Config& p, const TrimResult& t, const Config& trim) {
  // A trimmed value the 6-DOF refuses names the [trim] table that made it.
  const std::string origin = trim.place().str() + " ([trim])";
  p.set_from_text("alt_ft", num(-t.state[rb::kDown]), origin);
  p.set_from_text("u_fps", num(t.state[rb::kU]), origin);
  p.set_from_text("v_fps", num(t.state[rb::kV]), origin);
  p.set_from_text("w_fps", num(t.state[rb::kW]), origin);
  p.set_from_text("phi", num(t.phi_rad), origin);
  p.set_from_text("theta", num(t.theta_rad), origin);
  p.set_from_text("p", num(t.state[rb::kP]), origin);
  p.set_from_text("q", num(t.state[rb::kQ]), origin);
  p.set_from_text("r", num(t.state[rb::kR]), origin);
}

double trim_control_value(const TrimResult& t, const std::string& control) {
  if (control == "elevator") return t.inputs.elevator_rad;
  if (control == "aileron") return t.inputs.aileron_rad;
  if (control == "rudder") return t.inputs.rudder_rad;
  if (control == "throttle") return t.inputs.throttle;
  PHEAGLE_ASSERT(false && "unknown control");
  return 0;
}

Config input_table_with_trim(const Config& input, double trim_value, const std::string& unit) {
  Config t = input.detached_copy();
  const std::string type = input.has("type") && input.is_string("type") ? input.string("type") : "";
  const std::string origin = input.place().str() + " + trim";
  if (type == "csv" || type == "csv_replay" || type.empty()) return t;  // as recorded / reported by the source
  if (type == "constant") {
    t.set_from_text("value", num(input.number("value", 0.0, unit) + trim_value), origin);
  } else if (type == "sum") {
    std::string label = "trim";
    while (input.table("shapes").has(label)) label += "_";
    t.set_from_text("shapes." + label + ".shape", "\"constant\"", origin);
    t.set_from_text("shapes." + label + ".value", num(trim_value), origin);
  } else {
    t.set_from_text("offset", num(input.number("offset", 0.0, unit) + trim_value), origin);
  }
  return t;
}

}  // namespace pheagle
