#include "panel.h"

#include <imgui.h>

#include <algorithm>
#include <any>
#include <cstdio>
#include <cstdlib>

#include "a3/stepper_registry.h"
#include "forces/wind.h"
#include "projections/floor_collider.h"
#include "projections/sphere_collider.h"
#include "renderer.h"
#include "scene/printable.h"
#include "scene/scene_registry.h"
#include "steppers/small_steps.h"
#include "systems/chain_system.h"
#include "systems/cloth_system.h"
#include "systems/jelly_system.h"
#include "systems/pendulum_system.h"

namespace a3::app {

namespace {

constexpr int kMaxGrid = 60;  // the panel's largest cloth grid (--size N takes more)
const ImVec4 kAlertColour(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kNoticeColour(0.85f, 0.85f, 0.6f, 1.0f);

/// A number dragged (or typed after a double click) within [lo, hi]; true once an edit ends,
/// so that a drag restarts the scene once, not every frame.
bool editNumber(const char* label, double& value, double lo, double hi) {
  const float speed = float(std::max(1e-4, 0.005 * std::abs(value)));
  ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, &lo, &hi, "%.4g",
                    ImGuiSliderFlags_AlwaysClamp);
  return ImGui::IsItemDeactivatedAfterEdit();
}

bool header(const char* label, bool open = true) {
  return ImGui::CollapsingHeader(label, open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
}

/// The status lines, then the messages in a box of their own (wrapped, never over the scene).
void drawStatus(const PanelModel& m) {
  ImGui::PushTextWrapPos(0.0f);
  for (const std::string& line : m.status) ImGui::TextWrapped("%s", line.c_str());
  ImGui::PopTextWrapPos();
  // Tall enough for the whole alert and notice (at least five lines, at most half the window):
  // a divergence report is read whole, without scrolling; earlier notices may scroll.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float wrap = ImGui::GetContentRegionAvail().x - 2 * style.WindowPadding.x;
  float height = 2 * style.WindowPadding.y;
  for (const std::string* text : {&m.alert, &m.notice})
    if (!text->empty())
      height += ImGui::CalcTextSize(text->c_str(), nullptr, false, wrap).y + style.ItemSpacing.y;
  height = std::clamp(height, 5 * ImGui::GetTextLineHeightWithSpacing(),
                      0.5f * ImGui::GetIO().DisplaySize.y);
  ImGui::BeginChild("messages", ImVec2(0, height), true);
  ImGui::PushTextWrapPos(0.0f);
  if (!m.alert.empty()) ImGui::TextColored(kAlertColour, "%s", m.alert.c_str());
  if (!m.notice.empty()) ImGui::TextColored(kNoticeColour, "%s", m.notice.c_str());
  const ImVec4 dim = ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled);
  for (const std::string& e : m.earlier) ImGui::TextColored(dim, "%s", e.c_str());
  if (m.alert.empty() && m.notice.empty() && m.earlier.empty()) ImGui::TextDisabled("no messages");
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
}

void drawRun(const PanelModel& m, PanelActions& out) {
  if (ImGui::Button(m.paused ? "run" : "pause")) out.keys.push_back(' ');
  ImGui::SameLine();
  if (ImGui::Button("step") && m.paused) out.keys.push_back('.');
  ImGui::SameLine();
  if (ImGui::Button("reset")) out.keys.push_back('r');
  ImGui::SameLine();
  if (ImGui::Button("swing")) out.keys.push_back('s');
  ImGui::SameLine();
  if (ImGui::Button("wind")) out.keys.push_back('d');
}

void drawScenes(const PanelModel& m, PanelActions& out) {
  const auto& all = scenes();
  const std::string current = m.sceneIndex >= 0 ? std::string(all[std::size_t(m.sceneIndex)].name)
                                                : printable(m.opts->spec.name, 40) + " (file)";
  if (!ImGui::BeginCombo("scene", current.c_str())) return;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::string name(all[k].name);
    if (ImGui::Selectable(name.c_str(), long(k) == m.sceneIndex)) out.scene = k;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(all[k].description).c_str());
  }
  ImGui::EndCombo();
}

void drawSolver(const PanelModel& m, PanelActions& out) {
  const Options& o = *m.opts;
  // Two columns of radio buttons, keys 1-7 in order.
  const float column = ImGui::GetContentRegionAvail().x * 0.5f;
  int k = 0;
  for (const StepperInfo& s : steppers()) {
    char label[64];
    std::snprintf(label, sizeof label, "%c %s", s.letter, std::string(s.name).c_str());
    if (k++ % 2 == 1) ImGui::SameLine(column);
    if (ImGui::RadioButton(label, o.solver == s.letter) && o.solver != s.letter)
      out.solver = s.letter;
  }
  double h = o.h;
  if (ImGui::InputDouble("h (s)", &h, 0.0, 0.0, "%g", ImGuiInputTextFlags_EnterReturnsTrue))
    out.stepSize = h;
  if (ImGui::Button("h / 2  [")) out.keys.push_back('[');
  ImGui::SameLine();
  if (ImGui::Button("h x 2  ]")) out.keys.push_back(']');
  double tol = o.tol;
  if (ImGui::InputDouble("tolerance (a)", &tol, 0.0, 0.0, "%g",
                         ImGuiInputTextFlags_EnterReturnsTrue))
    out.tolerance = tol;
  int substeps = o.substeps > 0 ? o.substeps : SmallSteps::kDefaultSubsteps;
  if (ImGui::InputInt("substeps (x)", &substeps, 1, 10, ImGuiInputTextFlags_EnterReturnsTrue))
    out.substeps = substeps;
  const Preconditioner now = o.preconditioner.value_or(o.spec.preconditioner);
  if (ImGui::BeginCombo("preconditioner (i)", std::string(toString(now)).c_str())) {
    for (Preconditioner p : {Preconditioner::kBlockJacobi, Preconditioner::kMultigrid})
      if (ImGui::Selectable(std::string(toString(p)).c_str(), p == now) && p != now)
        out.preconditioner = p;
    ImGui::EndCombo();
  }
}

/// The cloth's own parameters; true when one was changed.
bool editCloth(ClothParams& c) {
  bool changed = false;
  int n = c.n;
  ImGui::SliderInt("grid n x n", &n, 2, kMaxGrid);
  if (ImGui::IsItemDeactivatedAfterEdit() && n != c.n) c.n = n, changed = true;
  changed |= editNumber("structural k", c.kStructural, 0.0, 1e6);
  changed |= editNumber("shear k", c.kShear, 0.0, 1e6);
  changed |= editNumber("flex k", c.kFlex, 0.0, 1e6);
  changed |= editNumber("damping (s)", c.damping, 0.0, 1.0);
  changed |= editNumber("mass (kg)", c.mass, 1e-3, 1e3);
  changed |= editNumber("drag", c.drag, 0.0, 1e3);
  bool limit = c.strainLimit.has_value();
  if (ImGui::Checkbox("strain limit", &limit)) {
    if (limit)
      c.strainLimit = StrainLimitParams{};
    else
      c.strainLimit.reset();
    changed = true;
  }
  if (c.strainLimit) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
    changed |= editNumber("max", c.strainLimit->max, 0.0, 1.0);
  }
  return changed;
}

/// The other systems' masses, springs and drag; true when one was changed.
bool editSystem(SystemParams& system) {
  if (ClothParams* c = system.get_if<ClothParams>()) return editCloth(*c);
  bool changed = false;
  if (ChainParams* c = system.get_if<ChainParams>()) {
    changed |= editNumber("mass (kg)", c->mass, 1e-3, 1e3);
    changed |= editNumber("stiffness k", c->stiffness, 0.0, 1e6);
    changed |= editNumber("drag", c->drag, 0.0, 1e3);
  } else if (PendulumParams* p = system.get_if<PendulumParams>()) {
    changed |= editNumber("mass (kg)", p->mass, 1e-3, 1e3);
    changed |= editNumber("stiffness k", p->stiffness, 0.0, 1e6);
    changed |= editNumber("drag", p->drag, 0.0, 1e3);
  } else if (JellyParams* j = system.get_if<JellyParams>()) {
    changed |= editNumber("mass (kg)", j->mass, 1e-4, 1e3);
    changed |= editNumber("structural k", j->kStructural, 0.0, 1e6);
    changed |= editNumber("damping (s)", j->damping, 0.0, 1.0);
  } else {
    ImGui::TextDisabled("(%s: its scene file holds its parameters)",
                        std::string(system.typeName()).c_str());
  }
  return changed;
}

/// The scene's wind and the colliders' friction; true when one was changed.
bool editEffects(SceneSpec& spec) {
  bool changed = false;
  for (EffectSpec& e : spec.effects) {
    ImGui::PushID(&e);
    if (WindParams* w = std::any_cast<WindParams>(&e.params)) {
      changed |= editNumber("wind speed", w->speed, 0.0, 100.0);
      float dir[3] = {float(w->direction.x()), float(w->direction.y()), float(w->direction.z())};
      ImGui::DragFloat3("wind direction", dir, 0.01f, -1.0f, 1.0f, "%.2f");
      const Eigen::Vector3d d(dir[0], dir[1], dir[2]);
      if (ImGui::IsItemDeactivatedAfterEdit() && d.norm() > 1e-6)
        w->direction = d.normalized(), changed = true;
      changed |= editNumber("wind friction", w->friction, 0.0, 10.0);
    } else if (FloorParams* f = std::any_cast<FloorParams>(&e.params)) {
      changed |= editNumber("floor friction", f->friction, 0.0, 10.0);
    } else if (SphereParams* s = std::any_cast<SphereParams>(&e.params)) {
      changed |= editNumber("sphere friction", s->friction, 0.0, 10.0);
    }
    ImGui::PopID();
  }
  return changed;
}

void drawParameters(const PanelModel& m, long generation, PanelEdits& edits, PanelActions& out) {
  if (edits.generation != generation) {
    edits.spec = m.opts->spec;
    edits.generation = generation;
  }
  ImGui::TextDisabled("a change restarts the scene");
  bool changed = editSystem(edits.spec.system);
  changed |= editEffects(edits.spec);
  if (changed) out.rebuild = edits.spec;
}

void drawView(const PanelModel& m, PanelActions& out) {
  if (ImGui::RadioButton("smooth", !m.wireframe) && m.wireframe) out.keys.push_back('w');
  ImGui::SameLine();
  if (ImGui::RadioButton("wireframe", m.wireframe) && !m.wireframe) out.keys.push_back('w');
  bool checker = m.checker, trail = m.trail, shadows = m.shadows, aa = m.antialias;
  bool plot = m.plotOn;
  if (ImGui::Checkbox("checker", &checker)) out.keys.push_back('c');
  ImGui::SameLine();
  if (ImGui::Checkbox("trail", &trail)) out.keys.push_back('l');
  ImGui::SameLine();
  if (ImGui::Checkbox("plot", &plot)) out.keys.push_back('e');
  if (ImGui::Checkbox("shadows", &shadows)) out.shadows = shadows;
  ImGui::SameLine();
  if (ImGui::Checkbox("anti-aliasing", &aa)) out.antialias = aa;
  ImGui::TextUnformatted("springs:");
  const struct {
    const char* name;
    unsigned bit;
  } kinds[] = {{"structural", render::kStructuralSprings},
               {"shear", render::kShearSprings},
               {"flex", render::kFlexSprings}};
  for (const auto& k : kinds) {
    ImGui::SameLine();
    bool on = (m.springKinds & k.bit) != 0;
    if (ImGui::Checkbox(k.name, &on)) out.springKinds = m.springKinds ^ k.bit;
  }
  // The debug overlays, toggled as their keys do.
  ImGui::TextUnformatted("overlays:");
  const struct {
    const char* name;
    unsigned bit;
    unsigned char key;
  } overlays[] = {{"strain", kStrainOverlay, 'x'},
                  {"contacts", kContactOverlay, 'n'},
                  {"forces", kForceOverlay, 'f'},
                  {"velocities", kVelocityOverlay, 'v'}};
  for (const auto& o : overlays) {
    ImGui::SameLine();
    bool on = (m.overlays & o.bit) != 0;
    if (ImGui::Checkbox(o.name, &on)) out.keys.push_back(o.key);
  }
}

void drawCamera(PanelActions& out) {
  const struct {
    const char* name;
    CameraView view;
  } views[] = {{"scene's", CameraView::kScene},
               {"front", CameraView::kFront},
               {"side", CameraView::kSide},
               {"top", CameraView::kTop}};
  for (const auto& v : views) {
    if (v.view != CameraView::kScene) ImGui::SameLine();
    if (ImGui::Button(v.name)) out.camera = v.view;
  }
}

/// Each curve as a line over the plot's time span, labelled with its last value and range.
void drawPlot(const PanelModel& m) {
  if (!m.plotOn || m.plot.empty()) {
    ImGui::TextDisabled(m.plotOn ? "(nothing to plot yet)" : "(off: e)");
    return;
  }
  std::vector<float> values;
  for (const render::PlotCurve& c : m.plot) {
    values.clear();
    for (const auto& s : c.samples) values.push_back(float(s.second));
    if (values.empty()) continue;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    char label[160];
    std::snprintf(label, sizeof label, "%s %.5g %s  [%.4g, %.4g]", c.label.c_str(), values.back(),
                  c.unit.c_str(), *lo, *hi);
    ImGui::TextUnformatted(label);
    ImGui::PushStyleColor(ImGuiCol_PlotLines, ImVec4(c.rgb[0], c.rgb[1], c.rgb[2], 1.0f));
    ImGui::PushID(c.label.c_str());
    ImGui::PlotLines("", values.data(), int(values.size()), 0, nullptr, *lo, *hi,
                     ImVec2(ImGui::GetContentRegionAvail().x, 3.0f * ImGui::GetTextLineHeight()));
    ImGui::PopID();
    ImGui::PopStyleColor();
  }
  ImGui::TextDisabled("the last %.0f s", m.plotSeconds);
}

/// The stages' mean milliseconds a frame over the last frames, each as a bar of its share.
void drawTimings(const PanelModel& m) {
  if (!m.timings) {
    ImGui::TextDisabled("(measured in the window)");
    return;
  }
  double total = 0;
  for (int r = 0; r < StageTimes::kRows; ++r) total += m.timings->meanMs(StageTimes::Row(r));
  for (int r = 0; r < StageTimes::kRows; ++r) {
    const double ms = m.timings->meanMs(StageTimes::Row(r));
    char text[96];
    std::snprintf(text, sizeof text, "%s  %.2f ms", StageTimes::name(StageTimes::Row(r)), ms);
    ImGui::ProgressBar(total > 0 ? float(ms / total) : 0.0f, ImVec2(-1.0f, 0.0f), text);
  }
  ImGui::TextDisabled("a frame: the mean of the last %zu", m.timings->frames());
}

void drawHelp(const PanelModel& m) {
  if (!m.help) return;
  for (const std::string& line : *m.help) {
    const std::size_t tab = line.find('\t');
    if (tab == std::string::npos) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("%s", line.c_str());
      ImGui::PopStyleColor();
      continue;
    }
    // The key, then what it does in a second column (under the key when the key is wider).
    const std::string keys = line.substr(0, tab);
    const float column = ImGui::GetFontSize() * 9.0f;
    ImGui::TextUnformatted(keys.c_str());
    if (ImGui::CalcTextSize(keys.c_str()).x + ImGui::GetStyle().ItemSpacing.x <
        column - ImGui::GetStyle().WindowPadding.x)
      ImGui::SameLine(column);
    else
      ImGui::SetCursorPosX(column);
    ImGui::TextWrapped("%s", line.substr(tab + 1).c_str());
  }
}

}  // namespace

void drawPanel(const PanelModel& m, long generation, PanelEdits& edits, PanelActions& out) {
  const ImGuiIO& io = ImGui::GetIO();
  const int width = panelWidth(int(io.DisplaySize.x), int(io.DisplaySize.y));
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(float(width), io.DisplaySize.y));
  const float* bg = kPanelBackground;
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(bg[0], bg[1], bg[2], 1.0f));
  ImGui::Begin("a3", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  drawStatus(m);
  if (header("run")) {
    drawRun(m, out);
    drawScenes(m, out);
  }
  if (header("solver")) drawSolver(m, out);
  if (header("energy")) drawPlot(m);
  if (header("timings")) drawTimings(m);
  if (header("view")) {
    drawView(m, out);
    drawCamera(out);
  }
  if (header("parameters")) drawParameters(m, generation, edits, out);
  if (m.helpOpen != edits.helpOpen) ImGui::SetNextItemOpen(edits.helpOpen = m.helpOpen);
  if (header("keys", false)) drawHelp(m);
  ImGui::TextDisabled(m.interactive ? "Tab hides this panel" : "a3-headless --hud");
  ImGui::PopItemWidth();
  ImGui::End();
  ImGui::PopStyleColor();
}

std::optional<std::string> panelAction(const std::string& token, const SceneSpec* spec,
                                       PanelActions& out) {
  const std::size_t eq = token.find('=');
  if (eq == std::string::npos) return "'" + printable(token, 40) + "' is not name=value";
  const std::string name = token.substr(0, eq), value = token.substr(eq + 1);
  if (name == "scene") {
    const auto& all = scenes();
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all[k].name == value) return out.scene = k, std::nullopt;
    return "scene=" + printable(value, 40) + ": expected one of " + sceneNames();
  }
  if (name == "solver") {
    if (value.size() == 1 && findStepper(value[0])) return out.solver = value[0], std::nullopt;
    return "solver=" + printable(value, 40) + ": expected a solver letter";
  }
  if (name == "grid") {
    char* end = nullptr;
    const long n = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || n < 2 || n > kMaxGrid)
      return "grid=" + printable(value, 40) + ": expected a whole number from 2 to " +
             std::to_string(kMaxGrid);
    if (!spec) return std::nullopt;
    SceneSpec edited = *spec;
    ClothParams* c = edited.system.get_if<ClothParams>();
    if (!c) return std::string("grid=N: the scene has no cloth");
    c->n = int(n);
    out.rebuild = std::move(edited);
    return std::nullopt;
  }
  return "'" + printable(name, 40) + "=' is not a panel action; expected scene=, solver= or grid=";
}

}  // namespace a3::app
