#include "cab/cab_cards.h"

#include <stdexcept>

#include "cab/register_cab_cards.h"
#include "cab/sim_cab_cards.h"

namespace pheagle::cab {

namespace {

SimCardLayout layout_of(const CabDefinition& cab) {
  SimCardLayout l;
  l.ad_base = cab.ad.base;
  l.ad_span = cab.ad.span;
  for (std::size_t i = 0; i < l.da.size(); ++i) l.da[i] = {cab.da[i].base, cab.da[i].span, cab.da[i].channels};
  return l;
}

class SimRegisterCards final : public RegisterCabCards {
 public:
  explicit SimRegisterCards(const CabDefinition& cab)
      : RegisterCabCards(cab, std::make_unique<SimCabCards>(layout_of(cab)),
                         fmt::format("simulated cards: A/D at 0x{:x}, D/A at 0x{:x} and 0x{:x}",
                                     cab.ad.base, cab.da[0].base, cab.da[1].base)) {}
  SimCabCards* sim() override { return static_cast<SimCabCards*>(&bus()); }
};

}  // namespace

const std::vector<std::string>& cab_backends() {
  static const std::vector<std::string> names{"sim", "port", "comedi"};
  return names;
}

std::unique_ptr<CabCards> open_sim_cards(const CabDefinition& cab) {
  return std::make_unique<SimRegisterCards>(cab);
}

std::unique_ptr<CabCards> open_cab_cards(const CabDefinition& cab, const std::string& backend) {
  if (backend == "sim") return open_sim_cards(cab);
  if (backend == "port") return open_port_cards(cab);
  if (backend == "comedi") return open_comedi_cards(cab);
  throw std::runtime_error("unknown cab backend '" + backend + "': expected sim, port or comedi");
}

}  // namespace pheagle::cab
