// lfctl's offline history: `lfctl history KIND --db FILE` reads a mission database directly and
// read-only with lf_storage, checked and answered exactly like lf-server's get_history.
#include "clients/lfctl/lfctl_history_store.hpp"

#include <chrono>
#include <variant>

#include "fleet_api/api_error.hpp"
#include "fleet_api/api_parse.hpp"
#include "fleet_api/api_requests.hpp"
#include "fleet_api/history_page.hpp"
#include "storage/history_reader.hpp"
#include "storage/storage_error.hpp"

namespace lf::lfctl {
namespace {

using nlohmann::json;

api::GetHistoryRequest parsed_request(const json& request) {
  json line = request;
  line["id"] = 1;
  api::ParseResult parsed = api::parse_request(line.dump());
  if (const auto* error = std::get_if<api::ApiError>(&parsed))
    throw HistoryRequestError(std::string(api::to_string(error->code)), error->message);
  const auto* history =
      std::get_if<api::GetHistoryRequest>(&std::get<api::ParsedRequest>(parsed).request);
  if (!history) throw HistoryRequestError("invalid_argument", "type: expected get_history");
  return *history;
}

}  // namespace

json read_history_page(const std::string& db_file, const json& request) {
  const api::GetHistoryRequest history = parsed_request(request);
  try {
    // lfctl's parser has checked that the file is there; the reader never creates nor writes it.
    storage::HistoryReader reader(db_file, std::chrono::milliseconds(5000),
                                  storage::HistoryReader::Mode::alone);
    auto page = api::history_page(reader, history);
    if (const auto* error = std::get_if<api::ApiError>(&page))
      throw HistoryRequestError(std::string(api::to_string(error->code)), error->message);
    return json::parse(std::get<nlohmann::ordered_json>(page).dump());
  } catch (const storage::StorageError& error) {
    throw HistoryFileError(std::string("--db: ").append(error.what()));
  }
}

}  // namespace lf::lfctl
