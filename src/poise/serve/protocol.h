#pragma once
// The wire format of `poise serve` (docs/serve.md), version 1: one request, one reply, each a
// single ZeroMQ message of little-endian fields. Kept apart from the socket so both ends can
// be tested (and written in another language) from this description alone.
//
// Request:  "PSRQ" | u16 version | u16 kind | u32 sequence | then by kind:
//   kCompute:  f64 t | u32 nq | u32 nv | f64 q[nq] | f64 v[nv] | u8 has_ground_force |
//              f64 ground_force[3] if has_ground_force      (t in s; q, v, force as
//              poise::Controller::Compute takes them)
//   kDescribe, kReset, kShutdown: nothing more
// Reply:    "PSRP" | u16 version | u16 status | u32 sequence (the request's, 0 when it could
//           not be read) | then by status:
//   a status below 100 after kCompute (the controller's): u32 nu | f64 tau[nu] |
//              f64 compute_us (tau zero for kWrongSize, kNotFinite, kTimeNotAdvancing)
//   kOk after kDescribe: UTF-8 JSON text to the end (the robot, its sizes and names)
//   kOk after kReset or kShutdown: nothing
//   a status of 100 or more: UTF-8 text to the end, what was wrong with the message
//
// Every request is answered; a malformed one with kBadMessage (never a crash), one of another
// version with kWrongVersion, one whose sequence number is not above the last answered
// compute's with kStale (a late, repeated or reordered state), a state the controller
// refuses with its Status (kWrongSize, kNotFinite, kTimeNotAdvancing; zero torques).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace poise::serve {

inline constexpr char kRequestMagic[4] = {'P', 'S', 'R', 'Q'};
inline constexpr char kReplyMagic[4] = {'P', 'S', 'R', 'P'};
inline constexpr uint16_t kProtocolVersion = 1;
// The largest request read: a robot of 10 000 dofs (a bound against garbage sizes).
inline constexpr uint32_t kMaxStateSize = 10000;

enum class RequestKind : uint16_t { kCompute = 1, kDescribe = 2, kReset = 3, kShutdown = 4 };

enum class ReplyStatus : uint16_t {
  kOk = 0,
  // the controller's statuses (poise::Status) on a well-formed state
  kWrongSize = 1,
  kNotFinite = 2,
  kTimeNotAdvancing = 3,
  kSolverFailed = 4,  // torques are still sent: the last tick's contact wrenches were reused
  kNoContact = 5,     // torques are still sent
  // the message itself
  kBadMessage = 100,
  kWrongVersion = 101,
  kStale = 102,
};
const char* ToString(ReplyStatus s);

struct Request {
  RequestKind kind = RequestKind::kCompute;
  uint32_t sequence = 0;
  double t = 0;
  Eigen::VectorXd q, v;
  bool has_ground_force = false;
  Eigen::Vector3d ground_force = Eigen::Vector3d::Zero();
};

// Reads a request; false (and *error says why) when it is malformed or of another version
// (*version_ok false then). Sizes q and v as the message says (within kMaxStateSize); does
// not allocate when they already have those sizes.
bool DecodeRequest(const void* data, size_t size, Request* out, std::string* error, bool* version_ok);

// Writes a compute request (for clients and tests).
std::vector<uint8_t> EncodeCompute(uint32_t sequence, double t, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& v, const Eigen::Vector3d* ground_force);
std::vector<uint8_t> EncodeSimple(RequestKind kind, uint32_t sequence);

// Writes a reply into *out (resized; no allocation once it has the capacity): the header,
// then the torques and compute time (compute replies) or the text.
void EncodeTorques(ReplyStatus status, uint32_t sequence, const Eigen::VectorXd& tau,
                   double compute_us, std::vector<uint8_t>* out);
void EncodeText(ReplyStatus status, uint32_t sequence, const std::string& text,
                std::vector<uint8_t>* out);

// A reply as a client reads it; false when malformed.
struct Reply {
  ReplyStatus status = ReplyStatus::kOk;
  uint32_t sequence = 0;
  Eigen::VectorXd tau;
  double compute_us = 0;
  std::string text;
};
bool DecodeReply(const void* data, size_t size, bool torques_expected, Reply* out);

}  // namespace poise::serve
