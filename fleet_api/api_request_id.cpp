#include "fleet_api/api_request_id.hpp"

namespace lf::api {

nlohmann::ordered_json to_json(const RequestId& id) {
  return std::visit([](const auto& value) { return nlohmann::ordered_json(value); }, id);
}

}  // namespace lf::api
