// The catalogue of bad scenario files: each is a document that must be refused with
// a problem naming `field`. Shared by the parser test (core scenarioFromText) and the CLI test
// (chainlab-cli simulate --scenario FILE), so both see the same inputs.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace chainlab::hardening {

struct BadScenario {
    std::string name;   // test name: letters, digits, underscores
    std::string text;   // the file's content
    std::string field;  // must appear in the report, e.g. "chain.dimensional.m[1]"
};
// Names the case in test output instead of a hex dump of the object.
inline void PrintTo(const BadScenario& bad, std::ostream* os) {
    *os << bad.name;
}

// A valid uniform scenario (the basic data set, short run) and a valid dimensional one (Fig. 2).
inline const std::string kUniform = R"({
  "schema": 1,
  "title": "catalogue base",
  "view": {"oscillators": [1, 2, 3]},
  "chain": {"n": 3, "uniform": {"alpha": 1.0, "beta": 0.1, "gamma": 0.02}},
  "excitation": {"a0": 0.5, "Omega": 2.074},
  "friction": {"enabled": false, "mu": 0.05, "eta": 100000.0},
  "initial": {"X0": 0.25},
  "run": {"tau_end": 60, "samples_per_period": 50, "rtol": 1e-08, "atol": 1e-10,
          "method": "auto"},
  "analysis": {"window_periods": 5}
}
)";

inline const std::string kDimensional = R"({
  "schema": 1,
  "chain": {"n": 3, "dimensional": {"m": [1, 4, 1], "k": [20, 40, 80], "kp": [10, 20, 10],
                                     "c": [0.2, 0.2, 0.2], "g": 9.81}},
  "excitation": {"A0": 0.4905, "omega_ex": 6.283185307179586},
  "initial": {"X0": 0.5},
  "run": {"tau_end": 60}
}
)";

// text with the first occurrence of `from` replaced by `to` (the test fails if it is absent).
inline std::string edited(const std::string& text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) return "catalogue error: \"" + from + "\" not in base";
    return text.substr(0, at) + to + text.substr(at + from.size());
}

inline std::string deeplyNested(int depth) {
    return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']');
}

inline std::vector<BadScenario> badScenarios() {
    const std::string& u = kUniform;
    const std::string& d = kDimensional;
    const std::string uniformChain = R"("uniform": {"alpha": 1.0, "beta": 0.1, "gamma": 0.02})";
    return {
        // Not JSON at all: the report names the file (its origin).
        {"empty_file", "", ".json"},
        {"only_whitespace", " \n\t\n", ".json"},
        {"truncated", u.substr(0, u.size() / 2), ".json"},
        {"binary_garbage",
         std::string("\x7f"
                     "ELF\x02\x01\x01\0\0\xff\xfe",
                     11),
         ".json"},
        {"trailing_garbage", u + "}", ".json"},
        // Syntax errors inside a member name the member.
        {"trailing_comma", edited(u, R"("gamma": 0.02})", R"("gamma": 0.02,})"), "chain.uniform"},
        {"nan_bare_token", edited(u, "2.074", "NaN"), "excitation.Omega"},
        {"infinity_bare_token", edited(u, "\"a0\": 0.5", "\"a0\": Infinity"), "excitation.a0"},
        {"huge_number_overflows_double", edited(u, "2.074", "1e999"), "excitation.Omega"},
        {"huge_number_in_array", edited(d, "[1, 4, 1]", "[1, 4e400, 1]"), "chain.dimensional.m[1]"},
        {"invalid_utf8_in_string", edited(u, "catalogue base", "caf\xc3\x28"), "title"},
        // Wrong shapes and types.
        {"document_is_array", "[1, 2, 3]", "(document)"},
        {"document_is_number", "42", "(document)"},
        {"n_is_string", edited(u, "\"n\": 3", "\"n\": \"three\""), "chain.n"},
        {"n_is_fraction", edited(u, "\"n\": 3", "\"n\": 2.5"), "chain.n"},
        {"alpha_is_bool", edited(u, "\"alpha\": 1.0", "\"alpha\": true"), "chain.uniform.alpha"},
        {"beta_is_null", edited(u, "\"beta\": 0.1", "\"beta\": null"), "chain.uniform.beta"},
        {"excitation_is_array", edited(u, R"({"a0": 0.5, "Omega": 2.074})", "[0.5, 2.074]"),
         "excitation"},
        {"method_is_number", edited(u, "\"method\": \"auto\"", "\"method\": 4"), "run.method"},
        {"method_unknown", edited(u, "\"method\": \"auto\"", "\"method\": \"euler\""),
         "run.method"},
        {"friction_enabled_is_string", edited(u, "\"enabled\": false", "\"enabled\": \"yes\""),
         "friction.enabled"},
        {"mass_entry_is_string", edited(d, "[1, 4, 1]", "[1, \"4\", 1]"), "chain.dimensional.m[1]"},
        // Missing and unknown keys.
        {"missing_schema", edited(u, "\"schema\": 1,", ""), "schema"},
        {"schema_from_the_future", edited(u, "\"schema\": 1", "\"schema\": 2"), "schema"},
        {"missing_chain", edited(u, R"("chain": {"n": 3, )" + uniformChain + "},", ""), "chain"},
        {"missing_n", edited(u, "\"n\": 3, ", ""), "chain.n"},
        {"missing_omega", edited(u, ", \"Omega\": 2.074", ""), "excitation.Omega"},
        {"missing_beta", edited(u, " \"beta\": 0.1,", ""), "chain.uniform.beta"},
        {"missing_masses", edited(d, "\"m\": [1, 4, 1], ", ""), "chain.dimensional.m"},
        {"no_chain_form", edited(u, ", " + uniformChain, ""), "chain"},
        {"two_chain_forms",
         edited(u, uniformChain, uniformChain + R"(, "links": {"alpha_left": [1]})"), "chain"},
        {"unknown_top_key", edited(u, "\"title\"", "\"colour\": \"red\", \"title\""), "colour"},
        {"unknown_nested_key", edited(u, "\"gamma\": 0.02", "\"gamma\": 0.02, \"delta\": 1"),
         "chain.uniform.delta"},
        {"misspelt_key", edited(u, "\"tau_end\"", "\"tauEnd\""), "run.tauEnd"},
        // Arrays of the wrong length.
        {"masses_too_short", edited(d, "[1, 4, 1]", "[1, 4]"), "chain.dimensional.m"},
        {"stiffness_too_long", edited(d, "[20, 40, 80]", "[20, 40, 80, 160]"),
         "chain.dimensional.k"},
        {"initial_wrong_length", edited(u, "\"X0\": 0.25", "\"X0\": [0.1, 0.2]"), "initial.X0"},
        {"links_wrong_length",
         edited(u, uniformChain,
                R"("links": {"alpha_left": [1, 1], "alpha_right": [1, 1, 0],
                   "beta_left": [0.1, 0.1, 0.2], "beta_right": [0.1, 0.1, 0],
                   "gamma_left": [0.02, 0.02, 0.04], "gamma_right": [0.02, 0.02, 0]})"),
         "chain.links.alpha_left"},
        // NaN and infinity written as strings.
        {"omega_nan_string", edited(u, "2.074", "\"NaN\""), "excitation.Omega"},
        {"a0_inf_string", edited(u, "\"a0\": 0.5", "\"a0\": \"inf\""), "excitation.a0"},
        {"initial_infinity_string", edited(u, "\"X0\": 0.25", "\"X0\": \"-Infinity\""),
         "initial.X0"},
        // Out of range.
        {"n_zero", edited(u, "\"n\": 3", "\"n\": 0"), "chain.n"},
        {"n_negative", edited(u, "\"n\": 3", "\"n\": -3"), "chain.n"},
        {"n_million", edited(u, "\"n\": 3", "\"n\": 1000000"), "chain.n"},
        {"n_beyond_uint64", edited(u, "\"n\": 3", "\"n\": 100000000000000000000"), "chain.n"},
        {"n_max_uint64", edited(u, "\"n\": 3", "\"n\": 18446744073709551615"), "chain.n"},
        {"negative_mass", edited(d, "[1, 4, 1]", "[1, -4, 1]"), "chain.dimensional.m[1]"},
        {"zero_first_mass", edited(d, "[1, 4, 1]", "[0, 4, 1]"), "chain.dimensional.m[0]"},
        {"negative_damping", edited(d, "[0.2, 0.2, 0.2]", "[0.2, 0.2, -0.2]"),
         "chain.dimensional.c[2]"},
        {"masses_far_apart_in_scale",
         edited(edited(d, "[1, 4, 1]", "[1, 1e-300, 1]"), "[20, 40, 80]", "[20, 1e300, 80]"),
         "chain.dimensional.m[1]"},
        {"negative_alpha", edited(u, "\"alpha\": 1.0", "\"alpha\": -1.0"), "chain.uniform.alpha"},
        {"omega_zero", edited(u, "2.074", "0"), "excitation.Omega"},
        {"omega_negative", edited(u, "2.074", "-2"), "excitation.Omega"},
        {"tau_end_zero", edited(u, "\"tau_end\": 60", "\"tau_end\": 0"), "run.tau_end"},
        {"tau_end_negative", edited(u, "\"tau_end\": 60", "\"tau_end\": -5"), "run.tau_end"},
        {"samples_per_period_tiny",
         edited(u, "\"samples_per_period\": 50", "\"samples_per_period\": 2"),
         "run.samples_per_period"},
        {"samples_per_period_huge",
         edited(u, "\"samples_per_period\": 50", "\"samples_per_period\": 1e18"),
         "run.samples_per_period"},
        {"rtol_above_one", edited(u, "\"rtol\": 1e-08", "\"rtol\": 2"), "run.rtol"},
        {"atol_zero", edited(u, "\"atol\": 1e-10", "\"atol\": 0"), "run.atol"},
        {"window_zero", edited(u, "\"window_periods\": 5", "\"window_periods\": 0"),
         "analysis.window_periods"},
        {"friction_eta_zero",
         edited(u, R"("enabled": false, "mu": 0.05, "eta": 100000.0)",
                R"("enabled": true, "mu": 0.05, "eta": 0)"),
         "friction.eta"},
        // A law so sharp that the implicit solver would crawl for hours instead of failing.
        {"friction_eta_1e300",
         edited(u, R"("enabled": false, "mu": 0.05, "eta": 100000.0)",
                R"("enabled": true, "mu": 0.05, "eta": 1e300)"),
         "friction.eta"},
        {"view_oscillator_zero", edited(u, "[1, 2, 3]", "[0]"), "view.oscillators"},
        {"view_oscillator_huge", edited(u, "[1, 2, 3]", "[1e300]"), "view.oscillators"},
        // Nesting deep enough to overflow a recursive parser's stack.
        {"deeply_nested_note",
         edited(u, "\"title\"", "\"note\": " + deeplyNested(100000) + ", \"title\""), "note"},
    };
}

}  // namespace chainlab::hardening
