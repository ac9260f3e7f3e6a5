// Parsers of hello, subscribe and unsubscribe.
#include <limits>

#include "fleet_api/api_limits.hpp"
#include "fleet_api/api_request_parsers.hpp"

namespace lf::api::detail {
namespace {

Stream stream_name(const json& value, const std::string& where) {
  return enum_value<Stream>(value, where, parse_stream, stream_names());
}

// The options a stream does not take are unknown fields of its entry.
std::vector<std::string_view> subscription_fields(Stream stream) {
  std::vector<std::string_view> known{"stream"};
  if (takes_robot_filter(stream)) known.push_back("robots");
  if (takes_rate(stream)) known.push_back("rate_hz");
  return known;
}

StreamSubscription parse_subscription(const json& value, const std::string& where) {
  if (!value.is_object()) {
    fail(where, std::string("expected an object, got ").append(describe(value)));
  }
  const auto name = value.find("stream");
  if (name == value.end()) fail(member(where, "stream"), "missing required field");
  StreamSubscription subscription;
  subscription.stream = stream_name(*name, member(where, "stream"));
  const ObjectFields fields(value, where, subscription_fields(subscription.stream));
  if (const json* robots = fields.optional("robots")) {
    subscription.robots = robot_id_list(*robots, fields.path_of("robots"));
  }
  if (takes_rate(subscription.stream)) {
    const json* rate = fields.optional("rate_hz");
    subscription.rate_hz = rate == nullptr ? kDefaultStateRateHz
                                           : number_in_range(*rate, fields.path_of("rate_hz"),
                                                             kMinStateRateHz, kMaxStateRateHz);
  }
  return subscription;
}

}  // namespace

HelloRequest parse_hello(const json& request) {
  const ObjectFields fields = request_fields(request, {"protocol", "client"});
  HelloRequest hello;
  hello.protocol = integer_in_range(fields.required("protocol"), "protocol", 1,
                                    std::numeric_limits<std::int64_t>::max());
  if (hello.protocol != kProtocolVersion) {
    fail("protocol", std::string("unsupported version ")
                         .append(std::to_string(hello.protocol))
                         .append(" (this server speaks ")
                         .append(std::to_string(kProtocolVersion))
                         .append(")"));
  }
  if (const json* client = fields.optional("client")) {
    hello.client = bounded_string(*client, "client", kMaxClientNameLength);
  }
  return hello;
}

SubscribeRequest parse_subscribe(const json& request) {
  const ObjectFields fields = request_fields(request, {"streams"});
  const json& streams = bounded_list(fields.required("streams"), "streams");
  SubscribeRequest subscribe;
  UniqueNames unique("streams");
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const std::string at = element("streams", i);
    subscribe.streams.push_back(parse_subscription(streams[i], at));
    unique.add(std::string(to_string(subscribe.streams.back().stream)), i, member(at, "stream"));
  }
  return subscribe;
}

UnsubscribeRequest parse_unsubscribe(const json& request) {
  const ObjectFields fields = request_fields(request, {"streams"});
  const json& streams = bounded_list(fields.required("streams"), "streams");
  UnsubscribeRequest unsubscribe;
  UniqueNames unique("streams");
  for (std::size_t i = 0; i < streams.size(); ++i) {
    const std::string at = element("streams", i);
    unsubscribe.streams.push_back(stream_name(streams[i], at));
    unique.add(streams[i].get<std::string>(), i, at);
  }
  return unsubscribe;
}

}  // namespace lf::api::detail
