#include "a3c/nn/spec.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/params.h"

namespace advat::a3c::nn {

namespace {

const std::vector<std::string> kTopKeys = {"encoder", "body", "tracker_aware",
                                           "lstm",    "trp",  "description"};
const std::vector<std::string> kKinds = {"conv", "maxpool", "relu", "fc"};
// Far above any network this CPU trainer can hold; a typo like 1600000 is refused.
constexpr int64_t kMaxSize = 1 << 16, kMaxKernel = 1024;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// The options of one layer kind, as the core's typed parameters (types, ranges, unknown and
// duplicate keys are refused by resolve_params).
ParamSpecs layer_params(const std::string& kind) {
  if (kind == "conv")
    return {ParamSpec::Int("conv", 0, 1, kMaxSize, "output channels"),
            ParamSpec::Int("kernel", 0, 1, kMaxKernel, "kernel size"),
            ParamSpec::Int("stride", 1, 1, kMaxKernel, "stride"),
            ParamSpec::Int("padding", 0, 0, kMaxKernel, "zero padding")};
  if (kind == "maxpool")
    return {ParamSpec::Int("maxpool", 2, 1, kMaxKernel, "window size"),
            ParamSpec::Int("stride", 0, 1, kMaxKernel, "stride (default: the window size)")};
  return {ParamSpec::Int("fc", 0, 1, kMaxSize, "output features")};
}

LayerSpec parse_layer(const ConfigDoc& doc, const YAML::Node& n, const std::string& path) {
  LayerSpec l;
  l.where = doc.where(n, path);
  if (n.IsScalar()) {
    const std::string k = n.Scalar();
    if (k == "relu") {
      l.kind = LayerSpec::Kind::kRelu;
    } else if (k == "maxpool") {
      l.kind = LayerSpec::Kind::kMaxPool;
      l.kernel = l.stride = 2;
    } else {
      throw Error(fmt::format(
          "{}network spec: unknown layer '{}' in '{}'; expected relu, maxpool or a mapping "
          "like {{conv: 16, kernel: 3}}{}",
          l.where, k, path, did_you_mean(k, kKinds)));
    }
    return l;
  }
  if (!n.IsMap()) {
    throw Error(fmt::format("{}network spec: a '{}' entry must be a layer name or a mapping",
                            l.where, path));
  }
  check_unique_keys(doc, n, path, "layer " + path);
  std::string kind;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    for (const auto& k : kKinds) {
      if (key != k) continue;
      if (!kind.empty()) {
        throw Error(fmt::format("{}network spec: layer has both '{}' and '{}'; one per entry",
                                doc.where(kv.first, path), kind, key));
      }
      kind = key;
    }
  }
  if (kind.empty()) {
    throw Error(
        fmt::format("{}network spec: layer entry in '{}' names no layer type; expected "
                    "one of the keys {}",
                    l.where, path, join(kKinds)));
  }
  if (kind == "relu")
    throw Error(fmt::format("{}network spec: relu takes no options; write '- relu'", l.where));
  const Params p = resolve_params(doc, n, path, layer_params(kind), kind + " layer", {});
  if (kind == "conv") {
    l.kind = LayerSpec::Kind::kConv;
    if (!n["kernel"].IsDefined())
      throw Error(fmt::format("{}network spec: conv layer needs 'kernel'", l.where));
    l.size = int(p.get_int("conv"));
    l.kernel = int(p.get_int("kernel"));
    l.stride = int(p.get_int("stride"));
    l.padding = int(p.get_int("padding"));
  } else if (kind == "maxpool") {
    l.kind = LayerSpec::Kind::kMaxPool;
    l.kernel = int(p.get_int("maxpool"));
    l.stride = n["stride"].IsDefined() ? int(p.get_int("stride")) : l.kernel;
  } else {
    l.kind = LayerSpec::Kind::kFc;
    l.size = int(p.get_int("fc"));
  }
  return l;
}

std::vector<LayerSpec> parse_list(const ConfigDoc& doc, const YAML::Node& n,
                                  const std::string& key) {
  if (!n.IsSequence()) {
    throw Error(
        fmt::format("{}network spec: '{}' must be a list of layers", doc.where(n, key), key));
  }
  std::vector<LayerSpec> layers;
  for (size_t i = 0; i < n.size(); ++i)
    layers.push_back(parse_layer(doc, n[i], fmt::format("{}[{}]", key, i)));
  return layers;
}

}  // namespace

const char* kind_name(LayerSpec::Kind k) {
  switch (k) {
    case LayerSpec::Kind::kConv:
      return "conv";
    case LayerSpec::Kind::kMaxPool:
      return "maxpool";
    case LayerSpec::Kind::kRelu:
      return "relu";
    case LayerSpec::Kind::kFc:
      return "fc";
  }
  return "?";
}

NetSpec NetSpec::from_doc(const ConfigDoc& doc) {
  const YAML::Node& root = doc.root();
  if (!root.IsMap()) {
    throw Error(fmt::format("{}network spec must be a mapping with keys {}", doc.where(root, ""),
                            join(kTopKeys)));
  }
  check_keys(doc, root, "", "network spec", kTopKeys);
  const Params p = resolve_params(
      doc, root, "",
      {ParamSpec::Bool("tracker_aware", false, "second input: the tracker's view and action"),
       ParamSpec::Int("lstm", 0, 0, kMaxSize, "LSTM hidden size (0: none)"),
       ParamSpec::Bool("trp", false, "tracker-reward predictor head"),
       ParamSpec::String("description", "", "free text")},
      "network spec", {"encoder", "body"});
  if (!root["encoder"].IsDefined()) {
    throw Error(fmt::format("{}network spec: missing key 'encoder'", doc.where(root, "")));
  }
  NetSpec spec;
  spec.source = doc.source();
  spec.encoder = parse_list(doc, root["encoder"], "encoder");
  if (root["body"].IsDefined()) {
    spec.body = parse_list(doc, root["body"], "body");
    for (const LayerSpec& l : spec.body) {
      if (l.kind != LayerSpec::Kind::kFc && l.kind != LayerSpec::Kind::kRelu) {
        throw Error(fmt::format("{}network spec: 'body' takes fc and relu layers only, got {}",
                                l.where, kind_name(l.kind)));
      }
    }
  }
  spec.tracker_aware = p.get_bool("tracker_aware");
  spec.lstm = int(p.get_int("lstm"));
  spec.trp = p.get_bool("trp");
  return spec;
}

NetSpec NetSpec::parse(const std::string& text, const std::string& source) {
  return from_doc(ConfigDoc::load_string(text, source));
}

NetSpec NetSpec::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot read network spec file", path));
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

}  // namespace advat::a3c::nn
