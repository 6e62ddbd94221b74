// The periodic orbits through the attractors of a map (attractor.hpp): each periodic attractor's
// first section point is the guess for shooting (periodic_orbit.hpp) a p-periodic orbit of the
// full equations (p its period in forcing periods). The orbit matches the attractor when Newton
// converges within the match tolerance of that point (the distance as the attractors are
// compared: max over oscillators of max(|ΔX_i|, |ΔV_i|/Ω), over the attractor's amplitude
// scale); its Floquet multipliers then confirm the attractor (all |μ| < 1), and the attractor's
// amplitudes are measured on the exact orbit rather than on a run's last point.
#pragma once

#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "chainlab/analyse/attractor.hpp"

namespace chainlab {

// Fills `orbit` of every periodic attractor (the other classes are left as they are). The
// shooting's column blocks are fixed, so the orbits do not depend on the thread count.
void shootAttractorOrbits(std::vector<Attractor>& attractors, const Scenario& scenario,
                          double matchTolerance, int threads = 0);

// {"converged", "message" (when not), "matched", "distance", "state": {X, V}, "multipliers":
// [[re, im], ...], "moduli", "stable", "residual", "iterations"}.
nlohmann::json attractorOrbitToJson(const AttractorOrbit& orbit, std::size_t n);

}  // namespace chainlab
