#include "analysis/analysis_json.h"

#include <cmath>

namespace pheagle::analysis {
namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json nums(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

}  // namespace

void to_json(nlohmann::json& j, const Mode& m) {
  nlohmann::json roots = nlohmann::json::array();
  for (const auto& r : m.roots) roots.push_back({{"re", r.real()}, {"im", r.imag()}});
  j = {{"kind", to_string(m.kind)},      {"roots", roots},
       {"oscillatory", m.oscillatory},   {"wn_radps", num(m.wn_radps)},
       {"zeta", num(m.zeta)},            {"wd_radps", num(m.wd_radps)},
       {"tau_s", num(m.tau_s)},          {"period_s", num(m.period_s)},
       {"t_half_s", num(m.t_half_s)},    {"t_double_s", num(m.t_double_s)},
       {"stable", m.stable}};
}

void to_json(nlohmann::json& j, const ModeSet& s) {
  j = nlohmann::json::array();
  for (const auto& m : s.modes) j.push_back(m);
}

void to_json(nlohmann::json& j, const FullModes& f) {
  j = {{"longitudinal", f.longitudinal}, {"lateral", f.lateral}};
}

void to_json(nlohmann::json& j, const Rating& r) {
  j = {{"criterion", r.criterion}, {"value", num(r.value)}, {"units", r.units},
       {"level", r.level},         {"level1_bound", r.level1_bound}};
}

void to_json(nlohmann::json& j, const HandlingQualities& hq) {
  j = {{"standard", "MIL-F-8785C"},
       {"aircraft_class", to_string(hq.aircraft_class)},
       {"flight_phase", to_string(hq.phase)},
       {"worst_level", hq.worst_level},
       {"ratings", hq.ratings}};
}

void to_json(nlohmann::json& j, const FrequencyResponse& r) {
  std::vector<double> re, im;
  for (const auto& h : r.h) {
    re.push_back(h.real());
    im.push_back(h.imag());
  }
  j = {{"freq_radps", nums(r.freq_radps)}, {"mag_db", nums(r.mag_db)},
       {"phase_deg", nums(r.phase_deg)},   {"coherence", nums(r.coherence)},
       {"h_re", nums(re)},                 {"h_im", nums(im)},
       {"random_error", nums(r.random_error)}};
}

void to_json(nlohmann::json& j, const LowOrderTf& m) {
  j = {{"kind", to_string(m.kind)}, {"gain", num(m.gain)}, {"delay_s", num(m.delay_s)},
       {"numerator", nums(m.numerator())}, {"denominator", nums(m.denominator())}};
  if (m.kind == TfModelKind::FirstOrder) j["t_s"] = num(m.t_s);
  if (m.kind == TfModelKind::SecondOrder || m.kind == TfModelKind::SecondOrderZero) {
    j["wn_radps"] = num(m.wn_radps);
    j["zeta"] = num(m.zeta);
  }
  if (m.kind == TfModelKind::SecondOrderZero) j["t_theta2_s"] = num(m.t_theta2_s);
}

void to_json(nlohmann::json& j, const FitResult& f) {
  j = {{"model", f.model},
       {"cost", num(f.cost)},
       {"points", f.points},
       {"band_lo_radps", num(f.band_lo_radps)},
       {"band_hi_radps", num(f.band_hi_radps)},
       {"iterations", f.iterations}};
}

void to_json(nlohmann::json& j, const SweepDefinition& s) {
  j = {{"w0_radps", s.w0_radps},
       {"w1_radps", s.w1_radps},
       {"duration_s", s.duration_s},
       {"dt_s", s.dt_s},
       {"amplitude", s.amplitude},
       {"lead_in_s", s.lead_in_s},
       {"lead_out_s", s.lead_out_s},
       {"shape", s.shape == SweepShape::Linear ? "linear" : "log"}};
}

}  // namespace pheagle::analysis
