// JSON archives for Serialize visitors (core/name_value.h): one list of fields per options
// struct drives both directions.
//   ToJson(options)             an object with every visited field (keys sorted, as nlohmann
//                               orders them), nested structs as nested objects
//   FromJson(json, &options, "source")  reads the same fields; a missing field, a value of
//                               another type, or a name no enum has is InputError naming
//                               source, the field's path and the value. Fields the JSON has
//                               but the struct does not are refused as well.
// Needs nlohmann_json on the include path (sim, bench and tools link it).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>

#include "core/name_value.h"
#include "scenes/scene_io.h"

namespace supportbench {

// Writes visited fields into a JSON object.
class JsonWriteArchive {
 public:
  explicit JsonWriteArchive(nlohmann::json* out) : out_(out) { *out_ = nlohmann::json::object(); }

  template <typename T>
  void Visit(const NameValue<T>& nv) {
    if constexpr (std::is_arithmetic_v<T>) {
      (*out_)[nv.name] = *nv.value;
    } else {
      nlohmann::json nested;
      JsonWriteArchive inner(&nested);
      nv.value->Serialize(&inner);
      (*out_)[nv.name] = std::move(nested);
    }
  }
  template <typename E, typename Names>
  void Visit(const NamedEnum<E, Names>& ne) {
    (*out_)[ne.name] = ne.names->Name(*ne.value);
  }

 private:
  nlohmann::json* out_;
};

// Reads visited fields from a JSON object; errors name `where` (source and field path).
class JsonReadArchive {
 public:
  JsonReadArchive(const nlohmann::json& in, std::string where) : in_(in), where_(std::move(where)) {
    if (!in_.is_object()) Fail("", "must be an object, got " + Excerpt(in_.dump()));
  }
  // After the visits: refuses the fields of the object that no Visit asked for.
  void Finish() const {
    for (const auto& item : in_.items()) {
      if (!seen_.count(item.key())) Fail(item.key(), "is no field here");
    }
  }

  template <typename T>
  void Visit(const NameValue<T>& nv) {
    const nlohmann::json& v = Field(nv.name);
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) Fail(nv.name, "must be true or false, got " + Excerpt(v.dump()));
      *nv.value = v.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!v.is_number_integer()) Fail(nv.name, "must be an integer, got " + Excerpt(v.dump()));
      *nv.value = v.get<T>();
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!v.is_number()) Fail(nv.name, "must be a number, got " + Excerpt(v.dump()));
      *nv.value = v.get<T>();
    } else {
      JsonReadArchive inner(v, Path(nv.name));
      nv.value->Serialize(&inner);
      inner.Finish();
    }
  }
  template <typename E, typename Names>
  void Visit(const NamedEnum<E, Names>& ne) {
    const nlohmann::json& v = Field(ne.name);
    const auto parsed = v.is_string() ? ne.names->Find(v.get<std::string>()) : std::nullopt;
    if (!parsed) {
      Fail(ne.name, "must be one of " + ne.names->Expected() + ", got " + Excerpt(v.dump()));
    }
    *ne.value = *parsed;
  }

 private:
  std::string Path(const std::string& key) const { return where_ + "." + key; }
  const nlohmann::json& Field(const char* key) {
    seen_.insert(key);
    const auto it = in_.find(key);
    if (it == in_.end()) Fail(key, "is missing");
    return *it;
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError("field '" + (key.empty() ? where_ : Path(key)) + "' " + what);
  }

  const nlohmann::json& in_;
  std::string where_;
  std::set<std::string> seen_;
};

template <typename T>
nlohmann::json ToJson(const T& options) {
  nlohmann::json out;
  JsonWriteArchive archive(&out);
  const_cast<T&>(options).Serialize(&archive);  // the writer only reads the fields
  return out;
}

// `where` starts the field paths of messages ("manifest.json: parameters").
template <typename T>
T FromJson(const nlohmann::json& in, const std::string& where, T options = T{}) {
  JsonReadArchive archive(in, where);
  options.Serialize(&archive);
  archive.Finish();
  return options;
}

}  // namespace supportbench
