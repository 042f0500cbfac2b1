#pragma once
// An OpenSim .sto/.mot table as the command-line tests read the tool's output: the labels after
// `endheader` and the numeric rows, with a column looked up by its label.
#include "../hardening/ToolRun.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace clitest {

struct Sto {
    std::vector<std::string> labels;
    std::vector<std::vector<double>> rows;
    /// The column of that label (a test failure and an empty column if there is none).
    std::vector<double> column(const std::string& label) const {
        for (std::size_t c = 0; c < labels.size(); ++c)
            if (labels[c] == label) {
                std::vector<double> v;
                for (const auto& r : rows) v.push_back(r[c]);
                return v;
            }
        ADD_FAILURE() << "no column " << label;
        return {};
    }
};

inline Sto readSto(const hardening::fs::path& p) {
    std::istringstream in(hardening::readFile(p));
    Sto s;
    std::string line;
    while (std::getline(in, line) && line != "endheader") {}
    std::getline(in, line);
    std::istringstream labels(line);
    for (std::string l; labels >> l;) s.labels.push_back(l);
    while (std::getline(in, line)) {
        std::istringstream r(line);
        std::vector<double> row;
        for (double v; r >> v;) row.push_back(v);
        if (!row.empty()) s.rows.push_back(row);
    }
    return s;
}

}  // namespace clitest
