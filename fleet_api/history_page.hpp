// get_history's result (docs/api.md, get_history): one page of recorded goals, plans, events or
// telemetry as JSON, read through a HistoryReader. One home for lf-server over its own store,
// lf-history-server over a recorded one and `lfctl history --db` offline.
#pragma once

#include <nlohmann/json.hpp>
#include <variant>

#include "fleet_api/api_error.hpp"
#include "fleet_api/api_requests.hpp"
#include "storage/history_reader.hpp"

namespace lf::api {

// The result, or not_found for a cursor that is not one of this query's. Storage failures are
// thrown (storage::StorageError, naming the file).
std::variant<nlohmann::ordered_json, ApiError> history_page(storage::HistoryReader& history,
                                                            const GetHistoryRequest& request);

}  // namespace lf::api
