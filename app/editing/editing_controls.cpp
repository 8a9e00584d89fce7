#include "editing_controls.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include "calvaria/interaction/pointer_ray.hpp"
#include "calvaria/interaction/render_interop.hpp"

namespace calvaria::app {

EditingControls::EditingControls(interaction::EditingSession& session) : session_(session) {}

void EditingControls::choose(char key) {
  interaction::ToolContext& context = session_.toolContext();
  // The tool in use is cancelled (what it had begun is dropped) before the next one takes its place.
  const auto switchTo = [&](std::unique_ptr<interaction::Tool> next) {
    if (tool_) tool_->cancel(context);
    tool_ = std::move(next);
  };
  const auto moveTool = [&] {
    auto tool = std::make_unique<interaction::MoveSegmentTool>();
    tool->setConstraint(moveMode_, moveAxis_);
    return tool;
  };
  switch (key) {
    case 'n':
      switchTo(nullptr);
      break;
    case 'm':
      switchTo(moveTool());
      break;
    case 'v':
      switchTo(std::make_unique<interaction::SelectTool>());
      break;
    case 't':
      switchTo(std::make_unique<interaction::AdjustPlaneTool>());
      break;
    case 'c':
    case 'p':
      switchTo(std::make_unique<interaction::CuttingPlaneTool>(key == 'c' ? interaction::CuttingPlaneMethod::ThreePoints
                                                                          : interaction::CuttingPlaneMethod::PerpendicularToBone));
      break;
    case 'e':
    case 's':
    case 'i': {
      // e edge markers, s surface markers; i switches between the implant's outside and inside.
      if (key == 'i') markerSide_ = markerSide_ == MarkerSide::Outside ? MarkerSide::Inside : MarkerSide::Outside;
      auto* markers = dynamic_cast<interaction::MarkerTool*>(tool_.get());
      if (key == 'i' && (!markers || markers->dragging())) break;
      const MarkerKind kind = key == 'e' ? MarkerKind::Edge : key == 's' ? MarkerKind::Surface : markers->kind();
      switchTo(std::make_unique<interaction::MarkerTool>(kind, markerSide_));
      break;
    }
    case 'd':
    case 'a':
    case 'g':
      // d distance, a angle, g distance to the nearest reference point (landmark).
      switchTo(std::make_unique<interaction::MeasureTool>(key == 'd'   ? MeasurementKind::Distance
                                                          : key == 'a' ? MeasurementKind::Angle
                                                                       : MeasurementKind::ToReference));
      break;
    case 'l':
      switchTo(std::make_unique<interaction::CutPathTool>());
      break;
    case 'w':
      switchTo(std::make_unique<interaction::TemplateTool>());
      break;
    case 'b':
      switchTo(std::make_unique<interaction::ScrewTool>());
      break;
    case 'x':
    case 'y':
    case 'z':
    case 'r':
      if (key == 'r') moveMode_ = moveMode_ == interaction::MoveMode::Translate ? interaction::MoveMode::Rotate : interaction::MoveMode::Translate;
      else moveAxis_ = key == 'x' ? Eigen::Vector3d::UnitX() : key == 'y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
      if (auto* move = dynamic_cast<interaction::MoveSegmentTool*>(tool_.get()); move && !move->grabbing()) move->setConstraint(moveMode_, moveAxis_);
      break;
    case 'k': {
      // Cut along the newest cutting plane or cut path.
      std::string newest;
      for (const Entity& entity : session_.history().plan().entities)
        if (std::holds_alternative<CuttingPlaneEntity>(entity) || std::holds_alternative<CutPathEntity>(entity)) newest = entityId(entity);
      message_ = newest.empty() ? "draw a cutting plane (c or p) or a cut path (l) first"
                 : session_.cutAlong(newest)        ? "cut along " + newest
                 : !session_.cutProblem().empty() ? "not cut: " + session_.cutProblem()
                                                  : newest + " is cut already";
      break;
    }
    case 'u':
      message_ = session_.takeProposedMarkers() ? "the proposed markers are the plan's now: drag them with e or s"
                                                : "no proposed markers to take: wait for the implant, or its design has markers already";
      break;
    case '\r':
    case '\n':
      if (tool_) tool_->finish(context);
      break;
    default:
      break;
  }
}

bool EditingControls::handle(const render::WindowInput& input, const EditCommands& commands, const render::CameraView& camera, int width,
                             int height) {
  apply(commands);
  for (const char key : input.typed) choose(key);
  sizeGizmoFor(camera);
  const interaction::Ray ray = interaction::rayThroughPixel(camera, input.cursorX + 0.5, input.cursorY + 0.5, width, height);
  const bool pressed = input.left && !leftWasDown_, released = !input.left && leftWasDown_;
  leftWasDown_ = input.left;
  interaction::PointerEvent event;
  event.origin = ray.origin;
  event.direction = ray.direction;
  event.buttons = interaction::button::kPrimary;
  event.action = pressed ? interaction::PointerAction::Press
                 : released ? interaction::PointerAction::Release
                 : input.left ? interaction::PointerAction::Drag
                              : interaction::PointerAction::Hover;
  if (event.action == interaction::PointerAction::Hover) event.buttons = 0;
  event.modifiers = (input.shift ? interaction::modifier::kShift : 0u) | (input.control ? interaction::modifier::kControl : 0u);
  const bool taken = pointer(event);
  if (input.escape && tool_) tool_->cancel(session_.toolContext());
  return taken;
}

void EditingControls::apply(const EditCommands& commands) {
  interaction::PlanHistory& history = session_.history();
  if (commands.undo && history.undo()) message_ = "undone";
  if (commands.redo && history.redo()) message_ = "redone";
  if (commands.save) {
    session_.save();
    message_ = "saved";
  }
  if (commands.waitForImplant) {
    session_.scene();  // asks for the design of the plan as it is now
    session_.waitForPreview();
  }
  for (const PlateChange& change : commands.plateChanges) changePlate(change);
  if (commands.waitForPlate) {
    session_.scene();  // asks for the plate of the plan as it is now
    session_.waitForPlate();
  }
  if (commands.takeProposedScrews)
    message_ = session_.takeProposedScrews() ? "the proposed screw holes are the plate's now: move them with b" : session_.plateProblem();
  if (commands.proposePlateOutline) {
    if (const std::optional<std::string> path = session_.proposePlateOutline()) {
      session_.select(*path);
      message_ = "the plate's outline is " + *path;
    } else {
      message_ = "no plate outline: " + session_.plateProblem();
    }
  }
  if (std::string notice = session_.takeNotice(); !notice.empty()) message_ = std::move(notice);
}

void EditingControls::changePlate(const PlateChange& change) {
  interaction::PlanHistory& history = session_.history();
  const PlateProduct* plate = interaction::plateOver(history.plan());
  if (!plate) {
    message_ = "the plan has no plate";
    return;
  }
  const interaction::PlateParameterRange& range = interaction::plateParameterRange(change.parameter);
  if (!interaction::plateParameterApplies(*plate, change.parameter)) {
    message_ = fmt::format("the {} of {} is set by its outline, {}", range.words, plate->id, plate->outline);
    return;
  }
  const std::optional<double> mm = change.steps != 0 ? interaction::steppedPlateParameter(*plate, change.parameter, change.steps) : change.mm;
  const std::string id = plate->id;
  history.apply(fmt::format("{} of {}", range.words, id), [&](Plan& edited) {
    if (PlateProduct* p = interaction::plateNamed(edited, id)) interaction::setPlateParameter(*p, change.parameter, mm);
  });
  const std::optional<double> now = interaction::plateParameter(*interaction::plateOver(history.plan()), change.parameter);
  message_ = now ? fmt::format("{}: {} {:.{}f} mm", id, range.words, *now, range.decimals) : fmt::format("{}: {}", id, range.offWords);
}

void EditingControls::sizeGizmoFor(const render::CameraView& camera) {
  // The gizmo keeps its size on the screen whatever the zoom.
  if (const std::optional<render::Gizmo> gizmo = toolGizmo()) {
    const double size = interaction::gizmoSizeFor(camera, interaction::toEigen(gizmo->origin));
    tool_->setGizmoSize(size);
  }
}

bool EditingControls::pointer(const interaction::PointerEvent& event) {
  const std::optional<PickResult> hover = session_.index().pick(event.origin, event.direction, layer::kBone);
  hovered_.reset();
  if (hover) hovered_ = hover->object;
  const auto& names = session_.toolContext().entityOfObject;
  underPointer_ = hover ? fmt::format("{} at ({:.1f}, {:.1f}, {:.1f}) mm", names.contains(hover->object) ? names.at(hover->object) : "bone",
                                      hover->position.x(), hover->position.y(), hover->position.z())
                        : "";
  hoverPoint_ = hover ? std::optional<Eigen::Vector3d>(hover->position) : std::nullopt;
  if (!tool_) return false;
  tool_->handle(event, session_.toolContext());
  return true;
}

std::optional<render::Gizmo> EditingControls::toolGizmo() const {
  if (!tool_) return std::nullopt;
  return tool_->gizmo(session_.toolContext());
}

void EditingControls::addToolOverlays(render::Scene& scene) const {
  // The object under the pointer lights up where a click would take it: selecting and moving.
  if (hovered_ && tool_ && tool_->takesObjects())
    if (const std::optional<std::size_t> mesh = session_.sceneMeshOf(*hovered_);
        mesh && *mesh < scene.meshes.size() && scene.meshes[*mesh].highlight == render::Highlight::None)
      scene.meshes[*mesh].highlight = render::Highlight::Hovered;
  scene.gizmo = toolGizmo();
  // The points a tool has collected so far, over the bone so that none hides behind it.
  if (!tool_) return;
  const auto [points, joined] = tool_->collectedPoints(session_.toolContext());
  if (points.empty()) return;
  render::PointSet dots;
  dots.colour = glm::vec3(1.0f, 0.55f, 0.1f);
  dots.size = 8.0f;
  dots.onTop = true;
  render::Polyline line;
  line.colour = dots.colour;
  line.onTop = true;
  for (const Eigen::Vector3d& p : points) {
    dots.points.push_back(interaction::toGlm(p));
    line.points.push_back(interaction::toGlm(p));
  }
  scene.points.push_back(std::move(dots));
  if (joined && line.points.size() > 1) scene.polylines.push_back(std::move(line));
}

std::string EditingControls::statusLine() const {
  const std::string toolStatus = tool_ ? tool_->statusLine(session_.toolContext())
                                        : "n navigate, v select, m move segment, c/p cutting plane, t adjust it, l cut path, k cut, w strip template, e/s markers, b screw holes, d/a/g measure";
  const std::string& notSaved = session_.history().autosaveProblem();
  return fmt::format("[{}] {}  |  {}  |  {}{}", activeTool(), toolStatus, underPointer_.empty() ? "-" : underPointer_, message_,
                     notSaved.empty() ? "" : "  |  NOT AUTOSAVED: " + notSaved);
}

void EditingControls::drawStatusBar(float width, float height) const {
  ImGui::SetNextWindowPos(ImVec2(0.0f, height - 26.0f));
  ImGui::SetNextWindowSize(ImVec2(width, 26.0f));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::TextUnformatted(statusLine().c_str());
  ImGui::End();
}

}  // namespace calvaria::app
