// One batch of samples taken from a reader, in Cyclone's own buffers (a loan).
// LoanedSamples takes them on construction and returns the loan on destruction.
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <vector>

namespace lf::dds {

class LoanedSamples {
 public:
  // Takes (removes) up to max_samples samples from the reader; throws std::runtime_error.
  LoanedSamples(dds_entity_t reader, std::size_t max_samples);
  ~LoanedSamples();

  LoanedSamples(const LoanedSamples&) = delete;
  LoanedSamples& operator=(const LoanedSamples&) = delete;

  std::size_t size() const { return count_; }
  // The IDL C sample, or null for one that carries no data (its instance was disposed).
  const void* data(std::size_t index) const;

 private:
  dds_entity_t reader_;
  std::vector<void*> samples_;
  std::vector<dds_sample_info_t> infos_;
  std::size_t count_ = 0;
};

}  // namespace lf::dds
