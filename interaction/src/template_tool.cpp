#include "calvaria/interaction/template_tool.hpp"

#include <fmt/format.h>

#include <utility>

#include <cctype>
#include <set>

#include "calvaria/interaction/move_segment_tool.hpp"

namespace calvaria::interaction {

std::string templateFileName(const Plan& plan, const std::string& segmentName) {
  std::set<std::string> written;
  for (const Product& product : plan.products)
    for (const auto& [field, file] : productOutputFiles(product)) written.insert(file);
  std::string stem = "template_";
  for (const char c : segmentName) stem += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '_';
  const auto taken = [&](const std::string& candidate) {
    return written.contains(candidate + ".pdf") || written.contains(candidate + ".svg") || written.contains(candidate + ".stl");
  };
  std::string chosen = stem;
  for (int n = 2; taken(chosen); ++n) chosen = fmt::format("{}_{}", stem, n);
  return chosen + ".pdf";
}

TemplateTool::TemplateTool() { status_ = "click a bone segment where the template's main strip is to begin"; }

std::optional<Eigen::Vector3d> TemplateTool::firstPoint(const ToolContext& context) const {
  if (!first_) return std::nullopt;
  return poseOfObject(object_, context) * *first_;
}

void TemplateTool::handle(const PointerEvent& event, ToolContext& context) {
  const std::optional<PickResult> hit = clickedOn(event, context, layer::kBone);
  if (!hit) return;
  if (stage_ == TemplateStage::Segment) {
    start(*hit, context);
    return;
  }
  if (hit->object != object_) {
    status_ = "click on the template's own segment (Enter to finish, Escape to stop)";
    return;
  }
  // Where the point lies on the segment before the plan moves it.
  const Eigen::Vector3d onSegment = poseOfObject(object_, context).inverse() * hit->position;
  if (first_) addTemplate(onSegment, context);
  else addPoint(onSegment, context);
}

void TemplateTool::start(const PickResult& hit, ToolContext& context) {
  if (!isSegment(hit.object, context)) {
    status_ = "that bone is not cut into segments yet: cut it first (k), then lay the template on a segment";
    return;
  }
  object_ = hit.object;
  first_ = poseOfObject(object_, context).inverse() * hit.position;
  stage_ = TemplateStage::MainPoints;
  status_ = "click the next point of the main strip along the segment (perpendicular to the bone)";
}

void TemplateTool::addTemplate(const Eigen::Vector3d& second, ToolContext& context) {
  context.history.apply("add strip template", [&](Plan& plan) {
    const std::optional<std::string> segment = nameSegmentIn(plan, object_, context);
    if (!segment) return;
    const BoneSegmentEntity* named = entityNamed<BoneSegmentEntity>(plan, *segment);
    const std::string segmentName = named && !named->name.empty() ? named->name : *segment;
    StripTemplateEntity strips;
    strips.id = plan.newEntityId("strip-template");
    strips.name = "Template on " + segmentName;
    strips.segment = *segment;
    strips.mainPoints = {*first_, second};
    StripTemplateProduct printout;
    printout.id = strips.id + "-printout";
    printout.design = strips.id;
    printout.file = templateFileName(plan, segmentName);
    template_ = strips.id;
    plan.entities.push_back(std::move(strips));
    plan.products.push_back(std::move(printout));
  });
  first_.reset();
  context.selection.entity = template_;
  status_ = fmt::format("{}: 2 main points; click more along the strip, Enter for the vertical strips", template_);
}

void TemplateTool::addPoint(const Eigen::Vector3d& point, ToolContext& context) {
  std::size_t count = 0;
  const bool main = stage_ == TemplateStage::MainPoints;
  context.history.apply(main ? "add main point" : "add vertical strip", [&](Plan& plan) {
    if (StripTemplateEntity* strips = entityNamed<StripTemplateEntity>(plan, template_)) {
      auto& points = main ? strips->mainPoints : strips->crossPoints;
      points.push_back(point);
      count = points.size();
    }
  });
  status_ = main ? fmt::format("{}: {} main points; Enter for the vertical strips", template_, count)
                 : fmt::format("{}: {} vertical strip{}; click on the main curve for more, Enter to finish", template_, count, count == 1 ? "" : "s");
}

std::optional<std::string> TemplateTool::finish(ToolContext&) {
  switch (stage_) {
    case TemplateStage::Segment:
      status_ = "click a bone segment, then points along it, first";
      return std::nullopt;
    case TemplateStage::MainPoints:
      if (template_.empty()) {
        status_ = "click at least two points along the segment first";
        return std::nullopt;
      }
      stage_ = TemplateStage::CrossPoints;
      status_ = fmt::format("{}: click points on the main curve, one per vertical strip; Enter to finish", template_);
      return std::nullopt;
    case TemplateStage::CrossPoints:
      status_ = fmt::format("{} laid out; make products prints it", template_);
      stage_ = TemplateStage::Segment;
      return std::exchange(template_, {});
  }
  return std::nullopt;
}

Tool::CollectedPoints TemplateTool::collectedPoints(const ToolContext& context) const {
  CollectedPoints collected;
  if (const std::optional<Eigen::Vector3d> first = firstPoint(context)) collected.points = {*first};
  return collected;
}

void TemplateTool::cancel(ToolContext&) {
  stage_ = TemplateStage::Segment;
  template_.clear();
  first_.reset();
  object_ = 0;
  status_ = "template layout ended; click a bone segment to lay out another";
}

}  // namespace calvaria::interaction
