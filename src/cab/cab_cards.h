#pragma once
// The three cards of a cab behind one backend:
//   sim    - SimCabCards, the register-level model, in-process (the default);
//   port   - real x86 ports (ioperm), for the original ISA cards;
//   comedi - any card libcomedi drives (device, subdevice, range in the cab file).
// sim and port share the register drivers (Pcl812AdCard, RegisterDaCard).
// Opening a backend that cannot work here throws std::runtime_error with
// what to do about it; nothing fails later inside the step.
#include <memory>
#include <string>
#include <vector>

#include "cab/cab_definition.h"
#include "cab/converters.h"

namespace pheagle::cab {

class SimCabCards;

class CabCards {
 public:
  virtual ~CabCards() = default;
  virtual AdConverter& ad() = 0;
  virtual DaConverter& da(int card) = 0;
  // The simulated cards, for tests and windows; null for real hardware.
  virtual SimCabCards* sim() { return nullptr; }
  virtual std::string description() const = 0;
};

const std::vector<std::string>& cab_backends();  // sim, port, comedi

std::unique_ptr<CabCards> open_cab_cards(const CabDefinition& cab, const std::string& backend);

// Each backend's own opener (cab_cards.cpp, port_io_bus.cpp, comedi_cards.cpp).
std::unique_ptr<CabCards> open_sim_cards(const CabDefinition& cab);
std::unique_ptr<CabCards> open_port_cards(const CabDefinition& cab);
std::unique_ptr<CabCards> open_comedi_cards(const CabDefinition& cab);

}  // namespace pheagle::cab
