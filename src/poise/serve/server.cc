#include "poise/serve/server.h"

#include <chrono>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

namespace poise::serve {

namespace {

ReplyStatus FromStatus(Status s) {
  switch (s) {
    case Status::kOk: return ReplyStatus::kOk;
    case Status::kWrongSize: return ReplyStatus::kWrongSize;
    case Status::kNotFinite: return ReplyStatus::kNotFinite;
    case Status::kTimeNotAdvancing: return ReplyStatus::kTimeNotAdvancing;
    case Status::kSolverFailed: return ReplyStatus::kSolverFailed;
    case Status::kNoContact: return ReplyStatus::kNoContact;
    case Status::kOtherRobot: break;  // (a Simulation's, not a served state's)
  }
  return ReplyStatus::kBadMessage;
}

}  // namespace

Server::Server(const Robot& robot, const ControllerOptions& options, const std::string& endpoint)
    : robot_(robot),
      options_(options),
      controller_(robot, options),
      context_(1),
      socket_(context_, zmq::socket_type::rep),
      tau_(Eigen::VectorXd::Zero(robot.nu())) {
  socket_.set(zmq::sockopt::linger, 0);
  try {
    socket_.bind(endpoint);
  } catch (const zmq::error_t& e) {
    throw std::invalid_argument("poise serve: cannot bind '" + endpoint + "': " + e.what());
  }
  endpoint_ = socket_.get(zmq::sockopt::last_endpoint);
  request_.q.resize(robot.nq());
  request_.v.resize(robot.nv());
}

std::string Server::Describe() const {
  nlohmann::json j;
  j["protocol"] = kProtocolVersion;
  j["robot"] = robot_.name();
  j["preset"] = controller_.preset();
  j["nq"] = robot_.nq();
  j["nv"] = robot_.nv();
  j["nu"] = robot_.nu();
  j["timestep_s"] = robot_.timestep();
  j["position_names"] = robot_.position_names();
  j["velocity_names"] = robot_.velocity_names();
  j["actuator_names"] = robot_.actuator_names();
  j["contact_names"] = robot_.contact_names();
  j["standing_q"] = std::vector<double>(robot_.standing_q().data(),
                                        robot_.standing_q().data() + robot_.standing_q().size());
  return j.dump();
}

bool Server::Answer(const void* data, size_t size, std::vector<uint8_t>* reply) {
  ++answered_;
  bool version_ok = true;
  if (!DecodeRequest(data, size, &request_, &error_, &version_ok)) {
    ++refused_;
    EncodeText(version_ok ? ReplyStatus::kBadMessage : ReplyStatus::kWrongVersion, 0, error_, reply);
    return true;
  }
  const uint32_t seq = request_.sequence;
  switch (request_.kind) {
    case RequestKind::kDescribe:
      EncodeText(ReplyStatus::kOk, seq, Describe(), reply);
      return true;
    case RequestKind::kReset:
      controller_.Reset();
      have_sequence_ = false;
      EncodeText(ReplyStatus::kOk, seq, "", reply);
      return true;
    case RequestKind::kShutdown:
      EncodeText(ReplyStatus::kOk, seq, "", reply);
      return false;
    case RequestKind::kCompute:
      break;
  }
  if (have_sequence_ && seq <= last_sequence_) {
    ++refused_;
    EncodeText(ReplyStatus::kStale, seq,
               "sequence " + std::to_string(seq) + " is not after the last state's, " +
                   std::to_string(last_sequence_) + ": a late, repeated or reordered state",
               reply);
    return true;
  }
  last_sequence_ = seq;
  have_sequence_ = true;
  const Status s = controller_.Compute(request_.t, request_.q, request_.v, tau_,
                                       request_.has_ground_force ? &request_.ground_force : nullptr);
  EncodeTorques(FromStatus(s), seq, tau_, controller_.compute_us(), reply);
  return true;
}

long Server::Serve(const std::atomic<bool>* stop, int poll_ms) {
  std::vector<uint8_t> reply;
  reply.reserve(64 + 8 * static_cast<size_t>(robot_.nu()));
  zmq::message_t message;
  const long before = answered_;
  while (stop == nullptr || !stop->load()) {
    zmq::pollitem_t item{static_cast<void*>(socket_), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(poll_ms)) == 0) continue;  // 0: spins
    if (!socket_.recv(message, zmq::recv_flags::dontwait)) continue;
    const bool go_on = Answer(message.data(), message.size(), &reply);
    socket_.send(zmq::buffer(reply), zmq::send_flags::none);
    if (!go_on) break;
  }
  return answered_ - before;
}

}  // namespace poise::serve
