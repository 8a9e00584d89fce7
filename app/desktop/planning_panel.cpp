#include "planning_panel.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <array>

#include "calvaria/interaction/measure_tool.hpp"
#include "calvaria/interaction/plate_parameters.hpp"
#include "calvaria/interaction/render_interop.hpp"
#include "tool_keys.hpp"

namespace calvaria::app {
namespace {

void drawPalette(EditingControls& controls) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float buttonWidth = (ImGui::GetContentRegionAvail().x - 2.0f * spacing) / 3.0f;
  int column = 0;
  for (const ToolKey& entry : kToolKeys) {
    if (!entry.paletteLabel) continue;
    if (column++ % 3) ImGui::SameLine();
    const bool active = !entry.tool.empty() && controls.activeTool() == entry.tool;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(entry.paletteLabel, ImVec2(buttonWidth, 0))) controls.choose(entry.key);
    if (active) ImGui::PopStyleColor();
  }
}

const char* entityKind(const Entity& entity) {
  return std::visit(
      [](const auto& e) -> const char* {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, ReferencePoint>) return "reference point";
        else if constexpr (std::is_same_v<T, ImplantDesignEntity>) return "implant design";
        else if constexpr (std::is_same_v<T, CuttingPlaneEntity>) return "cutting plane";
        else if constexpr (std::is_same_v<T, BoneSegmentEntity>) return "bone segment";
        else if constexpr (std::is_same_v<T, CutPathEntity>) return "cut path";
        else if constexpr (std::is_same_v<T, MeasurementEntity>) return "measurement";
        else return "strip template";
      },
      entity);
}

void drawEntityList(interaction::EditingSession& session) {
  const interaction::Selection& selected = session.toolContext().selection;
  const render::Scene& scene = session.scene();
  // The bones as drawn (segments, pieces not named yet, uncut bones), then the plan's other entities.
  for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    const bool chosen = scene.meshes[k].highlight == render::Highlight::Selected;
    if (ImGui::Selectable(scene.meshes[k].name.c_str(), chosen)) session.selectSceneMesh(k);
    ImGui::PopID();
  }
  for (const Entity& entity : session.history().plan().entities) {
    if (std::holds_alternative<BoneSegmentEntity>(entity)) continue;  // listed with the bones above
    const std::string& id = entityId(entity);
    const std::string label = fmt::format("{}  ({})", id, entityKind(entity));
    if (ImGui::Selectable(label.c_str(), selected.entity == id && selected.marker.empty())) session.select(id);
    if (const auto* design = std::get_if<ImplantDesignEntity>(&entity)) {
      ImGui::Indent();
      for (const ImplantMarker& marker : design->markers) {
        const std::string line = fmt::format("{}  {} {}", marker.id, markerKindName(marker.kind), markerSideName(marker.side));
        if (ImGui::Selectable(line.c_str(), selected.entity == id && selected.marker == marker.id))
          session.toolContext().selection = interaction::Selection{0, std::nullopt, id, marker.id};
      }
      ImGui::Unindent();
    }
  }
}

void drawSegmentProperties(interaction::EditingSession& session, PlanningPanelState& state) {
  interaction::ToolContext& context = session.toolContext();
  const interaction::Selection& selected = context.selection;
  const Eigen::Isometry3d pose = interaction::poseOfObject(selected.object, context);
  const Eigen::Vector3d pivot = pose * selected.pointOnObject.value_or(Eigen::Vector3d::Zero());
  const interaction::SegmentDisplacement shown = interaction::displacementOf(pose, selected.pointOnObject.value_or(Eigen::Vector3d::Zero()));
  ImGui::Text("%s: %.1f mm, %.1f deg from where the cut left it", interaction::selectionText(selected).c_str(), shown.millimetres,
              shown.degrees);
  ImGui::Text("pivot (%.1f, %.1f, %.1f) mm", pivot.x(), pivot.y(), pivot.z());
  ImGui::InputFloat3("move by (mm)", state.moveBy.data(), "%.1f");
  ImGui::InputFloat3("turn by (deg)", state.turnBy.data(), "%.1f");
  if (ImGui::Button("apply")) {
    interaction::moveSegment(context, selected.object, interaction::typedMove(state.moveBy.cast<double>(), state.turnBy.cast<double>(), pivot));
    state.moveBy.setZero(), state.turnBy.setZero();
  }
  ImGui::SameLine();
  if (ImGui::Button("put back")) interaction::moveSegment(context, selected.object, pose.inverse());
  // A named segment's colour is the plan's: one step when the picker is let go.
  const auto* segment = interaction::entityNamed<BoneSegmentEntity>(session.history().plan(), selected.entity);
  if (!segment) return;
  const std::optional<std::size_t> mesh = session.sceneMeshOf(selected.object);
  if (!mesh) return;
  glm::vec3& colour = session.scene().meshes[*mesh].colour;  // edited live, kept on release
  ImGui::ColorEdit3("colour", &colour.x, ImGuiColorEditFlags_NoInputs);
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    const std::string id = segment->id;
    const Eigen::Vector3d chosen(colour.x, colour.y, colour.z);
    session.history().apply("colour " + id, [&](Plan& plan) {
      if (BoneSegmentEntity* edited = interaction::entityNamed<BoneSegmentEntity>(plan, id)) edited->colour = chosen;
    });
  }
}

void drawPlaneProperties(EditingControls& controls, interaction::EditingSession& session, const CuttingPlaneEntity& cutting,
                         PlanningPanelState& state) {
  const Plane& plane = cutting.plane;
  ImGui::Text("point (%.1f, %.1f, %.1f) mm", plane.point.x(), plane.point.y(), plane.point.z());
  ImGui::Text("normal (%.3f, %.3f, %.3f)", plane.normal.x(), plane.normal.y(), plane.normal.z());
  ImGui::InputFloat("offset (mm)", &state.planeOffset, 0.5f, 5.0f, "%.1f");
  ImGui::InputFloat("tilt (deg, red)", &state.planeTiltFirst, 1.0f, 5.0f, "%.1f");
  ImGui::InputFloat("tilt (deg, green)", &state.planeTiltSecond, 1.0f, 5.0f, "%.1f");
  if (ImGui::Button("apply")) {
    const Plane moved = interaction::adjustedPlane(plane, state.planeOffset, state.planeTiltFirst, state.planeTiltSecond);
    interaction::setCuttingPlane(session.toolContext(), cutting.id, moved);
    state.planeOffset = state.planeTiltFirst = state.planeTiltSecond = 0.0f;
  }
  ImGui::SameLine();
  if (ImGui::Button("cut along it")) {
    controls.say(session.cutAlong(cutting.id)       ? "cut along " + cutting.id
                 : !session.cutProblem().empty() ? "not cut: " + session.cutProblem()
                                                 : cutting.id + " is cut already");
  }
}

// The template's flat pattern as it will be printed (cut outline, strip lines and ids), scaled to the
// panel's width.
void drawFlatPattern(const FlatPattern& pattern) {
  const float width = ImGui::GetContentRegionAvail().x;
  const Eigen::Vector2d size = pattern.bounds.sizes();
  if (size.x() <= 0.0 || size.y() <= 0.0) return;
  const float scale = std::min(width / float(size.x()), 220.0f / float(size.y()));
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  const auto at = [&](const Eigen::Vector2d& p) {
    return ImVec2(corner.x + scale * float(p.x() - pattern.bounds.min().x()), corner.y + scale * float(pattern.bounds.max().y() - p.y()));
  };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const FlatStrip& strip : pattern.strips) {
    for (const FlatLine& line : strip.lines) draw->AddLine(at(line.start), at(line.end), IM_COL32(120, 170, 200, 255), 1.0f);
    draw->AddText(at(strip.labelPosition), IM_COL32(230, 230, 230, 255), strip.id.c_str());
  }
  for (const std::vector<Eigen::Vector2d>& ring : pattern.cutOutline)
    for (std::size_t k = 0; k < ring.size(); ++k) draw->AddLine(at(ring[k]), at(ring[(k + 1) % ring.size()]), IM_COL32(255, 255, 255, 255), 1.5f);
  ImGui::Dummy(ImVec2(width, scale * float(size.y()) + 4.0f));
}

// A closed cut path as the outline of one of the plan's plates (or back to the overlap's).
void drawPlateOutlineChoice(EditingControls& controls, interaction::EditingSession& session, const CutPathEntity& path) {
  for (const Product& product : session.history().plan().products) {
    const auto* plate = std::get_if<PlateProduct>(&product);
    if (!plate) continue;
    ImGui::PushID(plate->id.c_str());
    const std::string plateId = plate->id, pathId = path.id;
    if (plate->outline == path.id) {
      ImGui::Text("the outline of plate %s", plate->id.c_str());
      ImGui::SameLine();
      if (ImGui::Button("use the overlap instead")) {
        session.history().apply(plateId + " by its overlap", [&](Plan& edited) {
          for (Product& p : edited.products)
            if (auto* p2 = std::get_if<PlateProduct>(&p); p2 && p2->id == plateId) p2->outline.clear();
        });
        controls.say(plateId + " follows its overlap again");
      }
    } else if (ImGui::Button(("make it the outline of plate " + plate->id).c_str())) {
      session.history().apply(pathId + " outlines " + plateId, [&](Plan& edited) {
        for (Product& p : edited.products)
          if (auto* p2 = std::get_if<PlateProduct>(&p); p2 && p2->id == plateId) p2->outline = pathId, p2->sideOverlaps.clear();
      });
      controls.say(pathId + " is the outline of " + plateId);
    }
    ImGui::PopID();
  }
}

void drawTemplateProperties(interaction::EditingSession& session, const StripTemplateEntity& strips) {
  ImGui::Text("%s on %s: %zu main points, %zu vertical strips", strips.id.c_str(), strips.segment.c_str(), strips.mainPoints.size(),
              strips.crossPoints.size());
  float width = static_cast<float>(strips.stripWidthMm.value_or(kStripWidthMm));
  // One undo step per drag of the slider; the strips follow it.
  interaction::PlanHistory& history = session.history();
  if (ImGui::SliderFloat("strip width (mm)", &width, 2.0f, 12.0f, "%.1f")) {
    if (!history.dragging()) history.begin("strip width of " + strips.id);
    const std::string id = strips.id;
    history.update([&](Plan& plan) {
      if (StripTemplateEntity* edited = interaction::entityNamed<StripTemplateEntity>(plan, id)) edited->stripWidthMm = width;
    });
  }
  if (ImGui::IsItemDeactivatedAfterEdit() && history.dragging()) history.commit();
  const interaction::EditingSession::TemplateView* view = session.templateView(strips.id);
  if (!view) return;
  if (!view->problem.empty()) {
    ImGui::TextWrapped("not made: %s", view->problem.c_str());
    return;
  }
  if (!view->pattern) return;
  double longest = 0.0;
  for (const FlatStrip& strip : view->pattern->strips) longest = std::max(longest, strip.lines[kCentreLine].curveLengthMm);
  ImGui::Text("pattern %.0f x %.0f mm, strips up to %.1f mm long", view->pattern->bounds.sizes().x(), view->pattern->bounds.sizes().y(), longest);
  drawFlatPattern(*view->pattern);
}

// A plate product's parameters: the plate over the design shown follows them in the background,
// see-through over the bone. One undo step per drag of a slider, per click of a box.
void drawPlateParameters(EditingControls& controls, interaction::EditingSession& session, const PlateProduct& plate) {
  interaction::PlanHistory& history = session.history();
  const std::string id = plate.id;
  ImGui::PushID(id.c_str());
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);  // room for the sliders' labels beside them
  ImGui::Text("%s over %s", id.c_str(), plate.design.c_str());
  for (const interaction::PlateParameter parameter : interaction::kPlateParameters) {
    const interaction::PlateParameterRange& range = interaction::plateParameterRange(parameter);
    const std::string step = fmt::format("{} of {}", range.words, id);
    const auto set = [&](std::optional<double> mm) {
      return [&, mm](Plan& edited) {
        if (PlateProduct* p = interaction::plateNamed(edited, id)) interaction::setPlateParameter(*p, parameter, mm);
      };
    };
    if (!interaction::plateParameterApplies(plate, parameter)) {
      ImGui::TextDisabled("%s: set by its outline, %s", range.words, plate.outline.c_str());
      continue;
    }
    const std::optional<double> value = interaction::plateParameter(plate, parameter);
    if (range.canBeOff) {
      bool on = value.has_value();
      ImGui::PushID(range.name);
      if (ImGui::Checkbox("##on", &on)) history.apply(step, set(on ? std::optional(range.whenTurnedOn) : std::nullopt));
      ImGui::PopID();
      ImGui::SameLine();
      const bool picked = parameter == interaction::PlateParameter::ScrewSpacing && !plate.screwPositions.empty();
      if (!on && picked) ImGui::Text("%zu screw holes picked (b moves them)", plate.screwPositions.size());
      else if (!on) ImGui::TextDisabled("%s", range.offWords);
      if (!on) continue;
    }
    float mm = static_cast<float>(value.value_or(range.whenTurnedOn));
    if (ImGui::SliderFloat(range.label, &mm, static_cast<float>(range.lowest), static_cast<float>(range.highest), range.step < 1.0 ? "%.2f" : "%.1f")) {
      if (!history.dragging()) history.begin(step);
      history.update(set(static_cast<double>(mm)));
    }
    if (ImGui::IsItemDeactivatedAfterEdit() && history.dragging()) history.commit();
    if (parameter == interaction::PlateParameter::ScrewSpacing && ImGui::Button("take the proposed screw holes (to move them)")) {
      EditCommands commands;
      commands.takeProposedScrews = true;
      controls.apply(commands);
    }
  }
  ImGui::PopItemWidth();
  ImGui::PopID();
}

void drawProperties(EditingControls& controls, interaction::EditingSession& session, PlanningPanelState& state) {
  interaction::ToolContext& context = session.toolContext();
  const interaction::Selection selected = context.selection;
  if (selected.empty()) {
    ImGui::TextDisabled("nothing selected (v, then click; or pick from the list)");
    return;
  }
  if (selected.object != 0 && interaction::isSegment(selected.object, context)) {
    drawSegmentProperties(session, state);
    return;
  }
  const Plan& plan = session.history().plan();
  const Entity* entity = plan.findEntity(selected.entity);
  if (!entity) {
    ImGui::Text("%s (not a segment: cut the bone to move it)", interaction::selectionText(selected).c_str());
    return;
  }
  if (const auto* cutting = std::get_if<CuttingPlaneEntity>(entity)) {
    ImGui::Text("%s", cutting->id.c_str());
    drawPlaneProperties(controls, session, *cutting, state);
  } else if (const auto* path = std::get_if<CutPathEntity>(entity)) {
    double length = 0.0;
    for (std::size_t k = 1; k < path->points.size(); ++k) length += (path->points[k] - path->points[k - 1]).norm();
    if (path->closed && path->points.size() > 2) length += (path->points.front() - path->points.back()).norm();
    ImGui::Text("%s: %zu points, %s, %.1f mm drawn", path->id.c_str(), path->points.size(), path->closed ? "closed" : "open", length);
    if (ImGui::Button("cut along it"))
      controls.say(session.cutAlong(path->id)        ? "cut along " + path->id
                   : !session.cutProblem().empty() ? "not cut: " + session.cutProblem()
                                                   : path->id + " is cut already");
    if (path->closed) drawPlateOutlineChoice(controls, session, *path);
  } else if (const auto* measurement = std::get_if<MeasurementEntity>(entity)) {
    ImGui::Text("%s: %s", measurement->id.c_str(), interaction::measurementText(*measurement, plan).c_str());
  } else if (const auto* design = std::get_if<ImplantDesignEntity>(entity)) {
    const auto marker = std::find_if(design->markers.begin(), design->markers.end(), [&](const ImplantMarker& m) { return m.id == selected.marker; });
    if (marker == design->markers.end()) {
      ImGui::Text("%s: %zu markers", design->id.c_str(), design->markers.size());
      const bool hasPlate = std::any_of(plan.products.begin(), plan.products.end(), [&](const Product& product) {
        const auto* plate = std::get_if<PlateProduct>(&product);
        return plate && plate->design == design->id;
      });
      if (hasPlate && ImGui::Button("propose the plate's outline")) {
        EditCommands commands;
        commands.proposePlateOutline = true;
        controls.apply(commands);
      }
      return;
    }
    ImGui::Text("%s: %s marker (%s) at (%.1f, %.1f, %.1f) mm", marker->id.c_str(), markerKindName(marker->kind), markerSideName(marker->side),
                marker->position.x(), marker->position.y(), marker->position.z());
    if (ImGui::Button("delete marker")) {
      const std::string designId = design->id, markerId = marker->id;
      session.history().apply("delete " + markerId, [&](Plan& edited) {
        if (ImplantDesignEntity* d = interaction::entityNamed<ImplantDesignEntity>(edited, designId))
          std::erase_if(d->markers, [&](const ImplantMarker& m) { return m.id == markerId; });
      });
      context.selection = {};
    }
  } else if (const auto* strips = std::get_if<StripTemplateEntity>(entity)) {
    drawTemplateProperties(session, *strips);
  } else if (const auto* reference = std::get_if<ReferencePoint>(entity)) {
    ImGui::Text("%s at (%.1f, %.1f, %.1f) mm", reference->id.c_str(), reference->position.x(), reference->position.y(), reference->position.z());
  }
}

void drawHistory(EditingControls& controls, interaction::EditingSession& session) {
  interaction::PlanHistory& history = session.history();
  if (ImGui::Button("undo") && history.undo()) controls.say("undone");
  ImGui::SameLine();
  if (ImGui::Button("redo") && history.redo()) controls.say("redone");
  ImGui::SameLine();
  if (ImGui::Button("save")) {
    session.save();
    controls.say("saved");
  }
  const std::vector<std::string> steps = history.stepNames();
  ImGui::BeginChild("steps", ImVec2(0, 110), true);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    // Steps after the current one are the redo list, drawn dim.
    if (k > history.currentStep()) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (ImGui::Selectable(steps[k].c_str(), k == history.currentStep())) {
      while (history.currentStep() > k && history.undo()) {}
      while (history.currentStep() < k && history.redo()) {}
    }
    if (k > history.currentStep()) ImGui::PopStyleColor();
    ImGui::PopID();
  }
  ImGui::EndChild();
}

}  // namespace

void drawPlanningPanel(EditingControls& controls, interaction::EditingSession& session, PlanningPanelState& state, float width) {
  ImGui::SetNextWindowPos(ImVec2(width - 500.0f, 10.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(490.0f, 0.0f), ImGuiCond_FirstUseEver);
  ImGui::Begin("Plan");
  if (ImGui::CollapsingHeader("Tools", ImGuiTreeNodeFlags_DefaultOpen)) drawPalette(controls);
  if (ImGui::CollapsingHeader("Plan", ImGuiTreeNodeFlags_DefaultOpen)) drawEntityList(session);
  if (ImGui::CollapsingHeader("Selected", ImGuiTreeNodeFlags_DefaultOpen)) drawProperties(controls, session, state);
  if (ImGui::CollapsingHeader("History", ImGuiTreeNodeFlags_DefaultOpen)) drawHistory(controls, session);
  if (ImGui::CollapsingHeader("Products", ImGuiTreeNodeFlags_DefaultOpen)) {
    const std::filesystem::path folder = productsFolderOf(session.planFile());
    ImGui::BeginDisabled(state.products.running() || session.history().plan().products.empty());
    if (ImGui::Button("make products")) state.products.start(session.history().plan(), session.planFile(), folder);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextWrapped("%s", state.products.status().empty() ? ("into " + folder.string()).c_str() : state.products.status().c_str());
    if (!session.previewStatus().empty()) {
      ImGui::TextWrapped("%s", session.previewStatus().c_str());
      if (ImGui::Button("take the proposed markers (u)")) controls.choose('u');
    }
    for (const Product& product : session.history().plan().products)
      if (const auto* plate = std::get_if<PlateProduct>(&product)) drawPlateParameters(controls, session, *plate);
    if (!session.plateStatus().empty()) ImGui::TextWrapped("%s", session.plateStatus().c_str());
  }
  ImGui::End();
}

}  // namespace calvaria::app
