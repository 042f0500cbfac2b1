#pragma once
/// @file MotionFile.h
/// OpenSim Storage and motion files (.sto, .mot) read into a table of columns over time: what an
/// inverse-kinematics result or a recorded trial hands to the toolkit.
///
/// The file: a header ending at a line `endheader`, then a row of column labels, then one row of
/// numbers per sample, fields separated by tabs or spaces. The first column is time [s].
///
/// Header lines read (key = the line up to the first space, tab or '='):
///   `version=N`                     the Storage version (1 in OpenSim 4.x files; absent: 0)
///   `nRows=`, `nr`, `datarows`      the number of data rows (checked when given)
///   `nColumns=`, `nc`, `datacolumns` the number of columns, time included (checked when given)
///   `inDegrees=yes|no`              rotational values in degrees or radians
///   `Angles are in degrees.` / `Angles are in radians.`   the same, in version-0 files
///   `name ...` or a first line without a key: the table's name
/// Anything else in the header (SIMM's `range`, `otherdata`, comments, `units=`...) is skipped.
///
/// Degrees, as OpenSim's Storage decides them: a version-0 `.mot` file (the older SIMM header)
/// is in degrees whatever its header says; any other file is in degrees exactly when its header
/// says so (`inDegrees=yes`, or `Angles are in degrees.` in version 0) and in radians otherwise.
/// The reader leaves the numbers as written; `inDegrees` tells the caller which rotational
/// columns to convert (motion/MotionDrivers.h converts those of rotational coordinates).
///
/// Refused, each with FILE:LINE and the column: no `endheader`, a first column that is not
/// `time`, a row with more or fewer fields than labels, a field that is not a number, NaN or
/// infinity, times that do not increase strictly, nRows / nColumns that disagree with the rows
/// and labels read, fewer than 2 rows.

#include <stdexcept>
#include <string>
#include <vector>

namespace fsim::motion {

/// A bad motion file: "FILE:LINE: message".
struct MotionError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct MotionTable {
    std::string name;    ///< from the header
    std::string source;  ///< the file it was read from
    int version = 0;     ///< Storage version (0: no `version=` line)
    bool inDegrees = false;
    std::vector<std::string> labels;           ///< the data columns' labels, time excluded
    std::vector<double> time;                  ///< [s], strictly increasing
    std::vector<std::vector<double>> columns;  ///< columns[c][row], as written
    std::vector<int> rowLines;                 ///< 1-based file line of each row
    int labelLine = 0;                         ///< 1-based line of the label row

    /// Index of the column labelled exactly `label`, or -1.
    int findColumn(const std::string& label) const;
};

/// Reads the file at `path`. Throws MotionError.
MotionTable readMotionFile(const std::string& path);
/// Same, from text; `path` names it in messages and (its extension) decides the degrees rule.
MotionTable parseMotion(const std::string& text, const std::string& path);

}  // namespace fsim::motion
