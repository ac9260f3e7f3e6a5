// Answers one validated API request against the running server (docs/api.md): checks the token's
// role, robots and state, applies the request and builds its reply line.
#pragma once

#include <string>

#include "fleet_api/api_requests.hpp"
#include "server/client_connection.hpp"

namespace lf::server {

class FleetServer;

std::string handle_request(FleetServer& server, const api::ParsedRequest& request,
                           ClientConnection& connection);

}  // namespace lf::server
