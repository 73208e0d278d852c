// v2x_interface: the AV's V2X radio interface. It binds the AV's port of the
// run's block (src/nodes/v2x_ports.hpp: port_base + v2x_port_offset + 2 + the
// AV's index in scenario.yaml's avs).
//  - Receiving, in the run's step (docs/architecture.md §2.3): the channel
//    releases step t's datagrams (the RSU's and the other AVs') as step frames
//    (v2x/step_frame.hpp); once the step's end frame and all its frames are in,
//    they are decoded in their order and published together as v2x/inbox
//    (stamped t, latched), which the DMM and the tactical decision join by
//    stamp. Each is also published raw (v2x/raw) and decoded on its own topic
//    (v2x/glosa, v2x/lam, v2x/platoon, v2x/cam, stamped with the sender's
//    timestamp) for tools and bags. Datagrams on v2x/replay (a recorded bag's
//    v2x/raw, remapped) and bare ones go into the next inbox. With ~stepped
//    false (no channel in the run) an inbox is published on each /clock tick.
//  - Sending: v2x/out (the tactical decision's, one per cycle t): its CAM and
//    platoon message are encoded and sent from the same socket to the channel's
//    port as step t's frames, then step t's end frame; each kind at most at
//    cam_rate / platoon_rate in simulation time (v2x::Outbox, by the messages'
//    stamps). A CAM goes out only when the ETSI generation rule says so
//    (v2x::CamTrigger, ~cam/*: heading, position, speed change; 0.1 s .. 1 s),
//    every 0.1 s while the AV is platooning. v2x/out of the same step again
//    (the chain republishing) sends the same frames again.
// Everything on the wire is ETSI GeoNetworking + BTP-B (docs/v2x_wire_format.md). From the RSU:
// MAPEM, SPATEM and MAVEN's LAM, read by world::V2xReceiver against the AV's own HD map (the
// MAPEM's lanes matched by geometry, the SPaT and LAM of its lanes turned into the advice of
// v2x/inbox). Between the AVs: the ETSI CAM with MAVEN's awareness message, and MAVEN's platoon
// message (world::AvSender; stations its.av_station_id_base + the AV's index). A datagram of
// the project's old format (magic "CDVX") is dropped and counted (old_format).
// Dropped datagrams are counted by reason, sent ones by type, in /diagnostics.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include "coopdrive/Cam.h"
#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/LaneAdvice.h"
#include "coopdrive/Misbehaviour.h"
#include "coopdrive/PlatoonMessage.h"
#include "coopdrive/V2xDatagram.h"
#include "coopdrive/V2xInbox.h"
#include "coopdrive/V2xOut.h"
#include "coopdrive/common/atomic_file.hpp"
#include "coopdrive/common/json.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/cam_trigger.hpp"
#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/outbox.hpp"
#include "coopdrive/v2x/pcap.hpp"
#include "coopdrive/v2x/sec/secured_frames.hpp"
#include "coopdrive/v2x/step_frame.hpp"
#include "coopdrive/world/av_messages.hpp"
#include "coopdrive/world/v2x_receiver.hpp"
#include "av_context.hpp"
#include "its_config.hpp"
#include "nodelet_of.hpp"
#include "coopdrive/common/run_config.hpp"
#include "ros_params.hpp"
#include "udp.hpp"
#include "v2x_convert.hpp"
#include "v2x_ports.hpp"

namespace coopdrive {
namespace nodes {

namespace {

/// A positive finite rate [Hz] of v2x.yaml. @throws std::invalid_argument naming it
double requireRate(const ros::NodeHandle& pnh, const std::string& name, double r) {
  if (!std::isfinite(r) || !(r > 0.0))
    throw std::invalid_argument("parameter '" + pnh.resolveName(name) + "' must be > 0 [Hz]: " + std::to_string(r));
  return r;
}

/// v2x.yaml's cam: the CAM generation rule. @throws naming a bad value
v2x::CamTriggerParams camTriggerParams(const common::V2xConfig::Cam& c) {
  v2x::CamTriggerParams p;
  p.heading_deg = c.heading_deg;
  p.position_m = c.position_m;
  p.speed_mps = c.speed_mps;
  p.min_interval_s = c.min_interval_s;
  p.max_interval_s = c.max_interval_s;
  p.validate();
  return p;
}

/// ~pki_dir, the run's PKI folder: required with security on.
std::string pkiDir(const ros::NodeHandle& pnh, const common::V2xConfig& c) {
  return c.security.enabled ? requireParam<std::string>(pnh, "pki_dir") : std::string();
}

}  // namespace

class V2xInterfaceRos {
 public:
  V2xInterfaceRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : cfg_(common::readV2xConfig(RosParamSource(pnh))),
        av_id_(requireParam<std::string>(pnh, "av_id")),
        ports_(cfg_.port_base, requireParam<int>(pnh, "v2x_port_offset")),
        scenario_(map::loadScenario(requireParam<std::string>(pnh, "scenario"))),
        av_port_(ports_.av(avIndex(scenario_, av_id_))),
        socket_(av_port_),
        channel_port_(ports_.channel()),
        max_future_skew_(cfg_.max_future_skew),
        report_path_(requireParam<std::string>(pnh, "output_dir") + "/v2x_" + av_id_ + ".json"),
        name_(pnh.getNamespace()),
        cam_(requireRate(pnh, "cam_rate", cfg_.cam_rate)),
        platoon_(requireRate(pnh, "platoon_rate", cfg_.platoon_rate)),
        cam_trigger_(camTriggerParams(cfg_.cam)),
        net_file_(scenario_.net_file),
        projection_(runProjection(cfg_, net_file_)),
        receiver_(loadHdMap(net_file_, pnh.getNamespace()), projection_, receiverParams(cfg_, scenario_)),
        sender_(projection_, runClock(cfg_), stationNames(cfg_, scenario_), stationNames(cfg_, scenario_).stationOf(av_id_)),
        pki_dir_(pkiDir(pnh, cfg_)),
        verifier_(runVerifier(cfg_, scenario_, pki_dir_)) {
    if (cfg_.security.enabled) {
      signer_.emplace(runSigner(cfg_, scenario_, pki_dir_, av_id_));
      ROS_INFO("v2x_interface: %s: signs with its ticket of %s and verifies against its trust store", av_id_.c_str(),
               pki_dir_.c_str());
    } else {
      ROS_WARN("v2x_interface: %s: security off (v2x.yaml security/enabled false): nothing signed or verified",
               av_id_.c_str());
    }
    if (requireParam<bool>(pnh, "pcap")) {  // the ETSI frames it receives, for Wireshark (v2x/pcap.hpp)
      pcap_path_ = requireParam<std::string>(pnh, "output_dir") + "/v2x_" + av_id_ + ".pcap";
      pcap_ = std::make_unique<v2x::PcapWriter>(pcap_path_, runClock(cfg_));
      ROS_INFO("v2x_interface: %s: recording the GeoNetworking frames it receives in %s", av_id_.c_str(),
               pcap_path_.c_str());
    }
    if (!std::isfinite(max_future_skew_) || max_future_skew_ < 0.0)
      throw std::invalid_argument("max_future_skew must be >= 0 [s], got " + std::to_string(max_future_skew_));
    const double poll_period = cfg_.poll_period;
    raw_pub_ = nh.advertise<coopdrive::V2xDatagram>("v2x/raw", 100);
    glosa_pub_ = nh.advertise<coopdrive::GlosaAdvice>("v2x/glosa", 100);
    lam_pub_ = nh.advertise<coopdrive::LaneAdvice>("v2x/lam", 100);
    platoon_pub_ = nh.advertise<coopdrive::PlatoonMessage>("v2x/platoon", 100);
    cam_pub_ = nh.advertise<coopdrive::Cam>("v2x/cam", 100);
    diag_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
    inbox_pub_ = nh.advertise<coopdrive::V2xInbox>("v2x/inbox", 10, true);  // latched: a late subscriber gets it
    replay_sub_ = nh.subscribe("v2x/replay", 100, &V2xInterfaceRos::onReplay, this, stepHints());
    misbehaviour_sub_ = nh.subscribe("v2x/misbehaviour", 1000, &V2xInterfaceRos::onMisbehaviour, this);
    out_sub_ = subscribeStep<coopdrive::V2xOut>(nh, "v2x/out", 10, [this](const coopdrive::V2xOut::ConstPtr& m) { onOut(*m); });
    stepped_ = requireParam<bool>(pnh, "stepped");
    if (!stepped_)  // no channel: the inbox follows the clock (not joined with anyone's sending)
      clock_sub_ = subscribeStep<rosgraph_msgs::Clock>(nh, "/clock", 10, [this](const rosgraph_msgs::Clock::ConstPtr& c) {
        std::lock_guard<std::mutex> lock(decoder_mutex_);
        if (c->clock.toSec() > last_inbox_ + 1e-6) publishInbox(c->clock.toSec(), {});
      });
    // A receive thread blocks on the socket (woken by a datagram, or after poll_period to see a
    // shutdown): no busy polling, which with 20 AVs cost more CPU than their planners.
    const int wait_ms = std::max(1, static_cast<int>(std::lround(poll_period * 1000.0)));
    step_frame_wait_ = cfg_.step_frame_wait;
    if (!(step_frame_wait_ > 0.0)) throw std::invalid_argument("step_frame_wait must be > 0 [s]");
    socket_.setReceiveBuffer(4 << 20);  // a step's release comes as a burst
    rx_ = std::thread([this, wait_ms] {
      while (!stop_ && ros::ok()) {
        if (socket_.waitReadable(wait_ms)) poll();
        takeIncomplete();
      }
    });
    diag_ = nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
      if (pcap_) {
        std::lock_guard<std::mutex> lock(decoder_mutex_);
        pcap_->flush();
      }
      diagnostics();
      writeReport();
    });
    ROS_INFO("v2x_interface: %s on UDP port %d, sends to the channel's port %d", av_id_.c_str(), av_port_,
             channel_port_);
  }

 private:
  // A CAM: is one due by the generation rule? 10 Hz in a platoon and while the AV seeks one
  // (platoon capable and desired): the platoon logic forms from the CAMs it hears, and with
  // the slower rule a follower-to-be missed its predecessor and led a platoon of its own
  // (maps/platoon_string: av3 led av4 instead of joining av2 in one run of two).
  bool due(const coopdrive::Cam& m, v2x::CamReason* why) const {
    const bool platoon_rate = platooning_ || (m.platoon_capable && m.platoon_desire);
    *why = cam_trigger_.check({m.header.stamp.toSec(), m.x, m.y, m.heading, m.speed}, platoon_rate);
    return *why != v2x::CamReason::kNone;
  }
  bool due(const coopdrive::PlatoonMessage&, v2x::CamReason* why) const {
    *why = v2x::CamReason::kNone;
    return true;  // every one the rate lets through
  }
  void generated(const coopdrive::Cam& m, v2x::CamReason why) {
    cam_trigger_.generated({m.header.stamp.toSec(), m.x, m.y, m.heading, m.speed});
    cam_reasons_[static_cast<int>(why)]++;
  }
  void generated(const coopdrive::PlatoonMessage&, v2x::CamReason) {}

  std::vector<std::vector<std::uint8_t>> frames(const coopdrive::Cam& m) const { return sender_.cam(fromMsg(m, av_id_)); }
  std::vector<std::vector<std::uint8_t>> frames(const coopdrive::PlatoonMessage& m) const {
    return {sender_.platoon(fromMsg(m, av_id_))};
  }

  // 1. check age and rate in simulation time (and for a CAM the generation
  // rule), 2. encode (refusal: counted, logged). The GN frames to send (a CAM: MAVEN's awareness
  // message and the CAM), or none.
  template <class Msg>
  std::optional<std::vector<std::vector<std::uint8_t>>> compose(v2x::Outbox& box, const Msg& msg, const char* kind) {
    const double stamp = msg.header.stamp.toSec();
    if (box.admit(stamp, stamp) != v2x::OutboxVerdict::kSend) return std::nullopt;  // the step's own time: never stale
    v2x::CamReason why = v2x::CamReason::kNone;
    if (!due(msg, &why)) {
      not_due_++;
      return std::nullopt;
    }
    std::vector<std::vector<std::uint8_t>> bytes;
    try {
      if (!msg.sender_id.empty() && msg.sender_id != av_id_)
        throw std::invalid_argument("sender_id '" + msg.sender_id + "' is not this AV ('" + av_id_ + "')");
      bytes = frames(msg);
    } catch (const std::invalid_argument& e) {
      box.refused();
      ROS_WARN_THROTTLE(1.0, "v2x_interface: %s: not sending a %s: %s", av_id_.c_str(), kind, e.what());
      return std::nullopt;
    }
    box.sent(stamp, true);
    generated(msg, why);
    return bytes;
  }

  // Step t's sending: its datagrams, then its end frame (the channel waits for it).
  void onOut(const coopdrive::V2xOut& m) {
    const double t = m.header.stamp.toSec();
    if (std::abs(t - last_out_) < 1e-6) {  // the step again: the same frames again
      sendFrames();
      return;
    }
    if (t < last_out_) return;
    last_out_ = t;
    platooning_ = m.platooning;
    std::vector<std::vector<std::uint8_t>> datagrams;
    for (const coopdrive::Cam& c : m.cam)
      if (auto b = compose(cam_, c, "CAM"))
        for (auto& f : *b)
          if (secure(f, t)) {
            cam_bytes_ += f.size();
            datagrams.push_back(std::move(f));
          }
    for (const coopdrive::PlatoonMessage& p : m.platoon)
      if (auto b = compose(platoon_, p, "platoon message"))
        for (auto& f : *b)
          if (secure(f, t)) {
            platoon_bytes_ += f.size();
            datagrams.push_back(std::move(f));
          }
    frames_ = v2x::encodeStep(t, datagrams);
    sendFrames();
  }
  /// With security on, the frame as a secured packet signed with the AV's ticket at t (false: it
  /// could not be signed, not sent).
  bool secure(std::vector<std::uint8_t>& frame, double t) {
    if (!signer_) return true;
    if (certificate_next_.exchange(false)) signer_->sendCertificateNext();
    try {
      frame = v2x::sec::signFrame(*signer_, frame, t);
      signed_++;
      return true;
    } catch (const std::exception& e) {
      sign_failed_++;
      ROS_ERROR_THROTTLE(1.0, "v2x_interface: %s: a frame not signed (not sent): %s", av_id_.c_str(), e.what());
      return false;
    }
  }
  void sendFrames() {
    for (const std::vector<std::uint8_t>& f : frames_)
      if (!socket_.sendTo(channel_port_, f)) {
        send_failed_++;
        ROS_WARN_THROTTLE(1.0, "v2x_interface: %s: send to the channel's port %d failed", av_id_.c_str(), channel_port_);
      }
  }

  // From the channel: step frames, assembled into steps; a step complete: its inbox.
  void poll() {
    std::vector<std::uint8_t> data;
    std::string source;
    while (socket_.receive(data, source)) {
      std::lock_guard<std::mutex> lock(decoder_mutex_);
      const std::optional<v2x::StepFrame> f = v2x::decodeFrame(data.data(), data.size());
      if (!f) {  // not from the step carrier: into the next inbox
        bare_++;
        publishRaw(data, source);
        handle(data, ros::Time::now().toSec(), &pending_);
        continue;
      }
      if (f->kind == v2x::FrameKind::kEnd && std::abs(f->step - last_inbox_) < 1e-6) {
        inbox_pub_.publish(last_inbox_msg_);  // the channel sending the step again: a late subscriber gets it
        continue;
      }
      steps_.add(*f);
      while (const std::optional<double> t = steps_.earliestEnded()) {
        if (!steps_.complete(*t)) break;
        const std::vector<std::vector<std::uint8_t>> datagrams = steps_.take(*t);
        for (const auto& d : datagrams) publishRaw(d, source);
        publishInbox(*t, datagrams);
      }
    }
  }
  // A step whose end frame came but some of whose frames did not (a full socket buffer) for
  // step_frame_wait of wall time: taken without them (counted step_lost), so the run goes on.
  void takeIncomplete() {
    std::lock_guard<std::mutex> lock(decoder_mutex_);
    const std::optional<double> t = steps_.earliestEnded();
    if (!t || steps_.complete(*t)) {
      incomplete_since_.reset();
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!incomplete_since_) incomplete_since_ = now;
    if (std::chrono::duration<double>(now - *incomplete_since_).count() < step_frame_wait_) return;
    incomplete_since_.reset();
    ROS_ERROR("v2x_interface: %s: step %.2f ended without all of its frames for %.1f s: taken without them (lost; "
              "this run is no longer reproducible)", av_id_.c_str(), *t, step_frame_wait_);
    publishInbox(*t, steps_.take(*t));
  }
  void publishRaw(const std::vector<std::uint8_t>& data, const std::string& source) {
    if (raw_pub_.getNumSubscribers() == 0) return;  // a recording (record_glosa.launch) listens
    coopdrive::V2xDatagram raw;
    raw.header.stamp = ros::Time::now();
    raw.source = source;
    raw.data = data;
    raw_pub_.publish(raw);
  }
  /// Step t's inbox: what came outside the steps since the last one, then the step's datagrams
  /// (decoded against t: the same verdicts whatever the receiver's clock says).
  void publishInbox(double t, const std::vector<std::vector<std::uint8_t>>& datagrams) {
    auto inbox = boost::make_shared<coopdrive::V2xInbox>(std::move(pending_));
    pending_ = coopdrive::V2xInbox();
    inbox->header.stamp = ros::Time(t);
    for (const auto& d : datagrams) handle(d, t, inbox.get());
    last_inbox_ = t;
    last_inbox_msg_ = inbox;
    inbox_pub_.publish(last_inbox_msg_);
  }
  void onReplay(const coopdrive::V2xDatagram& d) {
    std::lock_guard<std::mutex> lock(decoder_mutex_);
    handle(d.data, ros::Time::now().toSec(), &pending_);
  }

  // Decoded messages carry the sender's timestamp, not the reception time; each
  // goes on its own topic and into `inbox`. Under decoder_mutex_ (the receive
  // thread, the replay subscription, the clock).
  // Against `now`, the receiver's simulation time: a message from the future would never expire.
  // Before the first /clock the simulation is at 0 s (ros::Time::now() is 0): datagrams
  // already queued on the socket then are judged against 0 s too, not let through
  // unchecked (a forged 1e6 s stamp got in that way, once per run).
  void handle(const std::vector<std::uint8_t>& data, double now, coopdrive::V2xInbox* inbox) {
    inbox->datagrams++;
    if (data.empty()) {  // a frame the link's FCS dropped (v2x/step_frame.hpp)
      bad_fcs_++;
      return;
    }
    if (oldFormat(data)) {  // everything is ETSI now: the old format is not read
      old_format_++;
      return;
    }
    if (pcap_) record(data, now);
    try {
      // Verified first (security on): what fails is dropped, counted by its verdict.
      const v2x::sec::OpenedFrame o = verifier_.open(data.data(), data.size(), now);
      newNeighbour(o);
      if (o.verdict != v2x::sec::Verdict::kOk) {
        ROS_WARN_THROTTLE(5.0, "v2x_interface: %s: a frame dropped: %s (psid %lld, signer %s)", av_id_.c_str(),
                          v2x::sec::toString(o.verdict), static_cast<long long>(o.psid),
                          o.signer.empty() ? "-" : o.signer.c_str());
        return;
      }
      read(o.frame, now, inbox, o.signer);
    } catch (const std::exception& e) {  // the receiver never throws on input; a last guard for the rest
      internal_errors_++;
      ROS_ERROR_THROTTLE(5.0, "v2x_interface: %s: a received frame could not be handled: %s", av_id_.c_str(), e.what());
    }
  }
  void read(const std::vector<std::uint8_t>& data, double now, coopdrive::V2xInbox* inbox, const std::string& signer) {
    world::RxAdvice advice;
    const world::RxVerdict v = receiver_.receive(data.data(), data.size(), now, max_future_skew_, &advice);
    for (v2x::GlosaAdvice& g : advice.glosa) g.signer = signer;  // a misbehaviour report names it
    if (v == world::RxVerdict::kFutureStamp)
      ROS_WARN_THROTTLE(5.0, "v2x_interface: %s: a message stamped beyond %.1f s after the clock (%.2f s): dropped",
                        av_id_.c_str(), max_future_skew_, now);
    if (receiver_.problems().size() > problems_logged_) {
      for (std::size_t i = problems_logged_; i < receiver_.problems().size(); ++i)
        ROS_WARN("v2x_interface: %s: MAPEM %s", av_id_.c_str(), receiver_.problems()[i].c_str());
      problems_logged_ = receiver_.problems().size();
    }
    // The per-type topics are for tools and bags (the stack reads v2x/inbox): published only
    // while someone listens, since a city's RSU sends tens of frames per step to every AV.
    for (const v2x::GlosaAdvice& g : advice.glosa) {
      inbox->glosa.push_back(toMsg(g));
      if (glosa_pub_.getNumSubscribers() > 0) glosa_pub_.publish(inbox->glosa.back());
    }
    for (const v2x::LaneAdvice& l : advice.lam) {
      inbox->lam.push_back(toMsg(l));
      if (lam_pub_.getNumSubscribers() > 0) lam_pub_.publish(inbox->lam.back());
    }
    for (const v2x::PlatoonMessage& p : advice.platoon) {
      inbox->platoon.push_back(toMsg(p));
      if (platoon_pub_.getNumSubscribers() > 0) platoon_pub_.publish(inbox->platoon.back());
    }
    for (const v2x::Cam& c : advice.cam) {
      inbox->cam.push_back(toMsg(c));
      if (cam_pub_.getNumSubscribers() > 0) cam_pub_.publish(inbox->cam.back());
    }
  }

  /// A new neighbour (a ticket first verified, or a signer this AV does not know yet): the AV's
  /// next message carries its ticket, so the neighbour can verify it at once (TS 103 097 7.1.1)
  /// rather than dropping its messages until the next second's ticket.
  void newNeighbour(const v2x::sec::OpenedFrame& o) {
    if (!signer_) return;
    const bool unknown = o.verdict == v2x::sec::Verdict::kUnknownSigner;
    if (!unknown && !(o.verdict == v2x::sec::Verdict::kOk && !o.signer.empty())) return;
    if (!unknown && !neighbours_.insert(o.signer).second) return;
    if (neighbours_.size() > 4096) neighbours_.clear();  // a flood of forged tickets: forget, at worst send tickets
    certificate_next_ = true;  // the signer is onOut's: it takes the flag there
    new_neighbours_++;
  }

  /// The world model's report of an advice contradicting the light (tactical_decision).
  void onMisbehaviour(const coopdrive::Misbehaviour& m) {
    std::lock_guard<std::mutex> lock(decoder_mutex_);
    misbehaviour_count_++;
    misbehaviour_by_signer_[m.signer.empty() ? "unsigned" : m.signer]++;
    if (misbehaviour_.size() < kMisbehaviourKept) misbehaviour_.push_back(m);
  }

  /// Into the pcap: the frame as it came, from its sender's GN_ADDR MID (0 if it does not decode).
  void record(const std::vector<std::uint8_t>& data, double t) {
    std::uint64_t mid = 0;
    try {
      mid = v2x::gn::decode(data).source.address.mid;
    } catch (const v2x::gn::DecodeError&) {  // recorded as it came: Wireshark shows what is wrong
    }
    pcap_->write({t, data, mid});
  }

  /// The project's old format (its datagrams began with the magic "CDVX", 0x58564443 little-endian).
  static bool oldFormat(const std::vector<std::uint8_t>& d) {
    return d.size() >= 4 && (d[0] | d[1] << 8 | d[2] << 16 | static_cast<std::uint32_t>(d[3]) << 24) == 0x58564443u;
  }

  /// <output_dir>/v2x_<av>.json: accepted, dropped by reason, sent (via a temporary file).
  void writeReport() {
    std::lock_guard<std::mutex> lock(decoder_mutex_);
    std::ostringstream j;
    // accepted: frames the ETSI receiver read; dropped by reason: its verdicts, the old format's
    // datagrams and the frames whose FCS failed.
    using world::RxVerdict;
    const auto its = [&](RxVerdict v) { return receiver_.count(v); };
    std::uint64_t dropped_total = old_format_ + bad_fcs_ + internal_errors_;
    for (int v = 1; v < static_cast<int>(RxVerdict::kCount); ++v) dropped_total += its(static_cast<RxVerdict>(v));
    using v2x::sec::Verdict;
    const auto sec = [&](int v) { return verifier_.count(static_cast<Verdict>(v)); };
    for (int v = 1; v < static_cast<int>(Verdict::kCount); ++v) dropped_total += sec(v);
    j << "{\"av\": \"" << av_id_ << "\", \"station\": " << sender_.station() << ", \"accepted\": "
      << its(RxVerdict::kAccepted) << ", \"dropped\": {";
    for (int v = 1; v < static_cast<int>(RxVerdict::kCount); ++v)
      j << (v > 1 ? ", " : "") << "\"" << world::toString(static_cast<RxVerdict>(v)) << "\": " << its(static_cast<RxVerdict>(v));
    j << ", \"old_format\": " << old_format_ << ", \"bad_fcs\": " << bad_fcs_ << ", \"internal_error\": " << internal_errors_;
    for (int v = 1; v < static_cast<int>(Verdict::kCount); ++v)
      j << ", \"sec_" << v2x::sec::toString(static_cast<Verdict>(v)) << "\": " << sec(v);
    j << "}, \"dropped_total\": " << dropped_total << ", \"sent_cam\": " << cam_.sentCount()
      << ", \"sent_platoon\": " << platoon_.sentCount() << ", \"send_failed\": " << send_failed_
      << ", \"cam_not_due\": " << not_due_ << ", \"bare\": " << bare_ << ", \"step_lost\": " << steps_.lost()
      << ", \"step_late\": " << steps_.late() << ", \"inboxes_last\": " << last_inbox_ << ", \"old_format\": "
      << old_format_ << ", \"bad_fcs\": " << bad_fcs_ << ", \"sent_cam_bytes\": " << cam_bytes_
      << ", \"sent_platoon_bytes\": " << platoon_bytes_ << ", \"its\": {";
    for (int v = 0; v < static_cast<int>(world::RxVerdict::kCount); ++v)
      j << (v ? ", " : "") << "\"" << world::toString(static_cast<world::RxVerdict>(v))
        << "\": " << receiver_.count(static_cast<world::RxVerdict>(v));
    j << "}, \"mapem_intersections_matched\": " << receiver_.intersectionsMatched()
      << ", \"mapem_lanes_matched\": " << receiver_.lanesMatched() << ", \"pcap\": \"" << pcap_path_
      << "\", \"pcap_frames\": " << (pcap_ ? pcap_->written() : 0) << ", \"mapem_problems\": [";
    for (std::size_t i = 0; i < receiver_.problems().size(); ++i)
      j << (i ? ", " : "") << "\"" << receiver_.problems()[i] << "\"";
    j << "], \"cam_reasons\": {";
    for (int r = 1; r < static_cast<int>(v2x::CamReason::kCount); ++r)
      j << (r > 1 ? ", " : "") << "\"" << v2x::toString(static_cast<v2x::CamReason>(r)) << "\": " << cam_reasons_[r];
    // Security (docs/security.md): the verdicts of what came, what was signed, the misbehaviour found.
    j << "}, \"security\": {\"enabled\": " << (cfg_.security.enabled ? "true" : "false") << ", \"pki_dir\": "
      << common::jsonQuoted(pki_dir_) << ", \"verdicts\": {";
    for (int v = 0; v < static_cast<int>(Verdict::kCount); ++v)
      j << (v ? ", " : "") << "\"" << v2x::sec::toString(static_cast<Verdict>(v)) << "\": " << sec(v);
    j << "}, \"unverified\": " << verifier_.unverified() << ", \"ecdsa_verifications\": "
      << verifier_.verifier().ecdsaVerifications() << ", \"tickets_known\": " << verifier_.verifier().ticketsKnown()
      << ", \"signed\": " << signed_.load() << ", \"sign_failed\": " << sign_failed_.load()
      << ", \"new_neighbours\": " << new_neighbours_ << ", \"ticket\": "
      << common::jsonQuoted(signer_ ? v2x::sec::signerLabel(av_id_, signer_->digest()) : std::string())
      << "}, \"misbehaviour\": {\"count\": " << misbehaviour_count_ << ", \"by_signer\": {";
    bool first = true;
    for (const auto& [who, n] : misbehaviour_by_signer_) {
      j << (first ? "" : ", ") << common::jsonQuoted(who) << ": " << n;
      first = false;
    }
    j << "}, \"reports\": [";
    for (std::size_t i = 0; i < misbehaviour_.size(); ++i) {
      const coopdrive::Misbehaviour& m = misbehaviour_[i];
      j << (i ? ", " : "") << "{\"t\": " << common::jsonNumber(m.header.stamp.toSec()) << ", \"message_stamp\": "
        << common::jsonNumber(m.message_stamp) << ", \"reason\": " << common::jsonQuoted(m.reason)
        << ", \"signer\": " << common::jsonQuoted(m.signer) << ", \"intersection\": "
        << common::jsonQuoted(m.intersection_id) << ", \"ingress_lane\": " << common::jsonQuoted(m.ingress_lane)
        << ", \"advised\": \"" << v2x::toString(static_cast<v2x::SignalPhase>(m.advised_phase)) << "\", \"seen\": \""
        << v2x::toString(static_cast<v2x::SignalPhase>(m.seen_phase)) << "\"}";
    }
    j << "]}}\n";
    if (!common::writeFileAtomically(report_path_, j.str()))
      ROS_ERROR_THROTTLE(10.0, "v2x_interface: cannot write %s", report_path_.c_str());
  }

 public:
  void finalReport() { writeReport(); }

 private:
  void diagnostics() {
    std::lock_guard<std::mutex> lock(decoder_mutex_);
    diagnostic_msgs::DiagnosticArray d;
    d.header.stamp = ros::Time::now();
    diagnostic_msgs::DiagnosticStatus st;
    st.name = name_;
    const std::uint64_t sent = cam_.sentCount() + platoon_.sentCount();
    std::uint64_t its_dropped = 0;
    for (int v = 1; v < static_cast<int>(world::RxVerdict::kCount); ++v)
      its_dropped += receiver_.count(static_cast<world::RxVerdict>(v));
    for (int v = 1; v < static_cast<int>(v2x::sec::Verdict::kCount); ++v)
      its_dropped += verifier_.count(static_cast<v2x::sec::Verdict>(v));
    const bool trouble = its_dropped + old_format_ + bad_fcs_ + internal_errors_ + misbehaviour_count_ > 0 || send_failed_ > 0 ||
                         cam_.refusedCount() + platoon_.refusedCount() > 0;
    st.level = trouble ? st.WARN : st.OK;
    st.message = std::to_string(receiver_.count(world::RxVerdict::kAccepted)) + " accepted, " +
                 std::to_string(its_dropped + old_format_ + bad_fcs_) + " dropped, " + std::to_string(sent) + " sent";
    auto add = [&](const std::string& key, std::uint64_t value) {
      diagnostic_msgs::KeyValue kv;
      kv.key = key;
      kv.value = std::to_string(value);
      st.values.push_back(kv);
    };
    add("sent_cam", cam_.sentCount());
    add("sent_platoon", platoon_.sentCount());
    add("stale_cam", cam_.stale());
    add("stale_platoon", platoon_.stale());
    add("skipped_rate_cam", cam_.skippedRate());
    add("skipped_rate_platoon", platoon_.skippedRate());
    add("refused_cam", cam_.refusedCount());
    add("refused_platoon", platoon_.refusedCount());
    add("cam_not_due", not_due_);
    for (int r = 1; r < static_cast<int>(v2x::CamReason::kCount); ++r)
      add(std::string("cam_") + v2x::toString(static_cast<v2x::CamReason>(r)), cam_reasons_[r]);
    add("send_failed", send_failed_);
    add("old_format", old_format_);
    add("bad_fcs", bad_fcs_);
    add("internal_error", internal_errors_);
    for (int v = 0; v < static_cast<int>(world::RxVerdict::kCount); ++v)
      add(std::string("its_") + world::toString(static_cast<world::RxVerdict>(v)), receiver_.count(static_cast<world::RxVerdict>(v)));
    add("mapem_lanes_matched", receiver_.lanesMatched());
    for (int v = 0; v < static_cast<int>(v2x::sec::Verdict::kCount); ++v)
      add(std::string("sec_") + v2x::sec::toString(static_cast<v2x::sec::Verdict>(v)),
          verifier_.count(static_cast<v2x::sec::Verdict>(v)));
    add("misbehaviour", misbehaviour_count_);
    d.status.push_back(st);
    diag_pub_.publish(d);
  }

  const common::V2xConfig cfg_;  // first: the members below are built from it
  std::string av_id_;
  V2xPorts ports_;
  map::Scenario scenario_;
  int av_port_;
  UdpSocket socket_;  // bound to the AV's port: receives from, and sends to, the channel
  int channel_port_;
  double max_future_skew_;  // [s]
  std::string report_path_;
  std::string name_;  ///< the node's: /<av>/v2x_interface (a nodelet or a process)
  v2x::Outbox cam_, platoon_;
  v2x::CamTrigger cam_trigger_;
  std::string net_file_;
  std::shared_ptr<const map::Projection> projection_;  // the run's (after net_file_)
  world::V2xReceiver receiver_;  // every ETSI frame received (after projection_)
  world::AvSender sender_;       // this AV's CAM and platoon frames
  std::string pki_dir_;          // the run's PKI ("" with security off)
  v2x::sec::FrameVerifier verifier_;  // every frame received, before the receiver (under decoder_mutex_)
  std::optional<v2x::sec::Signer> signer_;  // security on: the AV's ticket
  std::atomic<std::uint64_t> signed_{0}, sign_failed_{0};  // onOut's thread; read by the report's
  std::set<std::string> neighbours_;  // tickets verified so far (under decoder_mutex_)
  std::uint64_t new_neighbours_ = 0;  // times the next message was to carry the ticket
  std::atomic<bool> certificate_next_{false};  // set by the receive side, taken by secure()
  std::vector<coopdrive::Misbehaviour> misbehaviour_;  // the first kMisbehaviourKept reports
  std::map<std::string, std::uint64_t> misbehaviour_by_signer_;
  std::uint64_t misbehaviour_count_ = 0;
  static constexpr std::size_t kMisbehaviourKept = 200;
  std::size_t problems_logged_ = 0;
  std::uint64_t old_format_ = 0;  // GLOSA / LAM datagrams of the old format: dropped
  std::uint64_t bad_fcs_ = 0;     // frames whose FCS failed (the channel's corruption)
  std::uint64_t internal_errors_ = 0;  // frames whose handling threw (a bug: logged, never a crash)
  std::string pcap_path_;
  std::unique_ptr<v2x::PcapWriter> pcap_;  // ~pcap: the ETSI frames received (under decoder_mutex_)
  bool platooning_ = false;  // the tactical decision's (v2x/out): CAMs at 10 Hz while platooning
  bool stepped_ = true;      // the channel releases steps (false: no channel, the inbox follows /clock)
  double last_out_ = -1e300;   // [s] the last step sent
  std::vector<std::vector<std::uint8_t>> frames_;  // its frames, to send again
  v2x::StepAssembler steps_;   // the channel's frames
  coopdrive::V2xInbox pending_;  // what came outside the steps (replay, bare datagrams): the next inbox's
  double last_inbox_ = -1e300;   // [s]
  coopdrive::V2xInbox::ConstPtr last_inbox_msg_;
  std::uint64_t bare_ = 0;       // datagrams without a step frame
  double step_frame_wait_ = 1.0;  // [s] wall time
  std::optional<std::chrono::steady_clock::time_point> incomplete_since_;
  std::uint64_t not_due_ = 0;  // CAMs the generation rule did not send
  std::uint64_t cam_reasons_[static_cast<int>(v2x::CamReason::kCount)] = {};
  std::uint64_t send_failed_ = 0;
  std::uint64_t cam_bytes_ = 0, platoon_bytes_ = 0;  // [bytes] GN frames generated (a CAM: with its awareness message)
  ros::Publisher raw_pub_, glosa_pub_, lam_pub_, platoon_pub_, cam_pub_, inbox_pub_, diag_pub_;
  ros::Subscriber replay_sub_, out_sub_, clock_sub_, misbehaviour_sub_;
  ros::WallTimer diag_;
  std::mutex decoder_mutex_;
  std::atomic<bool> stop_{false};
  std::thread rx_;  // last: started after everything it uses, joined first

 public:
  ~V2xInterfaceRos() {
    // Nothing may call in while the members go: the timer and the subscriptions first, then the
    // receive thread (the mutex they lock is destroyed after them).
    diag_.stop();
    replay_sub_.shutdown();
    misbehaviour_sub_.shutdown();
    out_sub_.shutdown();
    clock_sub_.shutdown();
    stop_ = true;
    if (rx_.joinable()) rx_.join();
  }
};

}  // namespace nodes
}  // namespace coopdrive

// init, construct, spin; then the final report (the counters at shutdown): runNode alone,
// NodeletOf's destructor in the AV's process (both call finalReport()).
COOPDRIVE_NODE(coopdrive::nodes::V2xInterfaceRos, v2x_interface)
