#pragma once
// `poise serve`: the controller behind a process boundary, for loops that cannot link poise
// (another MuJoCo version, another language). A ZeroMQ REP socket answers each request of
// the wire format in protocol.h (docs/serve.md) with one reply: a state with the torques of
// poise::Controller::Compute, anything else with a status that says what was wrong.

#include <atomic>
#include <memory>
#include <string>

#include <zmq.hpp>

#include "poise/api/controller.h"
#include "poise/serve/protocol.h"

namespace poise::serve {

class Server {
 public:
  // Binds a REP socket to endpoint (e.g. "tcp://127.0.0.1:5555"; "tcp://127.0.0.1:*" picks a
  // free port). Throws std::invalid_argument naming the preset or the endpoint when the
  // controller cannot be built or the socket cannot be bound.
  Server(const Robot& robot, const ControllerOptions& options, const std::string& endpoint);

  // The endpoint bound (the port chosen for a wildcard).
  const std::string& endpoint() const { return endpoint_; }

  // Answers requests until a shutdown request, or until *stop is set (checked every
  // poll_ms milliseconds while idle; 0: the socket is polled without sleeping, which answers
  // sooner and keeps one core busy). Returns the number of requests answered.
  long Serve(const std::atomic<bool>* stop = nullptr, int poll_ms = 100);

  long answered() const { return answered_; }
  long refused() const { return refused_; }  // replies with a status of 100 or more

  // One request's reply (the socket-free part of Serve, for tests): returns false when the
  // request was a shutdown.
  bool Answer(const void* data, size_t size, std::vector<uint8_t>* reply);

 private:
  std::string Describe() const;

  Robot robot_;
  ControllerOptions options_;
  Controller controller_;
  zmq::context_t context_;
  zmq::socket_t socket_;
  std::string endpoint_;
  Request request_;
  Eigen::VectorXd tau_;
  std::string error_;
  uint32_t last_sequence_ = 0;
  bool have_sequence_ = false;
  long answered_ = 0, refused_ = 0;
};

}  // namespace poise::serve
