#include "cli/IdaFigures.h"

#include "cli/ModelSupport.h"
#include "io/Plot.h"

#include <fmt/format.h>

#include <stdexcept>

namespace fsim::cli {

std::vector<std::string> drawMuscleFatigueFigures(const model::ModelDescription& desc, const std::string& csv,
                                                  const std::string& dir, std::optional<double> failure,
                                                  const std::string& subtitle) {
    const std::vector<io::ResultColumn> cols = idaColumns(desc);
    auto column = [&](const std::string& label) {
        for (std::size_t i = 0; i < cols.size(); ++i)
            if (cols[i].label == label) return static_cast<int>(i) + 1;  // gnuplot columns are 1-based
        throw std::runtime_error("no column '" + label + "' in the results");
    };
    std::vector<std::string> written;
    for (const model::Muscle& mu : desc.muscles) {
        const std::string m = mu.parameters.name;
        io::PlotSpec s;
        s.title = fmt::format("{}: activation and fatigue compartments (paper Fig. 5){}", m, subtitle);
        s.xLabel = "time [s]";
        s.yLabel = "activation, fraction of motor units";
        s.y2Label = "F_CE [N]";
        s.series.emplace_back(column(m + ".F_CE"), "F_CE (right axis)");
        s.series.back().y2 = true;
        s.series.emplace_back(column(m + ".activation"), "activation a");
        s.series.emplace_back(column(m + ".MA"), "M_A active");
        s.series.emplace_back(column(m + ".MR"), "M_R resting");
        s.series.emplace_back(column(m + ".MF"), "M_F fatigued");
        if (failure) {
            s.markerX = *failure;
            s.markerLabel = fmt::format("failure {:.1f} s", *failure);
        }
        for (const char* ext : {".png", ".svg"}) {
            const std::string path = dir + "/fatigue_" + m + ext;
            io::plotCsv(csv, path, s);
            written.push_back(path);
        }
    }
    return written;
}

}  // namespace fsim::cli
