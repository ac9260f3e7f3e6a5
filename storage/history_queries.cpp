#include "storage/history_queries.hpp"

#include <algorithm>
#include <charconv>

#include "storage/record_rows.hpp"
#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

// Where one kind of history lives. Every name is a constant: values are always bound.
struct Table {
  const char* name;         // also tags its cursors
  const char* columns;      // what the decoder reads, from column 0
  const char* time_column;  // the paging key: (time, id)
  const char* id_column;
  const char* robot_column;   // nullptr: no robot filter
  const char* choice_column;  // the column `choices` restrict (state, kind), or nullptr
};

constexpr Table kGoals{"goals", kGoalColumns, "created_ms", "seq", "robot", "state"};
constexpr Table kGoalHistory{"goals", kGoalHistoryColumns, "created_ms", "seq", "robot", "state"};
constexpr Table kGoalTransitions{
    "goal_transitions", kGoalTransitionColumns, "time_ms", "seq", "robot", "to_state"};
constexpr Table kPlans{"plans", kPlanColumns, "time_ms", "plan_id", nullptr, nullptr};
constexpr Table kEvents{"events", kEventColumns, "time_ms", "event_id", "robot", "kind"};
constexpr Table kTelemetry{"telemetry", kTelemetryColumns, "time_ms", "seq", "robot", nullptr};

struct Key {
  TimeMs time = 0;
  std::int64_t id = 0;
};

// A bound value: text or an integer. (Not a std::variant: GCC 12 warns falsely about it here.)
struct Value {
  bool is_text = false;
  std::int64_t number = 0;
  std::string text;
};

// The SQL of one page query and the values for its placeholders, in order.
struct Query {
  std::string sql;
  std::vector<Value> values;
  bool filtered = false;

  void where(const std::string& condition) {
    sql.append(filtered ? " AND " : " WHERE ").append(condition);
    filtered = true;
  }
  void add(std::int64_t number) {
    values.push_back({.is_text = false, .number = number, .text = {}});
  }
  void add(std::string text) {
    values.push_back({.is_text = true, .number = 0, .text = std::move(text)});
  }
};

// The decoder's columns come first; the paging key follows them.
int column_count(std::string_view columns) {
  return static_cast<int>(std::count(columns.begin(), columns.end(), ',')) + 1;
}

std::string direction_tag(bool newest_first) {
  return newest_first ? "d" : "a";
}

std::string encode_cursor(const Table& table, bool newest_first, const Key& key) {
  return std::string(table.name)
      .append("/")
      .append(direction_tag(newest_first))
      .append("/")
      .append(std::to_string(key.time))
      .append("/")
      .append(std::to_string(key.id));
}

bool parse_int(std::string_view text, std::int64_t& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

Key decode_cursor(const Table& table, bool newest_first, const std::string& cursor) {
  const std::string prefix =
      std::string(table.name).append("/").append(direction_tag(newest_first)).append("/");
  if (cursor.rfind(prefix, 0) != 0) {
    throw InvalidRecord("history.cursor", std::string("not a cursor of a ")
                                              .append(table.name)
                                              .append(newest_first ? " newest-first" : "")
                                              .append(" query"));
  }
  const std::string_view rest = std::string_view(cursor).substr(prefix.size());
  const std::size_t slash = rest.find('/');
  Key key;
  if (slash == std::string_view::npos || !parse_int(rest.substr(0, slash), key.time) ||
      !parse_int(rest.substr(slash + 1), key.id)) {
    throw InvalidRecord("history.cursor", "malformed");
  }
  return key;
}

void check(const HistoryFilter& filter) {
  if (filter.limit < 1) throw InvalidRecord("history.limit", "must be at least 1");
  if (filter.from_ms && filter.to_ms && *filter.from_ms > *filter.to_ms) {
    throw InvalidRecord("history.from_ms", "after history.to_ms");
  }
}

std::string placeholders(std::size_t count) {
  std::string list;
  for (std::size_t i = 0; i < count; ++i) list.append(i == 0 ? "?" : ", ?");
  return list;
}

Query build(const Table& table, const HistoryFilter& filter,
            const std::vector<std::string>& choices) {
  const std::string time = table.time_column;
  Query query{std::string("SELECT ")
                  .append(table.columns)
                  .append(", ")
                  .append(time)
                  .append(", ")
                  .append(table.id_column)
                  .append(" FROM ")
                  .append(table.name),
              {},
              false};
  if (filter.robot && table.robot_column != nullptr) {
    query.where(std::string(table.robot_column).append(" = ?"));
    query.add(*filter.robot);
  } else if (!filter.robots.empty() && table.robot_column != nullptr) {
    query.where(std::string(table.robot_column)
                    .append(" IN (")
                    .append(placeholders(filter.robots.size()))
                    .append(")"));
    for (const std::string& robot : filter.robots) query.add(robot);
  }
  if (filter.from_ms) {
    query.where(std::string(time).append(" >= ?"));
    query.add(*filter.from_ms);
  }
  if (filter.to_ms) {
    query.where(std::string(time).append(" < ?"));
    query.add(*filter.to_ms);
  }
  if (!choices.empty() && table.choice_column != nullptr) {
    query.where(std::string(table.choice_column)
                    .append(" IN (")
                    .append(placeholders(choices.size()))
                    .append(")"));
    for (const std::string& choice : choices) query.add(choice);
  }
  const char* order = filter.newest_first ? " DESC" : " ASC";
  if (!filter.cursor.empty()) {
    const Key after = decode_cursor(table, filter.newest_first, filter.cursor);
    query.where(std::string("(")
                    .append(time)
                    .append(", ")
                    .append(table.id_column)
                    .append(filter.newest_first ? ") < (?, ?)" : ") > (?, ?)"));
    query.add(after.time);
    query.add(after.id);
  }
  query.sql.append(" ORDER BY ")
      .append(time)
      .append(order)
      .append(", ")
      .append(table.id_column)
      .append(order)
      .append(" LIMIT ?");
  return query;
}

template <typename T, typename Read>
Page<T> run_page(Database& db, const Table& table, const HistoryFilter& filter,
                 const std::vector<std::string>& choices, Read read) {
  check(filter);
  const Query query = build(table, filter, choices);
  const int limit = std::min(filter.limit, kMaxPageSize);
  Statement statement = db.prepare(query.sql);
  int index = 1;
  for (const Value& value : query.values) {
    if (value.is_text) {
      statement.bind(index++, value.text);
    } else {
      statement.bind(index++, value.number);
    }
  }
  statement.bind(index, limit + 1);  // one more than a page: is there a next one?
  Page<T> page;
  const int key_column = column_count(table.columns);
  Key last;
  while (statement.step()) {
    if (static_cast<int>(page.items.size()) == limit) {
      page.next_cursor = encode_cursor(table, filter.newest_first, last);
      break;
    }
    page.items.push_back(read(statement));
    last = {statement.int64(key_column), statement.int64(key_column + 1)};
  }
  return page;
}

template <typename Enum>
std::vector<std::string> names(std::span<const Enum> values) {
  std::vector<std::string> list;
  for (const Enum value : values) list.emplace_back(to_string(value));
  return list;
}

}  // namespace

Page<GoalRecord> query_goals(Database& db, const HistoryFilter& filter,
                             std::span<const GoalState> states) {
  return run_page<GoalRecord>(db, kGoals, filter, names(states), read_goal);
}

Page<GoalHistoryItem> query_goal_history(Database& db, const HistoryFilter& filter,
                                         std::span<const GoalState> states) {
  return run_page<GoalHistoryItem>(db, kGoalHistory, filter, names(states), read_goal_history);
}

Page<GoalTransition> query_goal_transitions(Database& db, const HistoryFilter& filter,
                                            std::span<const GoalState> to_states) {
  return run_page<GoalTransition>(db, kGoalTransitions, filter, names(to_states),
                                  read_goal_transition);
}

Page<PlanRecord> query_plans(Database& db, const HistoryFilter& filter) {
  return run_page<PlanRecord>(db, kPlans, filter, {}, read_plan);
}

Page<EventRecord> query_events(Database& db, const HistoryFilter& filter,
                               std::span<const EventKind> kinds) {
  return run_page<EventRecord>(db, kEvents, filter, names(kinds), read_event);
}

Page<TelemetryRecord> query_telemetry(Database& db, const HistoryFilter& filter) {
  return run_page<TelemetryRecord>(db, kTelemetry, filter, {}, read_telemetry);
}

}  // namespace lf::storage
