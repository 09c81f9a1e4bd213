// Event-stream bound on aliases and expanded size (see yaml_limits.hpp).
#include "io/yaml_limits.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/yaml.h>

#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace hyperspring::io::detail {

namespace {

class SizeCounter : public YAML::EventHandler {
 public:
  // Every node of the document's own takes at least one character of its text: more nodes than
  // that is a parser that no longer advances (yaml-cpp can repeat events on some malformed input).
  explicit SizeCounter(std::size_t text_size) : max_own_(text_size + 16) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    child(mark, nullptr);
    leaf(mark, anchor);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    child(mark, &value);
    leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    child(mark, nullptr);
    if (++aliases_ > kMaxAliases)
      fail(mark, "more than " + std::to_string(kMaxAliases) + " aliases (*name) in one file");
    if (open_anchors_.count(anchor)) fail(mark, "an alias refers to a node that contains it (recursive document)");
    const auto it = sizes_.find(anchor);
    const std::size_t n = it == sizes_.end() ? 1 : it->second;
    alias_added_ += n;
    if (alias_added_ > kMaxExpandedNodes)
      fail(mark, "the document expands to more than " + std::to_string(kMaxExpandedNodes) +
                     " nodes beyond its own (aliases of aliases, a \"billion laughs\")");
    add(n);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor = 0;
    std::size_t size = 1;  // expanded nodes so far, this node included
    bool map = false;
    std::string path;  // key path of this node ("" for the document)
    std::size_t children = 0;
    std::string last_key;
    std::unordered_map<std::string, std::size_t> keys;  // key -> line, maps only
  };

  [[noreturn]] static void fail(const YAML::Mark& mark, const std::string& what) {
    std::ostringstream s;
    s << "YAML document refused at line " << mark.line + 1 << ": " << what << " (limits: " << kMaxAliases
      << " aliases, " << kMaxExpandedNodes << " nodes added by aliases)";
    throw YamlLimitExceeded(s.str());
  }
  // A node inside the innermost open one: a map's keys are checked for repeats.
  void child(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty()) return;
    Open& top = stack_.back();
    const bool is_key = top.map && top.children % 2 == 0;
    ++top.children;
    if (!is_key) return;
    top.last_key = scalar ? *scalar : "?";
    if (!scalar || *scalar == "<<") return;
    const std::size_t line = static_cast<std::size_t>(mark.line) + 1;
    const auto [it, fresh] = top.keys.emplace(*scalar, line);
    if (!fresh) {
      const std::string where = top.path.empty() ? *scalar : top.path + "." + *scalar;
      throw YamlLimitExceeded("duplicate key '" + where + "' at line " + std::to_string(line) +
                              " (first given at line " + std::to_string(it->second) + "); give each key once");
    }
  }
  std::string child_path() const {
    if (stack_.empty()) return "";
    const Open& top = stack_.back();
    if (top.map) return top.path.empty() ? top.last_key : top.path + "." + top.last_key;
    return top.path + "[" + std::to_string(top.children - 1) + "]";
  }
  void add(std::size_t n) {
    if (!stack_.empty()) stack_.back().size += n;
  }
  void own(const YAML::Mark& mark) {
    if (++own_ > max_own_) fail(mark, "the parser reports more nodes than the text has characters (a malformed document)");
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    own(mark);
    add(1);
    if (anchor) sizes_[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    child(mark, nullptr);
    own(mark);
    std::string path = child_path();
    add(1);
    Open o;
    o.anchor = anchor;
    o.map = map;
    o.path = std::move(path);
    stack_.push_back(std::move(o));
    if (anchor) open_anchors_.insert(anchor);
  }
  void close() {
    const Open done = std::move(stack_.back());
    stack_.pop_back();
    if (!stack_.empty()) stack_.back().size += done.size - 1;  // the 1 for the node itself was added on open
    if (done.anchor) {
      open_anchors_.erase(done.anchor);
      sizes_[done.anchor] = done.size;
    }
  }

  std::size_t max_own_, own_ = 0;
  std::size_t aliases_ = 0, alias_added_ = 0;
  std::vector<Open> stack_;
  std::unordered_map<YAML::anchor_t, std::size_t> sizes_;
  std::unordered_set<YAML::anchor_t> open_anchors_;
};

}  // namespace

void check_yaml_limits(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  SizeCounter counter(text.size());
  while (parser.HandleNextDocument(counter)) {
  }
}

std::string normalise_line_breaks(const std::string& text) {
  if (text.find('\r') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out.push_back(text[i]);
    } else {
      out.push_back('\n');
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    }
  }
  return out;
}

YAML::Node load_bounded(const std::string& text) {
  const std::string lf = normalise_line_breaks(text);
  check_yaml_limits(lf);
  return YAML::Load(lf);
}

}  // namespace hyperspring::io::detail
