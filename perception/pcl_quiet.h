// PCL's console chatter off, process-wide: its RANSAC prints "Sample points too similar" to
// stderr; results say why a fit failed instead. Include only from PCL translation units.
#pragma once

#include <pcl/console/print.h>

namespace supportbench {

// Sets PCL's verbosity once, on first use.
inline void QuietPcl() {
  static const bool once = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)once;
}

}  // namespace supportbench
