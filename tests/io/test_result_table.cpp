// Result tables: CSV and OpenSim .sto written side by side, valid after every flush (so an
// interrupted run leaves readable files), with units in the headers.
#include "io/ResultTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using fsim::io::ResultColumn;
using fsim::io::ResultTable;

namespace {

std::vector<std::string> lines(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

/// Reads a .sto the way OpenSim's Storage does: header until endheader, nRows, then the labels
/// and exactly nRows data rows.
struct Sto {
    long nRows = -1, nColumns = -1;
    std::vector<std::string> labels;
    std::vector<std::vector<double>> rows;
};
Sto readSto(const fs::path& p) {
    Sto s;
    auto ls = lines(p);
    std::size_t i = 1;  // line 0 is the name
    for (; i < ls.size() && ls[i] != "endheader"; ++i) {
        if (ls[i].rfind("nRows=", 0) == 0) s.nRows = std::stol(ls[i].substr(6));
        if (ls[i].rfind("nColumns=", 0) == 0) s.nColumns = std::stol(ls[i].substr(9));
    }
    std::istringstream lab(ls.at(i + 1));
    for (std::string t; std::getline(lab, t, '\t');) s.labels.push_back(t);
    for (std::size_t r = 0; r < static_cast<std::size_t>(s.nRows); ++r) {
        std::istringstream row(ls.at(i + 2 + r));
        std::vector<double> v;
        for (std::string t; std::getline(row, t, '\t');) v.push_back(std::stod(t));
        s.rows.push_back(v);
    }
    return s;
}

TEST(ResultTable, CsvAndStoAgreeAndCarryUnits) {
    const fs::path dir = fs::temp_directory_path() / "fsim_result_table";
    fs::create_directories(dir);
    {
        ResultTable t((dir / "a.csv").string(), (dir / "a.sto").string(), "test",
                      {{"time", "s"}, {"elbow.q", "rad"}, {"flexor.F_CE", "N"}});
        for (int k = 0; k < 5; ++k) t.append({0.1 * k, std::sin(0.1 * k), 100.0 * k});
        t.append({0.5, std::nan(""), 1.0});
    }
    const auto csv = lines(dir / "a.csv");
    ASSERT_EQ(csv.size(), 7u);
    EXPECT_EQ(csv[0], "time[s],elbow.q[rad],flexor.F_CE[N]");
    EXPECT_EQ(csv[6], "0.5,nan,1");
    const Sto sto = readSto(dir / "a.sto");
    EXPECT_EQ(sto.nRows, 6);
    EXPECT_EQ(sto.nColumns, 3);
    EXPECT_EQ(sto.labels, (std::vector<std::string>{"time", "elbow.q", "flexor.F_CE"}));
    EXPECT_NEAR(sto.rows[3][1], std::sin(0.3), 1e-9);
    EXPECT_TRUE(std::isnan(sto.rows[5][1]));
    EXPECT_THROW(ResultTable((dir / "b.csv").string(), "", "x", {{"time", "s"}}).append({1, 2}), std::invalid_argument);
}

// Numbers are written as printf's %.10g writes them (the tables' documented precision), whatever
// the formatter inside: compared with snprintf over signs, magnitudes from subnormal to 1e300,
// integers, values that round up at the 10th digit, and the non-finite values.
TEST(ResultTable, NumbersAreWrittenAsPrintfWritesTenSignificantDigits) {
    const fs::path dir = fs::temp_directory_path() / "fsim_result_table";
    fs::create_directories(dir);
    const std::vector<double> values = {
        0.0,           -0.0,           1.0,          -1.0,     0.1,      1.0 / 3.0, -2.0 / 3.0, 9.9999999995,
        9.99999999949, 123456789012.0, 1e-5,         1.5e-300, 4.9e-324, 1e300,     -7.25e22,   0.000123456789012,
        6.02214076e23, 44.074,         std::nan(""), HUGE_VAL, -HUGE_VAL};
    std::vector<ResultColumn> cols;
    for (std::size_t i = 0; i < values.size(); ++i) cols.push_back({"c" + std::to_string(i), "-"});
    {
        ResultTable t((dir / "n.csv").string(), (dir / "n.sto").string(), "numbers", cols);
        t.append(values);
    }
    std::string expected;
    for (std::size_t i = 0; i < values.size(); ++i) {
        char buf[64];
        if (std::isnan(values[i])) std::snprintf(buf, sizeof buf, "nan");
        else if (std::isinf(values[i])) std::snprintf(buf, sizeof buf, values[i] > 0 ? "inf" : "-inf");
        else std::snprintf(buf, sizeof buf, "%.10g", values[i]);
        expected += (i ? "," : "") + std::string(buf);
    }
    const auto csv = lines(dir / "n.csv");
    ASSERT_EQ(csv.size(), 2u);
    EXPECT_EQ(csv[1], expected);
    const auto sto = lines(dir / "n.sto");
    std::string stoExpected = expected;
    for (char& c : stoExpected)
        if (c == ',') c = '\t';
    EXPECT_EQ(sto.back(), stoExpected);
}

TEST(ResultTable, ValidAfterEveryFlushEvenIfNeverClosed) {
    const fs::path dir = fs::temp_directory_path() / "fsim_result_table";
    fs::create_directories(dir);
    auto* t = new ResultTable((dir / "c.csv").string(), (dir / "c.sto").string(), "run", {{"time", "s"}, {"x", "m"}});
    t->autoFlushRows = 10;
    for (int k = 0; k < 25; ++k) t->append({double(k), 2.0 * k});
    // 20 rows flushed automatically; as if the process died now (the object is leaked on purpose).
    const Sto sto = readSto(dir / "c.sto");
    EXPECT_EQ(sto.nRows, 20);
    EXPECT_DOUBLE_EQ(sto.rows.back()[1], 38.0);
    EXPECT_GE(lines(dir / "c.csv").size(), 21u);
    t->flush();
    EXPECT_EQ(readSto(dir / "c.sto").nRows, 25);
    delete t;
}

TEST(ResultTable, UnwritablePathIsNamed) {
    try {
        ResultTable t("/nonexistent/x.csv", "", "x", {{"time", "s"}});
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/x.csv"), std::string::npos);
    }
}

}  // namespace
