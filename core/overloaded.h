// Overloaded{lambdas...}: one visitor from several lambdas, for std::visit over the closed
// shape variant (core/geometry.h) and others.
#pragma once

namespace supportbench {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace supportbench
