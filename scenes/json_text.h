// A JSON value shown in an error message (scenes/ readers only): compact text cut after
// max_chars characters with "...", written without recursing past a fixed depth, so that a
// huge or deeply nested value ("[[[[...", 200000 levels) neither floods the message nor
// overflows the stack (nlohmann's dump() recurses once per level).
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace supportbench {

std::string ShownJson(const nlohmann::json& value, std::size_t max_chars = 80);

}  // namespace supportbench
