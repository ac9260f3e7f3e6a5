#include "storage/storage_error.hpp"

namespace lf::storage {

StorageError::StorageError(const std::string& message, int sqlite_code)
    : std::runtime_error(message), sqlite_code_(sqlite_code) {}

SchemaTooNew::SchemaTooNew(const std::string& message, int found_version, int supported_version)
    : StorageError(message), found_version_(found_version), supported_version_(supported_version) {}

InvalidRecord::InvalidRecord(const std::string& field, const std::string& problem)
    : std::invalid_argument(std::string("storage: ").append(field).append(": ").append(problem)),
      field_(field) {}

}  // namespace lf::storage
