// The Flow panel: the cine of particles (play, pause, the phase, its speed), how many particles
// and how long their trails, the vortex threshold, hiding laminar lines, lines in front of the
// picture, and loopback to see them inside the vessel.
#include "viewer_window.h"

#include <cstdio>

#include <imgui.h>

namespace tc {

void Viewer::startFlow(AsyncSceneLoader::Result& result) {
  flow_.stop();
  if (!result.field) return;
  try {
    std::string how;
    FlowMask mask = particleMask(options_.flow, *scene_, tf_.function, how);
    flow_.start(result.field, std::move(mask), options_.flow, how);
    char line[256];
    std::snprintf(line, sizeof line, "flow: %zu particles in %s, %d phases%s", flow_.particleCount(), how.c_str(), flow_.phaseCount(),
                  flow_.playing() ? ", playing" : "");
    log(line);
  } catch (const std::exception& e) {
    error_ += (error_.empty() ? "" : "\n") + std::string(e.what());
    log(std::string("flow failed: ") + e.what());
    flow_.stop();
  }
  lastFlowTick_ = ViewerClock::now();
}

// Once a frame: the cine moves on by the time since the last frame (at most a tenth of a second,
// so that a stall does not jump). A screenshot asked for holds it until the frame it waits for
// is shown.
void Viewer::playFlow() {
  const ViewerClock::time_point now = ViewerClock::now();
  const double wallMs = std::min(100.0, std::chrono::duration<double, std::milli>(now - lastFlowTick_).count());
  lastFlowTick_ = now;
  if (shots_.pending || shots_.windowPending) return;
  const int before = flow_.phase();
  if (!flow_.tick(wallMs)) return;
  dirty_ = true;
  if (flow_.phase() != before) log("flow phase " + std::to_string(flow_.phase()));
}

void Viewer::flowSection() {
  FlowSetup& s = flow_.setup();
  if (ImGui::Button(flow_.playing() ? "Pause" : "Play")) {
    flow_.setPlaying(!flow_.playing());
    log(flow_.playing() ? "flow play" : "flow pause");
  }
  ImGui::SameLine();
  ImGui::Text("%.0f ms, phase %d of %d", flow_.timeMs(), flow_.phase(), flow_.phaseCount());
  int phase = flow_.phase();
  if (flow_.phaseCount() > 1 && ImGui::SliderInt("phase", &phase, 0, flow_.phaseCount() - 1)) {
    flow_.seekPhase(phase);
    dirty_ = true;
    log("flow phase " + std::to_string(flow_.phase()));
  }
  float speed = static_cast<float>(flow_.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.005f, 1.0f, "%.3fx", ImGuiSliderFlags_Logarithmic)) flow_.speed = speed;
  ImGui::SliderInt("particles", &s.particles, 100, 20000, "%d", ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    flow_.restart();
    dirty_ = true;
    log("flow particles " + std::to_string(flow_.particleCount()));
  }
  float trail = static_cast<float>(s.trailMs);
  if (ImGui::SliderFloat("trail (ms)", &trail, 5.0f, 1000.0f, "%.0f", ImGuiSliderFlags_Logarithmic)) s.trailMs = trail;
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    flow_.restart();
    dirty_ = true;
    log("flow trail " + std::to_string(static_cast<int>(s.trailMs)) + " ms");
  }
  float turns = static_cast<float>(s.vortexTurns);
  if (ImGui::SliderFloat("vortex turns", &turns, 0.1f, 4.0f, "%.2f")) {
    s.vortexTurns = turns;
    flow_.relabel();
    dirty_ = true;
  }
  if (ImGui::Checkbox("hide laminar", &s.hideLaminar)) {
    flow_.relabel();
    dirty_ = true;
    log(s.hideLaminar ? "flow hide laminar" : "flow show laminar");
  }
  int colour = s.style.colour == LineColour::Class ? 1 : 0;
  if (ImGui::Combo("colour", &colour, "speed\0class (vortex red)\0")) {
    s.style.colour = colour ? LineColour::Class : LineColour::Speed;
    dirty_ = true;
  }
  if (ImGui::Checkbox("lines in front (as over a MIP)", &s.linesInFront)) dirty_ = true;
  if (ImGui::Checkbox("loopback (see inside)", &st_.settings.mode.loopback.enabled)) {
    dirty_ = true;
    log(st_.settings.mode.loopback.enabled ? "loopback on" : "loopback off");
  }
  ImGui::TextWrapped("%zu particles seeded in %s; advanced in %.1f ms a frame", flow_.particleCount(), flow_.maskHow().c_str(), flow_.lastAdvanceMs());
}

}  // namespace tc
