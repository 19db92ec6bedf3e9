// The check every bad-input test makes: the error is an InputError, its message is one line,
// and it names the file to blame and the problem.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "host/core/input_error.h"

namespace slamm::test {

// Expects fn to throw an InputError whose message names `file` and contains `problem`.
template <class Fn>
void expect_input_error(Fn&& fn, const std::filesystem::path& file, const std::string& problem) {
  try {
    fn();
    ADD_FAILURE() << "expected an InputError about " << file;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

}  // namespace slamm::test
