// The options `mtmr amase export` and `mtmr amase run` share, set up once:
// what the exported AMASE scenario and the bridge must agree on (the
// geographic frame, the robots' altitude and speed, the scenario duration).
//
//   AmaseCommonOptions common;
//   AddAmaseCommonOptions(command, &common);
//   ...  // after parsing:
//   options.frame = common.frame;
//   options.duration = common.DurationFor(&config);
#ifndef MTMR_APPS_AMASE_OPTIONS_H_
#define MTMR_APPS_AMASE_OPTIONS_H_

#include <CLI/CLI.hpp>

#include <optional>

#include "amase/export.h"
#include "mtmr/simulation.h"

namespace mtmr {

struct AmaseCommonOptions {
  amase::GeoFrame frame;       // --lat, --lon, --scale.
  double altitude = 500.0;     // --altitude, metres MSL.
  double speed = 25.0;         // --speed, AMASE m/s.
  std::optional<double> duration;  // --duration, seconds; unset: DurationFor's default.

  // The scenario duration: --duration when given, else a simulation file's
  // own duration (simulation.duration), else 600 s (`amase export` of a
  // plain scenario).
  double DurationFor(const sim::SimulationConfig* config) const {
    if (duration) return *duration;
    return config != nullptr ? config->duration : 600.0;
  }
};

// Adds --lat, --lon, --scale, --altitude, --speed and --duration to
// `command`, bound to *options (which must outlive the command).
inline void AddAmaseCommonOptions(CLI::App* command, AmaseCommonOptions* options) {
  command
      ->add_option("--lat", options->frame.origin_latitude,
                   "latitude of the scenario origin, degrees (amase run: as given to amase "
                   "export)")
      ->capture_default_str();
  command
      ->add_option("--lon", options->frame.origin_longitude,
                   "longitude of the scenario origin, degrees (amase run: as given to amase "
                   "export)")
      ->capture_default_str();
  command
      ->add_option("--scale", options->frame.scale,
                   "AMASE metres per scenario metre (amase run: as given to amase export)")
      ->capture_default_str();
  command
      ->add_option("--altitude", options->altitude,
                   "the robots' altitude, metres MSL (amase run: commanded to a vehicle that "
                   "has not reported one)")
      ->capture_default_str();
  command
      ->add_option("--speed", options->speed,
                   "the robots' nominal airspeed, m/s (amase run: the commanded airspeed)")
      ->capture_default_str();
  command->add_option("--duration", options->duration,
                      "simulated time of the AMASE scenario, seconds (default: a simulation "
                      "file's duration, else 600; amase run: as given to amase export)");
}

}  // namespace mtmr

#endif  // MTMR_APPS_AMASE_OPTIONS_H_
