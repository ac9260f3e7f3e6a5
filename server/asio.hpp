// Boost.Asio for the server. Boost 1.74's Asio under C++20 with GCC 12 uses std::exchange
// without including <utility>, so it must come first (measured here).
#pragma once

// clang-format off
#include <utility>
#include <boost/asio.hpp>
// clang-format on
