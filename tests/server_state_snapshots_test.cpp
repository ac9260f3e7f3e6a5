// get_state's shared snapshot (server/state_snapshots.hpp): built once per period however many
// ask, built anew once it is older or invalidated, and the same text for every reader meanwhile;
// and a reply around a serialized result is the reply around the result itself.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "fleet_api/api_json_values.hpp"
#include "fleet_api/api_reply.hpp"
#include "server/state_snapshots.hpp"

namespace lf::server {
namespace {

TEST(StateSnapshots, OneBuildServesEveryReaderWithinThePeriod) {
  StateSnapshots snapshots(std::chrono::milliseconds(200));
  int builds = 0;
  const auto build = [&] { return "{\"n\":" + std::to_string(++builds) + "}"; };
  const auto first = snapshots.current(build);
  std::vector<std::thread> readers;
  std::vector<std::shared_ptr<const std::string>> seen(8);
  for (std::size_t i = 0; i < seen.size(); ++i)
    readers.emplace_back([&, i] { seen[i] = snapshots.current(build); });
  for (auto& reader : readers) reader.join();
  EXPECT_EQ(builds, 1);
  for (const auto& text : seen) EXPECT_EQ(text.get(), first.get());
  snapshots.invalidate();
  EXPECT_EQ(*snapshots.current(build), "{\"n\":2}");
  EXPECT_EQ(*first, "{\"n\":1}");  // a reader's copy outlives the snapshot it came from
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_EQ(*snapshots.current(build), "{\"n\":3}");
}

TEST(StateSnapshots, AReplyAroundTheTextIsTheReplyAroundTheResult) {
  const nlohmann::ordered_json result = {{"time_ms", 5}, {"robots", {{{"robot", "cf01"}}}},
                                         {"name", "quote \" and \u00e9"}};
  for (const api::RequestId& id : {api::RequestId{std::int64_t{7}}, api::RequestId{"a\"b"}})
    EXPECT_EQ(api::ok_reply_text(id, api::dump_line(result)), api::ok_reply(id, result));
}

}  // namespace
}  // namespace lf::server
