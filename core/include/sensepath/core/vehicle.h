#pragma once
// The vehicle model (thesis §1.4): constant speed and altitude, minimum turn radius.

namespace sensepath {

struct Vehicle {
  double turn_radius = 1700.0;  ///< R_t, scenario length unit (ft for the thesis defaults)
  double speed = 394.0;         ///< ft/s (120 m/s); used only for times over target
};

}  // namespace sensepath
