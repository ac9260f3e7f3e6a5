#include "fleet_api/loaned_samples.hpp"

#include <cstdint>

#include "fleet_api/dds_error.hpp"

namespace lf::dds {

LoanedSamples::LoanedSamples(dds_entity_t reader, std::size_t max_samples)
    : reader_(reader), samples_(max_samples, nullptr), infos_(max_samples) {
  // Null buffers ask Cyclone to lend its own.
  const dds_return_t taken = dds_take(reader_, samples_.data(), infos_.data(), max_samples,
                                      static_cast<std::uint32_t>(max_samples));
  check(taken, "take samples");
  count_ = static_cast<std::size_t>(taken);
}

LoanedSamples::~LoanedSamples() {
  if (count_ == 0) return;
  static_cast<void>(dds_return_loan(reader_, samples_.data(), static_cast<std::int32_t>(count_)));
}

const void* LoanedSamples::data(std::size_t index) const {
  return infos_[index].valid_data ? samples_[index] : nullptr;
}

}  // namespace lf::dds
