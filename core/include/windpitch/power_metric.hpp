#pragma once
// The paper's power metric, eq. 48: how far the generated power is from its
// rated value, in percent. The study's tables, the simulation's summary and
// the monitor's statistics are all of this one function.

#include <cmath>

namespace windpitch {

// PM = 100 |P_g - P_g,N| / P_g,N [%], for P_g and P_g,N in W.
inline double power_metric_percent(double power_w, double rated_power_w) {
  return 100.0 * std::abs(power_w - rated_power_w) / rated_power_w;
}

}  // namespace windpitch
