// A picture of a realization that a person reads at a glance: obstacles,
// targets, robots at start and at solution with the move between, monitor
// range circles and sight lines, centroid marks and their coalitions, relay
// links, everything violated in red, a legend and a scale bar.
//
// Example:
//   mtmr::Realization r = mtmr::Realize(scenario, mtmr::RealizeOptions{}, nullptr);
//   std::string svg = mtmr::RenderSvg(scenario, r);
//   std::ofstream("out.svg") << svg;   // Standalone SVG 1.1 for a browser.
#ifndef MTMR_RENDER_SVG_H_
#define MTMR_RENDER_SVG_H_

#include <string>

#include "mtmr/realize.h"
#include "mtmr/scenario.h"

namespace mtmr {

// A standalone SVG document (with XML declaration).  World y points up.
// Deterministic: the same inputs give the same bytes.
std::string RenderSvg(const Scenario& scenario, const Realization& realization);

}  // namespace mtmr

#endif  // MTMR_RENDER_SVG_H_
