#include "a3c/nn/spec.h"

#include <fmt/format.h>

#include <algorithm>

#include "advat/error.h"

namespace advat::a3c::nn {

namespace {

const std::vector<std::string> kTopKeys = {"encoder", "body", "tracker_aware",
                                           "lstm",    "trp",  "description"};
const std::vector<std::string> kKinds = {"conv", "maxpool", "relu", "fc"};

std::string at(const std::string& source, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return source + ": ";
  return fmt::format("{}:{}:{}: ", source, m.line + 1, m.column + 1);
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

int get_int(const std::string& source, const YAML::Node& n, const std::string& key, int min) {
  int v = 0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<int>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || v < min) {
    throw Error(fmt::format("{}network spec: '{}' must be an integer >= {}, got '{}'",
                            at(source, n), key, min, n.IsScalar() ? n.Scalar() : "non-scalar"));
  }
  return v;
}

bool get_bool(const std::string& source, const YAML::Node& n, const std::string& key) {
  if (n.IsScalar()) {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
    }
  }
  throw Error(fmt::format("{}network spec: '{}' must be true or false, got '{}'", at(source, n),
                          key, n.IsScalar() ? n.Scalar() : "non-scalar"));
}

LayerSpec parse_layer(const std::string& source, const YAML::Node& n, const std::string& list) {
  LayerSpec l;
  l.where = at(source, n);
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
          l.where, k, list, did_you_mean(k, kKinds)));
    }
    return l;
  }
  if (!n.IsMap()) {
    throw Error(fmt::format("{}network spec: a '{}' entry must be a layer name or a mapping",
                            l.where, list));
  }
  std::string kind;
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    for (const auto& k : kKinds) {
      if (key != k) continue;
      if (!kind.empty()) {
        throw Error(fmt::format("{}network spec: layer has both '{}' and '{}'; one per entry",
                                at(source, kv.first), kind, key));
      }
      kind = key;
    }
  }
  if (kind.empty()) {
    throw Error(
        fmt::format("{}network spec: layer entry in '{}' names no layer type; expected "
                    "one of the keys {}",
                    l.where, list, join(kKinds)));
  }
  std::vector<std::string> options;
  if (kind == "conv") {
    l.kind = LayerSpec::Kind::kConv;
    options = {"conv", "kernel", "stride", "padding"};
  } else if (kind == "maxpool") {
    l.kind = LayerSpec::Kind::kMaxPool;
    options = {"maxpool", "stride"};
  } else if (kind == "fc") {
    l.kind = LayerSpec::Kind::kFc;
    options = {"fc"};
  } else {
    throw Error(fmt::format("{}network spec: relu takes no options; write '- relu'", l.where));
  }
  bool has_stride = false;
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(options.begin(), options.end(), key) == options.end()) {
      throw Error(fmt::format("{}network spec: unknown key '{}' in {} layer; expected {}{}",
                              at(source, kv.first), key, kind, join(options),
                              did_you_mean(key, options)));
    }
    if (key == "conv" || key == "fc") {
      l.size = get_int(source, kv.second, key, 1);
    } else if (key == "kernel" || key == "maxpool") {
      l.kernel = get_int(source, kv.second, key, 1);
    } else if (key == "stride") {
      l.stride = get_int(source, kv.second, key, 1);
      has_stride = true;
    } else if (key == "padding") {
      l.padding = get_int(source, kv.second, key, 0);
    }
  }
  if (l.kind == LayerSpec::Kind::kConv && l.kernel == 0) {
    throw Error(fmt::format("{}network spec: conv layer needs 'kernel'", l.where));
  }
  if (l.kind == LayerSpec::Kind::kMaxPool && !has_stride) l.stride = l.kernel;
  return l;
}

std::vector<LayerSpec> parse_list(const std::string& source, const YAML::Node& n,
                                  const std::string& key) {
  if (!n.IsSequence()) {
    throw Error(fmt::format("{}network spec: '{}' must be a list of layers", at(source, n), key));
  }
  std::vector<LayerSpec> layers;
  for (const auto& item : n) layers.push_back(parse_layer(source, item, key));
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

NetSpec NetSpec::from_yaml(const YAML::Node& root, const std::string& source) {
  if (!root.IsMap()) {
    throw Error(fmt::format("{}network spec must be a mapping with keys {}", at(source, root),
                            join(kTopKeys)));
  }
  NetSpec spec;
  spec.source = source;
  bool has_encoder = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (key == "encoder") {
      spec.encoder = parse_list(source, v, key);
      has_encoder = true;
    } else if (key == "body") {
      spec.body = parse_list(source, v, key);
      for (const LayerSpec& l : spec.body) {
        if (l.kind != LayerSpec::Kind::kFc && l.kind != LayerSpec::Kind::kRelu) {
          throw Error(fmt::format("{}network spec: 'body' takes fc and relu layers only, got {}",
                                  l.where, kind_name(l.kind)));
        }
      }
    } else if (key == "tracker_aware") {
      spec.tracker_aware = get_bool(source, v, key);
    } else if (key == "lstm") {
      spec.lstm = get_int(source, v, key, 0);
    } else if (key == "trp") {
      spec.trp = get_bool(source, v, key);
    } else if (key == "description") {
      // Free text for the reader.
    } else {
      throw Error(fmt::format("{}network spec: unknown key '{}'; expected one of {}{}",
                              at(source, kv.first), key, join(kTopKeys),
                              did_you_mean(key, kTopKeys)));
    }
  }
  if (!has_encoder) {
    throw Error(fmt::format("{}network spec: missing key 'encoder'", at(source, root)));
  }
  return spec;
}

NetSpec NetSpec::parse(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(fmt::format("{}:{}:{}: network spec: bad YAML: {}", source, e.mark.line + 1,
                            e.mark.column + 1, e.msg));
  }
  return from_yaml(root, source);
}

NetSpec NetSpec::load_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(fmt::format("{}: cannot read network spec file", path));
  } catch (const YAML::ParserException& e) {
    throw Error(fmt::format("{}:{}:{}: network spec: bad YAML: {}", path, e.mark.line + 1,
                            e.mark.column + 1, e.msg));
  }
  return from_yaml(root, path);
}

}  // namespace advat::a3c::nn
