// Shared by the fuzz targets: what a reader may do with hostile bytes. A reader either
// returns a value or throws one of its documented exceptions (InputError, and
// std::invalid_argument from the library's own validation); anything else, a crash, a
// sanitizer report or a broken round trip, is a finding and aborts.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

#include "scenes/scene_io.h"

namespace supportbench::fuzz {

// Aborts with a message: libFuzzer saves the input as a crash.
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// Runs `body`; the documented exceptions are fine, every other one is a finding. Error
// messages must stay short (the readers quote at most ~200 characters of the input).
template <typename Body>
void ExpectOnlyInputErrors(Body body) {
  auto check_length = [](const std::exception& e) {
    if (std::string(e.what()).size() > 2000) Finding("an error message over 2000 characters");
  };
  try {
    body();
  } catch (const InputError& e) {
    check_length(e);
  } catch (const std::invalid_argument& e) {
    check_length(e);
  } catch (const std::exception& e) {
    Finding(std::string("unexpected exception: ") + e.what());
  }
}

}  // namespace supportbench::fuzz
