// A named pointer to a field, for Serialize visitors (as Drake's DRAKE_NVP): an options
// struct lists its persistent fields once,
//
//   template <typename Archive>
//   void Serialize(Archive* a) {
//     a->Visit(SB_NVP(t_gt_s));
//     a->Visit(SB_NVP(world));  // a nested struct with its own Serialize
//   }
//
// and every archive (scenes/json_archive.h: JSON out and in) walks that one list.
#pragma once

namespace supportbench {

template <typename T>
struct NameValue {
  const char* name;
  T* value;
};

// A closed-enum field written and read by its name through `names` (core/enum_names.h).
template <typename E, typename Names>
struct NamedEnum {
  const char* name;
  E* value;
  const Names* names;
};

}  // namespace supportbench

#define SB_NVP(field) \
  ::supportbench::NameValue<decltype(field)> { #field, &(field) }
