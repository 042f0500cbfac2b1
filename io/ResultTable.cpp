#include "io/ResultTable.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace fsim::io {

namespace {
std::FILE* openOrThrow(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
    return f;
}
/// Writes v into buf as printf's "%.10g" would (std::to_chars with a precision is specified as
/// printf in the C locale, and is several times faster than glibc's printf), "nan", "inf" or
/// "-inf" for the non-finite values; returns the length. buf holds at least kNumberChars.
constexpr std::size_t kNumberChars = 32;
std::size_t formatNumber(char* buf, double v) {
    if (std::isnan(v)) return std::strlen(std::strcpy(buf, "nan"));
    if (std::isinf(v)) return std::strlen(std::strcpy(buf, v > 0 ? "inf" : "-inf"));
    return static_cast<std::size_t>(std::to_chars(buf, buf + kNumberChars, v, std::chars_format::general, 10).ptr -
                                    buf);
}
}  // namespace

ResultTable::ResultTable(const std::string& csvPath, const std::string& stoPath, const std::string& name,
                         std::vector<ResultColumn> columns)
    : columns_(std::move(columns)), csvPath_(csvPath), stoPath_(stoPath) {
    if (columns_.empty()) throw std::invalid_argument("ResultTable needs at least the time column");
    if (!csvPath.empty()) {
        csv_ = openOrThrow(csvPath);
        for (std::size_t i = 0; i < columns_.size(); ++i)
            std::fprintf(csv_, "%s%s[%s]", i ? "," : "", columns_[i].label.c_str(), columns_[i].unit.c_str());
        std::fputc('\n', csv_);
    }
    if (!stoPath.empty()) {
        try {
            sto_ = openOrThrow(stoPath);
        } catch (...) {
            if (csv_) std::fclose(csv_);
            throw;
        }
        std::fprintf(sto_, "%s\nversion=1\nnRows=", name.c_str());
        stoRowsFieldOffset_ = std::ftell(sto_);
        std::fprintf(sto_, "%012d\nnColumns=%zu\ninDegrees=no\nunits=", 0, columns_.size());
        for (std::size_t i = 0; i < columns_.size(); ++i)
            std::fprintf(sto_, "%s%s", i ? " " : "", columns_[i].unit.c_str());
        std::fputs("\nendheader\n", sto_);
        for (std::size_t i = 0; i < columns_.size(); ++i)
            std::fprintf(sto_, "%s%s", i ? "\t" : "", columns_[i].label.c_str());
        std::fputc('\n', sto_);
    }
    flush();
}

ResultTable::~ResultTable() { close(); }

void ResultTable::append(const std::vector<double>& row) {
    if (row.size() != columns_.size())
        throw std::invalid_argument("ResultTable: row of " + std::to_string(row.size()) + " values for " +
                                    std::to_string(columns_.size()) + " columns");
    char buf[kNumberChars];
    for (std::size_t i = 0; i < row.size(); ++i) {
        const std::size_t n = formatNumber(buf, row[i]);  // once for both files
        if (csv_) {
            if (i) std::fputc(',', csv_);
            std::fwrite(buf, 1, n, csv_);
        }
        if (sto_) {
            if (i) std::fputc('\t', sto_);
            std::fwrite(buf, 1, n, sto_);
        }
    }
    if (csv_) std::fputc('\n', csv_);
    if (sto_) std::fputc('\n', sto_);
    ++rows_;
    if (rows_ - flushedRows_ >= autoFlushRows) flush();
}

void ResultTable::flush() {
    if (csv_) std::fflush(csv_);
    if (sto_) {
        std::fflush(sto_);
        const long end = std::ftell(sto_);
        std::fseek(sto_, stoRowsFieldOffset_, SEEK_SET);
        std::fprintf(sto_, "%012zu", rows_);
        std::fseek(sto_, end, SEEK_SET);
        std::fflush(sto_);
    }
    flushedRows_ = rows_;
}

void ResultTable::close() {
    if (!csv_ && !sto_) return;
    flush();
    if (csv_) std::fclose(csv_);
    if (sto_) std::fclose(sto_);
    csv_ = sto_ = nullptr;
}

}  // namespace fsim::io
