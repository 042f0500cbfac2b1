#include "motion/MotionFile.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fsim::motion {

namespace {

std::string trim(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    std::string f;
    while (in >> f) out.push_back(f);
    return out;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
    throw MotionError(path + ":" + std::to_string(line) + ": " + what);
}

/// A header count (nRows=121): a non-negative integer, else an error naming the key.
int headerCount(const std::string& path, int line, const std::string& key, const std::string& value) {
    const std::string v = trim(value);
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || errno != 0 || n < 0 || n > 100000000)
        fail(path, line, key + ": expected a count, got '" + v + "'");
    return static_cast<int>(n);
}

}  // namespace

int MotionTable::findColumn(const std::string& label) const {
    for (std::size_t c = 0; c < labels.size(); ++c)
        if (labels[c] == label) return static_cast<int>(c);
    return -1;
}

MotionTable readMotionFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw MotionError(path + ": a folder, not a motion file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MotionError(path + ": cannot open the motion file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseMotion(text.str(), path);
}

MotionTable parseMotion(const std::string& text, const std::string& path) {
    MotionTable t;
    t.source = path;
    std::istringstream in(text);
    std::string raw;
    int lineNo = 0;
    int nRows = -1, nColumns = -1, nRowsLine = 0, nColumnsLine = 0;
    bool ended = false, first = true;
    while (std::getline(in, raw)) {
        ++lineNo;
        const std::string line = trim(raw);
        if (line.empty()) continue;
        const std::size_t delim = line.find_first_of(" \t=");
        const std::string key = line.substr(0, delim);
        const std::size_t restAt =
            delim == std::string::npos ? std::string::npos : line.find_first_not_of(" \t=", delim);
        const std::string rest = restAt == std::string::npos ? "" : line.substr(restAt);
        if (key == "endheader") {
            ended = true;
            break;
        }
        if (key == "name") {
            t.name = rest;
        } else if (key == "nRows" || key == "nr" || key == "datarows") {
            nRows = headerCount(path, lineNo, key, rest), nRowsLine = lineNo;
        } else if (key == "nColumns" || key == "nc" || key == "datacolumns") {
            nColumns = headerCount(path, lineNo, key, rest), nColumnsLine = lineNo;
        } else if (key == "version") {
            t.version = headerCount(path, lineNo, key, rest);
        } else if (key == "inDegrees") {
            const std::string v = lower(rest);
            if (v == "yes" || v == "y") t.inDegrees = true;
            else if (v == "no" || v == "n") t.inDegrees = false;
            else fail(path, lineNo, "inDegrees: expected yes or no, got '" + rest + "'");
        } else if (key == "Angles" && t.version == 0) {
            if (line == "Angles are in degrees.") t.inDegrees = true;
            if (line == "Angles are in radians.") t.inDegrees = false;
        } else if (first) {
            t.name = line;
        }
        first = false;
    }
    if (!ended) fail(path, std::max(lineNo, 1), "no 'endheader' line: not an OpenSim Storage or motion file");
    // OpenSim's rule: an old-style (version 0) .mot file from SIMM is in degrees.
    if (t.version < 1 && endsWith(lower(path), ".mot")) t.inDegrees = true;

    // The label row: the first non-blank line after endheader.
    std::vector<std::string> labels;
    while (std::getline(in, raw)) {
        ++lineNo;
        labels = fields(raw);
        if (!labels.empty()) break;
    }
    if (labels.empty()) fail(path, lineNo, "no column labels after 'endheader'");
    t.labelLine = lineNo;
    if (lower(labels[0]) != "time") fail(path, lineNo, "the first column must be 'time', got '" + labels[0] + "'");
    if (nColumns >= 0 && nColumns != static_cast<int>(labels.size()))
        fail(path, nColumnsLine,
             "nColumns=" + std::to_string(nColumns) + " but the label row (line " + std::to_string(lineNo) + ") has " +
                 std::to_string(labels.size()) + " columns");
    t.labels.assign(labels.begin() + 1, labels.end());
    t.columns.assign(t.labels.size(), {});

    while (std::getline(in, raw)) {
        ++lineNo;
        const std::vector<std::string> f = fields(raw);
        if (f.empty()) continue;
        if (f.size() != labels.size())
            fail(path, lineNo,
                 "this row has " + std::to_string(f.size()) + " fields, the label row (line " +
                     std::to_string(t.labelLine) + ") " + std::to_string(labels.size()));
        for (std::size_t c = 0; c < f.size(); ++c) {
            char* end = nullptr;
            const double v = std::strtod(f[c].c_str(), &end);
            if (end == f[c].c_str() || *end != '\0') fail(path, lineNo, labels[c] + ": '" + f[c] + "' is not a number");
            if (!std::isfinite(v)) fail(path, lineNo, labels[c] + ": " + f[c] + " (every value must be finite)");
            if (c == 0) {
                if (!t.time.empty() && !(v > t.time.back()))
                    fail(path, lineNo,
                         "time " + f[c] + " does not increase (the previous row, line " +
                             std::to_string(t.rowLines.back()) + ", is at " + std::to_string(t.time.back()) + " s)");
                t.time.push_back(v);
            } else {
                t.columns[c - 1].push_back(v);
            }
        }
        t.rowLines.push_back(lineNo);
    }
    if (nRows >= 0 && nRows != static_cast<int>(t.time.size()))
        fail(path, nRowsLine,
             "nRows=" + std::to_string(nRows) + " but the file has " + std::to_string(t.time.size()) + " data rows");
    if (t.time.size() < 2)
        fail(path, lineNo, "a motion needs at least 2 rows, the file has " + std::to_string(t.time.size()));
    return t;
}

}  // namespace fsim::motion
