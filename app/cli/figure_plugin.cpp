// The plugin side of figure_writers.hpp: the GUI's figure functions behind one table.
#include "figure_writers.hpp"

namespace {

bool quantityFromName(const std::string& name, chainlab::ui::SweepQuantity& quantity) {
    return chainlab::ui::sweepQuantityFromName(name, quantity);
}

const chainlab::cli::FigureWriters kWriters{
    &chainlab::ui::writeSweepPng,       &chainlab::ui::writeMapPng,
    &chainlab::ui::writeCurvesPng,      &quantityFromName,
    &chainlab::ui::sweepFigureTitle,    &chainlab::ui::writeSectionPng,
    &chainlab::ui::writeBifurcationPng, &chainlab::ui::writeSpectrumPng,
    &chainlab::ui::writeBasinPng,       &chainlab::ui::writeMultistabilityPng,
    &chainlab::ui::writeSpaceTimePng,   &chainlab::ui::writeTransmissionPng};

}  // namespace

extern "C" __attribute__((visibility("default"))) const chainlab::cli::FigureWriters*
chainlab_figure_writers() {
    return &kWriters;
}
