// The round trip of `poise serve` on loopback at 1 kHz, with the server sleeping on its
// socket between requests and with it spinning (--spin): a server on its own thread (the
// default preset on Dodo), a REQ client sending Dodo's standing state once per millisecond
// (paced by the clock, as a 1 kHz control loop would) for `seconds` s after a second of
// warm-up, timing each request to its reply. Prints the median, p99 and worst round trip,
// and the controller's own time inside it (the reply's compute_us).
//
//   build/bench/serve/poise_serve_bench [seconds=5]

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "poise/api/controller.h"
#include "poise/serve/protocol.h"
#include "poise/serve/server.h"

namespace {

using Clock = std::chrono::steady_clock;

// One measurement: the server sleeping on its socket between requests (poll_ms > 0) or
// spinning on it (poll_ms 0, `poise serve --spin`).
int Measure(const poise::Robot& robot, double seconds, int poll_ms) {
  poise::serve::Server server(robot, poise::ControllerOptions{}, "tcp://127.0.0.1:*");
  std::atomic<bool> stop{false};
  std::thread thread([&] { server.Serve(&stop, poll_ms); });

  zmq::context_t ctx(1);
  zmq::socket_t client(ctx, zmq::socket_type::req);
  client.set(zmq::sockopt::linger, 0);
  client.connect(server.endpoint());
  const Eigen::VectorXd q = robot.standing_q(), v = Eigen::VectorXd::Zero(robot.nv());
  const int warmup = 1000, n = static_cast<int>(seconds * 1000);
  std::vector<double> rtt_us, compute_us;
  rtt_us.reserve(n);
  compute_us.reserve(n);
  poise::serve::Reply reply;
  auto next = Clock::now();
  for (int k = 0; k < warmup + n; ++k) {
    next += std::chrono::microseconds(1000);
    std::this_thread::sleep_until(next);
    const std::vector<uint8_t> m =
        poise::serve::EncodeCompute(static_cast<uint32_t>(k + 1), k * robot.timestep(), q, v, nullptr);
    const auto start = Clock::now();
    client.send(zmq::buffer(m), zmq::send_flags::none);
    zmq::message_t answer;
    if (!client.recv(answer, zmq::recv_flags::none) ||
        !poise::serve::DecodeReply(answer.data(), answer.size(), true, &reply) ||
        reply.status != poise::serve::ReplyStatus::kOk) {
      std::fprintf(stderr, "request %d: no good reply\n", k);
      return 1;
    }
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    if (k >= warmup) {
      rtt_us.push_back(us);
      compute_us.push_back(reply.compute_us);
    }
  }
  client.send(zmq::buffer(poise::serve::EncodeSimple(poise::serve::RequestKind::kShutdown, 0)),
              zmq::send_flags::none);
  zmq::message_t bye;
  (void)client.recv(bye, zmq::recv_flags::none);
  thread.join();
  const auto quantile = [](std::vector<double> x, double p) {
    std::sort(x.begin(), x.end());
    return x[std::min(x.size() - 1, static_cast<size_t>(p * static_cast<double>(x.size())))];
  };
  std::printf("poise serve%s, dodo, loopback at 1 kHz, %d requests: round trip median %.1f us, "
              "p99 %.1f us, max %.1f us; the controller inside it median %.1f us\n",
              poll_ms == 0 ? " --spin" : "", n, quantile(rtt_us, 0.5), quantile(rtt_us, 0.99),
              quantile(rtt_us, 1.0), quantile(compute_us, 0.5));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  if (!(seconds > 0 && seconds <= 600)) {
    std::fprintf(stderr, "seconds must be in (0, 600]\n");
    return 2;
  }
  const poise::Robot robot(std::string(POISE_SOURCE_DIR) + "/models/dodo/dodo.yaml");
  const int sleeping = Measure(robot, seconds, 100);
  return sleeping != 0 ? sleeping : Measure(robot, seconds, 0);
}
