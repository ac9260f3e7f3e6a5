// The TCP API's wire contract in one include: requests, parsing, replies, roles and framing.
// Implements nothing itself; see docs/api.md for the protocol these headers define.
#pragma once

#include "fleet_api/api_access.hpp"
#include "fleet_api/api_error.hpp"
#include "fleet_api/api_json_values.hpp"
#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_line_splitter.hpp"
#include "fleet_api/api_parse.hpp"
#include "fleet_api/api_reply.hpp"
#include "fleet_api/api_request_id.hpp"
#include "fleet_api/api_request_json.hpp"
#include "fleet_api/api_requests.hpp"
#include "fleet_api/api_roles.hpp"
#include "fleet_api/api_shapes.hpp"
#include "fleet_api/api_streams.hpp"
