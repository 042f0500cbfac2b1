#pragma once
/// @file UsageError.h
/// Bad input from the user (a flag, a value, a file). `fatiguesim` prints its message as one line on
/// stderr and exits with status 2; anything else that goes wrong exits with status 1.

#include <stdexcept>
#include <string>

namespace fsim::cli {

struct UsageError : std::runtime_error {
    explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

}  // namespace fsim::cli
