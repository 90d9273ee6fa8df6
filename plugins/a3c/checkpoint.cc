#include "a3c/checkpoint.h"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "advat/csv.h"
#include "advat/error.h"

namespace advat::a3c {
namespace {

constexpr char kMagic[8] = {'A', 'D', 'V', 'A', 'T', 'C', 'K', 'P'};

uint64_t fnv1a(const char* data, size_t n) {
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ uint8_t(data[i])) * 1099511628211ull;
  return h;
}

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

void put_floats(std::string& out, const FloatVec& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
}

class Reader {
 public:
  Reader(const std::string& path, const std::string& data) : path_(path), data_(data) {}
  template <typename T>
  T get() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string bytes(size_t n) {
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void floats(FloatVec& v, size_t n) {
    need(n * sizeof(float));
    v.resize(n);
    std::memcpy(v.data(), data_.data() + pos_, n * sizeof(float));
    pos_ += n * sizeof(float);
  }
  size_t pos() const { return pos_; }

 private:
  void need(size_t n) {
    if (n > data_.size() - pos_) throw Error(path_ + ": truncated checkpoint");
  }
  const std::string& path_;
  const std::string& data_;
  size_t pos_ = 0;
};

}  // namespace

const AgentCheckpoint* Checkpoint::find(const std::string& role) const {
  for (const auto& a : agents)
    if (a.role == role) return &a;
  return nullptr;
}

bool is_checkpoint_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[sizeof(kMagic)] = {};
  return in.read(head, sizeof head) && std::memcmp(head, kMagic, sizeof kMagic) == 0;
}

void save_checkpoint(const std::string& path, const Checkpoint& c) {
  YAML::Emitter header;
  header << YAML::BeginMap;
  header << YAML::Key << "global_updates" << YAML::Value << c.global_updates;
  header << YAML::Key << "env_steps" << YAML::Value << c.env_steps;
  header << YAML::Key << "wall_seconds" << YAML::Value << format_number(c.wall_seconds);
  header << YAML::Key << "best_validation_ar" << YAML::Value << format_number(c.best_validation_ar);
  header << YAML::Key << "validations" << YAML::Value << c.validations;
  header << YAML::Key << "agents" << YAML::Value << YAML::BeginSeq;
  for (const auto& a : c.agents) {
    header << YAML::BeginMap;
    header << YAML::Key << "role" << YAML::Value << a.role;
    header << YAML::Key << "observation" << YAML::Value << YAML::Flow << YAML::BeginSeq
           << a.observation.c << a.observation.h << a.observation.w << YAML::EndSeq;
    header << YAML::Key << "num_actions" << YAML::Value << a.num_actions;
    header << YAML::Key << "tracker_aware" << YAML::Value << a.tracker_aware;
    header << YAML::Key << "trp" << YAML::Value << a.trp;
    header << YAML::Key << "num_params" << YAML::Value << a.params.size();
    header << YAML::Key << "adam_step" << YAML::Value << a.adam_step;
    header << YAML::Key << "network" << YAML::Value << YAML::Literal << a.network_yaml;
    header << YAML::EndMap;
  }
  header << YAML::EndSeq;
  header << YAML::Key << "config" << YAML::Value << c.config;
  header << YAML::EndMap;
  const std::string text = header.c_str();

  std::string out(kMagic, sizeof(kMagic));
  put(out, kCheckpointVersion);
  put(out, uint64_t(text.size()));
  out += text;
  for (const auto& a : c.agents) {
    if (a.m.size() != a.params.size() || a.v.size() != a.params.size() ||
        a.vmax.size() != a.params.size())
      throw Error(path + ": inconsistent optimiser state for the " + a.role);
    put_floats(out, a.params), put_floats(out, a.m), put_floats(out, a.v), put_floats(out, a.vmax);
  }
  put(out, fnv1a(out.data(), out.size()));
  write_file_atomic(path, out);
}

Checkpoint load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": no such checkpoint (or it cannot be read)");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string data = ss.str();
  if (data.size() < sizeof(kMagic) || std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0)
    throw Error(path + ": not an advat checkpoint");
  Reader r(path, data);
  r.bytes(sizeof(kMagic));
  const uint32_t version = r.get<uint32_t>();
  if (version != kCheckpointVersion)
    throw Error(fmt::format("{}: checkpoint format v{}, this advat reads v{}", path, version,
                            kCheckpointVersion));
  const uint64_t header_len = r.get<uint64_t>();
  if (header_len > data.size()) throw Error(path + ": truncated checkpoint");
  const std::string text = r.bytes(header_len);
  if (data.size() < sizeof(uint64_t)) throw Error(path + ": truncated checkpoint");
  Checkpoint c;
  size_t left = data.size() - r.pos();  // for the weights
  try {
    YAML::Node h = YAML::Load(text);
    c.global_updates = h["global_updates"].as<int64_t>();
    c.env_steps = h["env_steps"].as<int64_t>();
    c.wall_seconds = h["wall_seconds"].as<double>();
    c.best_validation_ar = h["best_validation_ar"].as<double>();
    c.validations = h["validations"].as<int64_t>();
    c.config = h["config"];
    for (const auto& a : h["agents"]) {
      AgentCheckpoint ac;
      ac.role = a["role"].as<std::string>();
      ac.observation = {a["observation"][0].as<int>(), a["observation"][1].as<int>(),
                        a["observation"][2].as<int>()};
      ac.num_actions = a["num_actions"].as<int>();
      ac.tracker_aware = a["tracker_aware"].as<bool>();
      ac.trp = a["trp"].as<bool>();
      ac.adam_step = a["adam_step"].as<int64_t>();
      ac.network_yaml = a["network"].as<std::string>();
      // Checked against the bytes left before anything is allocated: a corrupt header could
      // ask for any size. Each weight has 4 floats (params, m, v, vmax).
      const size_t n = a["num_params"].as<size_t>();
      if (n > left / (4 * sizeof(float)))
        throw Error(
            fmt::format("{}: truncated checkpoint (its header declares {} weights for the "
                        "{}, more than the file holds)",
                        path, n, ac.role));
      left -= n * 4 * sizeof(float);
      ac.params.resize(n);
      c.agents.push_back(std::move(ac));
    }
  } catch (const YAML::Exception& e) {
    throw Error(path + ": corrupt checkpoint header (" + e.msg + ")");
  }
  for (auto& a : c.agents) {
    const size_t n = a.params.size();
    r.floats(a.params, n), r.floats(a.m, n), r.floats(a.v, n), r.floats(a.vmax, n);
  }
  const size_t body = r.pos();
  const uint64_t stored = r.get<uint64_t>();
  if (r.pos() != data.size()) throw Error(path + ": corrupt checkpoint (trailing bytes)");
  if (stored != fnv1a(data.data(), body))
    throw Error(path + ": corrupt checkpoint (checksum mismatch)");
  return c;
}

}  // namespace advat::a3c
