// Which topic, IDL C type and QoS carry each in-process message type.
// TopicTraits<Message> is specialized for PlanMessage, RobotState, Pose, Command and
// ServerHeartbeat.
#pragma once

#include <dds/dds.h>

#include "fleet_api/lf_fleet.h"
#include "fleet_api/robot_messages.hpp"
#include "fleet_api/topic_qos.hpp"

namespace lf::dds {

template <class Message>
struct TopicTraits;

template <>
struct TopicTraits<fleet::PlanMessage> {
  using Wire = lf_dds_Plan;
  static constexpr const char* name = "lf/plan";
  static const dds_topic_descriptor_t& descriptor() { return lf_dds_Plan_desc; }
  static Qos qos() { return plan_qos(); }
};

template <>
struct TopicTraits<fleet::RobotState> {
  using Wire = lf_dds_RobotState;
  static constexpr const char* name = "lf/robot_state";
  static const dds_topic_descriptor_t& descriptor() { return lf_dds_RobotState_desc; }
  static Qos qos() { return robot_state_qos(); }
};

template <>
struct TopicTraits<fleet::Pose> {
  using Wire = lf_dds_Pose;
  static constexpr const char* name = "lf/pose";
  static const dds_topic_descriptor_t& descriptor() { return lf_dds_Pose_desc; }
  static Qos qos() { return pose_qos(); }
};

template <>
struct TopicTraits<fleet::Command> {
  using Wire = lf_dds_Command;
  static constexpr const char* name = "lf/command";
  static const dds_topic_descriptor_t& descriptor() { return lf_dds_Command_desc; }
  static Qos qos() { return command_qos(); }
};

template <>
struct TopicTraits<fleet::ServerHeartbeat> {
  using Wire = lf_dds_ServerHeartbeat;
  static constexpr const char* name = "lf/heartbeat";
  static const dds_topic_descriptor_t& descriptor() { return lf_dds_ServerHeartbeat_desc; }
  static Qos qos() { return heartbeat_qos(); }
};

}  // namespace lf::dds
