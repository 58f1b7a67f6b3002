#pragma once
// The register drivers of the three cards on one PortBus (sim or port).
#include <fmt/format.h>

#include <memory>

#include "cab/cab_cards.h"
#include "cab/pcl812_ad_card.h"
#include "cab/register_da_card.h"

namespace pheagle::cab {

class RegisterCabCards : public CabCards {
 public:
  RegisterCabCards(const CabDefinition& cab, std::unique_ptr<PortBus> bus, std::string what)
      : bus_(std::move(bus)),
        ad_(*bus_, cab.ad.base, cab.ad.span, cab.max_polls),
        da16_(*bus_, cab.da[0].base, cab.da[0].span, cab.da[0].channels),
        da12_(*bus_, cab.da[1].base, cab.da[1].span, cab.da[1].channels),
        what_(std::move(what)) {
    ad_.initialize();
  }
  AdConverter& ad() override { return ad_; }
  DaConverter& da(int card) override { return card == 0 ? static_cast<DaConverter&>(da16_) : da12_; }
  std::string description() const override { return what_; }

 protected:
  PortBus& bus() { return *bus_; }

 private:
  std::unique_ptr<PortBus> bus_;
  Pcl812AdCard ad_;
  RegisterDaCard da16_;
  RegisterDaCard da12_;
  std::string what_;
};

}  // namespace pheagle::cab
