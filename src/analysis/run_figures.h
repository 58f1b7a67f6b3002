#pragma once
// The standard figures of `pheagle run --plot`, built from a recording's
// columns: longitudinal and lateral time histories for an aircraft's standard
// columns, else every column (up to 8 panels a figure). Angles are shown in
// deg and rates in deg/s, and the legend names the series in the unit of the
// axis it is drawn on (theta_deg on a degree axis, not theta_rad). The title
// is the scenario's title, whatever the output folder is called.
#include <map>
#include <string>
#include <vector>

#include "analysis/plot.h"

namespace pheagle::analysis {

struct RunFigure {
  std::string name;  // file stem: "longitudinal", "lateral", "signals_1", ...
  TimeHistoryPlot plot;
  PlotSize size;     // the size `run --plot` draws it at
};

// columns: the CSV header in order (time_s among them); data: column -> values.
std::vector<RunFigure> run_figures(const std::string& title, const std::vector<std::string>& columns,
                                   const std::map<std::string, std::vector<double>>& data);

}  // namespace pheagle::analysis
