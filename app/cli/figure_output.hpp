// --png FILE and --png-size WxH of the section, bifurcation and spectrum commands: the options
// checked before a run (the path writable, the figure plugin loadable) and the figure written
// through the plugin after it. Qt-free: the plugin is loaded only when a PNG is asked for.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "chainlab/analyse/section.hpp"
#include "chainlab/analyse/spacetime.hpp"
#include "chainlab/analyse/spectrum.hpp"
#include "chainlab/analyse/transmission.hpp"
#include "chainlab/batch/bifurcation.hpp"
#include "cli_common.hpp"

namespace chainlab::cli {

struct PngRequest {
    std::string path;
    int width = 900, height = 600;
};

// The valued options a command with a figure takes: png, png-size.
const std::vector<std::string>& pngOptions();
// Nothing without --png. With it: a problem naming --png when the file cannot be written or
// the figure plugin cannot be loaded (or the build has no GUI), naming --png-size when the size
// is not WxH within 64..8192 pixels.
std::optional<PngRequest> readPngRequest(const Options& options, std::vector<Problem>& problems);

// --oscillators for a figure of an n-oscillator run: 1-based, `last` = n; empty when not given
// (the figure shows every oscillator). A problem naming --oscillators for one beyond n.
std::vector<std::size_t> figureOscillators(const Options& options, std::size_t n,
                                           std::vector<Problem>& problems);

bool writeSectionFigure(const PngRequest& png, const Scenario& scenario,
                        const StroboscopicSection& section, const ResponseClassification& response,
                        const std::vector<std::size_t>& oscillators, std::string& error);
bool writeBifurcationFigure(const PngRequest& png, const BifurcationResult& result,
                            std::string& error);
bool writeSpectrumFigure(const PngRequest& png, const Scenario& scenario,
                         const AmplitudeSpectrum& spectrum,
                         const std::vector<std::size_t>& oscillators, int harmonics,
                         std::string& error);

bool writeSpaceTimeFigure(const PngRequest& png, const Scenario& scenario,
                          const SpaceTimeAccumulator& grid, std::string& error);
bool writeTransmissionFigure(const PngRequest& png, const Scenario& scenario,
                             const Transmission& transmission, std::string& error);

}  // namespace chainlab::cli
