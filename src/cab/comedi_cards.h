#pragma once
// The `comedi` backend: the cab's A/D and D/A channels on any card libcomedi
// drives (the kernel's pcl812 driver covers the thesis's A/D family). The
// cab file's [comedi] table names the device, the subdevices, the range and
// the reference. Each channel converts with comedi's own calibration: the
// software-calibration polynomial of the device's calibration file when the
// subdevice is soft-calibrated (run comedi_soft_calibrate once), otherwise
// the hardware converter. Not register-level: a comedi card is an
// AdConverter / DaConverter directly.
#include <string>

namespace pheagle::cab {

// What `pheagle cab list` says about comedi here: the devices it can open.
std::string describe_comedi_devices();

}  // namespace pheagle::cab
