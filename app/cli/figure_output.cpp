#include "figure_output.hpp"

#include <cstdio>

#ifdef CHAINLAB_CLI_PLOTS
#include "figure_writers.hpp"
#endif

namespace chainlab::cli {

namespace {

constexpr int kMinSide = 64, kMaxSide = 8192;

#ifdef CHAINLAB_CLI_PLOTS
ui::FigureOptions figureOptions(const PngRequest& png) {
    ui::FigureOptions options;
    options.width = png.width;
    options.height = png.height;
    return options;
}
#else
constexpr const char* kNoFigures = "PNG output needs the GUI build (CHAINLAB_BUILD_GUI=ON)";
#endif

}  // namespace

std::optional<PngRequest> readPngRequest(const Options& options, std::vector<Problem>& problems) {
    if (!options.has("png")) {
        if (options.has("png-size")) problems.push_back({"--png-size", "needs --png FILE"});
        return std::nullopt;
    }
    PngRequest png;
    png.path = options.get("png");
    if (options.has("png-size")) {
        const std::string size = options.get("png-size");
        int w = 0, h = 0, used = 0;
        if (std::sscanf(size.c_str(), "%dx%d%n", &w, &h, &used) != 2 ||
            used != static_cast<int>(size.size()) || w < kMinSide || w > kMaxSide || h < kMinSide ||
            h > kMaxSide) {
            problems.push_back(
                {"--png-size", "must be WIDTHxHEIGHT in pixels, each " + std::to_string(kMinSide) +
                                   ".." + std::to_string(kMaxSide) + " (is \"" + size + "\")"});
        } else {
            png.width = w;
            png.height = h;
        }
    }
    std::string error;
    if (!outputWritable(png.path, error)) {
        problems.push_back({"--png", error});
        return png;
    }
#ifdef CHAINLAB_CLI_PLOTS
    // Before the run: a long diagram should not end in "no figures".
    if (figureWriters(&error) == nullptr) problems.push_back({"--png", error});
#else
    problems.push_back({"--png", kNoFigures});
#endif
    return png;
}

std::vector<std::size_t> figureOscillators(const Options& options, std::size_t n,
                                           std::vector<Problem>& problems) {
    if (!options.has("oscillators")) return {};
    const Parsed<std::vector<std::size_t>> list = parseOscillatorList(options.get("oscillators"));
    for (const Problem& p : list.problems) problems.push_back({"--oscillators", p.message});
    if (!list.ok()) return {};
    std::vector<std::size_t> out;
    for (std::size_t i : *list.value) {
        if (i > n) {
            problems.push_back(
                {"--oscillators", "oscillator " + std::to_string(i) +
                                      " is beyond the chain (n = " + std::to_string(n) + ")"});
        }
        out.push_back(i == kLastOscillator ? n : i);
    }
    return out;
}

#ifdef CHAINLAB_CLI_PLOTS

bool writeSectionFigure(const PngRequest& png, const Scenario& scenario,
                        const StroboscopicSection& section, const ResponseClassification& response,
                        const std::vector<std::size_t>& oscillators, std::string& error) {
    const FigureWriters* writers = figureWriters(&error);
    return writers != nullptr && writers->writeSectionPng(scenario, section, response, oscillators,
                                                          figureOptions(png), png.path, &error);
}

bool writeBifurcationFigure(const PngRequest& png, const BifurcationResult& result,
                            std::string& error) {
    const FigureWriters* writers = figureWriters(&error);
    return writers != nullptr &&
           writers->writeBifurcationPng(result, figureOptions(png), png.path, &error);
}

bool writeSpectrumFigure(const PngRequest& png, const Scenario& scenario,
                         const AmplitudeSpectrum& spectrum,
                         const std::vector<std::size_t>& oscillators, int harmonics,
                         std::string& error) {
    const FigureWriters* writers = figureWriters(&error);
    return writers != nullptr &&
           writers->writeSpectrumPng(scenario, spectrum, oscillators, harmonics, figureOptions(png),
                                     png.path, &error);
}

bool writeSpaceTimeFigure(const PngRequest& png, const Scenario& scenario,
                          const SpaceTimeAccumulator& grid, std::string& error) {
    const FigureWriters* writers = figureWriters(&error);
    return writers != nullptr &&
           writers->writeSpaceTimePng(scenario, grid, figureOptions(png), png.path, &error);
}

bool writeTransmissionFigure(const PngRequest& png, const Scenario& scenario,
                             const Transmission& transmission, std::string& error) {
    const FigureWriters* writers = figureWriters(&error);
    return writers != nullptr && writers->writeTransmissionPng(
                                     scenario, transmission, figureOptions(png), png.path, &error);
}

#else

bool writeSpaceTimeFigure(const PngRequest&, const Scenario&, const SpaceTimeAccumulator&,
                          std::string& error) {
    error = kNoFigures;
    return false;
}

bool writeTransmissionFigure(const PngRequest&, const Scenario&, const Transmission&,
                             std::string& error) {
    error = kNoFigures;
    return false;
}

bool writeSectionFigure(const PngRequest&, const Scenario&, const StroboscopicSection&,
                        const ResponseClassification&, const std::vector<std::size_t>&,
                        std::string& error) {
    error = kNoFigures;
    return false;
}

bool writeBifurcationFigure(const PngRequest&, const BifurcationResult&, std::string& error) {
    error = kNoFigures;
    return false;
}

bool writeSpectrumFigure(const PngRequest&, const Scenario&, const AmplitudeSpectrum&,
                         const std::vector<std::size_t>&, int, std::string& error) {
    error = kNoFigures;
    return false;
}

#endif

}  // namespace chainlab::cli
