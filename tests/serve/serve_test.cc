// `poise serve`: the wire format read and written (protocol.h), every kind of bad message
// answered with a status that names the trouble, and a client over a loopback socket getting
// the torques an in-process poise::Controller computes for the same states.

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include "poise/api/controller.h"
#include "poise/serve/protocol.h"
#include "poise/serve/server.h"
#include "support/paths.h"

namespace poise::serve {
namespace {

const Robot& DodoRobot() {
  static const Robot robot(testing::DodoConfig());
  return robot;
}

TEST(ServeProtocol, AComputeRequestReadsBackAsWritten) {
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(19, -1, 1), v = Eigen::VectorXd::LinSpaced(18, 2, 3);
  const Eigen::Vector3d f(1, -2, 39.4);
  const std::vector<uint8_t> m = EncodeCompute(7, 0.125, q, v, &f);
  // header 12, t 8, sizes 8, q and v 37 x 8, flag 1, force 24
  EXPECT_EQ(m.size(), 12u + 8 + 8 + 37 * 8 + 1 + 24);
  Request r;
  std::string error;
  bool version_ok = false;
  ASSERT_TRUE(DecodeRequest(m.data(), m.size(), &r, &error, &version_ok)) << error;
  EXPECT_EQ(r.kind, RequestKind::kCompute);
  EXPECT_EQ(r.sequence, 7u);
  EXPECT_EQ(r.t, 0.125);
  EXPECT_EQ(r.q, q);
  EXPECT_EQ(r.v, v);
  EXPECT_TRUE(r.has_ground_force);
  EXPECT_EQ(r.ground_force, f);
  // an empty state reads as one (the controller then answers it as the wrong size); found by
  // the fuzzer: copying zero doubles into an empty vector's null data
  Request empty;
  const std::vector<uint8_t> e = EncodeCompute(8, 0.5, Eigen::VectorXd(), Eigen::VectorXd(), nullptr);
  ASSERT_TRUE(DecodeRequest(e.data(), e.size(), &empty, &error, &version_ok)) << error;
  EXPECT_EQ(empty.q.size(), 0);
  EXPECT_EQ(empty.v.size(), 0);
}

// Each malformed request is refused with a reason, never read past its end.
TEST(ServeProtocol, MalformedRequestsAreRefusedWithAReason) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(19), v = Eigen::VectorXd::Zero(18);
  const std::vector<uint8_t> good = EncodeCompute(1, 0.0, q, v, nullptr);
  struct Case {
    std::string name;
    std::vector<uint8_t> bytes;
    std::string reason;
    bool version_ok = true;
  };
  std::vector<Case> cases;
  cases.push_back({"empty", {}, "PSRQ"});
  cases.push_back({"text", {'h', 'e', 'l', 'l', 'o'}, "PSRQ"});
  std::vector<uint8_t> v2 = good;
  v2[4] = 2;
  cases.push_back({"version 2", v2, "version 2", false});
  std::vector<uint8_t> kind = good;
  kind[6] = 9;
  cases.push_back({"kind 9", kind, "kind 9"});
  cases.push_back({"cut short", std::vector<uint8_t>(good.begin(), good.end() - 9), "shorter"});
  std::vector<uint8_t> longer = good;
  longer.push_back(0);
  cases.push_back({"a byte too many", longer, "1 bytes after"});
  std::vector<uint8_t> huge = good;
  const uint32_t big = 1u << 30;
  std::memcpy(huge.data() + 20, &big, 4);
  cases.push_back({"nq 2^30", huge, "more than"});
  std::vector<uint8_t> flag = good;
  flag.back() = 2;
  cases.push_back({"flag 2", flag, "has_ground_force is 2"});
  std::vector<uint8_t> describe_extra = EncodeSimple(RequestKind::kDescribe, 3);
  describe_extra.push_back(1);
  cases.push_back({"describe with a body", describe_extra, "no body"});
  for (const Case& c : cases) {
    Request r;
    std::string error;
    bool version_ok = true;
    EXPECT_FALSE(DecodeRequest(c.bytes.data(), c.bytes.size(), &r, &error, &version_ok)) << c.name;
    EXPECT_NE(error.find(c.reason), std::string::npos) << c.name << ": " << error;
    EXPECT_EQ(version_ok, c.version_ok) << c.name;
  }
}

// The socket-free part of the server: each request's reply.
TEST(ServeServer, AnswersStatesAsTheControllerAndRefusesBadOnes) {
  const Robot& robot = DodoRobot();
  Server server(robot, ControllerOptions{}, "tcp://127.0.0.1:*");
  Controller local(robot);
  std::vector<uint8_t> reply;
  Reply r;
  ASSERT_TRUE(server.Answer(EncodeSimple(RequestKind::kDescribe, 1).data(), 12, &reply));
  ASSERT_TRUE(DecodeReply(reply.data(), reply.size(), false, &r));
  EXPECT_EQ(r.status, ReplyStatus::kOk);
  const nlohmann::json d = nlohmann::json::parse(r.text);
  EXPECT_EQ(d.at("nq").get<int>(), 19);
  EXPECT_EQ(d.at("robot").get<std::string>(), "dodo");

  const Eigen::VectorXd q = robot.standing_q(), v = Eigen::VectorXd::Zero(robot.nv());
  Eigen::VectorXd tau(robot.nu());
  uint32_t seq = 10;
  for (int k = 0; k < 300; ++k, ++seq) {  // through the settle phase into balance
    const double t = k * robot.timestep();
    const std::vector<uint8_t> m = EncodeCompute(seq, t, q, v, nullptr);
    server.Answer(m.data(), m.size(), &reply);
    ASSERT_TRUE(DecodeReply(reply.data(), reply.size(), true, &r));
    ASSERT_EQ(r.status, ReplyStatus::kOk) << r.text;
    EXPECT_EQ(r.sequence, seq);
    local.Compute(t, q, v, tau);
    ASSERT_EQ(r.tau, tau) << "tick " << k;
  }
  // the same sequence number again: stale
  const double t_next = 300 * robot.timestep();
  std::vector<uint8_t> m = EncodeCompute(seq - 1, t_next, q, v, nullptr);
  server.Answer(m.data(), m.size(), &reply);
  ASSERT_TRUE(DecodeReply(reply.data(), reply.size(), true, &r));
  EXPECT_EQ(r.status, ReplyStatus::kStale);
  EXPECT_NE(r.text.find("not after"), std::string::npos) << r.text;
  // a time that does not advance: the controller's status, zero torques
  m = EncodeCompute(seq++, 0.0, q, v, nullptr);
  server.Answer(m.data(), m.size(), &reply);
  ASSERT_TRUE(DecodeReply(reply.data(), reply.size(), true, &r));
  EXPECT_EQ(r.status, ReplyStatus::kTimeNotAdvancing);
  EXPECT_EQ(r.tau, Eigen::VectorXd::Zero(robot.nu()));
  // a state of another robot's size
  m = EncodeCompute(seq++, t_next, Eigen::VectorXd::Zero(7), v, nullptr);
  server.Answer(m.data(), m.size(), &reply);
  ASSERT_TRUE(DecodeReply(reply.data(), reply.size(), true, &r));
  EXPECT_EQ(r.status, ReplyStatus::kWrongSize);
  // a NaN
  Eigen::VectorXd bad = v;
  bad(4) = std::numeric_limits<double>::quiet_NaN();
  m = EncodeCompute(seq++, t_next, q, bad, nullptr);
  server.Answer(m.data(), m.size(), &reply);
  ASSERT_TRUE(DecodeReply(reply.data(), reply.size(), true, &r));
  EXPECT_EQ(r.status, ReplyStatus::kNotFinite);
  // garbage and another version
  const char garbage[] = "GET / HTTP/1.1";
  server.Answer(garbage, sizeof(garbage), &reply);
  ASSERT_TRUE(DecodeReply(reply.data(), reply.size(), true, &r));
  EXPECT_EQ(r.status, ReplyStatus::kBadMessage);
  EXPECT_EQ(server.refused(), 2);  // the stale state and the garbage
  // shutdown is answered, and ends the serving
  EXPECT_FALSE(server.Answer(EncodeSimple(RequestKind::kShutdown, seq).data(), 12, &reply));
}

// Over a real loopback socket: a client's states answered, garbage answered, then shut down.
TEST(ServeServer, AClientOverLoopbackGetsTorquesAndCanStopIt) {
  const Robot& robot = DodoRobot();
  Server server(robot, ControllerOptions{}, "tcp://127.0.0.1:*");
  std::atomic<bool> stop{false};
  long served = 0;
  std::thread thread([&] { served = server.Serve(&stop, 20); });
  zmq::context_t ctx(1);
  zmq::socket_t client(ctx, zmq::socket_type::req);
  client.set(zmq::sockopt::linger, 0);
  client.set(zmq::sockopt::rcvtimeo, 5000);
  client.connect(server.endpoint());
  const auto ask = [&](const std::vector<uint8_t>& m, bool torques, Reply* r) {
    client.send(zmq::buffer(m), zmq::send_flags::none);
    zmq::message_t answer;
    const auto got = client.recv(answer, zmq::recv_flags::none);
    return got.has_value() && DecodeReply(answer.data(), answer.size(), torques, r);
  };
  Reply r;
  const Eigen::VectorXd q = robot.standing_q(), v = Eigen::VectorXd::Zero(robot.nv());
  ASSERT_TRUE(ask(EncodeCompute(1, 0.0, q, v, nullptr), true, &r));
  EXPECT_EQ(r.status, ReplyStatus::kOk);
  EXPECT_EQ(r.tau.size(), robot.nu());
  EXPECT_TRUE(ask({'x'}, true, &r));
  EXPECT_EQ(r.status, ReplyStatus::kBadMessage);
  ASSERT_TRUE(ask(EncodeSimple(RequestKind::kShutdown, 2), false, &r));
  EXPECT_EQ(r.status, ReplyStatus::kOk);
  thread.join();
  EXPECT_EQ(served, 3);
}

TEST(ServeServer, AnEndpointThatCannotBeBoundIsAnErrorNamingIt) {
  try {
    Server server(DodoRobot(), ControllerOptions{}, "tcp://no-such-host-name.invalid:1");
    FAIL() << "bound a bad endpoint";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-host-name.invalid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace poise::serve
