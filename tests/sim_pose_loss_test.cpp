// lf-sim's lost poses (PoseLoss): none at 0; the fraction asked for, per robot and independently
// between robots; a robot's losses depend on the seed and its own samples alone (not on which
// other poses come with them); fractions outside [0, 1) are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim_fleet/pose_loss.hpp"

namespace lf::sim {
namespace {

const std::vector<std::string> kFleet = {"cf01", "cf02", "cf03"};

fleet::Pose pose_of(const std::string& robot, fleet::TimeNs stamp) {
  fleet::Pose pose;
  pose.robot = robot;
  pose.stamp = stamp;
  return pose;
}

// Whether each of `samples` batches still held `robot`'s pose after the filter.
std::vector<bool> kept_samples(PoseLoss& loss, const std::vector<std::string>& batch_robots,
                               const std::string& robot, int samples) {
  std::vector<bool> kept;
  for (int k = 0; k < samples; ++k) {
    std::vector<fleet::Pose> batch;
    for (const std::string& id : batch_robots) batch.push_back(pose_of(id, k));
    bool found = false;
    for (const fleet::Pose& pose : loss.filter(batch)) found |= pose.robot == robot;
    kept.push_back(found);
  }
  return kept;
}

TEST(PoseLoss, NothingIsLostAtZero) {
  PoseLoss loss(0, 7, kFleet);
  const std::vector<fleet::Pose> batch = {pose_of("cf01", 1), pose_of("cf02", 1)};
  EXPECT_EQ(loss.filter(batch).size(), 2u);
  EXPECT_EQ(loss.dropped(), 0u);
}

TEST(PoseLoss, LosesTheFractionPerRobotAndIndependentlyBetweenRobots) {
  constexpr int kSamples = 20000;
  constexpr double kFraction = 0.1;
  PoseLoss loss(kFraction, 3, kFleet);
  int lost[2] = {0, 0}, both = 0;
  for (int k = 0; k < kSamples; ++k) {
    bool kept[2] = {false, false};
    for (const fleet::Pose& pose : loss.filter({pose_of("cf01", k), pose_of("cf02", k)}))
      kept[pose.robot == "cf01" ? 0 : 1] = true;
    lost[0] += kept[0] ? 0 : 1;
    lost[1] += kept[1] ? 0 : 1;
    both += !kept[0] && !kept[1] ? 1 : 0;
  }
  // Binomial: 4 standard deviations.
  const double sigma = std::sqrt(kFraction * (1 - kFraction) / kSamples);
  EXPECT_NEAR(lost[0] / double(kSamples), kFraction, 4 * sigma);
  EXPECT_NEAR(lost[1] / double(kSamples), kFraction, 4 * sigma);
  const double p2 = kFraction * kFraction;
  EXPECT_NEAR(both / double(kSamples), p2, 4 * std::sqrt(p2 * (1 - p2) / kSamples));
  EXPECT_EQ(loss.dropped(), static_cast<std::size_t>(lost[0] + lost[1]));
}

TEST(PoseLoss, ARobotsLossesDependOnTheSeedAndItsOwnSamplesAlone) {
  PoseLoss alone(0.5, 11, kFleet), with_others(0.5, 11, kFleet), other_seed(0.5, 12, kFleet);
  const std::vector<bool> a = kept_samples(alone, {"cf02"}, "cf02", 200);
  const std::vector<bool> b = kept_samples(with_others, {"cf01", "cf02", "cf03"}, "cf02", 200);
  const std::vector<bool> c = kept_samples(other_seed, {"cf02"}, "cf02", 200);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(PoseLoss, RefusesFractionsOutsideZeroToOne) {
  EXPECT_THROW(PoseLoss(-0.1, 1, kFleet), std::invalid_argument);
  EXPECT_THROW(PoseLoss(1.0, 1, kFleet), std::invalid_argument);
  EXPECT_THROW(PoseLoss(std::nan(""), 1, kFleet), std::invalid_argument);
  EXPECT_NO_THROW(PoseLoss(0.99, 1, kFleet));
}

TEST(PoseLoss, PosesOfRobotsOutsideTheFleetPass) {
  PoseLoss loss(0.99, 1, kFleet);
  EXPECT_EQ(loss.filter({pose_of("intruder", 1)}).size(), 1u);
}

}  // namespace
}  // namespace lf::sim
