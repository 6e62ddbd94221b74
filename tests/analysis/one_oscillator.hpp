// One oscillator on a left link only (a `links` chain of n = 1): u = X_1 − X_0 obeys the
// forced Duffing equation u'' + γ u' + α u + β u³ = a0 Ω² cos Ωτ, whose closed forms and
// literature results (Ueda's chart, harmonic balance) the analysis tests check against.
#pragma once

#include "chainlab/model/model.hpp"

namespace chainlab {

inline Scenario oneOscillatorScenario(double alpha, double beta, double gamma, double a0,
                                      double Omega) {
    Scenario s = basicScenario(1);
    s.chain.kind = ChainKind::Links;
    s.chain.n = 1;
    s.chain.links.alphaLeft = {alpha};
    s.chain.links.alphaRight = {0.0};
    s.chain.links.betaLeft = {beta};
    s.chain.links.betaRight = {0.0};
    s.chain.links.gammaLeft = {gamma};
    s.chain.links.gammaRight = {0.0};
    s.excitation.a0 = a0;
    s.excitation.Omega = Omega;
    return s;
}

}  // namespace chainlab
