#include "poise/serve/protocol.h"

#include <cmath>
#include <cstring>

namespace poise::serve {

namespace {

// Little-endian reads and writes (x86-64 and AArch64 are little-endian; memcpy keeps them
// free of alignment assumptions).
static_assert(sizeof(double) == 8, "f64 is an IEEE double");

class Reader {
 public:
  Reader(const void* data, size_t size) : p_(static_cast<const uint8_t*>(data)), left_(size) {}
  template <typename T>
  bool Get(T* out) {
    if (left_ < sizeof(T)) return false;
    std::memcpy(out, p_, sizeof(T));
    p_ += sizeof(T);
    left_ -= sizeof(T);
    return true;
  }
  bool GetDoubles(double* out, size_t n) {
    if (left_ / sizeof(double) < n) return false;
    if (n == 0) return true;  // out may be null (an empty vector's data())
    std::memcpy(out, p_, n * sizeof(double));
    p_ += n * sizeof(double);
    left_ -= n * sizeof(double);
    return true;
  }
  size_t left() const { return left_; }
  const uint8_t* here() const { return p_; }

 private:
  const uint8_t* p_;
  size_t left_;
};

template <typename T>
void Put(std::vector<uint8_t>* out, T value) {
  const size_t at = out->size();
  out->resize(at + sizeof(T));
  std::memcpy(out->data() + at, &value, sizeof(T));
}

void PutDoubles(std::vector<uint8_t>* out, const double* values, size_t n) {
  const size_t at = out->size();
  out->resize(at + n * sizeof(double));
  if (n > 0) std::memcpy(out->data() + at, values, n * sizeof(double));
}

void PutHeader(std::vector<uint8_t>* out, const char magic[4], uint16_t a, uint32_t sequence) {
  out->insert(out->end(), magic, magic + 4);
  Put<uint16_t>(out, kProtocolVersion);
  Put<uint16_t>(out, a);
  Put<uint32_t>(out, sequence);
}

}  // namespace

const char* ToString(ReplyStatus s) {
  switch (s) {
    case ReplyStatus::kOk: return "ok";
    case ReplyStatus::kWrongSize: return "wrong size";
    case ReplyStatus::kNotFinite: return "not finite";
    case ReplyStatus::kTimeNotAdvancing: return "time not advancing";
    case ReplyStatus::kSolverFailed: return "solver failed";
    case ReplyStatus::kNoContact: return "no contact";
    case ReplyStatus::kBadMessage: return "bad message";
    case ReplyStatus::kWrongVersion: return "wrong version";
    case ReplyStatus::kStale: return "stale";
  }
  return "unknown";
}

bool DecodeRequest(const void* data, size_t size, Request* out, std::string* error,
                   bool* version_ok) {
  *version_ok = true;
  Reader r(data, size);
  char magic[4];
  uint16_t version = 0, kind = 0;
  if (!r.Get(&magic) || std::memcmp(magic, kRequestMagic, 4) != 0) {
    *error = "not a poise serve request (it must start with \"PSRQ\")";
    return false;
  }
  if (!r.Get(&version)) {
    *error = "request cut short in its header";
    return false;
  }
  if (version != kProtocolVersion) {
    *version_ok = false;
    *error = "request of protocol version " + std::to_string(version) + "; this server speaks " +
             std::to_string(kProtocolVersion);
    return false;
  }
  if (!r.Get(&kind) || !r.Get(&out->sequence)) {
    *error = "request cut short in its header";
    return false;
  }
  if (kind < 1 || kind > 4) {
    *error = "unknown request kind " + std::to_string(kind) + " (1 compute, 2 describe, 3 reset, 4 shutdown)";
    return false;
  }
  out->kind = static_cast<RequestKind>(kind);
  if (out->kind != RequestKind::kCompute) {
    if (r.left() != 0) {
      *error = std::to_string(r.left()) + " bytes after a request that has no body";
      return false;
    }
    return true;
  }
  uint32_t nq = 0, nv = 0;
  if (!r.Get(&out->t) || !r.Get(&nq) || !r.Get(&nv)) {
    *error = "compute request cut short before its sizes";
    return false;
  }
  if (nq > kMaxStateSize || nv > kMaxStateSize) {
    *error = "compute request with nq " + std::to_string(nq) + ", nv " + std::to_string(nv) +
             ": more than " + std::to_string(kMaxStateSize);
    return false;
  }
  if (out->q.size() != nq) out->q.resize(nq);
  if (out->v.size() != nv) out->v.resize(nv);
  uint8_t has_force = 0;
  if (!r.GetDoubles(out->q.data(), nq) || !r.GetDoubles(out->v.data(), nv) || !r.Get(&has_force)) {
    *error = "compute request shorter than its nq " + std::to_string(nq) + " and nv " +
             std::to_string(nv) + " say";
    return false;
  }
  if (has_force > 1) {
    *error = "compute request's has_ground_force is " + std::to_string(has_force) + " (0 or 1)";
    return false;
  }
  out->has_ground_force = has_force == 1;
  if (out->has_ground_force && !r.GetDoubles(out->ground_force.data(), 3)) {
    *error = "compute request cut short in its ground force";
    return false;
  }
  if (r.left() != 0) {
    *error = std::to_string(r.left()) + " bytes after the compute request's fields";
    return false;
  }
  return true;
}

std::vector<uint8_t> EncodeCompute(uint32_t sequence, double t, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& v, const Eigen::Vector3d* ground_force) {
  std::vector<uint8_t> out;
  PutHeader(&out, kRequestMagic, static_cast<uint16_t>(RequestKind::kCompute), sequence);
  Put<double>(&out, t);
  Put<uint32_t>(&out, static_cast<uint32_t>(q.size()));
  Put<uint32_t>(&out, static_cast<uint32_t>(v.size()));
  PutDoubles(&out, q.data(), static_cast<size_t>(q.size()));
  PutDoubles(&out, v.data(), static_cast<size_t>(v.size()));
  Put<uint8_t>(&out, ground_force != nullptr ? 1 : 0);
  if (ground_force != nullptr) PutDoubles(&out, ground_force->data(), 3);
  return out;
}

std::vector<uint8_t> EncodeSimple(RequestKind kind, uint32_t sequence) {
  std::vector<uint8_t> out;
  PutHeader(&out, kRequestMagic, static_cast<uint16_t>(kind), sequence);
  return out;
}

void EncodeTorques(ReplyStatus status, uint32_t sequence, const Eigen::VectorXd& tau,
                   double compute_us, std::vector<uint8_t>* out) {
  out->clear();
  PutHeader(out, kReplyMagic, static_cast<uint16_t>(status), sequence);
  Put<uint32_t>(out, static_cast<uint32_t>(tau.size()));
  PutDoubles(out, tau.data(), static_cast<size_t>(tau.size()));
  Put<double>(out, compute_us);
}

void EncodeText(ReplyStatus status, uint32_t sequence, const std::string& text,
                std::vector<uint8_t>* out) {
  out->clear();
  PutHeader(out, kReplyMagic, static_cast<uint16_t>(status), sequence);
  out->insert(out->end(), text.begin(), text.end());
}

bool DecodeReply(const void* data, size_t size, bool torques_expected, Reply* out) {
  Reader r(data, size);
  char magic[4];
  uint16_t version = 0, status = 0;
  if (!r.Get(&magic) || std::memcmp(magic, kReplyMagic, 4) != 0 || !r.Get(&version) ||
      version != kProtocolVersion || !r.Get(&status) || !r.Get(&out->sequence)) {
    return false;
  }
  out->status = static_cast<ReplyStatus>(status);
  out->text.clear();
  if (torques_expected && status < 100) {
    uint32_t nu = 0;
    if (!r.Get(&nu) || nu > kMaxStateSize) return false;
    out->tau.resize(nu);
    if (!r.GetDoubles(out->tau.data(), nu) || !r.Get(&out->compute_us)) return false;
    return r.left() == 0;
  }
  out->text.assign(reinterpret_cast<const char*>(r.here()), r.left());
  return true;
}

}  // namespace poise::serve
