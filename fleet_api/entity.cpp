#include "fleet_api/entity.hpp"

#include <utility>

#include "fleet_api/dds_error.hpp"

namespace lf::dds {

Entity::Entity(dds_entity_t created, std::string_view action)
    : handle_(checked_entity(created, action)) {}

Entity::~Entity() {
  reset();
}

Entity::Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

void Entity::reset() noexcept {
  // A parent deleted first has already deleted this entity; that error is of no interest here.
  if (handle_ > 0) static_cast<void>(dds_delete(handle_));
  handle_ = 0;
}

}  // namespace lf::dds
