#include "a3/scene_json.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "a3/printable.h"
#include "a3/stepper_registry.h"

namespace a3 {

namespace {

using Json = nlohmann::ordered_json;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// At most `limit` characters of j as compact JSON, then "...". Walks j with an explicit stack
/// and stops as soon as the text is long enough: bounded work and no recursion, whatever the
/// value holds.
std::string preview(const Json& j, std::size_t limit = 40) {
  // A string shows at most limit bytes (invalid UTF-8 after the cut is replaced, not thrown).
  auto leaf = [&](const Json& v) {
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

/// Reads one JSON object, remembering where it is (for messages) and which keys it used.
class Reader {
 public:
  Reader(const Json& j, std::string path, const std::string& source)
      : j_(j), path_(std::move(path)), source_(source) {
    if (!j_.is_object()) fail(path_, j_, "an object");
  }

  /// Every key must be one of these (call after reading them all).
  void allowOnly(std::initializer_list<const char*> keys) const {
    for (const auto& item : j_.items()) {
      bool known = false;
      for (const char* k : keys) known = known || item.key() == k;
      if (known) continue;
      std::string list;
      for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
      throw SceneError(source_ + ": " + at(printable(item.key(), 40)) +
                       ": unknown field; expected one of " + list);
    }
  }

  bool has(const char* key) const { return j_.contains(key); }

  void number(const char* key, double& out, double lo = -kInf, double hi = kInf,
              bool openLo = false) const {
    if (!has(key)) return;
    const Json& v = j_.at(key);
    if (!v.is_number()) fail(at(key), v, "a number");
    const double x = v.get<double>();
    const bool low = openLo ? !(x > lo) : !(x >= lo);
    if (!std::isfinite(x) || low || x > hi) fail(at(key), v, range(lo, hi, openLo));
    out = x;
  }
  void positive(const char* key, double& out) const { number(key, out, 0.0, kInf, true); }
  void nonNegative(const char* key, double& out) const { number(key, out, 0.0); }

  void integer(const char* key, int& out, int lo, int hi) const {
    if (!has(key)) return;
    const Json& v = j_.at(key);
    if (!v.is_number_integer()) fail(at(key), v, "a whole number");
    const long long x = v.get<long long>();
    if (x < lo || x > hi)
      fail(at(key), v, "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    out = static_cast<int>(x);
  }

  void vec3(const char* key, Eigen::Vector3d& out) const {
    if (!has(key)) return;
    const Json& v = j_.at(key);
    if (!v.is_array() || v.size() != 3) fail(at(key), v, "an array of 3 numbers [x, y, z]");
    for (int k = 0; k < 3; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>()))
        fail(at(key) + "[" + std::to_string(k) + "]", v[k], "a finite number");
      out[k] = v[k].get<double>();
    }
  }

  void text(const char* key, std::string& out) const {
    if (!has(key)) return;
    const Json& v = j_.at(key);
    if (!v.is_string()) fail(at(key), v, "a string");
    out = v.get<std::string>();
  }

  const Json& json() const { return j_; }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const std::string& where, const Json& found,
                         const std::string& expected) const {
    throw SceneError(source_ + ": " + where + ": found " + preview(found) + ", expected " +
                     expected);
  }

 private:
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
};

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

// --- systems ---

void readSystem(const Reader& r, SimpleParams& p) {
  r.vec3("start", p.start);
  r.allowOnly({"type", "start"});
}
void readSystem(const Reader& r, PendulumParams& p) {
  r.vec3("anchor", p.anchor);
  r.vec3("start", p.start);
  r.positive("mass", p.mass);
  r.nonNegative("restLength", p.restLength);
  r.allowOnly({"type", "anchor", "start", "mass", "restLength"});
}
void readSystem(const Reader& r, ChainParams& p) {
  r.integer("particles", p.particles, 2, 10000);
  r.vec3("anchor", p.anchor);
  r.positive("mass", p.mass);
  r.positive("restLength", p.restLength);
  r.allowOnly({"type", "particles", "anchor", "mass", "restLength"});
}
void readSystem(const Reader& r, ClothParams& p) {
  r.integer("n", p.n, 2, 1024);
  r.positive("width", p.width);
  r.positive("mass", p.mass);
  r.vec3("origin", p.origin);
  if (r.has("plane")) {
    std::string plane;
    r.text("plane", plane);
    if (plane == "horizontal")
      p.plane = ClothPlane::kHorizontal;
    else if (plane == "vertical")
      p.plane = ClothPlane::kVertical;
    else
      r.fail(r.at("plane"), r.json().at("plane"), "\"horizontal\" or \"vertical\"");
  }
  if (r.has("pins")) {
    const Json& pins = r.json().at("pins");
    if (!pins.is_array()) r.fail(r.at("pins"), pins, "an array of [row, column] pairs");
    std::vector<std::array<int, 2>> out;
    for (std::size_t k = 0; k < pins.size(); ++k) {
      const std::string where = r.at("pins") + "[" + std::to_string(k) + "]";
      const Json& pin = pins[k];
      const bool pair = pin.is_array() && pin.size() == 2 && pin[0].is_number_integer() &&
                        pin[1].is_number_integer();
      if (!pair) r.fail(where, pin, "a [row, column] pair of whole numbers");
      const long long i = pin[0].get<long long>(), j = pin[1].get<long long>();
      if (i < 0 || j < 0 || i >= p.n || j >= p.n)
        r.fail(where, pin,
               "a grid position inside the " + std::to_string(p.n) + " x " + std::to_string(p.n) +
                   " cloth (0.." + std::to_string(p.n - 1) + ")");
      out.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
    p.pins = out;
  }
  r.allowOnly({"type", "n", "width", "mass", "origin", "plane", "pins"});
}
void readSystem(const Reader& r, JellyParams& p) {
  r.integer("a", p.a, 2, 64);
  r.integer("b", p.b, 2, 64);
  r.integer("c", p.c, 2, 64);
  r.positive("spacing", p.spacing);
  r.positive("mass", p.mass);
  r.vec3("origin", p.origin);
  r.allowOnly({"type", "a", "b", "c", "spacing", "mass", "origin"});
}

Json writeSystem(const SimpleParams& p) {
  return Json{{"type", "simple"}, {"start", vec(p.start)}};
}
Json writeSystem(const PendulumParams& p) {
  return Json{{"type", "pendulum"},
              {"anchor", vec(p.anchor)},
              {"start", vec(p.start)},
              {"mass", p.mass},
              {"restLength", p.restLength}};
}
Json writeSystem(const ChainParams& p) {
  return Json{{"type", "chain"},
              {"particles", p.particles},
              {"anchor", vec(p.anchor)},
              {"mass", p.mass},
              {"restLength", p.restLength}};
}
Json writeSystem(const ClothParams& p) {
  Json pins = Json::array();
  for (const auto& rc : p.effectivePins()) pins.push_back(Json::array({rc[0], rc[1]}));
  return Json{{"type", "cloth"},
              {"n", p.n},
              {"width", p.width},
              {"mass", p.mass},
              {"origin", vec(p.origin)},
              {"plane", p.plane == ClothPlane::kHorizontal ? "horizontal" : "vertical"},
              {"pins", pins}};
}
Json writeSystem(const JellyParams& p) {
  return Json{{"type", "jelly"},
              {"a", p.a},
              {"b", p.b},
              {"c", p.c},
              {"spacing", p.spacing},
              {"mass", p.mass},
              {"origin", vec(p.origin)}};
}

// --- the effects that live in the system's parameters ---

/// Gravity, drag and springs of a system: pointers into its parameters (null: not supported).
struct CoreEffects {
  double* gravity = nullptr;
  double* drag = nullptr;
  double* kSingle = nullptr;  // pendulum, chain: one stiffness
  double* kStructural = nullptr;
  double* kShear = nullptr;
  double* kFlex = nullptr;
  double* restScale = nullptr;
  double* damping = nullptr;                                // dampers along the springs
  std::optional<StrainLimitParams>* strainLimit = nullptr;  // cloth
};

CoreEffects coreEffects(SystemParams& s) {
  CoreEffects c;
  std::visit(
      [&](auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (!std::is_same_v<P, SimpleParams>) {
          c.gravity = &p.gravity;
          c.drag = &p.drag;
        }
        if constexpr (std::is_same_v<P, PendulumParams> || std::is_same_v<P, ChainParams>)
          c.kSingle = &p.stiffness;
        if constexpr (std::is_same_v<P, ClothParams> || std::is_same_v<P, JellyParams>) {
          c.kStructural = &p.kStructural;
          c.kShear = &p.kShear;
          c.kFlex = &p.kFlex;
          c.restScale = &p.restLengthScale;
          c.damping = &p.damping;
        }
        if constexpr (std::is_same_v<P, ClothParams>) c.strainLimit = &p.strainLimit;
      },
      s);
  return c;
}

void readEffects(const Json& list, SceneSpec& spec, const std::string& source) {
  CoreEffects core = coreEffects(spec.system);
  const std::string type = systemType(spec.system);
  // Listed or not: an effect the file does not name is absent.
  if (core.gravity) *core.gravity = 0;
  if (core.drag) *core.drag = 0;
  for (double* k : {core.kSingle, core.kStructural, core.kShear, core.kFlex, core.damping})
    if (k) *k = 0;
  if (core.strainLimit) core.strainLimit->reset();

  if (!list.is_array())
    throw SceneError(source + ": effects: found " + preview(list) +
                     ", expected an array of effect objects");
  std::vector<std::string> seen;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string path = "effects[" + std::to_string(k) + "]";
    const Reader r(list[k], path, source);
    if (!r.has("type") || !r.json().at("type").is_string())
      r.fail(r.at("type"), r.has("type") ? r.json().at("type") : Json(nullptr),
             "an effect type: gravity, drag, springs, strainLimit (cloth), wind, sphere or floor");
    const std::string name = r.json().at("type").get<std::string>();
    for (const std::string& s : seen)
      if (s == name)
        r.fail(r.at("type"), r.json().at("type"),
               "each effect at most once (\"" + name + "\" appears twice)");
    seen.push_back(name);
    const bool mechanical = core.gravity != nullptr;
    if (!mechanical)
      r.fail(r.at("type"), r.json().at("type"), "no effect: the " + type + " system takes none");

    if (name == "gravity") {
      double g = 9.8;
      r.number("g", g);
      *core.gravity = g;
      r.allowOnly({"type", "g"});
    } else if (name == "drag") {
      double k = 0.0;
      r.nonNegative("k", k);
      *core.drag = k;
      r.allowOnly({"type", "k"});
    } else if (name == "springs") {
      if (core.kSingle) {
        double k = 0.0;
        r.nonNegative("k", k);
        *core.kSingle = k;
        r.allowOnly({"type", "k"});
      } else {
        r.nonNegative("structural", *core.kStructural);
        r.nonNegative("shear", *core.kShear);
        r.nonNegative("flex", *core.kFlex);
        r.positive("restScale", *core.restScale);
        if (core.damping) {
          r.nonNegative("damping", *core.damping);
          r.allowOnly({"type", "structural", "shear", "flex", "restScale", "damping"});
        } else {
          r.allowOnly({"type", "structural", "shear", "flex", "restScale"});
        }
      }
    } else if (name == "strainLimit" && core.strainLimit) {
      StrainLimitParams l;
      r.positive("max", l.max);
      r.integer("iterations", l.iterations, 1, 1000);
      if (r.has("shear")) {
        const Json& sh = r.json().at("shear");
        if (!sh.is_boolean()) r.fail(r.at("shear"), sh, "true or false");
        l.shear = sh.get<bool>();
      }
      r.allowOnly({"type", "max", "iterations", "shear"});
      *core.strainLimit = l;
    } else if (name == "wind") {
      WindParams w;
      r.vec3("direction", w.direction);
      if (w.direction.norm() == 0)
        r.fail(r.at("direction"), r.json().at("direction"), "a non-zero direction");
      r.nonNegative("speed", w.speed);
      r.nonNegative("gust", w.gust);
      r.nonNegative("coefficient", w.coefficient);
      r.nonNegative("friction", w.friction);
      if (r.has("seed")) {
        const Json& s = r.json().at("seed");
        if (!s.is_number_integer() || s.get<long long>() < 0 || s.get<long long>() > 4294967295LL)
          r.fail(r.at("seed"), s, "a whole number from 0 to 4294967295");
        w.seed = static_cast<std::uint32_t>(s.get<long long>());
      }
      r.allowOnly({"type", "direction", "speed", "gust", "coefficient", "friction", "seed"});
      spec.wind = w;
    } else if (name == "sphere") {
      SphereParams s;
      r.vec3("center", s.center);
      r.positive("radius", s.radius);
      r.nonNegative("thickness", s.thickness);
      r.allowOnly({"type", "center", "radius", "thickness"});
      spec.sphere = s;
    } else if (name == "floor") {
      FloorParams f;
      r.number("height", f.height);
      r.allowOnly({"type", "height"});
      spec.floor = f;
    } else {
      r.fail(r.at("type"), r.json().at("type"),
             "an effect type: gravity, drag, springs, strainLimit (cloth), wind, sphere or floor");
    }
  }
}

Json writeEffects(const SceneSpec& spec) {
  Json list = Json::array();
  SystemParams copy = spec.system;
  const CoreEffects core = coreEffects(copy);
  if (core.gravity && *core.gravity != 0)
    list.push_back({{"type", "gravity"}, {"g", *core.gravity}});
  if (core.drag && *core.drag > 0) list.push_back({{"type", "drag"}, {"k", *core.drag}});
  if (core.kSingle && *core.kSingle != 0)
    list.push_back({{"type", "springs"}, {"k", *core.kSingle}});
  if (core.kStructural && (*core.kStructural != 0 || *core.kShear != 0 || *core.kFlex != 0)) {
    Json springs = {{"type", "springs"},
                    {"structural", *core.kStructural},
                    {"shear", *core.kShear},
                    {"flex", *core.kFlex},
                    {"restScale", *core.restScale}};
    if (core.damping && *core.damping != 0) springs["damping"] = *core.damping;
    list.push_back(springs);
  }
  if (core.strainLimit && *core.strainLimit)
    list.push_back({{"type", "strainLimit"},
                    {"max", (*core.strainLimit)->max},
                    {"iterations", (*core.strainLimit)->iterations},
                    {"shear", (*core.strainLimit)->shear}});
  if (spec.wind)
    list.push_back({{"type", "wind"},
                    {"direction", vec(spec.wind->direction)},
                    {"speed", spec.wind->speed},
                    {"gust", spec.wind->gust},
                    {"coefficient", spec.wind->coefficient},
                    {"friction", spec.wind->friction},
                    {"seed", spec.wind->seed}});
  if (spec.sphere)
    list.push_back({{"type", "sphere"},
                    {"center", vec(spec.sphere->center)},
                    {"radius", spec.sphere->radius},
                    {"thickness", spec.sphere->thickness}});
  if (spec.floor) list.push_back({{"type", "floor"}, {"height", spec.floor->height}});
  return list;
}

void readCamera(const Reader& r, CameraSpec& c) {
  r.vec3("target", c.target);
  r.positive("distance", c.distance);
  r.number("yaw", c.yaw);
  r.number("pitch", c.pitch, -90, 90);
  r.number("fovy", c.fovy, 0, 180, true);
  if (c.fovy >= 180) r.fail(r.at("fovy"), r.json().at("fovy"), "an angle below 180");
  r.allowOnly({"target", "distance", "yaw", "pitch", "fovy"});
}

SystemParams defaultsOf(const std::string& type) {
  if (type == "simple") return SimpleParams{};
  if (type == "pendulum") return PendulumParams{};
  if (type == "chain") return ChainParams{};
  if (type == "cloth") return ClothParams{};
  if (type == "jelly") return JellyParams{};
  throw std::invalid_argument(type);
}

}  // namespace

std::string systemType(const SystemParams& p) {
  return std::visit(
      [](const auto& s) -> std::string {
        using P = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<P, SimpleParams>) return "simple";
        if constexpr (std::is_same_v<P, PendulumParams>) return "pendulum";
        if constexpr (std::is_same_v<P, ChainParams>) return "chain";
        if constexpr (std::is_same_v<P, ClothParams>) return "cloth";
        return "jelly";
      },
      p);
}

SceneSpec parseScene(const std::string& text, const std::string& file) {
  const std::string source = printable(file, 1024);  // messages stay one line
  checkText(text, source);
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {
    // e.what() reads "[json.exception.parse_error.101] parse error at line L, column C: ..."
    // (or out_of_range.406 for a number too large for a double)
    std::string what = e.what();
    const auto cut = what.find("] ");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    throw SceneError(source + ": " + what);
  }
  const Reader top(root, "", source);
  SceneSpec spec;
  top.text("name", spec.name);
  top.text("description", spec.description);

  if (!top.has("system"))
    throw SceneError(source +
                     ": system: missing; expected an object "
                     "with a \"type\" (simple, pendulum, chain, cloth, "
                     "jelly)");
  const Reader sys(root.at("system"), "system", source);
  std::string type;
  if (!sys.has("type"))
    sys.fail("system.type", Json(nullptr),
             "a system type: simple, pendulum, chain, cloth or jelly");
  sys.text("type", type);
  try {
    spec.system = defaultsOf(type);
  } catch (const std::invalid_argument&) {
    sys.fail("system.type", root.at("system").at("type"),
             "a system type: simple, pendulum, chain, cloth or jelly");
  }
  std::visit([&](auto& p) { readSystem(sys, p); }, spec.system);

  // Without an "effects" list the system keeps its defaults (the simple system has none).
  if (top.has("effects")) readEffects(root.at("effects"), spec, source);
  if (top.has("camera")) readCamera(Reader(root.at("camera"), "camera", source), spec.camera);

  if (top.has("solver")) {
    const Json& s = root.at("solver");
    const bool ok = s.is_string() && s.get<std::string>().size() == 1 &&
                    findStepper(s.get<std::string>()[0]) != nullptr;
    if (!ok) top.fail("solver", s, "a solver letter: " + stepperLetters());
    spec.solver = s.get<std::string>()[0];
  }
  top.positive("step", spec.stepSize);
  top.allowOnly({"name", "description", "system", "effects", "camera", "solver", "step"});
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
  root["system"] = std::visit([](const auto& p) { return writeSystem(p); }, spec.system);
  root["effects"] = writeEffects(spec);
  root["camera"] = Json{{"target", vec(spec.camera.target)},
                        {"distance", spec.camera.distance},
                        {"yaw", spec.camera.yaw},
                        {"pitch", spec.camera.pitch},
                        {"fovy", spec.camera.fovy}};
  root["solver"] = std::string(1, spec.solver);
  root["step"] = spec.stepSize;
  return joinNumberArrays(root.dump(2)) + "\n";
}

}  // namespace a3
