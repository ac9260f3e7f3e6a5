// One visitor from several lambdas, for std::visit over a std::variant.
// The deduction guide is for compilers without aggregate CTAD (clang 16, used for fuzzing).
#pragma once

namespace lf::base {

template <class... Visitors>
struct Overloaded : Visitors... {
  using Visitors::operator()...;
};
template <class... Visitors>
Overloaded(Visitors...) -> Overloaded<Visitors...>;

}  // namespace lf::base
