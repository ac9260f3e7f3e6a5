#include "fleet_api/participant.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace lf::dds {
namespace {

std::shared_ptr<const Domain> required(std::shared_ptr<const Domain> domain) {
  if (!domain) throw std::invalid_argument("Participant: domain is null");
  return domain;
}

}  // namespace

Participant::Participant(const DomainConfig& config)
    : Participant(std::make_shared<const Domain>(config)) {}

Participant::Participant(std::shared_ptr<const Domain> domain)
    : domain_(required(std::move(domain))),
      participant_(dds_create_participant(domain_->id(), nullptr, nullptr),
                   "create participant in domain " + std::to_string(domain_->id())) {}

}  // namespace lf::dds
