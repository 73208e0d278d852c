// CAM generation (include/coopdrive/v2x/cam_trigger.hpp, ETSI EN 302 637-2)
// and the outbox rate limit (include/coopdrive/v2x/outbox.hpp).
#include <gtest/gtest.h>

// STL
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include "coopdrive/v2x/cam_trigger.hpp"
#include "coopdrive/v2x/outbox.hpp"

using namespace coopdrive::v2x;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

CamSample at(double t, double x = 0.0, double heading = 0.0, double speed = 10.0, double y = 0.0) {
  return CamSample{t, x, y, heading, speed};
}

// A trigger whose last CAM was at t = 0, (0, 0), heading 0, 10 m/s.
CamTrigger started() {
  CamTrigger t{CamTriggerParams{}};
  EXPECT_EQ(t.update(at(0.0), false), CamReason::kFirst);
  return t;
}

// The ETSI defaults of config/v2x.yaml `cam:`.
CamTriggerParams fromConfig() {
  const YAML::Node c = YAML::LoadFile(std::string(COOPDRIVE_CONFIG_DIR) + "/v2x.yaml")["cam"];
  CamTriggerParams p;
  p.heading_deg = c["heading_deg"].as<double>();
  p.position_m = c["position_m"].as<double>();
  p.speed_mps = c["speed_mps"].as<double>();
  p.min_interval_s = c["min_interval_s"].as<double>();
  p.max_interval_s = c["max_interval_s"].as<double>();
  return p;
}

}  // namespace

TEST(CamTriggerParams, ValidateNamesTheField) {
  EXPECT_NO_THROW(CamTriggerParams{}.validate());
  auto expectThrow = [](CamTriggerParams p, const std::string& field) {
    try {
      p.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CamTriggerParams p;
  p.heading_deg = 0.0;
  expectThrow(p, "heading_deg");
  p = {};
  p.position_m = nan;
  expectThrow(p, "position_m");
  p = {};
  p.speed_mps = -0.5;
  expectThrow(p, "speed_mps");
  p = {};
  p.min_interval_s = 0.0;
  expectThrow(p, "min_interval_s");
  p = {};
  p.max_interval_s = 0.05;  // below min_interval_s
  expectThrow(p, "max_interval_s");
  p = {};
  p.max_interval_s = std::numeric_limits<double>::infinity();
  expectThrow(p, "max_interval_s");
  EXPECT_THROW(CamTrigger{p}, std::invalid_argument);
}

TEST(CamTriggerParams, TheConfigHasTheEtsiValues) {
  const CamTriggerParams p = fromConfig();
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.heading_deg, 4.0);
  EXPECT_DOUBLE_EQ(p.position_m, 4.0);
  EXPECT_DOUBLE_EQ(p.speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(p.min_interval_s, 0.1);
  EXPECT_DOUBLE_EQ(p.max_interval_s, 1.0);
}

TEST(CamTriggerParams, ThePlatoonCamTimeoutOutlastsSeveralLostCamsAtThePlatoonRate) {
  // A platoon peer (capable and with the desire: v2x_interface sends its CAMs at
  // the platoon rate, every min_interval_s, in a platoon and while seeking one)
  // must stay fresh (platoon.yaml cam_timeout) past several lost CAMs.
  const CamTriggerParams p = fromConfig();
  const double cam_timeout =
      YAML::LoadFile(std::string(COOPDRIVE_CONFIG_DIR) + "/platoon.yaml")["cam_timeout"].as<double>();
  EXPECT_GE(cam_timeout, 5.0 * p.min_interval_s);
}

TEST(CamTrigger, TheFirstCamIsGeneratedAtOnce) {
  CamTrigger t{CamTriggerParams{}};
  EXPECT_FALSE(t.last().has_value());
  EXPECT_EQ(t.check(at(3.0), false), CamReason::kFirst);
  EXPECT_FALSE(t.last().has_value()) << "check() does not change the state";
  EXPECT_EQ(t.update(at(3.0), false), CamReason::kFirst);
  ASSERT_TRUE(t.last().has_value());
  EXPECT_DOUBLE_EQ(t.last()->t, 3.0);
}

TEST(CamTrigger, HeadingChangeOfMoreThanFourDegrees) {
  const CamTrigger t = started();
  EXPECT_EQ(t.check(at(0.2, 0.0, 3.9 * kDeg), false), CamReason::kNone);
  EXPECT_EQ(t.check(at(0.2, 0.0, 4.0 * kDeg), false), CamReason::kNone) << "more than 4 deg, not 4";
  EXPECT_EQ(t.check(at(0.2, 0.0, 4.1 * kDeg), false), CamReason::kHeading);
  EXPECT_EQ(t.check(at(0.2, 0.0, -4.1 * kDeg), false), CamReason::kHeading);
  // Across +-pi: 179 deg -> -179 deg is 2 deg, not 358.
  CamTrigger w{CamTriggerParams{}};
  w.update(at(0.0, 0.0, 179.0 * kDeg), false);
  EXPECT_EQ(w.check(at(0.2, 0.0, -179.0 * kDeg), false), CamReason::kNone);
  EXPECT_EQ(w.check(at(0.2, 0.0, -175.0 * kDeg), false), CamReason::kHeading);
  // Headings beyond [-pi, pi] (a yaw summed up over turns) are the same angle.
  EXPECT_EQ(w.check(at(0.2, 0.0, (179.0 + 360.0) * kDeg), false), CamReason::kNone);
}

TEST(CamTrigger, PositionChangeOfMoreThanFourMetres) {
  const CamTrigger t = started();
  EXPECT_EQ(t.check(at(0.3, 3.9), false), CamReason::kNone);
  EXPECT_EQ(t.check(at(0.3, 4.0), false), CamReason::kNone);
  EXPECT_EQ(t.check(at(0.3, 4.1), false), CamReason::kPosition);
  EXPECT_EQ(t.check(at(0.3, 3.0, 0.0, 10.0, 3.0), false), CamReason::kPosition);  // 4.24 m diagonally
  EXPECT_EQ(t.check(at(0.3, -2.0, 0.0, 10.0, 2.0), false), CamReason::kNone);    // 2.83 m
}

TEST(CamTrigger, SpeedChangeOfMoreThanHalfAMetrePerSecond) {
  const CamTrigger t = started();
  EXPECT_EQ(t.check(at(0.3, 0.0, 0.0, 10.4), false), CamReason::kNone);
  EXPECT_EQ(t.check(at(0.3, 0.0, 0.0, 10.5), false), CamReason::kNone);
  EXPECT_EQ(t.check(at(0.3, 0.0, 0.0, 10.6), false), CamReason::kSpeed);
  EXPECT_EQ(t.check(at(0.3, 0.0, 0.0, 9.4), false), CamReason::kSpeed);
}

TEST(CamTrigger, NoCamWithinTheMinimumIntervalWhateverChanged) {
  const CamTrigger t = started();
  const CamSample wild{0.09, 50.0, 0.0, 1.0, 0.0};  // 50 m, 57 deg, -10 m/s: but only 90 ms later
  EXPECT_EQ(t.check(wild, false), CamReason::kNone);
  EXPECT_EQ(t.check(wild, true), CamReason::kNone);
  CamSample later = wild;
  later.t = 0.1;
  EXPECT_EQ(t.check(later, false), CamReason::kHeading);
  // A stamp a rounding error short of 100 ms counts as 100 ms.
  later.t = 0.1 - 1e-9;
  EXPECT_EQ(t.check(later, false), CamReason::kHeading);
}

TEST(CamTrigger, AtMostTheMaximumIntervalWithoutChange) {
  CamTrigger t = started();
  // Standing still: one CAM a second, none in between.
  int generated = 0;
  for (int k = 1; k <= 50; ++k) {  // 5 s at 10 Hz
    const CamReason r = t.update(at(0.1 * k, 0.0, 0.0, 10.0), false);
    if (r != CamReason::kNone) {
      EXPECT_EQ(r, CamReason::kMaxInterval) << "k " << k;
      EXPECT_EQ(k % 10, 0) << "k " << k;
      ++generated;
    }
  }
  EXPECT_EQ(generated, 5);
}

TEST(CamTrigger, ADrivingCarSendsWhenItHasMovedFourMetres) {
  // 9.5 m/s checked every 0.1 s: 0.95 m per check, so a CAM every 0.5 s (the first sample beyond 4 m).
  CamTrigger t = started();
  int generated = 0;
  double last = 0.0;
  for (int k = 1; k <= 30; ++k) {
    const double time = 0.1 * k;
    if (t.update(at(time, 9.5 * time), false) == CamReason::kPosition) {
      EXPECT_NEAR(time - last, 0.5, 1e-9);
      last = time;
      ++generated;
    }
  }
  EXPECT_EQ(generated, 6);
  // 50 m/s: more than 4 m every check, but at most 10 Hz.
  CamTrigger f = started();
  generated = 0;
  for (int k = 1; k <= 40; ++k)  // every 25 ms for 1 s
    if (f.update(at(0.025 * k, 50.0 * 0.025 * k), false) != CamReason::kNone) ++generated;
  EXPECT_EQ(generated, 10);
}

TEST(CamTrigger, PlatooningKeepsTenHertz) {
  CamTrigger t = started();
  int generated = 0;
  for (int k = 1; k <= 20; ++k) {  // standing still, every 50 ms for 2 s
    const CamReason r = t.update(at(0.05 * k), true);
    if (r != CamReason::kNone) {
      EXPECT_EQ(r, CamReason::kPlatoon);
      ++generated;
    }
  }
  EXPECT_EQ(generated, 20 / 2) << "one CAM per 100 ms";
  // Leaving the platoon: back to the dynamics rule (standing still: after 1 s).
  const double t0 = t.last()->t;
  EXPECT_EQ(t.check(at(t0 + 0.5), false), CamReason::kNone);
  EXPECT_EQ(t.check(at(t0 + 0.5), true), CamReason::kPlatoon);
  EXPECT_EQ(t.check(at(t0 + 1.0), false), CamReason::kMaxInterval);
}

TEST(CamTrigger, TheClockGoingBackStartsAgain) {
  CamTrigger t = started();
  t.update(at(100.0, 500.0), false);
  EXPECT_EQ(t.check(at(1.0), false), CamReason::kFirst);  // a new simulation
}

TEST(Outbox, RateStaleAndANewSimulation) {
  EXPECT_THROW(Outbox(0.0), std::invalid_argument);
  EXPECT_THROW(Outbox(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  Outbox o(10.0);
  EXPECT_EQ(o.admit(1.0, 1.0), OutboxVerdict::kSend);
  o.sent(1.0, true);
  EXPECT_EQ(o.admit(1.05, 1.05), OutboxVerdict::kRate);  // within 1 / rate
  EXPECT_EQ(o.admit(1.1 - 1e-9, 1.1), OutboxVerdict::kSend);  // 100 ms up to rounding
  o.sent(1.1, false);  // the socket refused it: not counted, but the rate counts from it
  EXPECT_EQ(o.admit(1.15, 1.15), OutboxVerdict::kRate);
  EXPECT_EQ(o.admit(1.2, 1.45), OutboxVerdict::kStale);  // 250 ms old > 2 / rate
  EXPECT_EQ(o.admit(1.2, 1.4), OutboxVerdict::kSend);    // 200 ms: not yet
  o.refused();  // its encoding failed: the rate still counts from 1.1
  EXPECT_EQ(o.lastSent(), 1.1);
  EXPECT_EQ(o.admit(0.0, 0.0), OutboxVerdict::kSend);  // the clock went back: the last one is forgotten
  EXPECT_EQ(o.sentCount(), 1u);
  EXPECT_EQ(o.skippedRate(), 2u);
  EXPECT_EQ(o.stale(), 1u);
  EXPECT_EQ(o.refusedCount(), 1u);
}
