// Ownership of one Cyclone DDS entity handle (domain, participant, topic, reader, writer, ...).
// Entity deletes its handle, and with it the entity's children, when it goes out of scope.
#pragma once

#include <dds/dds.h>

#include <string_view>

namespace lf::dds {

class Entity {
 public:
  Entity() = default;
  // Takes ownership of the result of a creating call; throws std::runtime_error naming `action`
  // when that call failed.
  Entity(dds_entity_t created, std::string_view action);
  ~Entity();

  Entity(Entity&& other) noexcept;
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }

 private:
  void reset() noexcept;

  dds_entity_t handle_ = 0;
};

}  // namespace lf::dds
