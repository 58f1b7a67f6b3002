#include "cab/comedi_cards.h"

#include <comedilib.h>
#include <fmt/format.h>

#include <array>
#include <filesystem>
#include <stdexcept>

#include "cab/cab_cards.h"

namespace pheagle::cab {

namespace {

std::string comedi_error() { return comedi_strerror(comedi_errno()); }

int aref_of(const std::string& reference) {
  if (reference == "common") return AREF_COMMON;
  if (reference == "differential") return AREF_DIFF;
  return AREF_GROUND;
}

// Opens the device and closes it on every exit path.
class ComediDevice {
 public:
  explicit ComediDevice(const std::string& path) : dev_(comedi_open(path.c_str())) {
    if (!dev_)
      throw std::runtime_error(fmt::format(
          "the comedi backend cannot open {}: {} (no comedi device: load the card's kernel driver, "
          "e.g. `modprobe pcl812` and `comedi_config /dev/comedi0 pcl812 0x220`, or set [comedi] "
          "device in the cab file; use --backend sim to run without the cards)",
          path, comedi_error()));
    comedi_set_global_oor_behavior(COMEDI_OOR_NUMBER);
  }
  ~ComediDevice() { comedi_close(dev_); }
  ComediDevice(const ComediDevice&) = delete;
  ComediDevice& operator=(const ComediDevice&) = delete;
  comedi_t* get() const { return dev_; }

 private:
  comedi_t* dev_;
};

int subdevice_of(comedi_t* dev, std::optional<int> configured, int type, const char* what,
                 const std::string& path) {
  const int s = configured ? *configured : comedi_find_subdevice_by_type(dev, type, 0);
  if (s < 0) throw std::runtime_error(fmt::format("{} has no {} subdevice", path, what));
  return s;
}

// One polynomial per channel, found at open so the step only evaluates it.
comedi_polynomial_t converter_of(comedi_t* dev, unsigned subdevice, unsigned channel, unsigned range,
                                 comedi_conversion_direction direction) {
  comedi_polynomial_t p{};
  const int flags = comedi_get_subdevice_flags(dev, subdevice);
  if (flags >= 0 && (flags & SDF_SOFT_CALIBRATED)) {
    char* path = comedi_get_default_calibration_path(dev);
    comedi_calibration_t* cal = path ? comedi_parse_calibration_file(path) : nullptr;
    const std::string file = path ? path : "";
    free(path);
    if (!cal)
      throw std::runtime_error(fmt::format(
          "subdevice {} is software-calibrated but {} cannot be read: run comedi_soft_calibrate once",
          subdevice, file));
    const int ok = comedi_get_softcal_converter(subdevice, channel, range, direction, cal, &p);
    comedi_cleanup_calibration(cal);
    if (ok < 0) throw std::runtime_error(fmt::format("no software calibration for subdevice {} channel {}", subdevice, channel));
    return p;
  }
  if (comedi_get_hardcal_converter(dev, subdevice, channel, range, direction, &p) < 0)
    throw std::runtime_error(fmt::format("comedi has no converter for subdevice {} channel {} range {}: {}",
                                         subdevice, channel, range, comedi_error()));
  return p;
}

class ComediAd final : public AdConverter {
 public:
  ComediAd(comedi_t* dev, int subdevice, int channels, const ComediConfig& c)
      : dev_(dev), sub_(static_cast<unsigned>(subdevice)), channels_(channels),
        range_(static_cast<unsigned>(c.range)), aref_(static_cast<unsigned>(aref_of(c.reference))) {
    for (int ch = 0; ch < channels_; ++ch)
      poly_[static_cast<std::size_t>(ch)] = converter_of(dev, sub_, static_cast<unsigned>(ch), range_, COMEDI_TO_PHYSICAL);
  }
  int channel_count() const override { return channels_; }
  AdSample read(int channel) override {
    AdSample& last = last_[static_cast<std::size_t>(channel)];
    lsampl_t data = 0;
    if (comedi_data_read(dev_, sub_, static_cast<unsigned>(channel), range_, aref_, &data) < 0) {
      ++faults_;
      last.fresh = false;
      return last;
    }
    last = {data, comedi_to_physical(data, &poly_[static_cast<std::size_t>(channel)]), true};
    return last;
  }
  std::uint64_t fault_count() const override { return faults_; }

 private:
  comedi_t* dev_;
  unsigned sub_;
  int channels_;
  unsigned range_, aref_;
  std::array<comedi_polynomial_t, max_ad_channels> poly_{};
  std::array<AdSample, max_ad_channels> last_{};
  std::uint64_t faults_ = 0;
};

class ComediDa final : public DaConverter {
 public:
  ComediDa(comedi_t* dev, int subdevice, int first, int channels, const ComediConfig& c)
      : dev_(dev), sub_(static_cast<unsigned>(subdevice)), first_(first), channels_(channels),
        range_(static_cast<unsigned>(c.range)), aref_(static_cast<unsigned>(aref_of(c.reference))),
        maxdata_(comedi_get_maxdata(dev, sub_, 0)) {
    for (int ch = 0; ch < channels_; ++ch)
      poly_[static_cast<std::size_t>(ch)] =
          converter_of(dev, sub_, static_cast<unsigned>(first_ + ch), range_, COMEDI_FROM_PHYSICAL);
  }
  int channel_count() const override { return channels_; }
  std::uint32_t write(int channel, double volts_V) override {
    lsampl_t code = comedi_from_physical(volts_V, &poly_[static_cast<std::size_t>(channel)]);
    if (code > maxdata_) code = maxdata_;
    comedi_data_write(dev_, sub_, static_cast<unsigned>(first_ + channel), range_, aref_, code);
    return code;
  }

 private:
  comedi_t* dev_;
  unsigned sub_;
  int first_, channels_;
  unsigned range_, aref_;
  lsampl_t maxdata_;
  std::array<comedi_polynomial_t, 16> poly_{};
};

// The cab's two D/A "cards" are the first and second 16 channels of the
// analog-output subdevice (one comedi device may hold all of them).
class ComediCabCards final : public CabCards {
 public:
  explicit ComediCabCards(const CabDefinition& cab) : device_(cab.comedi.device) {
    const ComediConfig& c = cab.comedi;
    comedi_t* dev = device_.get();
    const int ad_sub = subdevice_of(dev, c.ad_subdevice, COMEDI_SUBD_AI, "analog-input", c.device);
    const int da_sub = subdevice_of(dev, c.da_subdevice, COMEDI_SUBD_AO, "analog-output", c.device);
    const int ad_n = std::min(comedi_get_n_channels(dev, static_cast<unsigned>(ad_sub)), cab.ad.channels);
    const int da_n = comedi_get_n_channels(dev, static_cast<unsigned>(da_sub));
    ad_ = std::make_unique<ComediAd>(dev, ad_sub, ad_n, c);
    const int first_n = std::min(da_n, cab.da[0].channels);
    da_[0] = std::make_unique<ComediDa>(dev, da_sub, 0, first_n, c);
    da_[1] = std::make_unique<ComediDa>(dev, da_sub, first_n, std::min(da_n - first_n, cab.da[1].channels), c);
    what_ = fmt::format("comedi {} (board {}): A/D subdevice {} ({} channels), D/A subdevice {} ({} channels)",
                        c.device, comedi_get_board_name(dev), ad_sub, ad_n, da_sub, da_n);
  }
  AdConverter& ad() override { return *ad_; }
  DaConverter& da(int card) override { return *da_[static_cast<std::size_t>(card)]; }
  std::string description() const override { return what_; }

 private:
  ComediDevice device_;
  std::unique_ptr<ComediAd> ad_;
  std::array<std::unique_ptr<ComediDa>, 2> da_;
  std::string what_;
};

}  // namespace

std::unique_ptr<CabCards> open_comedi_cards(const CabDefinition& cab) {
  return std::make_unique<ComediCabCards>(cab);
}

std::string describe_comedi_devices() {
  std::string out;
  for (int i = 0; i < 16; ++i) {
    const std::string path = fmt::format("/dev/comedi{}", i);
    if (!std::filesystem::exists(path)) continue;
    comedi_t* dev = comedi_open(path.c_str());
    if (!dev) {
      out += fmt::format("{}: cannot open ({})\n", path, comedi_error());
      continue;
    }
    out += fmt::format("{}: {} / {}\n", path, comedi_get_driver_name(dev), comedi_get_board_name(dev));
    comedi_close(dev);
  }
  return out.empty() ? "no /dev/comedi* device (no card driver loaded)\n" : out;
}

}  // namespace pheagle::cab
