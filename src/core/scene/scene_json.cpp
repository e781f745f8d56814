#include "scene/scene_json.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "a3/stepper_registry.h"
#include "scene/did_you_mean.h"
#include "scene/printable.h"

namespace a3 {

namespace {

using Json = nlohmann::ordered_json;

/// At most `limit` characters of j as compact JSON, then "...". Walks j with an explicit stack
/// and stops as soon as the text is long enough: bounded work and no recursion, whatever the
/// value holds.
/// The text each floating-point number of the file being parsed was written as ("2e6", not
/// the 2000000.0 nlohmann prints), by its node in the parsed value: messages quote numbers as
/// the user wrote them. Set while parseScene reads a file (WrittenNumbers, below).
thread_local const std::unordered_map<const Json*, std::string>* tWritten = nullptr;

std::string preview(const Json& j, std::size_t limit = 40) {
  // A string shows at most limit bytes (invalid UTF-8 after the cut is replaced, not thrown).
  auto leaf = [&](const Json& v) {
    if (v.is_number_float() && tWritten) {
      const auto it = tWritten->find(&v);
      if (it != tWritten->end()) return it->second;
    }
    if (!v.is_string()) return v.dump();
    const std::string& s = v.get_ref<const std::string&>();
    return Json(s.size() > limit ? s.substr(0, limit) : s)
        .dump(-1, ' ', false, Json::error_handler_t::replace);
  };
  struct Frame {
    const Json* node;
    Json::const_iterator next;
  };
  std::vector<Frame> stack;
  std::string out;
  auto visit = [&](const Json& v) {
    if (v.is_array() || v.is_object()) {
      out += v.is_array() ? '[' : '{';
      stack.push_back({&v, v.cbegin()});
    } else {
      out += leaf(v);
    }
  };
  visit(j);
  while (!stack.empty() && out.size() <= limit) {
    Frame& f = stack.back();
    const Json& node = *f.node;
    if (f.next == node.cend()) {
      out += node.is_array() ? ']' : '}';
      stack.pop_back();
      continue;
    }
    if (f.next != node.cbegin()) out += ',';
    if (node.is_object()) out += leaf(Json(f.next.key())) + ":";
    const Json& child = *f.next;
    ++f.next;
    visit(child);  // may grow the stack: f is not used after this
  }
  if (out.size() > limit) out = out.substr(0, limit - 3) + "...";
  return out;
}

/// Where a left-to-right pass over JSON text stands with respect to strings: feed() each byte
/// in turn; it says whether that byte belongs to a string (its quotes included).
class StringTracker {
 public:
  bool feed(char c) {
    if (inString_) {
      if (escaped_)
        escaped_ = false;
      else if (c == '\\')
        escaped_ = true;
      else if (c == '"')
        inString_ = false;
      return true;
    }
    inString_ = c == '"';
    return inString_;
  }

 private:
  bool inString_ = false, escaped_ = false;
};

/// Refuses what nlohmann::json would read wrongly or what could hurt later code: a NUL byte
/// (the parser takes it for the end of the text and would ignore what follows) and nesting
/// deeper than kMaxSceneDepth, counted in one pass over the bytes before parsing.
void checkText(const std::string& text, const std::string& source) {
  if (text.size() > kMaxSceneBytes)
    throw SceneError(source + ": the text is " + std::to_string(text.size()) +
                     " bytes; a scene file may hold at most " + std::to_string(kMaxSceneBytes) +
                     " bytes (1 MiB)");
  int depth = 0;
  StringTracker strings;
  long line = 1, column = 0;
  for (const char c : text) {
    ++column;
    if (c == '\0')
      throw SceneError(source + ": a NUL byte at line " + std::to_string(line) + ", column " +
                       std::to_string(column) + "; expected JSON text");
    if (c == '\n') {
      ++line;
      column = 0;
    }
    if (strings.feed(c)) continue;
    if (c == ']' || c == '}')
      --depth;
    else if ((c == '[' || c == '{') && ++depth > kMaxSceneDepth)
      throw SceneError(source + ": nesting deeper than " + std::to_string(kMaxSceneDepth) +
                       " levels of arrays and objects at line " + std::to_string(line) +
                       ", column " + std::to_string(column) + "; a scene file may nest at most " +
                       std::to_string(kMaxSceneDepth));
  }
}

/// Follows the parser through the text (nlohmann's parse callback): where it is, as a field's
/// path ("effects[1].speed"), and the keys of each open object, so that a key given twice in one
/// object is refused (JSON leaves it undefined; the parser would keep the last silently).
class ParsePosition {
 public:
  explicit ParsePosition(const std::string& source) : source_(source) {}

  bool operator()(int, nlohmann::json::parse_event_t event, Json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        frames_.push_back({event == E::array_start, 0, {}, {}});
        break;
      case E::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw SceneError(source_ + ": " + path() +
                           ": the key appears twice in one object; expected each key once");
        break;
      }
      case E::object_end:
      case E::array_end:
        frames_.pop_back();
        next();
        break;
      case E::value:
        next();
        break;
    }
    return true;
  }

  /// The field being read: "system.n", "effects[0]", or "" at the top.
  std::string path() const {
    std::string p;
    for (std::size_t k = 0; k < frames_.size(); ++k) {
      const Frame& f = frames_[k];
      if (f.array)
        p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty())
        p += (p.empty() ? "" : ".") + printable(f.key, 60);
    }
    return p;
  }

 private:
  struct Frame {
    bool array;
    int index;                   ///< the element being read, in an array
    std::string key;             ///< the key being read, in an object
    std::set<std::string> keys;  ///< the keys read so far, in an object
  };
  // An element of an array has ended.
  void next() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }

  const std::string& source_;
  std::vector<Frame> frames_;
};

/// The floating-point numbers of a parsed text as written, for preview(): a SAX pass over the
/// text lists their lexemes in the order they appear, and a walk of the parsed value in the
/// same order (ordered_json keeps it; a key given twice is refused) pairs each with its node.
/// Installed for preview() while it lives.
class WrittenNumbers {
 public:
  WrittenNumbers(const std::string& text, const Json& root) : previous_(tWritten) {
    Lexemes lexemes;
    Json::sax_parse(text, &lexemes);
    std::size_t next = 0;
    pair(root, lexemes.floats, next);
    tWritten = &written_;
  }
  ~WrittenNumbers() { tWritten = previous_; }
  WrittenNumbers(const WrittenNumbers&) = delete;
  WrittenNumbers& operator=(const WrittenNumbers&) = delete;

 private:
  struct Lexemes : nlohmann::json_sax<Json> {
    std::vector<std::string> floats;
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t& s) override {
      floats.push_back(s);
      return true;
    }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(string_t&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
      return false;
    }
  };

  // Depth-first in document order; the depth is bounded by kMaxSceneDepth (checkText).
  void pair(const Json& v, const std::vector<std::string>& floats, std::size_t& next) {
    if (v.is_number_float()) {
      if (next < floats.size()) written_[&v] = floats[next++];
    } else if (v.is_structured()) {
      for (const Json& child : v) pair(child, floats, next);
    }
  }

  std::unordered_map<const Json*, std::string> written_;
  const std::unordered_map<const Json*, std::string>* previous_;
};

/// One pretty-printed JSON text with each array of numbers on one line ([x, y, z], a pin),
/// for people to read. A single left-to-right pass that skips strings, so a string's bytes
/// are copied exactly whatever they hold.
std::string joinNumberArrays(const std::string& text) {
  auto numeric = [](char c) {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
  };
  auto space = [](char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; };
  std::string out;
  out.reserve(text.size());
  StringTracker strings;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (strings.feed(c)) {
      out += c;
      continue;
    }
    if (c != '[') {
      out += c;
      continue;
    }
    // An array holding only numbers, commas and white space up to its ']'?
    std::size_t end = i + 1;
    bool digits = false;
    while (end < text.size() && (numeric(text[end]) || space(text[end]) || text[end] == ',')) {
      digits = digits || numeric(text[end]);
      ++end;
    }
    if (!digits || end == text.size() || text[end] != ']') {
      out += c;
      continue;
    }
    out += '[';
    for (std::size_t k = i + 1; k < end; ++k) {
      if (text[k] == ',')
        out += ", ";
      else if (!space(text[k]))
        out += text[k];
    }
    out += ']';
    i = end;
  }
  return out;
}

/// Reads one JSON object's fields, remembering where it is (for messages) and which fields
/// were asked for (allowOnlyAsked refuses any other).
class JsonReader final : public SceneFields {
 public:
  JsonReader(const Json& j, std::string path, const std::string& source)
      : j_(j), path_(std::move(path)), source_(source) {
    if (!j_.is_object()) failAt(path_, j_, "an object");
  }

  bool reading() const override { return true; }
  bool has(const char* key) const override { return j_.contains(key); }

  void number(const char* key, double& out, double lo, double hi, bool openLo) override {
    const Json* v = field(key);
    if (!v) return;
    if (!v->is_number()) failAt(at(key), *v, "a number");
    const double x = v->get<double>();
    const bool low = openLo ? !(x > lo) : !(x >= lo);
    if (!std::isfinite(x) || low || x > hi) failAt(at(key), *v, range(lo, hi, openLo));
    out = x;
  }

  void integer(const char* key, long long& out, long long lo, long long hi) override {
    const Json* v = field(key);
    if (!v) return;
    if (!v->is_number_integer()) failAt(at(key), *v, "a whole number");
    // Beyond long long, nlohmann stores an unsigned; such a number is out of any range here.
    const bool huge = v->is_number_unsigned() &&
                      v->get<unsigned long long>() > static_cast<unsigned long long>(hi);
    const long long x = huge ? hi : v->get<long long>();
    if (huge || x < lo || x > hi)
      failAt(at(key), *v,
             "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    out = x;
  }

  void vec3(const char* key, Eigen::Vector3d& out) override {
    const Json* v = field(key);
    if (!v) return;
    if (!v->is_array() || v->size() != 3) failAt(at(key), *v, "an array of 3 numbers [x, y, z]");
    for (int k = 0; k < 3; ++k) {
      const Json& e = (*v)[k];
      if (!e.is_number() || !std::isfinite(e.get<double>()))
        failAt(at(key) + "[" + std::to_string(k) + "]", e, "a finite number");
      out[k] = e.get<double>();
    }
  }

  void boolean(const char* key, bool& out) override {
    const Json* v = field(key);
    if (!v) return;
    if (!v->is_boolean()) failAt(at(key), *v, "true or false");
    out = v->get<bool>();
  }

  void word(const char* key, int& index, const std::vector<std::string_view>& words) override {
    const Json* v = field(key);
    if (!v) return;
    std::string list;
    for (std::size_t k = 0; k < words.size(); ++k) {
      if (k > 0) list += k + 1 == words.size() ? " or " : ", ";
      list += "\"" + std::string(words[k]) + "\"";
    }
    if (v->is_string())
      for (std::size_t k = 0; k < words.size(); ++k)
        if (v->get_ref<const std::string&>() == words[k]) {
          index = static_cast<int>(k);
          return;
        }
    failAt(at(key), *v, list);
  }

  void pairs(const char* key, std::vector<std::array<int, 2>>& out, int bound, const char* pair,
             const std::string& inside) override {
    const Json* v = field(key);
    if (!v) return;
    if (!v->is_array()) failAt(at(key), *v, std::string("an array of ") + pair + " pairs");
    std::vector<std::array<int, 2>> read;
    for (std::size_t k = 0; k < v->size(); ++k) {
      const std::string where = at(key) + "[" + std::to_string(k) + "]";
      const Json& e = (*v)[k];
      const bool whole =
          e.is_array() && e.size() == 2 && e[0].is_number_integer() && e[1].is_number_integer();
      if (!whole) failAt(where, e, std::string("a ") + pair + " pair of whole numbers");
      // Non-negative numbers are stored unsigned (and may exceed long long), others signed.
      auto inside_ = [bound](const Json& c) {
        return c.is_number_unsigned() ? c.get<unsigned long long>() < unsigned(bound)
                                      : c.get<long long>() >= 0 && c.get<long long>() < bound;
      };
      if (!inside_(e[0]) || !inside_(e[1])) failAt(where, e, inside);
      read.push_back(
          {static_cast<int>(e[0].get<long long>()), static_cast<int>(e[1].get<long long>())});
    }
    out = read;
  }

  [[noreturn]] void fail(const char* key, const std::string& expected) const override {
    if (!has(key)) failAt(at(key), Json(nullptr), expected);
    failAt(at(key), j_.at(key), expected);  // the node itself: preview() quotes its numbers
  }

  void text(const char* key, std::string& out) {
    const Json* v = field(key);
    if (!v) return;
    if (!v->is_string()) failAt(at(key), *v, "a string");
    out = v->get<std::string>();
  }

  /// Every field must be one of those asked for so far, or of `also` (call after reading).
  void allowOnlyAsked(std::initializer_list<const char*> also = {}) const {
    for (const auto& item : j_.items()) {
      bool known = false;
      for (const char* k : also) known = known || item.key() == k;
      for (const std::string& k : asked_) known = known || item.key() == k;
      if (known) continue;
      std::string list;
      std::vector<std::string_view> names;
      for (const char* k : also) {
        list += std::string(list.empty() ? "" : ", ") + k;
        names.emplace_back(k);
      }
      for (const std::string& k : asked_) {
        list += (list.empty() ? "" : ", ") + k;
        names.emplace_back(k);
      }
      throw SceneError(source_ + ": " + at(printable(item.key(), 40)) + ": unknown field" +
                       didYouMean(item.key(), names) + "; expected one of " + list);
    }
  }

  /// Counts `key` as asked for (a field read by other means).
  void ask(const char* key) { field(key); }

  const Json& json() const { return j_; }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  [[noreturn]] void failAt(const std::string& where, const Json& found,
                           const std::string& expected) const {
    throw SceneError(source_ + ": " + where + ": found " + preview(found) + ", expected " +
                     expected);
  }

 private:
  /// The field's value, or nullptr when absent; either way the key counts as asked for.
  const Json* field(const char* key) {
    bool seen = false;
    for (const std::string& k : asked_) seen = seen || k == key;
    if (!seen) asked_.emplace_back(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }

  static std::string range(double lo, double hi, bool openLo) {
    std::ostringstream os;
    os << "a finite number";
    if (lo > -kInf && hi < kInf)
      os << " from " << lo << (openLo ? " (exclusive)" : "") << " to " << hi;
    else if (lo > -kInf)
      os << (openLo ? " > " : " >= ") << lo;
    return os.str();
  }

  const Json& j_;
  std::string path_;
  const std::string& source_;
  std::vector<std::string> asked_;
};

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

/// Writes the fields into one JSON object, in the order they are given.
class JsonWriter final : public SceneFields {
 public:
  explicit JsonWriter(Json& out) : out_(out) {}
  bool reading() const override { return false; }
  bool has(const char*) const override { return true; }
  void number(const char* key, double& x, double, double, bool) override { out_[key] = x; }
  void integer(const char* key, long long& x, long long, long long) override { out_[key] = x; }
  void vec3(const char* key, Eigen::Vector3d& x) override { out_[key] = vec(x); }
  void boolean(const char* key, bool& x) override { out_[key] = x; }
  void word(const char* key, int& index, const std::vector<std::string_view>& words) override {
    out_[key] = std::string(words.at(static_cast<std::size_t>(index)));
  }
  void pairs(const char* key, std::vector<std::array<int, 2>>& x, int, const char*,
             const std::string&) override {
    Json list = Json::array();
    for (const auto& p : x) list.push_back(Json::array({p[0], p[1]}));
    out_[key] = list;
  }
  [[noreturn]] void fail(const char* key, const std::string& expected) const override {
    throw std::logic_error(std::string("writing ") + key + ": expected " + expected);
  }

 private:
  Json& out_;
};

// --- effects ---

/// "gravity, drag, springs, wind, sphere or floor": the effects a system of this type takes.
std::string effectNames(std::vector<SystemEffect>& own) {
  std::vector<std::string_view> names;
  for (const SystemEffect& e : own) names.push_back(e.name);
  for (const EffectType* t : effectTypes()) names.push_back(t->name);
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) out += k + 1 == names.size() ? " or " : ", ";
    out += names[k];
  }
  return out;
}

/// The "effects" list: the system's own effects are switched on in its parameters (and those
/// not listed off); the others become the scene's effects, in the order listed.
void readEffects(const Json& list, SceneSpec& spec, const std::string& source) {
  const SystemType& type = spec.system.type();
  std::vector<SystemEffect> own = type.effects(spec.system.value());
  for (SystemEffect& e : own) e.off();
  spec.effects.clear();

  if (!list.is_array())
    throw SceneError(source + ": effects: found " + preview(list) +
                     ", expected an array of effect objects");
  const std::string expected =
      "an effect type of the " + std::string(type.name) + " system: " + effectNames(own);
  std::vector<std::string> seen;
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonReader r(list[k], "effects[" + std::to_string(k) + "]", source);
    const Json typeField = r.has("type") ? r.json().at("type") : Json(nullptr);
    if (!type.mechanical)
      r.failAt(r.at("type"), typeField,
               "no effect: the " + std::string(type.name) + " system takes none");
    if (!typeField.is_string()) r.failAt(r.at("type"), typeField, expected);
    const std::string name = typeField.get<std::string>();
    for (const std::string& s : seen)
      if (s == name)
        r.failAt(r.at("type"), typeField,
                 "each effect at most once (\"" + name + "\" appears twice)");
    seen.push_back(name);

    bool found = false;
    for (SystemEffect& e : own) {
      if (e.name != name) continue;
      e.fields(r);
      found = true;
    }
    if (!found) {
      const EffectType* t = findEffectType(name);
      if (!t) r.failAt(r.at("type"), typeField, expected);
      EffectSpec effect{t, t->defaults()};
      t->fields(r, effect.params);
      spec.effects.push_back(std::move(effect));
    }
    r.allowOnlyAsked({"type"});
  }
}

Json writeEffects(const SceneSpec& spec) {
  Json list = Json::array();
  std::any params = spec.system.value();  // SystemEffect refers into it
  for (SystemEffect& e : spec.system.type().effects(params)) {
    if (!e.on) continue;
    Json entry = {{"type", std::string(e.name)}};
    JsonWriter w(entry);
    e.fields(w);
    list.push_back(entry);
  }
  for (const EffectSpec& e : spec.effects) {
    Json entry = {{"type", std::string(e.type->name)}};
    JsonWriter w(entry);
    std::any copy = e.params;
    e.type->fields(w, copy);
    list.push_back(entry);
  }
  return list;
}

// --- constraints ---

/// The "constraints" list: rigid constraints added to the system, in the order listed.
void readConstraints(const Json& list, SceneSpec& spec, const std::string& source) {
  const SystemType& type = spec.system.type();
  spec.constraints.clear();
  if (!list.is_array())
    throw SceneError(source + ": constraints: found " + preview(list) +
                     ", expected an array of constraint objects");
  const long particles = type.particles(spec.system.value());
  const std::string expected = "a constraint type: " + constraintTypeNames();
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonReader r(list[k], "constraints[" + std::to_string(k) + "]", source);
    const Json typeField = r.has("type") ? r.json().at("type") : Json(nullptr);
    if (!type.mechanical)
      r.failAt(r.at("type"), typeField,
               "no constraint: the " + std::string(type.name) + " system takes none");
    if (!typeField.is_string()) r.failAt(r.at("type"), typeField, expected);
    const ConstraintType* t = findConstraintType(typeField.get<std::string>());
    if (!t) r.failAt(r.at("type"), typeField, expected);
    ConstraintSpec constraint{t, t->defaults()};
    t->fields(r, constraint.params, particles);
    spec.constraints.push_back(std::move(constraint));
    r.allowOnlyAsked({"type"});
  }
}

Json writeConstraints(const SceneSpec& spec) {
  Json list = Json::array();
  const long particles = spec.system.type().particles(spec.system.value());
  for (const ConstraintSpec& c : spec.constraints) {
    Json entry = {{"type", std::string(c.type->name)}};
    JsonWriter w(entry);
    std::any copy = c.params;
    c.type->fields(w, copy, particles);
    list.push_back(entry);
  }
  return list;
}

/// How far the rigid constraints may drift, read or written (a3/drift_control.h).
void driftFields(SceneFields& f, DriftControl& d) {
  f.nonNegative("stiffness", d.stiffness);
  f.nonNegative("damping", d.damping);
  f.boolean("project", d.project);
}

/// Whether a printed scene says how its rigid constraints drift: when it lists some, or its
/// system has its own, or the control differs from the default.
bool writesDrift(const SceneSpec& spec) {
  const DriftControl d = spec.drift, standard = SceneSpec{}.drift;
  const bool changed = d.stiffness != standard.stiffness || d.damping != standard.damping ||
                       d.project != standard.project;
  return changed || spec.hasRigidConstraints();
}

/// The pins' swing, read or written; a start or stop of "never" is left out.
void swingFields(SceneFields& f, SwingParams& p) {
  f.direction("axis", p.axis, "a non-zero axis");
  f.length("amplitude", p.amplitude);
  f.length("period", p.period);
  if (f.reading() || p.start != SwingParams::kNever) f.number("start", p.start, 0.0, 1e15);
  if (f.reading() || p.stop != SwingParams::kNever) f.number("stop", p.stop, 0.0, 1e15);
  if (f.reading() && f.has("stop") && !f.has("start"))
    f.fail("stop", "a stop after a \"start\" (without one only the s key swings the pins)");
  if (f.reading() && p.stop < p.start) f.fail("stop", "a time at or after \"start\"");
}

/// Whether a printed scene gives its swing: when it differs from the `s` key's.
bool writesSwing(const SceneSpec& spec) {
  const SwingParams& s = spec.swing;
  const SwingParams standard;
  return s.axis != standard.axis || s.amplitude != standard.amplitude ||
         s.period != standard.period || s.start != standard.start || s.stop != standard.stop;
}

/// The camera, read or written.
void cameraFields(SceneFields& f, CameraSpec& c) {
  f.point("target", c.target);
  f.length("distance", c.distance);
  f.number("yaw", c.yaw);
  f.number("pitch", c.pitch, -90, 90);
  f.number("fovy", c.fovy, 0, 180, true);
  if (f.reading() && c.fovy >= 180) f.fail("fovy", "an angle below 180");
}

/// The object `fields` writes for `value` (a copy: the fields take it by reference).
template <class T>
Json written(void (*fields)(SceneFields&, T&), T value) {
  Json out = Json::object();
  JsonWriter w(out);
  fields(w, value);
  return out;
}

// "system": its type (a registered one) and that type's fields.
void readSystem(const Json& system, SceneSpec& spec, const std::string& source) {
  const std::string types = "a system type: " + systemTypeNames();
  JsonReader sys(system, "system", source);
  if (!sys.has("type")) sys.failAt("system.type", Json(nullptr), types);
  std::string typeName;
  sys.text("type", typeName);
  const SystemType* type = findSystemType(typeName);
  if (!type) {
    std::vector<std::string_view> names;
    for (const SystemType* t : systemTypes()) names.push_back(t->name);
    sys.failAt("system.type", system.at("type"), types + didYouMean(typeName, names));
  }
  spec.system = SystemParams(*type, type->defaults());
  type->fields(sys, spec.system.value());
  sys.allowOnlyAsked();
}

// "solver", "step" and "preconditioner".
void readSolver(JsonReader& top, const Json& root, SceneSpec& spec) {
  if (top.has("solver")) {
    const Json& s = root.at("solver");
    const bool ok = s.is_string() && s.get<std::string>().size() == 1 &&
                    findStepper(s.get<std::string>()[0]) != nullptr;
    if (!ok) top.failAt("solver", s, "a solver letter: " + stepperLetters());
    spec.solver = s.get<std::string>()[0];
  }
  top.positive("step", spec.stepSize);
  if (top.has("preconditioner")) {
    const Json& p = root.at("preconditioner");
    const auto found = p.is_string() ? findPreconditioner(p.get<std::string>()) : std::nullopt;
    if (!found)
      top.failAt("preconditioner", p,
                 "implicit Euler's preconditioner, one of " + preconditionerNames());
    spec.preconditioner = *found;
  }
}

}  // namespace

SceneSpec parseScene(const std::string& text, const std::string& file) {
  const std::string source = printable(file, 1024);  // messages stay one line
  checkText(text, source);
  Json root;
  ParsePosition position(source);
  try {
    root = Json::parse(text, std::ref(position));
  } catch (const Json::exception& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line L, column C: ..."
    // (or out_of_range.406 for a number too large for a double, which says neither: the field
    // it belongs to is named)
    std::string what = e.what();
    const auto cut = what.find("] ");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    const std::string field = position.path();
    if (e.id == 406) what += "; expected a number of at most 1.8e308 in magnitude";
    throw SceneError(source + ": " + (e.id == 406 && !field.empty() ? field + ": " : "") + what);
  }
  const WrittenNumbers written(text, root);
  JsonReader top(root, "", source);
  SceneSpec spec;
  top.text("name", spec.name);
  top.text("description", spec.description);
  for (const char* key :
       {"system", "effects", "constraints", "drift", "swing", "camera", "solver", "preconditioner"})
    top.ask(key);

  if (!top.has("system"))
    throw SceneError(source + ": system: missing; expected an object with a \"type\" (" +
                     systemTypeNames() + ")");
  readSystem(root.at("system"), spec, source);
  const SystemType* type = &spec.system.type();

  // Without an "effects" list the system keeps its defaults (the simple system has none).
  if (top.has("effects")) readEffects(root.at("effects"), spec, source);
  if (top.has("constraints")) readConstraints(root.at("constraints"), spec, source);
  if (top.has("drift")) {
    JsonReader drift(root.at("drift"), "drift", source);
    driftFields(drift, spec.drift);
    drift.allowOnlyAsked();
  }
  if (top.has("swing")) {
    if (!type->mechanical)
      top.failAt("swing", root.at("swing"),
                 "no swing: the " + std::string(type->name) + " system has no pins");
    JsonReader swing(root.at("swing"), "swing", source);
    swingFields(swing, spec.swing);
    swing.allowOnlyAsked();
  }
  if (top.has("camera")) {
    JsonReader camera(root.at("camera"), "camera", source);
    cameraFields(camera, spec.camera);
    camera.allowOnlyAsked();
  }

  readSolver(top, root, spec);
  top.allowOnlyAsked();
  return spec;
}

SceneSpec loadSceneFile(const std::string& path) {
  const std::string shown = "'" + printable(path, 1024) + "'";
  // O_NONBLOCK: opening a pipe without a writer must not wait; it is refused below anyway.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw SceneError("cannot read scene file " + shown + ": " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    throw SceneError("cannot read scene file " + shown + ": " + std::strerror(errno));
  if (S_ISDIR(st.st_mode))
    throw SceneError("scene file " + shown + " is a directory; expected a JSON file");
  if (!S_ISREG(st.st_mode))
    throw SceneError("scene file " + shown +
                     " is not a regular file (a device, pipe or socket); expected a JSON file");
  const std::string tooLarge = "scene file " + shown + " is larger than " +
                               std::to_string(kMaxSceneBytes) +
                               " bytes (1 MiB), the limit for a scene file";
  if (st.st_size > static_cast<off_t>(kMaxSceneBytes)) throw SceneError(tooLarge);
  // Read at most one byte more than the limit: a file that grows meanwhile is caught too.
  std::string text(kMaxSceneBytes + 1, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, &text[got], text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw SceneError("cannot read scene file " + shown + ": " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > kMaxSceneBytes) throw SceneError(tooLarge);
  text.resize(got);
  return parseScene(text, path);
}

std::string sceneToJson(const SceneSpec& spec) {
  Json root;
  root["name"] = spec.name;
  root["description"] = spec.description;
  Json system = {{"type", std::string(spec.system.typeName())}};
  JsonWriter sys(system);
  std::any params = spec.system.value();
  spec.system.type().fields(sys, params);
  root["system"] = system;
  root["effects"] = writeEffects(spec);
  if (!spec.constraints.empty()) root["constraints"] = writeConstraints(spec);
  if (writesDrift(spec)) root["drift"] = written(driftFields, spec.drift);
  if (writesSwing(spec)) root["swing"] = written(swingFields, spec.swing);
  root["camera"] = written(cameraFields, spec.camera);
  root["solver"] = std::string(1, spec.solver);
  root["step"] = spec.stepSize;
  if (spec.preconditioner != Preconditioner::kBlockJacobi)
    root["preconditioner"] = std::string(toString(spec.preconditioner));
  return joinNumberArrays(root.dump(2)) + "\n";
}

SceneSpec resizedCloth(const SceneSpec& spec, int n, const std::string& source) {
  Json root = Json::parse(sceneToJson(spec));
  Json& system = root["system"];
  const long old = system["n"].get<long>();
  system["n"] = n;
  if (root.contains("constraints")) {
    Json& constraints = root["constraints"];
    for (std::size_t k = 0; k < constraints.size(); ++k)
      for (const char* key : {"particle", "other"}) {
        if (!constraints[k].contains(key)) continue;
        Json& index = constraints[k][key];
        // Particle p = row n + column, in the old grid and in the new one.
        const long p = index.get<long>(), row = p / old, column = p % old;
        if (row >= n || column >= n)
          throw SceneError(printable(source, 1024) + ": constraints[" + std::to_string(k) + "]." +
                           key + ": found " + std::to_string(p) + ", row " + std::to_string(row) +
                           ", column " + std::to_string(column) + " of the " + std::to_string(old) +
                           " x " + std::to_string(old) + " cloth, expected a particle inside the " +
                           std::to_string(n) + " x " + std::to_string(n) +
                           " cloth (rows and columns are kept, as for pins)");
        index = row * n + column;
      }
  }
  return parseScene(root.dump(), source);
}

}  // namespace a3
